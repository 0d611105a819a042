// vkpeople histogram: the integral depth histograms of one frame on a chosen backend, timed;
// prints the per-bin pixel counts and a checksum so that two backends can be compared.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <regex>

#include <nlohmann/json.hpp>

#include "engine/histograms/depth_histograms.h"
#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "sim/synthetic_depth.h"
#include "engine/core/timing_stats.h"
#include "host/backend_factory.h"
#include "host/cli/commands.h"

namespace vkp::cli {

namespace {

struct HistogramOptions {
  std::string input;
  std::optional<std::string> camera;
  std::string generate;  // WxH[:seed]
  BackendChoice backend;
  DepthBinning binning;
  int repeat = 1;
  bool json = false;
};

// A generated frame is for timing the kernels: its integral histogram is held to what any
// machine can hold, not to what the command line can say.
constexpr size_t kMaxGeneratedIntegralBytes = size_t{1} << 31;

DepthFrame load_or_generate(const HistogramOptions& o) {
  if (!o.input.empty()) return load_depth_frame(o.input, o.camera);
  std::smatch m;
  static const std::regex size_re(R"((\d{1,5})x(\d{1,5})(?::(\d{1,19}))?)");
  require(std::regex_match(o.generate, m, size_re), "--generate: expected WxH or WxH:SEED, got '" + o.generate + "'");
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  require(w > 0 && h > 0 && w <= 8192 && h <= 8192, "--generate: size must be 1..8192 on each side");
  const size_t bytes = IntegralHistogramShape{w, h, o.binning.bins, 1}.bytes();
  require(bytes <= kMaxGeneratedIntegralBytes, "--generate, --bins: the integral histogram of " + o.generate + " with " +
                                                   std::to_string(o.binning.bins) + " bins would take " +
                                                   std::to_string(bytes >> 20) + " MiB (at most 2048)");
  return synthetic_depth_frame(w, h, m[3].matched ? std::stoull(m[3]) : 1);
}

int run_histogram(const HistogramOptions& o) {
  require(!o.input.empty() || !o.generate.empty(), "histogram: give --input PATH or --generate WxH");
  const DepthFrame frame = load_or_generate(o);
  auto backend = make_backend(o.backend);
  DepthHistograms hist(*backend, frame.width, frame.height, o.binning);
  std::map<std::string, std::vector<double>> kernel_ms;
  std::vector<double> frame_ms;
  for (int i = 0; i < o.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& k : hist.compute(frame)) kernel_ms[k.kernel].push_back(k.ms);
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  const std::vector<uint32_t> integral = hist.download_integral();
  const auto& s = hist.shape();
  std::vector<uint32_t> totals(integral.end() - s.bins, integral.end());  // the last cell: whole image
  uint64_t binned = 0;
  for (uint32_t c : totals) binned += c;

  nlohmann::json j;
  j["source"] = frame.source;
  j["width"] = frame.width;
  j["height"] = frame.height;
  j["backend"] = backend->device().description;
  j["bins"] = o.binning.bins;
  j["bin_m"] = o.binning.bin_m;
  j["pixels_binned"] = binned;
  j["bin_counts"] = totals;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(integral)));
  j["checksum"] = hex;
  const TimingStats total = timing_stats(frame_ms);
  j["timing_ms"] = {{"median", total.median}, {"p90", total.p90}, {"runs", total.runs}};
  for (const auto& [k, v] : kernel_ms) j["kernel_ms"][k] = timing_stats(v).median;
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << frame.source << " " << frame.width << "x" << frame.height << " on " << j["backend"].get<std::string>()
            << ": " << binned << " of " << frame.depth_m.size() << " pixels in " << o.binning.bins
            << " bins, integral checksum " << hex << ", " << total.median << " ms per frame (median of "
            << total.runs << ")\n";
  return 0;
}

CommandRunner add_histogram_command(CLI::App& app) {
  auto o = std::make_shared<HistogramOptions>();
  CLI::App* cmd = app.add_subcommand("histogram", "integral depth histograms of one frame, timed");
  cmd->add_option("--input", o->input, "depth frame: organized .pcd, or 16-bit depth .png with --camera");
  cmd->add_option("--camera", o->camera, "camera file (OpenCV YAML/JSON) for a depth PNG, or to override a PCD's");
  cmd->add_option("--generate", o->generate, "use a generated frame of WxH[:SEED] pixels instead of --input");
  add_backend_options(cmd, o->backend);
  cmd->add_option("--bins", o->binning.bins, "number of depth bins")->check(CLI::Range(1, DepthBinning::kMaxBins));
  cmd->add_option("--bin-width", o->binning.bin_m, "bin width in metres")->check(positive_number());
  cmd->add_option("--min-depth", o->binning.min_m, "first bin edge in metres");
  cmd->add_option("--repeat", o->repeat, "run N times and report the median")->check(CLI::Range(1, 100000));
  cmd->add_flag("--json", o->json, "print JSON");
  return [o] { return run_histogram(*o); };
}

const CommandRegistration kRegistration("histogram", add_histogram_command);

}  // namespace
}  // namespace vkp::cli
