// `vkpeople eval` as scripts call it: a truth file against itself, against a copy shifted by
// 1 m, the --plot PNG, and one-line errors for bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <vkpeople/io.hpp>
#include "test_support.h"

namespace vkp {
namespace {

using Outcome = test::CliRun;

Outcome vkpeople(const std::string& args, const std::string& streams = "2>&1") {
  return test::run_vkpeople(args, streams);
}

// 6 frames of 3 persons walking, 3 m apart (so that a 1 m shift reaches no one else), with
// ids, visible fractions, boxes, and a tilted camera's floor plane.
DetectionsFile truth_file() {
  DetectionsFile f;
  f.ground_plane = FloorPlane{{0, -0.96, -0.28, 2.2}};
  for (int frame = 0; frame < 6; ++frame) {
    FrameDetections fr{frame, "frame" + std::to_string(frame) + ".pcd", {}};
    for (int k = 0; k < 3; ++k) {
      Detection d;
      d.center = {-3.0 + 3.0 * k + 0.1 * frame, 0.5, 4.0 + k};
      d.height = 1.75;
      d.box = {100.0 + 150 * k, 120, 60, 140};
      d.id = k + 1;
      d.visible = 1.0;
      d.pose = "walking";
      fr.detections.push_back(d);
    }
    f.frames.push_back(fr);
  }
  return f;
}

// The truth as a tracker would report it: scores, track ids, x moved by dx metres.
DetectionsFile as_predictions(DetectionsFile f, double dx) {
  f.ground_plane.reset();
  double score = 1.0;
  for (auto& fr : f.frames)
    for (auto& d : fr.detections) {
      d.center.x() += dx;
      d.score = score -= 0.01;
      d.track_id = *d.id + 100;
      d.id.reset();
      d.visible.reset();
    }
  return f;
}

struct Files {
  std::string truth, self, shifted, dir;
};

Files write_files(const std::string& test) {
  const auto dir = test::temp_dir(test);
  Files f{(dir / "truth.json").string(), (dir / "self.json").string(), (dir / "shifted.json").string(),
          dir.string()};
  write_detections(f.truth, truth_file());
  write_detections(f.self, as_predictions(truth_file(), 0.0));
  write_detections(f.shifted, as_predictions(truth_file(), 1.0));
  return f;
}

nlohmann::json eval_json(const std::string& args) {
  const Outcome r = vkpeople("eval --json " + args, "2>/dev/null");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.out;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(EvalCli, TruthAgainstItselfIsPerfect) {
  const Files f = write_files("eval_self");
  for (const std::string rule : {"", "--iou"}) {
    const auto j = eval_json("--truth " + f.truth + " --pred " + f.self + " " + rule);
    for (const char* key : {"precision", "recall", "f1", "ap", "tp_rate", "seed_precision"})
      EXPECT_DOUBLE_EQ(j[key].get<double>(), 1.0) << key << " " << rule;
    EXPECT_EQ(j["tp"], 18);
    EXPECT_EQ(j["fp"], 0);
    EXPECT_EQ(j["fn"], 0);
    EXPECT_DOUBLE_EQ(j["fd_rate"].get<double>(), 0.0);
    EXPECT_EQ(j["frames"], 6);
    ASSERT_TRUE(j["tracking"].is_object()) << j.dump();
    EXPECT_DOUBLE_EQ(j["tracking"]["mota"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["tracking"]["idf1"].get<double>(), 1.0);
    EXPECT_EQ(j["tracking"]["id_switches"], 0);
    EXPECT_NEAR(j["tracking"]["motp"].get<double>(), 0.0, 1e-12);
    EXPECT_TRUE(j["by_distance"].is_array());
    ASSERT_TRUE(j["hota"].is_object()) << j.dump();
    for (const char* key : {"hota", "deta", "assa", "loca", "detre", "detpr", "assre", "asspr"})
      EXPECT_DOUBLE_EQ(j["hota"][key].get<double>(), 1.0) << key << " " << rule;
    EXPECT_EQ(j["hota"]["similarity"], rule.empty() ? "floor_distance" : "iou");
    ASSERT_EQ(j["hota"]["by_alpha"].size(), 19u);
    EXPECT_DOUBLE_EQ(j["hota"]["by_alpha"][0]["alpha"].get<double>(), 0.05);
    EXPECT_EQ(j["hota"]["by_alpha"][18]["tp"], 18);
  }
}

TEST(EvalCli, ACopyShiftedByOneMetreIsAllMisses) {
  const Files f = write_files("eval_shifted");
  const auto j = eval_json("--truth " + f.truth + " --pred " + f.shifted);
  EXPECT_DOUBLE_EQ(j["recall"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["precision"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["ap"].get<double>(), 0.0);
  EXPECT_EQ(j["tp"], 0);
  EXPECT_EQ(j["fp"], 18);
  EXPECT_EQ(j["fn"], 18);
  EXPECT_DOUBLE_EQ(j["match_distance"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["hota"]["hota"].get<double>(), 0.0);
  EXPECT_TRUE(j["hota"]["loca"].is_null());  // nothing matched at any alpha
  // A match distance past the shift finds everyone again.
  const auto wide = eval_json("--truth " + f.truth + " --pred " + f.shifted + " --match-distance 1.2");
  EXPECT_DOUBLE_EQ(wide["recall"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(wide["match_distance"].get<double>(), 1.2);
}

TEST(EvalCli, TextSummaryWithoutJson) {
  const Files f = write_files("eval_text");
  const Outcome r = vkpeople("eval --truth " + f.truth + " --pred " + f.self);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("precision 1.000  recall 1.000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MOTA 1.000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("HOTA 1.000  DetA 1.000  AssA 1.000"), std::string::npos) << r.out;
}

TEST(EvalCli, HotaSkippedWithItsReasonWithoutTrackIds) {
  const Files f = write_files("eval_untracked");
  DetectionsFile untracked = as_predictions(truth_file(), 0.0);
  for (auto& fr : untracked.frames)
    for (auto& d : fr.detections) d.track_id.reset();
  const std::string pred = f.dir + "/untracked.json";
  write_detections(pred, untracked);
  const auto j = eval_json("--truth " + f.truth + " --pred " + pred);
  EXPECT_TRUE(j["hota"].is_null());
  EXPECT_NE(j["hota_skipped"].get<std::string>().find("track_id"), std::string::npos) << j.dump();
}

TEST(EvalCli, PlotWritesAPngThatOpenCvReads) {
  const Files f = write_files("eval_plot");
  const std::string png = f.dir + "/pr curve.png";
  const Outcome r = vkpeople("eval --truth " + f.truth + " --pred " + f.self + " --plot '" + png + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << png;
  EXPECT_EQ(img.cols, 720);
  EXPECT_EQ(img.rows, 560);
  EXPECT_LT(cv::mean(img)[0], 254.0);  // something drawn on the white page
  for (const auto& entry : std::filesystem::directory_iterator(f.dir))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(EvalCli, BadInputGivesOneLineNamingIt) {
  const Files f = write_files("eval_bad");
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = f.dir + "/" + name;
    FILE* out = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), out);
    std::fclose(out);
    return path;
  };
  const std::string invalid = write("invalid.json", "{\"frames\": [");
  const std::string shape = write("shape.json", R"({"frames": [{"frame": 0, "detections": [{"center": [1, 2]}]}]})");
  const std::string stray = write("stray.json", R"({"frames": [{"frame": 9, "detections": []}]})");
  const std::string t = " --truth " + f.truth, p = " --pred " + f.self;
  const struct {
    std::string args, names;
  } cases[] = {
      {"eval --truth " + f.dir + "/missing.json" + p, "missing.json"},
      {"eval" + t + " --pred " + invalid, "invalid.json"},
      {"eval" + t + " --pred " + shape, "shape.json"},
      {"eval" + t + " --pred " + stray, "frame 9"},
      {"eval" + t + p + " --match-distance -0.5", "--match-distance"},
      {"eval" + t + p + " --match-distance inf", "--match-distance"},
      {"eval" + t + p + " --min-visible 1.5", "--min-visible"},
      {"eval" + t + p + " --iou --match-distance 1", "--iou"},
      {"eval" + t + p + " --plot " + f.dir + "/curve.jpg", "--plot"},
      {"eval" + t + p + " --plot " + f.dir + "/no/such/dir/curve.png", "curve.png"},
      {"eval" + t, "--pred"},
  };
  for (const auto& c : cases) {
    const Outcome r = vkpeople(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << c.args << " printed:\n" << r.out;
    EXPECT_NE(r.out.find(c.names), std::string::npos) << c.args << " printed:\n" << r.out;
  }
}

TEST(EvalCli, HelpExitsZero) {
  const Outcome r = vkpeople("eval --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--match-distance"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace vkp
