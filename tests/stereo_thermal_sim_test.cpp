// Seed 002's whole detector (--method stereo-thermal) on a simulated robot-thermal sequence no
// choice was made on (seed 953): the fusion keeps the verified people and drops the verified
// segments that are not warm (the scenario's box-on-box, coat stand, mannequin and furniture);
// the warm radiators and monitor are no segments of their own. Through the command, on the shipped
// thermal model, both backends giving the same people.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <vkpeople/io.hpp>

#include "eval/evaluation.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

const fs::path& sequence() {
  static const fs::path dir = [] {
    const fs::path d = test::temp_dir("stereo_thermal_sim") / "seq";
    const test::CliRun r = test::run_vkpeople("simulate --scenario robot-thermal --frames 6 --seed 953 --out " + d.string());
    EXPECT_EQ(r.status, 0) << r.out;
    return d;
  }();
  return dir;
}

Evaluation detect_and_score(const std::string& method, const std::string& backend, const std::string& name) {
  const fs::path out = sequence().parent_path() / (name + ".json");
  const test::CliRun r = test::run_vkpeople("detect " + method + " --backend " + backend + " --input " +
                                            sequence().string() + " --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EvalOptions o;
  o.min_visible = 0.5;
  return evaluate(read_detections((sequence() / "truth.json").string()), read_detections(out.string()), o);
}

TEST(StereoThermalSim, FusionKeepsThePeopleAndDropsTheColdLookalikes) {
  const Evaluation verified = detect_and_score("--method stereo-segments", "cpu", "verified");
  const Evaluation fused = detect_and_score("--method stereo-thermal", "cpu", "fused");
  std::printf("[ robot-thermal 953 ] verified: %d of %d, %d false; fused: %d of %d, %d false\n", verified.tp,
              verified.truths, verified.fp, fused.tp, fused.truths, fused.fp);
  ASSERT_GT(verified.truths, 10);
  EXPECT_GT(verified.fp, 5);                   // the lookalikes pass the stereo test...
  EXPECT_LE(fused.fp, 1);                      // ...and not the thermal one
  EXPECT_GE(fused.tp, verified.tp - 1);        // while the people stay
  EXPECT_GE(fused.recall, 0.5);
}

TEST(StereoThermalSim, BothBackendsGiveTheSamePeople) {
  VKP_REQUIRE_VULKAN(vulkan);
  (void)vulkan;
  const fs::path dir = sequence().parent_path();
  detect_and_score("--method stereo-thermal", "cpu", "cpu");
  detect_and_score("--method stereo-thermal", "vulkan", "vulkan");
  const DetectionsFile a = read_detections((dir / "cpu.json").string()), b = read_detections((dir / "vulkan.json").string());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t f = 0; f < a.frames.size(); ++f) {
    ASSERT_EQ(a.frames[f].detections.size(), b.frames[f].detections.size()) << "frame " << f;
    for (size_t k = 0; k < a.frames[f].detections.size(); ++k)
      EXPECT_LT((a.frames[f].detections[k].center - b.frames[f].detections[k].center).norm(), 1e-3);
  }
}

TEST(StereoThermalSim, FramesWithoutAThermalImageAreNamed) {
  const fs::path tmp = test::temp_dir("stereo_thermal_bad");
  const fs::path overhead = tmp / "overhead";
  ASSERT_EQ(test::run_vkpeople("simulate --scenario overhead --frames 1 --seed 5 --out " + overhead.string()).status, 0);
  test::expect_one_line_error("detect --method stereo-thermal --backend cpu --input " + overhead.string() + " --out " +
                                  (tmp / "p.json").string(),
                              "thermal", tmp / "p.json");
}

}  // namespace
}  // namespace vkp
