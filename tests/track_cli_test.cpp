// vkpeople run, track and perturb as a user calls them: tracks with ids, velocities, telemetry
// and a MOTChallenge CSV; the tracker beats the greedy baseline on perturbed truth; bad input
// is one line naming it, with no output file left behind.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include <vkpeople/io.hpp>

#include "engine/io/file_io.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"

namespace vkp {
namespace {

const std::filesystem::path& office() {
  static const std::filesystem::path dir = [] {
    const auto d = test::temp_dir("track-cli-office") / "office";
    sim::write_dataset(sim::make_scenario("office", 5151, 30), d.string(), {});
    return d;
  }();
  return dir;
}

double tracking_score(const std::filesystem::path& truth, const std::filesystem::path& pred, const char* key) {
  const auto r = test::run_vkpeople("eval --truth " + truth.string() + " --pred " + pred.string() +
                                        " --match-distance 0.3 --json",
                                    "2>/dev/null");
  EXPECT_EQ(r.status, 0) << r.out;
  return nlohmann::json::parse(r.out)["tracking"][key].get<double>();
}

TEST(RunCli, WritesTracksTelemetryAndAMotCsv) {
  const auto dir = test::temp_dir("run-cli");
  const auto out = dir / "tracks.json", mot = dir / "tracks.csv";
  const auto r = test::run_vkpeople("run --input " + office().string() + " --backend cpu --in-flight 3 --out " +
                                    out.string() + " --mot " + mot.string() + " --draw-dir " + (dir / "pics").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.out.empty()) << "quiet when stderr is not a terminal: " << r.out;
  const DetectionsFile f = read_detections(out.string());
  ASSERT_EQ(f.frames.size(), 30u);
  size_t tracked = 0;
  for (const auto& fr : f.frames) {
    ASSERT_TRUE(fr.time_s.has_value());
    for (const auto& d : fr.detections)
      if (d.track_id) {
        ++tracked;
        EXPECT_TRUE(d.velocity.has_value());
      }
  }
  EXPECT_GT(tracked, 20u);
  const auto j = nlohmann::json::parse(read_file_bytes(out));
  EXPECT_EQ(j["telemetry"]["in_flight"], 3);
  EXPECT_EQ(j["telemetry"]["frames"], 30);
  EXPECT_TRUE(j["telemetry"]["stages"].contains("latency"));
  std::ifstream csv(mot);
  size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, tracked) << "one MOT row per tracked detection";
  EXPECT_TRUE(std::filesystem::exists(dir / "pics" / "frame_000000.png"));
  EXPECT_GT(tracking_score(office() / "truth.json", out, "idf1"), 0.5);
}

TEST(TrackCli, TheKalmanTrackerBeatsTheGreedyBaselineOnPerturbedTruth) {
  const auto dir = test::temp_dir("track-cli");
  const auto pert = dir / "perturbed.json";
  ASSERT_EQ(test::run_vkpeople("perturb --truth " + (office() / "truth.json").string() + " --seed 3 --out " +
                               pert.string()).status, 0);
  double idf1[2];
  int k = 0;
  for (const char* tracker : {"kalman", "greedy"}) {
    const auto out = dir / (std::string(tracker) + ".json");
    const auto r = test::run_vkpeople("track --detections " + pert.string() + " --fps 10 --tracker " + tracker +
                                      " --noise-base 0.08 --noise-range2 0 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    idf1[k++] = tracking_score(office() / "truth.json", out, "idf1");
  }
  EXPECT_GT(idf1[0], idf1[1]);
  EXPECT_GT(idf1[0], 0.8);
}

TEST(TrackCli, BadInputIsOneLineNamingItAndNoOutput) {
  const auto dir = test::temp_dir("track-cli-bad");
  const auto out = dir / "out.json";
  const auto no_time = dir / "no_time.json";
  {
    std::ofstream f(no_time);
    f << R"({"ground_plane": [0, -1, 0, 1], "frames": [{"frame": 0, "detections": []}]})";
  }
  test::expect_one_line_error("track --detections " + no_time.string() + " --out " + out.string(), "--fps", out);
  test::expect_one_line_error("run --input /nonexistent/frames.pcd --out " + out.string(), "/nonexistent/frames.pcd",
                              out);
  test::expect_one_line_error("run --input " + office().string() + " --input " + office().string() +
                                  " --draw-dir " + (dir / "p").string() + " --out " + out.string(),
                              "--draw-dir", out);
  test::expect_one_line_error("track --detections " + no_time.string() + " --tracker psychic", "--tracker", out);
}

}  // namespace
}  // namespace vkp
