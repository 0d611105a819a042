// Datasets on disk: identical bytes for the same seed, every scenario's files, the folder rules,
// reading a dataset back, and the simulate command line.
#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include <vkpeople/io.hpp>
#include "sim/dataset_writer.h"
#include "tests/synthetic_cloud.h"
#include "sim/scenarios.h"
#include "test_support.h"

namespace vkp::sim {
namespace {

namespace fs = std::filesystem;

// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = read_file_bytes(e.path().string());
  return out;
}

fs::path write(const std::string& scenario, uint64_t seed, int frames, const std::string& name, int threads = 2) {
  const fs::path dir = test::temp_dir("sim-" + name) / "data";
  WriteOptions o;
  o.threads = threads;
  write_dataset(make_scenario(scenario, seed, frames), dir.string(), o);
  return dir;
}

TEST(SimDataset, SameSeedGivesIdenticalBytesWhateverTheThreads) {
  for (const char* scenario : {"robot-thermal", "office", "corridor", "office_moving"}) {
    const auto a = contents(write(scenario, 42, 4, std::string(scenario) + "-a", 2));
    const auto b = contents(write(scenario, 42, 4, std::string(scenario) + "-b", 1));
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [name, bytes] : a) EXPECT_TRUE(b.at(name) == bytes) << scenario << ": " << name << " differs";
  }
}

TEST(SimDataset, DifferentSeedGivesDifferentFrames) {
  const auto a = contents(write("office", 1, 2, "seed-1"));
  const auto b = contents(write("office", 2, 2, "seed-2"));
  for (const char* name : {"000000_depth.png", "000001_color.png", "truth.json", "camera.yml"})
    EXPECT_FALSE(a.at(name) == b.at(name)) << name;
}

TEST(SimDataset, EveryScenarioWritesAllItsFilesAndReadsBack) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"office", {"depth", "color", "labels"}},
      {"corridor", {"depth", "amplitude", "labels"}},
      {"overhead", {"depth", "left", "right", "disparity", "labels"}},
      {"robot-thermal", {"depth", "left", "right", "disparity", "thermal", "thermal_labels", "labels"}},
      {"thermal-calibration", {"depth", "left", "right", "disparity", "thermal", "thermal_labels", "labels"}},
      {"crowd", {"depth", "color", "labels"}},
      {"office_moving", {"depth", "color", "labels"}}};
  for (const auto& name : scenario_names()) {
    if (make_scenario(name, 5, 3).cameras > 1) continue;  // a folder per camera: sim_moving_cameras_test
    const fs::path dir = write(name, 5, 3, "all-" + name);
    const SimDataset d = open_dataset(dir.string());
    EXPECT_EQ(d.scenario, name);
    EXPECT_EQ(d.seed, 5u);
    ASSERT_EQ(d.frames.size(), 3u);
    ASSERT_EQ(d.truth.frames.size(), 3u);
    ASSERT_TRUE(d.truth.ground_plane.has_value());
    ASSERT_TRUE(d.camera.camera_to_world.has_value());
    const bool thermal = name == "robot-thermal" || name == "thermal-calibration";
    EXPECT_EQ(d.camera.stereo.has_value(), name == "overhead" || thermal);
    EXPECT_EQ(d.camera.thermal.has_value(), thermal);
    const Intrinsics k = d.camera.depth.intrinsics();
    for (const auto& f : d.frames) {
      ASSERT_EQ(f.files.size(), expected.at(name).size()) << name;
      for (const auto& kind : expected.at(name)) {
        const cv::Mat img = cv::imread(f.path(kind), cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(img.empty()) << f.path(kind);
        const Intrinsics want = kind == "thermal" || kind == "thermal_labels" ? d.camera.thermal->camera.intrinsics() : k;
        EXPECT_EQ(img.cols, want.width) << f.path(kind);
        EXPECT_EQ(img.rows, want.height) << f.path(kind);
        const int depth = kind == "color" || kind == "left" || kind == "right" ? CV_8U : CV_16U;
        EXPECT_EQ(img.depth(), depth) << f.path(kind);
      }
    }
    int people = 0;
    for (const auto& fr : d.truth.frames)
      for (const auto& det : fr.detections) {
        ++people;
        EXPECT_TRUE(det.id && det.visible && !det.pose.empty());
        EXPECT_EQ(det.method, "truth");
      }
    EXPECT_GT(people, 0) << name;
    for (const auto& e : fs::directory_iterator(dir.parent_path()))
      EXPECT_EQ(e.path().filename(), "data") << "scratch folder left behind: " << e.path();
  }
}

TEST(SimDataset, RefusesAFolderWithOtherFilesAndReplacesAnEarlierDataset) {
  const fs::path dir = test::temp_dir("sim-refuse") / "data";
  fs::create_directories(dir);
  write_file_bytes(dir / "notes.txt", "mine");
  WriteOptions o;
  try {
    write_dataset(make_scenario("office", 1, 1), dir.string(), o);
    FAIL() << "wrote into a folder that is not a dataset";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out_dir"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file_bytes((dir / "notes.txt").string()), "mine");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.parent_path()), fs::directory_iterator()), 1);

  const fs::path again = write("office", 1, 3, "replace");
  write_dataset(make_scenario("office", 1, 1), again.string(), o);
  EXPECT_EQ(open_dataset(again.string()).frames.size(), 1u);
  EXPECT_FALSE(fs::exists(again / "000002_depth.png"));  // the old dataset went as a whole
}

TEST(SimDataset, OpenNamesTheMissingFile) {
  const fs::path dir = write("office", 1, 2, "missing");
  fs::remove(dir / "000001_color.png");
  test::expect_file_error([&] { open_dataset(dir.string()); }, dir / "000001_color.png", "missing");
  test::expect_file_error([&] { open_dataset((dir / "nope").string()); }, dir / "nope", "no such");
}

// scenario.json from elsewhere: kinds that are not names, a seed no integer holds, and a list
// of cameras nested deep enough that printing it in the message overflowed the stack.
TEST(SimDataset, OpenRefusesAHostileScenarioNamingIt) {
  const fs::path dir = write("office", 1, 1, "hostile");
  const std::string good = read_file_bytes((dir / "scenario.json").string());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string frame_files = good.substr(good.find("\"frame_files\""));
  const std::string kinds = frame_files.substr(0, frame_files.find(']') + 1);
  struct Case {
    std::string text;
    const char* part;
  };
  const std::vector<Case> cases = {
      {replaced(kinds, R"("frame_files": [5])"), "\"frame_files\" must hold the kinds' names"},
      {replaced(kinds, R"("frame_files": ["../../etc/passwd"])"), "\"frame_files\" must hold the kinds' names"},
      {replaced("\"seed\": 1", "\"seed\": 1e300"), "\"seed\" must be a non-negative integer"},
      {"{\"cameras\": [" + std::string(200000, '[') + std::string(200000, ']') + "]}", "nested deeper than 64"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.part);
    test::write_bytes(dir / "scenario.json", c.text);
    test::expect_file_error([&] { open_dataset(dir.string()); }, dir / "scenario.json", c.part);
  }
}

TEST(SimDataset, UnknownScenarioListsTheValidNames) {
  try {
    make_scenario("kitchen", 1, 1);
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("make_scenario name"), std::string::npos);
    for (const auto& n : scenario_names()) EXPECT_NE(m.find(n), std::string::npos) << m;
  }
}

using test::CliRun;

CliRun run(const std::string& args) { return test::run_vkpeople(args); }

TEST(SimCli, SimulateWritesADatasetAndRejectsBadArguments) {
  const fs::path dir = test::temp_dir("sim-cli");
  const CliRun ok = run("simulate --scenario corridor --frames 2 --seed 3 --out " + (dir / "d").string());
  ASSERT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(open_dataset((dir / "d").string()).frames.size(), 2u);

  const CliRun list = run("simulate --list");
  EXPECT_EQ(list.status, 0);
  for (const auto& n : scenario_names()) EXPECT_NE(list.out.find(n), std::string::npos);

  for (const auto& [args, names] : std::vector<std::pair<std::string, std::string>>{
           {"--scenario kitchen --frames 2 --out " + (dir / "x").string(), "--scenario"},
           {"--scenario office --frames 0 --out " + (dir / "x").string(), "--frames"},
           {"--scenario office --frames 2", "--out"},
           {"--scenario office --frames 2 --preview " + (dir / "p.jpg").string(), "--preview"}}) {
    const CliRun r = run("simulate " + args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.out.find(names), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "x"));
}

}  // namespace
}  // namespace vkp::sim
