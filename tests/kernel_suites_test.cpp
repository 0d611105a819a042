// Every kernel has an equivalence suite named after it (copy_buffer: CopyBufferEquivalence),
// and the list of kernels here is the list of shaders the build embeds, so a kernel added
// without a suite fails here rather than going untested.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace vkp {
namespace {

// Kernels by name; integral_histogram, scale_adaptive_filter and integral_image run as two
// shaders each.
const std::vector<std::string> kKernels = {
    "copy_buffer",         "depth_quantize",    "integral_histogram", "rect_histogram",     "rdsf_score",
    "rdsf_pair_bins",      "rdsf_bin_weights",
    "background_classify", "background_update", "mask_morphology",    "mask_despeckle",     "census_transform",
    "sgm_cost",            "sgm_aggregate",     "sgm_select",         "yd_histogram",       "scale_adaptive_filter",
    "stereo_prefilter",    "block_match",       "disparity_lr_check", "disparity_to_depth", "plan_view_density",
    "depth_slice_codes",   "slice_histogram",   "slice_masks",        "edge_gradients",     "integral_image",
    "template_scores",     "thermal_filter",    "disparity_floor_cut", "disparity_segment_cut"};

const std::map<std::string, std::string> kShaderParts = {
    {"integral_histogram_rows", "integral_histogram"},
    {"integral_histogram_cols", "integral_histogram"},
    {"scale_adaptive_filter_depth", "scale_adaptive_filter"},
    {"scale_adaptive_filter_columns", "scale_adaptive_filter"},
    {"plan_view_density_clear", "plan_view_density"},
    {"slice_histogram_clear", "slice_histogram"},
    {"integral_image_rows", "integral_image"},
    {"integral_image_cols", "integral_image"}};

std::string camel_case(const std::string& name) {
  std::string out;
  bool up = true;
  for (char ch : name) {
    if (ch == '_') {
      up = true;
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    up = false;
  }
  return out;
}

// Suite names as registered; a parameterised suite is "Prefix/Name".
std::set<std::string> registered_suites() {
  std::set<std::string> names;
  const testing::UnitTest& unit = *testing::UnitTest::GetInstance();
  for (int i = 0; i < unit.total_test_suite_count(); ++i) {
    const testing::TestSuite& suite = *unit.GetTestSuite(i);
    if (suite.total_test_count() == 0) continue;
    std::string name = suite.name();
    if (const auto slash = name.rfind('/'); slash != std::string::npos) name = name.substr(slash + 1);
    names.insert(name);
  }
  return names;
}

TEST(KernelSuites, CamelCaseOfAKernelName) {
  EXPECT_EQ(camel_case("copy_buffer"), "CopyBuffer");
  EXPECT_EQ(camel_case("disparity_lr_check"), "DisparityLrCheck");
}

TEST(KernelSuites, EveryKernelHasAnEquivalenceSuite) {
  const std::set<std::string> suites = registered_suites();
  for (const std::string& kernel : kKernels)
    EXPECT_TRUE(suites.count(camel_case(kernel) + "Equivalence"))
        << kernel << ": no " << camel_case(kernel) << "Equivalence suite is registered";
}

TEST(KernelSuites, TheListIsTheShadersTheBuildEmbeds) {
  const std::string path = std::string(VKP_SOURCE_DIR) + "/shaders/CMakeLists.txt";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::set<std::string> from_shaders;
  const std::regex shader(R"(([a-z0-9_]+)\.comp)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), shader); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    const auto part = kShaderParts.find(name);
    from_shaders.insert(part != kShaderParts.end() ? part->second : name);
  }
  ASSERT_FALSE(from_shaders.empty()) << path << " lists no shaders";
  EXPECT_EQ(from_shaders, std::set<std::string>(kKernels.begin(), kKernels.end()))
      << "a shader was added or removed in " << path << ": update kKernels (and give the kernel its suite)";
}

}  // namespace
}  // namespace vkp
