// `vkpeople detect --method template` end to end: a simulated overhead dataset (held out from
// training) on both backends, the same people within 1 mm and most of the truth found at IoU 0.5;
// one pair of files with --background and --camera, drawn; and bad input refused with one line.
#include <gtest/gtest.h>

#include <filesystem>

#include <vkpeople/io.hpp>

#include "eval/frame_matching.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

std::string overhead_dataset(const std::string& name, uint64_t seed, int frames) {
  const fs::path dir = test::temp_dir(name) / "data";
  sim::write_dataset(sim::make_scenario("overhead", seed, frames), dir.string(), {});
  return dir.string();
}

TEST(TemplateCli, BothBackendsFindTheSamePeopleInAnOverheadSequence) {
  const std::string data = overhead_dataset("template_cli_seq", 4401, 3);
  const fs::path dir = test::temp_dir("template_cli_out");
  std::vector<DetectionsFile> files;
  for (const char* backend : {"cpu", "vulkan"}) {
    const fs::path out = dir / (std::string(backend) + ".json");
    const auto r = test::run_vkpeople("detect --method template --input " + data + " --backend " + backend + " --out " +
                                      out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    files.push_back(read_detections(out.string()));
  }
  const DetectionsFile truth = read_detections(data + "/truth.json");
  ASSERT_EQ(files[0].frames.size(), 3u);
  int people = 0, found = 0;
  for (size_t f = 0; f < 3; ++f) {
    const auto& cpu = files[0].frames[f].detections;
    const auto& vk = files[1].frames[f].detections;
    ASSERT_EQ(cpu.size(), vk.size()) << "frame " << f;
    for (size_t i = 0; i < cpu.size(); ++i) {
      EXPECT_EQ(cpu[i].method, "template");
      EXPECT_LT((cpu[i].center - vk[i].center).norm(), 1e-3) << "frame " << f << " detection " << i;
    }
    for (const Detection& t : truth.frames[f].detections) {
      if (t.visible.value_or(1) < 0.5) continue;
      ++people;
      found += std::any_of(cpu.begin(), cpu.end(), [&](const Detection& p) { return box_iou(p.box, t.box) >= 0.5; });
    }
  }
  ASSERT_GT(people, 6);
  EXPECT_GE(found, people * 2 / 3) << found << " of " << people;
}

TEST(TemplateCli, APairOfFilesWithItsBackgroundIsDetectedAndDrawn) {
  const std::string data = overhead_dataset("template_cli_pair", 4402, 1);
  const fs::path dir = test::temp_dir("template_cli_pair_out");
  const std::string draw = (dir / "drawn.png").string();
  const auto r = test::run_vkpeople("detect --method template --backend cpu --left " + data + "/000000_left.png --right " +
                                    data + "/000000_right.png --background " + data + "/background_left.png " + data +
                                    "/background_right.png --camera " + data + "/camera.yml --draw " + draw +
                                    " --out " + (dir / "p.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(read_detections((dir / "p.json").string()).frames.at(0).detections.empty());
  const ColorImage drawn = read_color_image(draw);
  EXPECT_EQ(drawn.shape.width, 640);
}

TEST(TemplateCli, BadInputIsOneLineNamingWhatIsWrong) {
  const std::string data = overhead_dataset("template_cli_bad", 4403, 1);
  const fs::path dir = test::temp_dir("template_cli_bad_out");
  const std::string out = (dir / "p.json").string();
  const struct {
    std::string args, says;
  } cases[] = {
      {"detect --method template --left " + data + "/000000_left.png --right " + data + "/000000_right.png --camera " +
           data + "/camera.yml",
       "--background"},
      {"detect --method template --left " + data + "/000000_left.png --right " + data + "/000000_right.png --background " +
           data + "/background_left.png " + data + "/background_right.png",
       "--camera"},
      {"detect --method template --left " + data + "/000000_left.png --right " + data + "/nope.png --background " +
           data + "/background_left.png " + data + "/background_right.png --camera " + data + "/camera.yml",
       "nope.png"},
      {"detect --method template --input " + data + "/000000_left.png", "stereo dataset"},
      {"detect --method rdsf --left " + data + "/000000_left.png --input " + data, "only with --method template"},
      {"detect --method template --input " + data + " --model " + data + "/camera.yml", "--model: "},
  };
  for (const auto& c : cases) {
    const auto r = test::run_vkpeople(c.args + " --out " + out);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_LE(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace vkp
