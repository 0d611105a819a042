// The vkpeople command as scripts call it: exit codes, one-line errors, JSON outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <array>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/kernels/backend.h"
#include "test_support.h"

namespace vkp {
namespace {

using test::CliRun;

CliRun run(const std::string& args) { return test::run_vkpeople(args); }
CliRun run_stdout(const std::string& args) { return test::run_vkpeople(args, "2>/dev/null"); }

TEST(Cli, InfoJsonNamesTheChosenDevice) {
  VKP_REQUIRE_VULKAN(vulkan);
  const CliRun r = run_stdout("info --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["devices"].empty());
  EXPECT_EQ(j["chosen_name"].get<std::string>(), vulkan->device().name);
  EXPECT_GT(j["devices"][0]["subgroup_size"].get<int>(), 0);
}

TEST(Cli, HistogramChecksumsAgreeAcrossBackends) {
  VKP_REQUIRE_VULKAN(vulkan);
  const CliRun cpu = run_stdout("histogram --generate 160x120:3 --backend cpu --json");
  const CliRun vk = run_stdout("histogram --generate 160x120:3 --backend vulkan --json");
  ASSERT_EQ(cpu.status, 0) << cpu.out;
  ASSERT_EQ(vk.status, 0) << vk.out;
  EXPECT_EQ(nlohmann::json::parse(cpu.out)["checksum"], nlohmann::json::parse(vk.out)["checksum"]);
}

TEST(Cli, BadInputGivesOneLineNamingIt) {
  const struct {
    std::string args, names;
  } cases[] = {
      {"histogram --input /nonexistent/missing.pcd --backend cpu", "missing.pcd"},
      {"histogram --generate 0x5 --backend cpu", "--generate"},
      {"histogram --generate 64x48 --bins 0", "--bins"},
      {"histogram --generate 64x48 --backend tpu", "--backend"},
      {"info --device -3", "--device"},
      {"frobnicate", "frobnicate"},
  };
  for (const auto& c : cases) test::expect_one_line_error(c.args, c.names);
}

// An output that cannot be written is refused when the options are read, before any work:
// a missing folder, a file where a folder should be, a folder where a file should be.
TEST(Cli, UnwritableOutputsAreRefusedBeforeTheWork) {
  const auto dir = test::temp_dir("cli-outputs");
  const auto file = dir / "a_file";
  { std::ofstream(file) << "x"; }
  const std::string missing = "/nonexistent/folder/out.json", under = (file / "out.json").string();
  const std::string input = " --input /nonexistent/never-read.pcd";
  const struct {
    std::string args, names;
  } cases[] = {
      {"detect" + input + " --out " + missing, "--out"},
      {"detect" + input + " --out " + under, "a_file"},
      {"detect" + input + " --draw " + missing, "--draw"},
      {"run" + input + " --out " + missing, "--out"},
      {"run" + input + " --mot " + missing, "--mot"},
      {"run" + input + " --draw-dir " + under, "--draw-dir"},
      {"track --detections " + file.string() + " --out " + dir.string(), "is a folder"},
      {"perturb --truth " + file.string() + " --out " + missing, "--out"},
      {"simulate --scenario office --frames 1 --seed -1 --out " + (dir / "sim").string(), "--seed"},
      {"detect --input " + file.string() + " --ground 1e999,0,0,1", "--ground"},
      {"detect" + input + " --histogram-step 9", "--histogram-step"},
      {"detect" + input + " --histogram-step 0", "--histogram-step"},
      {"detect" + input + " --max-occluded 1.5", "--max-occluded"},
      {"run" + input + " --resources-every 0", "--resources-every"},
      {"run --input " + file.string() + " --no-frames --mot " + (dir / "t.csv").string(), "--mot"},
  };
  for (const auto& c : cases) test::expect_one_line_error(c.args, c.names);
  EXPECT_FALSE(std::filesystem::exists(dir / "sim"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
}

TEST(Cli, HelpExitsZero) {
  for (const char* args : {"--help", "info --help", "histogram --help"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.out.find("--"), std::string::npos) << args;
  }
}

}  // namespace
}  // namespace vkp
