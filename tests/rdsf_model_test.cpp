// RDSF model files: round trip, packing, and refusal of bad models with a one-line error.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <tuple>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/rdsf/rdsf_model.h"
#include "test_support.h"

namespace vkp {
namespace {

rdsf::Model small_model() {
  rdsf::Model m;
  m.lut_bins = 4;
  m.threshold = 0.25f;
  m.histogram_step = 2;
  m.weak = {{3, 17, {0.1f, -0.2f, 0.3f, -0.4f}, -1.5f}, {491, 0, {1, 2, 3, 4}, -std::numeric_limits<float>::infinity()}};
  return m;
}

TEST(RdsfModel, RoundTripsAndPacks) {
  const auto path = (test::temp_dir("rdsf_model") / "m.json").string();
  write_model(path, small_model());
  const rdsf::Model m = rdsf::read_model(path);
  ASSERT_EQ(m.weak.size(), 2u);
  EXPECT_EQ(m.weak[1].rect_a, 491);
  EXPECT_EQ(m.weak[0].lut, (std::vector<float>{0.1f, -0.2f, 0.3f, -0.4f}));
  EXPECT_FLOAT_EQ(m.weak[0].reject_below, -1.5f);
  EXPECT_TRUE(std::isinf(m.weak[1].reject_below));
  EXPECT_FLOAT_EQ(m.threshold, 0.25f);
  EXPECT_EQ(m.histogram_step, 2);
  const auto packed = rdsf::pack_weak_classifiers(m);
  ASSERT_EQ(packed.size(), 2u * rdsf::packed_stride(4));
  EXPECT_EQ(packed[0], 3u);
  EXPECT_EQ(packed[1], 17u);
  EXPECT_FLOAT_EQ(std::bit_cast<float>(packed[2]), -1.5f);
  EXPECT_FLOAT_EQ(std::bit_cast<float>(packed[3 + 2]), 0.3f);
}

TEST(RdsfModel, RefusesBadModels) {
  const auto dir = test::temp_dir("rdsf_model_bad");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto not_json = write("garbage.json", "{ not json");
  test::expect_file_error([&] { rdsf::read_model(not_json.string()); }, not_json, "not valid JSON");
  const auto other = write("other.json", R"({"format": "something-else"})");
  test::expect_file_error([&] { rdsf::read_model(other.string()); }, other, "not a vkpeople-rdsf model");
  // A format that is not a string once escaped as nlohmann's type_error (a fuzz regression).
  const auto number = test::fuzz_regression("rdsf_model_fuzz", "regression-format-is-a-number.json");
  test::expect_file_error([&] { rdsf::read_model(number.string()); }, number, "not a vkpeople-rdsf model");
  rdsf::Model bad = small_model();
  bad.weak[0].rect_b = 3;  // same rectangle twice
  EXPECT_THROW(rdsf::write_model((dir / "same.json").string(), bad), Error);
  bad = small_model();
  bad.histogram_step = 9;  // past IntegralHistogramShape::kMaxStep
  EXPECT_THROW(rdsf::write_model((dir / "step.json").string(), bad), Error);
  bad = small_model();
  bad.weak[1].lut.pop_back();
  EXPECT_THROW(rdsf::write_model((dir / "short.json").string(), bad), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "short.json")) << "nothing half-written";

  // Integers out of range are refused as read, not wrapped: 2^32 + 1 would be rectangle 1.
  rdsf::write_model((dir / "good.json").string(), small_model());
  const std::string good = read_file_bytes(dir / "good.json");
  for (const auto& [from, to, why] : {std::tuple{"\"a\": 3", "\"a\": 4294967297", "key a must be in 0..65535"},
                                      std::tuple{"\"a\": 3", "\"a\": -1", "key a must be in 0..65535"},
                                      std::tuple{"\"a\": 3", "\"a\": 3.5", "key a must be an integer"},
                                      std::tuple{"\"histogram_step\": 2", "\"histogram_step\": 0",
                                                 "histogram_step must be in 1..8"}}) {
    std::string text = good;
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "the written model has " << from;
    text.replace(at, std::string(from).size(), to);
    const auto path = write(std::string("wrapped") + std::to_string(at) + to + ".json", text);
    test::expect_file_error([&] { rdsf::read_model(path.string()); }, path, why);
  }
}

}  // namespace
}  // namespace vkp
