// The thermal-only person detector (engine/thermal/): the column-profile cut and the blob rules on
// drawn filtered images, the hysteresis that keeps a dim body with its warm head, the model file,
// the bank the trainer learns from labelled pixels; then on real LLVIP infrared frames: the same
// people on both backends, and a model trained on one half of the annotated frames scored on the other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <vkpeople/io.hpp>
#include <vkpeople/thermal.hpp>

#include "engine/core/error.h"
#include "engine/thermal/thermal_blobs.h"
#include "engine/thermal/thermal_detector.h"
#include "engine/thermal/thermal_model.h"
#include "eval/thermal_boxes.h"
#include "tests/test_support.h"
#include "kernels_cpu/thermal_filter.h"
#include "train/thermal/thermal_trainer.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;
using thermal::BlobRules;
using thermal::WarmBlob;

constexpr int kFilters = 3;  // train thermal's default

// A filtered image (0..255) with upright people drawn as head + body + two legs.
struct Canvas {
  ImageShape shape;
  cv::Mat img;
  Canvas(int w, int h) : shape{w, h}, img(h, w, CV_32FC1, cv::Scalar(0)) {}
  void person(int x, int y, int height, float value) {
    const int w = height / 4, head = height / 8;
    cv::circle(img, {x + w / 2, y + head / 2}, head / 2, value, cv::FILLED);
    cv::rectangle(img, cv::Rect(x, y + head, w, height * 3 / 8), value, cv::FILLED);
    cv::rectangle(img, cv::Rect(x + 1, y + head + height * 3 / 8, w / 3, height / 2), value, cv::FILLED);
    cv::rectangle(img, cv::Rect(x + w - 1 - w / 3, y + head + height * 3 / 8, w / 3, height / 2), value, cv::FILLED);
  }
  std::vector<float> response() const { return std::vector<float>(img.begin<float>(), img.end<float>()); }
};

BlobRules plain_rules() {
  BlobRules r;
  r.threshold = 128, r.grow = 128, r.close_px = 0, r.min_height = 0.1, r.min_fill = 0.2, r.max_fill = 0.9;
  r.min_aspect = 1.2, r.max_aspect = 6, r.max_width_ratio = 0.45, r.split_valley = 0.5;
  return r;
}

TEST(ThermalProfileCuts, TwoHumpsSplitAtTheirValleyAndOneHumpStaysWhole) {
  const std::vector<int> two = {1, 5, 9, 9, 5, 1, 0, 1, 6, 10, 8, 2};
  const auto cuts = thermal::profile_cuts(two, 0.5);
  ASSERT_EQ(cuts.size(), 2u);
  EXPECT_EQ(cuts[0], std::make_pair(0, 6));
  EXPECT_EQ(cuts[1], std::make_pair(6, 12));
  // A shallow dip (the gap between one walker's legs seen in the upper half is none; a coat's
  // fold is) stays one.
  const std::vector<int> one = {2, 8, 10, 8, 7, 9, 10, 3};
  EXPECT_EQ(thermal::profile_cuts(one, 0.5).size(), 1u);
  EXPECT_EQ(thermal::profile_cuts(std::vector<int>{}, 0.5).size(), 1u);
}

TEST(ThermalBlobs, SeparatePeopleAreFoundWithTheirBoxes) {
  Canvas c(200, 120);
  c.person(20, 10, 96, 200);
  c.person(120, 20, 80, 180);
  const auto found = thermal::warm_people(c.response(), c.shape, plain_rules());
  ASSERT_EQ(found.size(), 2u);
  std::vector<WarmBlob> sorted = found;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.box.u < b.box.u; });
  EXPECT_NEAR(sorted[0].box.u, 20, 1);
  EXPECT_NEAR(sorted[0].box.v, 10, 1);
  EXPECT_NEAR(sorted[0].box.h, 96, 2);
  EXPECT_NEAR(sorted[0].score, 200 / 255.0, 1e-6);
  EXPECT_NEAR(sorted[1].box.h, 80, 2);
  EXPECT_FALSE(sorted[0].split);
}

TEST(ThermalBlobs, PeopleSideBySideAreCutApart) {
  Canvas c(200, 120);
  c.person(40, 10, 96, 200);
  c.person(72, 10, 96, 200);
  cv::rectangle(c.img, cv::Rect(60, 30, 16, 6), 200.0f, cv::FILLED);  // arms touching
  const auto found = thermal::warm_people(c.response(), c.shape, plain_rules());
  ASSERT_EQ(found.size(), 2u);
  for (const WarmBlob& b : found) {
    EXPECT_TRUE(b.split);
    EXPECT_NEAR(b.box.h, 96, 2);
    EXPECT_LT(b.box.w, 34);
  }
}

TEST(ThermalBlobs, SmallSolidAndFlatBlobsAreNotPeople) {
  Canvas c(300, 200);
  c.person(10, 10, 12, 220);                                         // shorter than 10% of the image
  cv::rectangle(c.img, cv::Rect(60, 20, 40, 120), 220.0f, cv::FILLED);  // a solid block: fill 1
  cv::rectangle(c.img, cv::Rect(120, 150, 120, 30), 220.0f, cv::FILLED);  // lying flat: aspect 0.25
  EXPECT_TRUE(thermal::warm_people(c.response(), c.shape, plain_rules()).empty());
}

TEST(ThermalBlobs, ADimBodyStaysWithItsWarmHeadAndADimBlobAloneGoes) {
  Canvas c(200, 120);
  c.person(20, 10, 96, 90);                                     // dim clothes...
  cv::circle(c.img, {32, 16}, 6, 230.0f, cv::FILLED);           // ...and a warm face
  c.person(120, 10, 96, 90);                                    // dim, nothing warm
  BlobRules r = plain_rules();
  r.grow = 60;
  const auto found = thermal::warm_people(c.response(), c.shape, r);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT(found[0].box.u, 30);
  EXPECT_NEAR(found[0].box.h, 96, 2);
}

TEST(ThermalModel, RoundTripsAndNamesABadField) {
  thermal::Model m;
  m.intensity = thermal::Part{{{200, 60, 120, 255}}, plain_rules()};
  const fs::path dir = test::temp_dir("thermal_model");
  thermal::write_model((dir / "m.json").string(), m);
  const thermal::Model back = thermal::read_model((dir / "m.json").string());
  ASSERT_TRUE(back.intensity && !back.radiometric);
  EXPECT_EQ(back.intensity->bank[0].mean, 200);
  EXPECT_EQ(back.intensity->rules.split_valley, 0.5);
  EXPECT_THROW(back.part_for(true, "m.json"), Error);
  std::string text;
  {
    std::ifstream in(dir / "m.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string bad = text.replace(text.find("\"high\": 255"), 11, "\"high\": 300");
  try {
    thermal::parse_model(bad, "bad.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("intensity.bank[0].high"), std::string::npos) << e.what();
  }
}

TEST(ThermalTrainer, TheBankCoversTheValuesThatArePeoples) {
  // People at 180-230, background at 20-90 with a warm lamp at 150 that is not a person.
  thermal::LabelledImage im;
  im.image.shape = {100, 100};
  im.image.values.resize(10000);
  im.person.assign(10000, 0);
  for (int i = 0; i < 10000; ++i) {
    const int x = i % 100, y = i / 100;
    const bool person = x >= 20 && x < 40 && y >= 10 && y < 90;
    const bool lamp = x >= 70 && x < 80 && y < 20;
    im.person[i] = person;
    im.image.values[i] = static_cast<uint16_t>(person ? 180 + (i * 7) % 51 : lamp ? 150 : 20 + (i * 13) % 71);
  }
  const std::vector<ThermalFilter> bank = thermal::learn_bank({im}, 3, nullptr);
  ASSERT_FALSE(bank.empty());
  const auto response = [&](float v) {
    float best = 0;
    for (const ThermalFilter& f : bank) best = std::max(best, cpu::thermal_filter_value(f, v));
    return best;
  };
  EXPECT_GT(response(205), 200);
  EXPECT_GT(response(182), 100);
  EXPECT_LT(response(150), 30);  // the lamp
  EXPECT_LT(response(50), 30);
}

TEST(ThermalTrainer, AutomaticGainSpansTheGreyLevels) {
  ThermalImage k{{10, 10}, std::vector<uint16_t>(100), 0.01};
  for (int i = 0; i < 100; ++i) k.values[i] = static_cast<uint16_t>(29000 + 10 * i);
  const ThermalImage g = thermal::automatic_gain(k);
  EXPECT_FALSE(g.radiometric());
  EXPECT_EQ(*std::min_element(g.values.begin(), g.values.end()), 0);
  EXPECT_EQ(*std::max_element(g.values.begin(), g.values.end()), 255);
}

TEST(ThermalPeopleReal, LlvipPeopleAreTheSameOnBothBackends) {
  VKP_REQUIRE_DATA(path, "llvip_dev/infrared/010004.jpg");
  VKP_REQUIRE_VULKAN(vulkan);
  // A bank around this street's bright people, with rules of the kind the trainer picks.
  BlobRules rules = plain_rules();
  rules.grow = 40, rules.close_px = 3, rules.min_height = 0.08, rules.min_aspect = 1.0;
  thermal::Model m;
  m.intensity = thermal::Part{{{215, 70, 100, 255}, {140, 20, 20, 60}}, rules};
  const ThermalImage image = read_thermal_image(path.string());
  const auto cpu = thermal::detect_people(test::cpu_backend(), m, "thermal.json", image).people;
  const auto gpu = thermal::detect_people(*vulkan, m, "thermal.json", image).people;
  ASSERT_GE(cpu.size(), 5u);
  ASSERT_EQ(cpu.size(), gpu.size());
  for (size_t i = 0; i < cpu.size(); ++i) {
    EXPECT_EQ(cpu[i].box.u, gpu[i].box.u);
    EXPECT_EQ(cpu[i].box.v, gpu[i].box.v);
    EXPECT_EQ(cpu[i].box.w, gpu[i].box.w);
    EXPECT_EQ(cpu[i].box.h, gpu[i].box.h);
    EXPECT_NEAR(cpu[i].score, gpu[i].score, 1e-4);
  }
}

// A model trained on the annotated frames of fold 1 of 2 finds the people of fold 0, and the
// other way round (IoU >= 0.3). Bars from the figures measured (docs/methods/stereo_thermal.md),
// with a margin.
TEST(ThermalPeopleReal, LlvipHeldOutHalvesAreFound) {
  VKP_REQUIRE_DATA(truth_path, "llvip_dev/persons.json");
  const std::vector<ThermalTruthImage> truth = read_thermal_truth(truth_path.string());
  ASSERT_EQ(truth.size(), 12u);
  BoxScore all;
  for (int fold = 0; fold < 2; ++fold) {
    const auto train = thermal::annotated_images(truth_path.string(), fold_of(truth, fold, 2, false));
    thermal::Model m;
    m.intensity = thermal::train_part(test::cpu_backend(), train, kFilters, nullptr, nullptr);
    for (const ThermalTruthImage& t : fold_of(truth, fold, 2, true)) {
      const ThermalImage image = read_thermal_image((truth_path.parent_path() / t.file).string());
      std::vector<ImageBox> boxes;
      for (const WarmBlob& b : thermal::detect_people(test::cpu_backend(), m, "fold", image).people) boxes.push_back(b.box);
      all += score_boxes(boxes, t, 0.3);
    }
  }
  std::printf("[ llvip ] held-out halves: precision %.3f recall %.3f (%d found, %d false, %d missed)\n",
              all.precision(), all.recall(), all.true_positives, all.false_positives, all.misses);
  // Measured: precision 0.559, recall 0.673 (33 found, 26 false, 16 missed).
  EXPECT_GT(all.recall(), 0.6);
  EXPECT_GT(all.precision(), 0.45);
}

// The shipped model is trained on the simulator's rooms; this street at night takes one trained
// on its own annotated frames (those of fold 1 of 2, which 010001 is not in).
TEST(ThermalCli, OneImageGivesItsObjectAndAFolderOneFilePerImage) {
  VKP_REQUIRE_DATA(dir, "llvip_dev/infrared");
  const fs::path out = test::temp_dir("thermal_cli_out");
  const std::string model = (out / "llvip.json").string();
  const test::CliRun trained = test::run_vkpeople("train thermal --backend cpu --annotations " +
                                                  (dir.parent_path() / "persons.json").string() +
                                                  " --hold-out 0/2 --out " + model);
  ASSERT_EQ(trained.status, 0) << trained.out;
  EXPECT_TRUE(fs::exists(out / "llvip.report.json"));
  const test::CliRun one = test::run_vkpeople(
      "thermal --backend cpu --json --model " + model + " --input " + (dir / "010001.jpg").string(), "2>/dev/null");
  ASSERT_EQ(one.status, 0) << one.out;
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j.at("source"), "010001.jpg");
  EXPECT_EQ(j.at("width"), 1280);
  EXPECT_EQ(j.at("height"), 1024);
  ASSERT_FALSE(j.at("detections").empty());
  EXPECT_EQ(j["detections"][0].at("box").size(), 4u);
  const fs::path drawn = out / "drawn";
  const test::CliRun many = test::run_vkpeople("thermal --backend cpu --model " + model + " --input " + dir.string() + " --out " +
                                               (out / "json").string() + " --draw " + drawn.string());
  ASSERT_EQ(many.status, 0) << many.out;
  EXPECT_TRUE(fs::exists(out / "json" / "010102.json"));
  EXPECT_TRUE(fs::exists(drawn / "010102.png"));
  EXPECT_EQ(std::distance(fs::directory_iterator(out / "json"), fs::directory_iterator{}), 32);
}

TEST(ThermalCli, TruthScoresTheAnnotatedImages) {
  VKP_REQUIRE_DATA(truth, "llvip_dev/persons.json");
  const test::CliRun r = test::run_vkpeople("thermal --backend cpu --json --input " +
                                            (truth.parent_path() / "infrared").string() + " --truth " +
                                            truth.string() + " --hold-out 1/2", "2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("images"), 6);
  EXPECT_EQ(j.at("true_positives").get<int>() + j.at("misses").get<int>(), 25);
}

TEST(ThermalCli, BadInputGivesOneLineNamingIt) {
  const fs::path tmp = test::temp_dir("thermal_cli_bad");
  cv::Mat colour(20, 20, CV_8UC3, cv::Scalar(10, 200, 30));
  cv::imwrite((tmp / "colour.png").string(), colour);
  cv::imwrite((tmp / "grey.png").string(), cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)));
  std::ofstream(tmp / "model.json") << "{\"format\": \"vkpeople-thermal\", \"version\": 1}";
  const std::string grey = (tmp / "grey.png").string();
  test::expect_one_line_error("thermal --backend cpu --input " + (tmp / "absent.png").string(), "absent.png");
  test::expect_one_line_error("thermal --backend cpu --input " + (tmp / "colour.png").string(), "colour.png: a thermal image");
  test::expect_one_line_error("thermal --backend cpu --input " + grey + " --model " + (tmp / "model.json").string(),
                              "model.json");
  test::expect_one_line_error("thermal --backend cpu --input " + grey + " --hold-out 1/2", "--hold-out: needs --truth");
  test::expect_one_line_error("thermal --backend cpu --input " + grey + " --truth " + grey, "grey.png");
  test::expect_one_line_error("thermal --backend cpu --input " + tmp.string() + " --draw " + (tmp / "x.png").string(),
                              "--draw", tmp / "x.png");
  test::expect_one_line_error("train thermal --out " + (tmp / "m.json").string(), "--data or --annotations",
                              tmp / "m.json");
  test::expect_one_line_error("train thermal --data " + tmp.string() + " --hold-out 0/2 --out " + (tmp / "m.json").string(),
                              "--hold-out: needs --annotations", tmp / "m.json");
  const fs::path twins = test::temp_dir("thermal_cli_twins");
  cv::imwrite((twins / "a.png").string(), cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)));
  cv::imwrite((twins / "a.jpg").string(), cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)));
  test::expect_one_line_error("thermal --backend cpu --input " + twins.string() + " --out " + (tmp / "out").string(),
                              "would write the same outputs", tmp / "out");
  test::expect_one_line_error("thermal --backend cpu --input " + tmp.string() + " --draw " + tmp.string(),
                              "is the --input folder");
  test::expect_one_line_error("train thermal --data " + tmp.string() + " --out " + (tmp / "m.json").string(),
                              tmp.filename().string(), tmp / "m.json");
}

}  // namespace
}  // namespace vkp
