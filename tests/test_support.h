// Helpers shared by the test suites: where the real data lives, temp dirs, the shared backends.
#pragma once
#include <filesystem>
#include <functional>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace vkp {
class Backend;
}

namespace vkp::test {

// ../shared/data beside the checkout (or $VKPEOPLE_DATA_DIR); empty path if absent.
std::filesystem::path shared_data_dir();

// A file under shared/data, or "" when it is absent (callers GTEST_SKIP with a message).
std::filesystem::path shared_data_file(const std::string& relative);

// A fresh empty directory for one test, removed at process exit.
std::filesystem::path temp_dir(const std::string& name);
// A 12-frame simulated office sequence (seed 4242), written once per test process.
const std::string& small_office_dataset();

// The process-wide CPU backend and Vulkan backend (validation on); Vulkan is nullptr
// when no device could be created, and vulkan_unavailable_reason() says why.
Backend& cpu_backend();
// A process-wide CPU backend whose pool has exactly `threads` threads (one per count asked for).
Backend& cpu_backend(unsigned threads);
Backend* vulkan_backend();
std::string vulkan_unavailable_reason();
Backend* vulkan_backend_if_created();  // without creating it
void release_backends();
// Validation errors a test provoked on purpose (on its own instance), not counted as failures.
uint64_t expected_validation_errors();
void add_expected_validation_errors(uint64_t n);               // before exit, so validation sees an orderly teardown

// The built vkpeople binary run with `args`; `streams` says what is captured ("2>&1": stdout and
// stderr, "2>/dev/null": stdout only).
struct CliRun {
  int status = -1;  // exit status, -1 when it did not exit normally
  std::string out;
};
CliRun run_vkpeople(const std::string& args, const std::string& streams = "2>&1");

// Runs vkpeople with `args` and expects the command line's promise for bad input: a non-zero
// exit, exactly one line of output, containing `names`, and (when given) no file at `never`.
void expect_one_line_error(const std::string& args, const std::string& names, const std::filesystem::path& never = {});

// An input a fuzz target found (or that was made to pin a finding down), kept in the target's
// corpus: fuzz/corpus/<target>/<name>.
std::filesystem::path fuzz_regression(const std::string& target, const std::string& name);

// `text` n times over.
std::string repeated(const std::string& text, std::size_t n);

// Runs `read` and expects a one-line vkp::Error naming path's file name and containing `part`.
void expect_file_error(const std::function<void()>& read, const std::filesystem::path& path,
                       const std::string& part);

}  // namespace vkp::test

// Skips the current test with a clear message when a shared data file is absent.
#define VKP_REQUIRE_DATA(var, relative)                                                 \
  const auto var = ::vkp::test::shared_data_file(relative);                             \
  if (var.empty()) GTEST_SKIP() << "shared data file " << (relative)                    \
                                << " not found (../shared/data absent): skipping"

// Skips when there is no Vulkan device; in CI (CI=true) a missing device is a failure.
#define VKP_REQUIRE_VULKAN(var)                                                         \
  ::vkp::Backend* var = ::vkp::test::vulkan_backend();                                  \
  if (var == nullptr) {                                                                 \
    if (std::getenv("CI") != nullptr) FAIL() << "no Vulkan device in CI: "              \
                                             << ::vkp::test::vulkan_unavailable_reason(); \
    GTEST_SKIP() << "no Vulkan device: " << ::vkp::test::vulkan_unavailable_reason();   \
  }
