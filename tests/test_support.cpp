#include "test_support.h"

#include <algorithm>
#include <unistd.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "engine/core/error.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/cpu_backend.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"

namespace vkp::test {

namespace {

struct TempRoot {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("vkpeople-tests-" + std::to_string(::getpid()));
  ~TempRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

struct Backends {
  std::unique_ptr<CpuBackend> cpu;
  std::map<unsigned, std::unique_ptr<CpuBackend>> cpu_by_threads;
  std::unique_ptr<VulkanBackend> vulkan;
  bool tried_vulkan = false;
  std::string reason;
};

Backends& backends() {
  static Backends b;
  return b;
}

}  // namespace

std::filesystem::path shared_data_dir() {
  std::filesystem::path dir = VKP_SHARED_DATA_DIR;
  if (const char* env = std::getenv("VKPEOPLE_DATA_DIR"); env && *env) dir = env;
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path();
}

std::filesystem::path shared_data_file(const std::string& relative) {
  const auto dir = shared_data_dir();
  if (dir.empty()) return {};
  const auto file = dir / relative;
  return std::filesystem::exists(file) ? file : std::filesystem::path();
}

std::filesystem::path temp_dir(const std::string& name) {
  static TempRoot root;
  const auto dir = root.path / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

const std::string& small_office_dataset() {
  static const std::string dir = [] {
    const auto d = temp_dir("small-office") / "office";
    sim::write_dataset(sim::make_scenario("office", 4242, 12), d.string(), {});
    return d.string();
  }();
  return dir;
}

Backend& cpu_backend() {
  auto& b = backends();
  if (!b.cpu) b.cpu = std::make_unique<CpuBackend>();
  return *b.cpu;
}

Backend& cpu_backend(unsigned threads) {
  auto& slot = backends().cpu_by_threads[threads];
  if (!slot) slot = std::make_unique<CpuBackend>(threads);
  return *slot;
}

Backend* vulkan_backend() {
  auto& b = backends();
  if (!b.tried_vulkan) {
    b.tried_vulkan = true;
    try {
      VulkanOptions options = vulkan_options_from_environment();
      options.validation = true;
      b.vulkan = std::make_unique<VulkanBackend>(options);
    } catch (const Error& e) {
      b.reason = e.what();
    }
  }
  return b.vulkan.get();
}

Backend* vulkan_backend_if_created() { return backends().vulkan.get(); }

std::string vulkan_unavailable_reason() { return backends().reason; }

namespace {
uint64_t g_expected_errors = 0;
}
uint64_t expected_validation_errors() { return g_expected_errors; }
void add_expected_validation_errors(uint64_t n) { g_expected_errors += n; }

std::filesystem::path fuzz_regression(const std::string& target, const std::string& name) {
  return std::filesystem::path(VKP_SOURCE_DIR) / "fuzz" / "corpus" / target / name;
}

std::string repeated(const std::string& text, std::size_t n) {
  std::string out;
  out.reserve(text.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += text;
  return out;
}

void expect_file_error(const std::function<void()>& read, const std::filesystem::path& path,
                       const std::string& part) {
  try {
    read();
    ADD_FAILURE() << path << " was accepted";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path.filename().string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(part), std::string::npos) << "expected '" << part << "' in: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

CliRun run_vkpeople(const std::string& args, const std::string& streams) {
  const std::string command = std::string(VKP_BINARY_DIR) + "/bin/vkpeople " + args + " " + streams;
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> chunk;
  for (size_t n; (n = fread(chunk.data(), 1, chunk.size(), pipe)) > 0;) r.out.append(chunk.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void expect_one_line_error(const std::string& args, const std::string& names, const std::filesystem::path& never) {
  const CliRun r = run_vkpeople(args);
  EXPECT_NE(r.status, 0) << args;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << " printed:\n" << r.out;
  EXPECT_NE(r.out.find(names), std::string::npos) << args << " printed:\n" << r.out;
  if (!never.empty()) {
    EXPECT_FALSE(std::filesystem::exists(never)) << args << ": an output was written";
  }
}

void release_backends() {
  backends().vulkan.reset();
  backends().cpu.reset();
  backends().cpu_by_threads.clear();
}

}  // namespace vkp::test
