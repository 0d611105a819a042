// HOTA, Higher Order Tracking Accuracy (Luiten et al., IJCV 2021), computed as TrackEval computes
// it: one matching per frame by global alignment score x similarity, then detection (DetA) and
// association (AssA) accuracy at each localisation threshold alpha = 0.05, 0.10, ..., 0.95.
// docs/methods/evaluation.md gives every definition and where this departs from TrackEval.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/evaluation_frames.h"

namespace vkp {

// One frame as HOTA sees it: the counted truth ids, the scored track ids (each distinct within
// the frame) and their similarity in [0, 1], truths x tracks; 0 is a pair that may not match.
struct HotaFrame {
  std::vector<int> truth_ids, track_ids;
  Eigen::MatrixXd similarity;
};

// The scores at one alpha. NaN where a denominator is 0 (DetRe without truth, DetPr without
// tracks, DetA and HOTA with neither); without a match AssA, AssRe, AssPr are 0 and LocA is 1,
// as TrackEval has them, so that the means over alpha stay defined.
struct HotaAtAlpha {
  double alpha = 0;
  int tp = 0, fn = 0, fp = 0;
  double hota = 0, deta = 0, assa = 0, loca = 0;
  double detre = 0, detpr = 0, assre = 0, asspr = 0;
};

struct HotaScores {
  // Means over the 19 alphas, as TrackEval reports them (HOTA is the mean of sqrt(DetA·AssA)
  // per alpha, not the root of the mean DetA and AssA). LocA is NaN when nothing matches at any
  // alpha.
  double hota = 0, deta = 0, assa = 0, loca = 0;
  double detre = 0, detpr = 0, assre = 0, asspr = 0;
  std::vector<HotaAtAlpha> by_alpha;  // alpha ascending
};

struct HotaResult {
  std::optional<HotaScores> scores;
  std::string skipped_because;  // set when scores is empty
};

// 0.05 + 0.05·k for k = 0..18, the thresholds as TrackEval spells them (np.arange(0.05, 0.99, 0.05)).
std::vector<double> hota_alphas();

// The similarity of a truth and a prediction whose floor points are d metres apart: 1 at the
// same spot, falling linearly to 0 at the match distance. Needs match_distance > 0.
double floor_similarity(double d, double match_distance);

// HOTA of a sequence of frames, in order.
HotaScores hota_scores(const std::vector<HotaFrame>& frames);

// HOTA of the lined-up files: the predictions with a track_id against the counted truth persons;
// a prediction that the detection matching gives to a don't-care person is left out, as are
// don't-care persons. Similarity: floor_similarity with the rule's match distance, or the box
// IoU under box matching. Skipped (with the reason) where tracking scores are
// (tracking_skip_reason), for a match distance of 0, and for recorded truth, whose rule has no
// similarity score. Throws Error when an id or a track id appears twice in one frame.
HotaResult evaluate_hota(const EvalFrames& frames, const MatchRule& rule, const EvalSources& sources);

}  // namespace vkp
