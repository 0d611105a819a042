// Test entry point. The shared Vulkan backend runs with the validation layer on; any error it
// reports fails the run (ctest runs each test in its own process, so it fails that test).
#include <iostream>

#include <gtest/gtest.h>

#include <vkpeople/log.hpp>

#include "host/vulkan/instance.h"
#include "test_support.h"

namespace {

// Tests that provoke the layer on purpose use their own instance and subtract what they caused.
uint64_t validation_errors() {
  return vkp::vk::Instance::process_validation_errors() - vkp::test::expected_validation_errors();
}

// Names the test during which the layer spoke, so a failure points at its cause.
class ValidationListener : public testing::EmptyTestEventListener {
  void OnTestStart(const testing::TestInfo&) override { before_ = validation_errors(); }
  void OnTestEnd(const testing::TestInfo& info) override {
    const uint64_t now = validation_errors();
    if (now > before_)
      std::cerr << "FAILED: " << (now - before_) << " Vulkan validation error(s) during " << info.test_suite_name()
                << "." << info.name() << "\n";
  }
  uint64_t before_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  // Validation-layer messages reach the log: show them beside the failing test's output.
  vkp::set_log_callback([](vkp::LogLevel level, std::string_view message) {
    if (level >= vkp::LogLevel::Warning) std::cerr << "vkpeople: " << message << "\n";
  });
  testing::UnitTest::GetInstance()->listeners().Append(new ValidationListener);
  int rc = RUN_ALL_TESTS();
  vkp::test::release_backends();  // teardown is validated too (objects leaked, still in use)
  if (const uint64_t errors = validation_errors(); errors > 0) {
    std::cerr << "FAILED: the Vulkan validation layer reported " << errors << " error(s)\n";
    rc = 1;
  }
  return rc;
}
