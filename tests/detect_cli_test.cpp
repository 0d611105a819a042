// vkpeople detect as scripts call it: a detections file on the real frame with the shipped model,
// and one-line errors for bad arguments and files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <vkpeople/io.hpp>
#include "test_support.h"

namespace vkp {
namespace {

// The five people of five_people.pcd as image columns of their torsos (read off the depth image
// at rows 200-300, left to right), and their depth range (1.6-3.0 m, the data's README).
struct PersonColumns {
  double u0, u1;
};
constexpr PersonColumns kFivePeople[] = {{30, 150}, {145, 245}, {280, 370}, {365, 470}, {470, 610}};

// Which of the five people a detection's centre projects onto: the one whose columns hold it
// (the nearer middle where two overlap), -1 for none.
int person_of(const Detection& d, const Intrinsics& k) {
  const double u = k.cx + k.fx * d.center.x() / d.center.z();
  int best = -1;
  double best_gap = 1e9;
  for (int k = 0; k < 5; ++k) {
    const auto& p = kFivePeople[k];
    const double gap = std::abs(u - 0.5 * (p.u0 + p.u1));
    if (u >= p.u0 && u <= p.u1 && gap < best_gap) best = k, best_gap = gap;
  }
  return best;
}

TEST(DetectCli, FivePeopleWritesADetectionsFileOnBothBackends) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const auto dir = test::temp_dir("detect_cli");
  for (const char* backend : {"cpu", "vulkan"}) {
    const auto out = dir / (std::string(backend) + ".json");
    const auto picture = dir / (std::string(backend) + ".png");
    const auto r = test::run_vkpeople("detect --input " + pcd.string() + " --backend " + backend + " --out " +
                                      out.string() + " --draw " + picture.string() + " --repeat 2");
    ASSERT_EQ(r.status, 0) << r.out;
    const DetectionsFile f = read_detections(out.string());
    ASSERT_EQ(f.frames.size(), 1u);
    ASSERT_TRUE(f.ground_plane.has_value()) << "the floor is found automatically";
    EXPECT_NEAR(f.ground_plane->camera_height(), 1.27, 0.05);
    EXPECT_EQ(f.timing_ms->runs, 2);
    // The shipped model finds exactly the five people, each once, with the automatic floor.
    ASSERT_EQ(f.frames[0].detections.size(), 5u) << backend;
    std::vector<int> found;
    for (const auto& d : f.frames[0].detections) {
      EXPECT_EQ(d.method, "rdsf");
      EXPECT_GT(d.center.z(), 1.6);
      EXPECT_LT(d.center.z(), 3.2);
      found.push_back(person_of(d, *f.camera));
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, (std::vector<int>{0, 1, 2, 3, 4})) << backend << ": a person missed or found twice";
    EXPECT_TRUE(std::filesystem::exists(picture));
  }
}

// The plan-view detector from the command line: the five people, each once, each with its shape
// class, on both backends (the density kernel is the same bits on either).
TEST(DetectCli, FivePeopleWithThePlanViewDetector) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const auto dir = test::temp_dir("detect_cli_planview");
  for (const char* backend : {"cpu", "vulkan"}) {
    const auto out = dir / (std::string(backend) + ".json");
    const auto r = test::run_vkpeople("detect --input " + pcd.string() + " --method planview --backend " + backend +
                                      " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    const DetectionsFile f = read_detections(out.string());
    ASSERT_EQ(f.frames.size(), 1u);
    ASSERT_EQ(f.frames[0].detections.size(), 5u) << backend << "\n" << r.out;
    std::vector<int> found;
    for (const auto& d : f.frames[0].detections) {
      EXPECT_EQ(d.method, "planview");
      EXPECT_TRUE(d.pose == "frontal" || d.pose == "profile") << d.pose;
      EXPECT_GT(d.center.z(), 1.6);
      EXPECT_LT(d.center.z(), 3.2);
      found.push_back(person_of(d, *f.camera));
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, (std::vector<int>{0, 1, 2, 3, 4})) << backend << ": a person missed or found twice";
  }
}

// The depth-slice detector from the command line, both backends giving the same detections (its
// kernels are the same bits on either). What holds with models/slices.json: four of the five
// people (the two in the middle stand at one depth, touching, and make one region, whose fits
// find one head) and two false detections behind them (docs/methods/slices.md).
TEST(DetectCli, FivePeopleWithTheSlicesDetector) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const auto dir = test::temp_dir("detect_cli_slices");
  std::vector<std::vector<Eigen::Vector3d>> centres;
  for (const char* backend : {"cpu", "vulkan"}) {
    const auto out = dir / (std::string(backend) + ".json");
    const auto r = test::run_vkpeople("detect --input " + pcd.string() + " --method slices --backend " + backend +
                                      " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    const DetectionsFile f = read_detections(out.string());
    ASSERT_EQ(f.frames.size(), 1u);
    std::vector<int> found;
    int others = 0;
    centres.emplace_back();
    for (const auto& d : f.frames[0].detections) {
      EXPECT_EQ(d.method, "slices");
      centres.back().push_back(d.center);
      const bool near = d.center.z() > 1.6 && d.center.z() < 3.2;
      const int person = near ? person_of(d, *f.camera) : -1;
      if (person >= 0) found.push_back(person);
      else ++others;
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(std::unique(found.begin(), found.end()), found.end()) << backend << ": a person found twice";
    EXPECT_GE(found.size(), 4u) << backend << "\n" << r.out;
    EXPECT_LE(others, 2) << backend << "\n" << r.out;
  }
  ASSERT_EQ(centres[0].size(), centres[1].size());
  for (size_t i = 0; i < centres[0].size(); ++i) EXPECT_LT((centres[0][i] - centres[1][i]).norm(), 1e-9);
}

// --windows: one CSV row per scanned window (as many as detect reports on stderr), and the
// detections' windows among them score above the model's threshold.
TEST(DetectCli, WindowsCsvListsEveryScannedWindow) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const auto dir = test::temp_dir("detect_cli_windows");
  const auto csv = dir / "windows.csv";
  const auto r = test::run_vkpeople("detect --input " + pcd.string() + " --backend cpu --out " +
                                    (dir / "d.json").string() + " --windows " + csv.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "floor_x,floor_y,floor_z,vote_x,vote_y,vote_z,u,v,w,h,score,evaluated,rejected");
  int rows = 0, voted = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 13u) << line;
    voted += (v[0] != v[3] || v[2] != v[5]) ? 1 : 0;  // moved to the measured depth
  }
  const size_t at = r.out.find(" windows, ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const size_t start = r.out.rfind(' ', at - 1) + 1;
  EXPECT_EQ(rows, std::stoi(r.out.substr(start, at - start))) << r.out;
  EXPECT_GT(voted, 5) << "the positive windows vote at their measured depth";
}

TEST(DetectCli, BadInputGivesOneLineNamingIt) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const struct {
    std::string args, names;
  } cases[] = {
      {"--input /nonexistent/x.pcd", "x.pcd"},
      {"--input " + pcd.string() + " --ground 1,2", "--ground"},
      {"--input " + pcd.string() + " --ground 1.2.3,0,0,1", "--ground"},
      {"--input " + pcd.string() + " --ground 0,1,0,-1", "--ground"},
      {"--input " + pcd.string() + " --model /nonexistent/m.json", "m.json"},
      {"--input " + pcd.string() + " --method hog", "--method"},
      {"--input " + pcd.string() + " --repeat 0", "--repeat"},
  };
  const auto dir = test::temp_dir("detect_cli_bad");
  const auto out = dir / "never.json";
  for (const auto& c : cases) test::expect_one_line_error("detect --backend cpu " + c.args + " --out " + out.string(), c.names, out);
}

}  // namespace
}  // namespace vkp
