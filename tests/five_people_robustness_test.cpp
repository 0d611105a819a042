// The shipped depth detectors (RDSF, plan view, depth slices) on the real five_people frame as it would look
// through other cameras: re-rendered through cameras tilted and rolled by several degrees, at
// lower resolutions, with more depth noise, and cropped, each with its floor found automatically.
// The reference people are each detector's detections on the original frame, which must be the
// five people read off the image (tests/detect_cli_test.cpp's columns); here each variant is
// scored against the same people (centres within 0.3 m along the floor, the evaluator's match
// distance).
//
// What holds today, and so what is asserted: every variant misses at most one person and has at
// most one false detection; over all variants of a test at most two false detections appear, and
// at most one person is missed, except through the turned cameras, where at most
// Method::turned_missed are, and each half crop misses at most Method::crop_missed. Measured
// (models/rdsf.json): no false detection in any variant; the 7 turned cameras find 29 of the 35
// people (6 of them miss one person each); lower resolutions, noise and crops are exact.
// models/planview.json: docs/methods/planview.md. models/slices.json finds 4 of the 5 people
// with 2 false detections on the original frame, so it is scored against RDSF's five with those
// allowed on top (Method::reference); its figures are in docs/methods/slices.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/floor/floor_plane_estimator.h"
#include <vkpeople/io.hpp>
#include <vkpeople/detector.hpp>
#include "host/model_paths.h"
#include "tests/floor_test_frames.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

const Intrinsics kKinect{525, 525, 319.5, 239.5, 640, 480};

struct Found {
  std::vector<Detection> detections;
  FloorPlane ground;
};

struct Method {
  const char* name;
  int turned_missed;  // people the 7 turned cameras may miss in all
  int crop_missed;    // people each half crop may miss
  // A detector that does not give the five people on the original frame is scored against
  // another's (`reference`), with the misses and false detections it has there allowed on top.
  const char* reference = nullptr;
  int own_missed = 0;  // people missed on the original frame
  int own_false = 0;   // false detections on the original frame
  int variant_missed = 1;  // people one variant may miss
};

void PrintTo(const Method& m, std::ostream* os) { *os << m.name; }

Found detect(const std::string& method, const DepthFrame& f) {
  const auto floor = estimate_floor_plane(f);
  EXPECT_TRUE(floor.has_value()) << f.source << ": no floor found";
  if (!floor) return {};
  DetectorParams p;
  p.backend = std::shared_ptr<Backend>(&test::cpu_backend(), [](Backend*) {});
  p.models_dir = std::filesystem::path(default_model_path(method + ".json")).parent_path();
  p.floor = floor->plane;
  return {PeopleDetector::create(method, p)->detect(SensorFrame::from_depth(f)).people, floor->plane};
}

struct Score {
  int expected = 0, matched = 0, false_detections = 0;
};

// Each expected person matched by at most one detection within 0.3 m; the rest are false. A
// variant may miss Method::variant_missed people and add one false detection beyond the method's
// own on the original frame.
Score score_people(const std::string& name, const Found& found, const std::vector<Eigen::Vector3d>& expected,
                   const Method& method) {
  std::vector<int> taken(expected.size(), 0);
  Score s;
  s.expected = static_cast<int>(expected.size());
  std::string seen;  // what was found, for the failure message
  for (const auto& d : found.detections) {
    int best = -1;
    double best_d = 0.3, nearest = 1e9;
    const Eigen::Vector3d at = found.ground.project(d.center);
    for (size_t k = 0; k < expected.size(); ++k) {
      const double dist = (found.ground.project(expected[k]) - at).norm();
      nearest = std::min(nearest, dist);
      if (!taken[k] && dist <= best_d) best = static_cast<int>(k), best_d = dist;
    }
    if (best < 0) ++s.false_detections;
    else taken[best] = 1, ++s.matched;
    char line[160];
    std::snprintf(line, sizeof line, "  (%.2f, %.2f, %.2f) score %.1f, %.2f m from the nearest person\n", d.center.x(),
                  d.center.y(), d.center.z(), d.score, nearest);
    seen += line;
  }
  std::printf("[ robust   ] %s: %d of %d people, %d false\n", name.c_str(), s.matched, s.expected, s.false_detections);
  EXPECT_GE(s.matched, s.expected - method.variant_missed) << name << ": people missed; found\n" << seen;
  EXPECT_LE(s.false_detections, 1 + method.own_false) << name << ": false detections; found\n" << seen;
  return s;
}

// Over all variants of one test: at most `missed` people missed and `false_detections` false ones.
class Tally {
 public:
  explicit Tally(int missed = 1, int false_detections = 2) : missed_(missed), false_(false_detections) {}
  void add(const Score& s) {
    total_.expected += s.expected;
    total_.matched += s.matched;
    total_.false_detections += s.false_detections;
  }
  ~Tally() {
    EXPECT_GE(total_.matched, total_.expected - missed_) << "people missed over all variants";
    EXPECT_LE(total_.false_detections, false_) << "false detections over all variants";
  }

 private:
  int missed_, false_;
  Score total_;
};

class FivePeopleRobustness : public testing::TestWithParam<Method> {
 protected:
  void SetUp() override {
    VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
    const OrganizedCloud cloud = read_pcd(path.string());
    points_ = test::cloud_points(cloud);
    original_ = load_depth_frame(path.string(), std::nullopt);
    const Method& m = GetParam();
    reference_ = vkp::detect(m.reference != nullptr ? m.reference : m.name, original_).detections;
    ASSERT_EQ(reference_.size(), 5u) << m.name << ": the reference must give the five people";
    if (m.reference != nullptr) {
      const Score own = score_people(std::string(m.name) + ": the original frame", detect(original_), reference(Eigen::Matrix3d::Identity()), m);
      EXPECT_GE(own.matched, 5 - m.own_missed);
      EXPECT_LE(own.false_detections, m.own_false);
    }
  }
  Found detect(const DepthFrame& f) const { return vkp::detect(GetParam().name, f); }
  // The reference centres as seen by a camera turned by r.
  std::vector<Eigen::Vector3d> reference(const Eigen::Matrix3d& r) const {
    std::vector<Eigen::Vector3d> out;
    for (const auto& d : reference_) out.push_back(r * d.center);
    return out;
  }
  DepthFrame turned(double tilt, double roll, const Intrinsics& k, uint64_t noise = 0) const {
    char name[96];
    std::snprintf(name, sizeof name, "five_people tilt %+.0f roll %+.0f %dx%d%s", tilt, roll, k.width, k.height,
                  noise ? " +noise" : "");
    const test::Points pts = noise ? test::with_depth_noise(points_, noise) : points_;
    return test::render(test::rotated(pts, test::camera_turn(tilt, roll)), k, name);
  }
  Score score_turned(double tilt, double roll, const Intrinsics& k, uint64_t noise = 0) const {
    const DepthFrame f = turned(tilt, roll, k, noise);
    return score_people(std::string(GetParam().name) + ": " + f.source, detect(f),
                        reference(test::camera_turn(tilt, roll)), GetParam());
  }

  test::Points points_;
  DepthFrame original_;
  std::vector<Detection> reference_;
};

TEST_P(FivePeopleRobustness, CamerasTiltedAndRolled) {
  const Method& m = GetParam();
  Tally tally(m.turned_missed + 7 * m.own_missed, 2 + 7 * m.own_false);
  for (const auto& [tilt, roll] :
       std::vector<std::pair<double, double>>{{5, 0}, {-5, 0}, {8, 0}, {0, 5}, {0, -5}, {6, 4}, {-5, -4}})
    tally.add(score_turned(tilt, roll, kKinect));
}

TEST_P(FivePeopleRobustness, LowerResolutions) {
  Tally tally(1 + 3 * GetParam().own_missed, 2 + 3 * GetParam().own_false);
  tally.add(score_turned(0, 0, test::scaled(kKinect, 320, 240)));
  tally.add(score_turned(4, -3, test::scaled(kKinect, 320, 240)));
  tally.add(score_turned(0, 0, test::scaled(kKinect, 176, 144)));
}

TEST_P(FivePeopleRobustness, MoreDepthNoise) {
  Tally tally(1 + 2 * GetParam().own_missed, 2 + 2 * GetParam().own_false);
  tally.add(score_turned(0, 0, kKinect, 11));
  tally.add(score_turned(-4, 3, kKinect, 12));
}

// Crops keep the people wholly inside them: the left half holds the two leftmost people, the
// right half the two rightmost (the middle person straddles the cut and may go either way).
TEST_P(FivePeopleRobustness, Cropped) {
  const auto u_of = [](const Detection& d) { return kKinect.cx + kKinect.fx * d.center.x() / d.center.z(); };
  for (const bool left : {true, false}) {
    const DepthFrame f = test::crop(original_, left ? 0 : 320, 0, 320, 480);
    const Found found = detect(f);
    std::vector<Eigen::Vector3d> inside;
    int straddling = 0;
    for (const auto& d : reference_) {
      const double u = u_of(d), half = 0.5 * d.box.w;
      if (left ? u + half <= 320 : u - half >= 320) inside.push_back(d.center);
      else if (left ? u - half < 320 : u + half > 320) ++straddling;
    }
    std::vector<Detection> kept;  // detections of people inside the crop (drop the straddler's)
    for (const auto& d : found.detections) {
      bool of_straddler = true;
      for (const auto& c : inside)
        if ((found.ground.project(c) - found.ground.project(d.center)).norm() <= 0.3) of_straddler = false;
      if (!of_straddler || straddling == 0) kept.push_back(d);
    }
    EXPECT_LE(found.detections.size(), inside.size() + straddling + GetParam().own_false)
        << (left ? "left" : "right") << " half";
    const Score s = score_people(left ? "left half" : "right half", {kept, found.ground}, inside, GetParam());
    EXPECT_GE(s.matched, s.expected - GetParam().crop_missed) << (left ? "left" : "right") << " half";
    EXPECT_LE(s.false_detections, GetParam().own_false) << (left ? "left" : "right") << " half";
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, FivePeopleRobustness,
                         testing::Values(Method{"rdsf", 6, 0}, Method{"planview", 3, 1},
                                         Method{"slices", 7, 2, "rdsf", 1, 2, 4}),
                         [](const testing::TestParamInfo<Method>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace vkp
