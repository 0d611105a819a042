// copy_buffer: both backends copy exactly the bytes asked for, from one word to a copy whose
// dispatch must be split past maxComputeWorkGroupCount.
#include <gtest/gtest.h>

#include <string>

#include "equivalence_harness.h"
#include "test_support.h"

namespace vkp {
namespace {

struct CopyCase {
  std::string name;
  size_t bytes;
};

void PrintTo(const CopyCase& c, std::ostream* os) { *os << c.name; }

class CopyBufferEquivalence : public testing::TestWithParam<CopyCase> {};

TEST_P(CopyBufferEquivalence, CopiesExactlyTheBytes) {
  VKP_REQUIRE_VULKAN(vulkan);
  const size_t bytes = GetParam().bytes;
  std::vector<uint32_t> data(bytes / 4);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint32_t>(i * 2654435761u);
  test::KernelCase c;
  c.kernel = "copy_buffer";
  c.input("src", data).output("dst", bytes, test::Element::kU32);
  c.record = [&](Backend& b, test::KernelBuffers& buf, int) { b.copy_buffer(buf.in("src"), buf.out("dst"), bytes); };
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  EXPECT_EQ(e.cpu.get<uint32_t>(c, "dst"), data);
  for (const test::KernelRun* run : {&e.cpu, &e.vulkan}) {
    ASSERT_EQ(run->times.size(), 1u) << run->backend;
    // A copy of a few words may take less than the host clock's tick on the CPU.
    if (bytes >= (1u << 20)) {
      EXPECT_GT(run->times[0].ms, 0.0) << run->backend << ": no kernel time";
    }
  }
}

// 24 MiB holds more words than maxComputeWorkGroupCount x work-group size on lavapipe: the
// dispatch must be split.
INSTANTIATE_TEST_SUITE_P(Sizes, CopyBufferEquivalence,
                         testing::Values(CopyCase{"4B", 4}, CopyCase{"4100B", 4100},
                                         CopyCase{"1MiB", 1u << 20}, CopyCase{"24MiB_split", 24u << 20}),
                         [](const testing::TestParamInfo<CopyCase>& p) { return p.param.name; });

}  // namespace
}  // namespace vkp
