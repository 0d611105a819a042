// Tracking scores of predictions that carry track ids: CLEAR MOT (Bernardin and Stiefelhagen
// 2008: MOTA, MOTP, ID switches) and the identity scores of Ristani et al. 2016 (IDF1, IDP, IDR).
#pragma once
#include <optional>
#include <string>

#include "eval/evaluation_frames.h"

namespace vkp {

struct TrackingScores {
  double mota = 0;  // 1 - (fn + fp + id_switches) / gt; NaN when gt = 0
  double motp = 0;  // mean floor distance of the matched pairs, metres; NaN without a match
  double idf1 = 0, idp = 0, idr = 0;  // 2 IDTP / (gt + hypotheses), IDTP / hypotheses, IDTP / gt
  int id_switches = 0;
  int gt = 0, hypotheses = 0, matches = 0, fp = 0, fn = 0, idtp = 0;
};

struct TrackingResult {
  std::optional<TrackingScores> scores;
  std::string skipped_because;  // set when scores is empty
};

// Why tracking scores cannot be given (no prediction has a track id, or a cared-for truth
// person has no id), or nothing when they can. HOTA shares it.
std::optional<std::string> tracking_skip_reason(const EvalFrames& frames, const EvalSources& sources);

// Throws Error naming the file and frame when an id or a track id appears twice in the frame.
void check_unique_ids(const EvalFrame& f, const EvalSources& sources);

// Scores the predictions with a track_id (those without one are left out: a tracker's
// unconfirmed detections). Skipped (with the reason) when no prediction has a track id or a
// cared-for truth person has no id; throws Error naming the file and frame when an id or a
// track id appears twice in one frame.
TrackingResult evaluate_tracking(const EvalFrames& frames, const EvalSources& sources);

}  // namespace vkp
