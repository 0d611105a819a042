// vkpeople disparity: a rectified stereo pair to a 16-bit disparity PNG (value = round(16 d),
// 0 = no match), as DESIGN.md fixes it, with a JSON summary on request.
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <vkpeople/stereo.hpp>

#include <vkpeople/io.hpp>
#include "engine/core/error.h"
#include "engine/stereo/stereo_image.h"
#include "engine/core/timing_stats.h"
#include "host/backend_factory.h"
#include "host/cli/commands.h"

namespace vkp::cli {

namespace {

struct DisparityOptions {
  std::string left, right, out;
  int max_disparity = 0;
  std::optional<int> block;
  std::string method = "bm";
  std::string cost = "sad";
  std::string foreground;
  std::string background;
  bool lr_check = false;
  BackendChoice backend;
  int repeat = 1;
  bool json = false;
};

StereoParams stereo_params(const DisparityOptions& o, std::shared_ptr<Backend> backend) {
  StereoParams p;
  p.backend = std::move(backend);
  p.max_disparity = o.max_disparity;
  p.lr_check = o.lr_check;
  if (o.block) p.block = *o.block;
  p.cost = match_cost_from_string(o.cost, "--cost") == MatchCost::Census ? StereoCost::Census : StereoCost::Sad;
  return p;
}

StereoMethod stereo_method(const DisparityOptions& o) {
  if (!o.background.empty()) return StereoMethod::Subtraction;
  return o.method == "sgm" ? StereoMethod::Sgm : StereoMethod::BlockMatching;
}

std::optional<GrayImage> read_mask(const std::string& path, const ImageShape& shape) {
  if (path.empty()) return std::nullopt;
  GrayImage m = read_gray_image(path);
  require(m.shape == shape, path + ": foreground mask is " + std::to_string(m.shape.width) + "x" +
                                std::to_string(m.shape.height) + " but the views are " + std::to_string(shape.width) +
                                "x" + std::to_string(shape.height));
  return m;
}

// --background L0,R0: the person-free views the background model learns, the views' size.
std::optional<StereoPair> read_background(const DisparityOptions& o, const ImageShape& shape) {
  if (o.background.empty()) return std::nullopt;
  const size_t comma = o.background.find(',');
  require(comma != std::string::npos && comma > 0 && comma + 1 < o.background.size() &&
              o.background.find(',', comma + 1) == std::string::npos,
          "--background: expected L0.png,R0.png, got '" + o.background + "'");
  StereoPair views = read_stereo_pair(o.background.substr(0, comma), o.background.substr(comma + 1));
  require(views.left.shape == shape, "--background: the person-free views are " +
                                         std::to_string(views.left.shape.width) + "x" +
                                         std::to_string(views.left.shape.height) + " but the views are " +
                                         std::to_string(shape.width) + "x" + std::to_string(shape.height));
  return views;
}

double valid_fraction(const DisparityMap& d) {
  size_t valid = 0;
  for (uint16_t v : d.values) valid += v != 0;
  return d.values.empty() ? 0.0 : static_cast<double>(valid) / static_cast<double>(d.values.size());
}

int run_disparity(const DisparityOptions& o) {
  require(o.method == "bm" || o.method == "sgm", "--method: expected bm or sgm, got '" + o.method + "'");
  if (o.method == "sgm") {
    require(!o.block && o.cost == "sad", "--block/--cost: block matching options, not used by --method sgm");
    require(o.foreground.empty(), "--foreground: --method sgm matches the whole frame (use bm for masks)");
    require(o.background.empty(), "--background: --method sgm matches the whole frame (use bm for subtraction)");
  }
  require(o.foreground.empty() || o.background.empty(), "--foreground and --background: give one of them, not both");
  const StereoPair pair = read_stereo_pair(o.left, o.right);
  const std::optional<GrayImage> mask = read_mask(o.foreground, pair.left.shape);
  const std::optional<StereoPair> empty_views = read_background(o, pair.left.shape);

  StereoParams params = stereo_params(o, make_backend(o.backend));
  params.foreground = mask;
  params.background = empty_views;
  auto matcher = StereoMatcher::create(stereo_method(o), params);
  DisparityMap map;
  std::vector<double> ms;
  for (int k = 0; k < o.repeat; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    map = matcher->compute(pair.left, pair.right);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  double kernel_ms = 0;
  for (const auto& t : matcher->last_times()) kernel_ms += t.ms;
  write_disparity_png(o.out, map);
  if (!o.json) return 0;
  const TimingStats t = timing_stats(ms);
  const bool sgm = matcher->method() == StereoMethod::Sgm;
  const nlohmann::json j = {{"left", o.left},
                            {"right", o.right},
                            {"out", o.out},
                            {"width", map.shape.width},
                            {"height", map.shape.height},
                            {"method", o.method},
                            {"cost", sgm ? std::string("census 9x7") : o.cost},
                            {"block", sgm ? nlohmann::json(nullptr) : nlohmann::json(params.block)},
                            {"max_disparity", params.max_disparity},
                            {"lr_check", o.lr_check},
                            {"foreground", !o.foreground.empty() || !o.background.empty()},
                            {"background", !o.background.empty()},
                            {"valid_fraction", valid_fraction(map)},
                            {"backend", matcher->backend().description},
                            {"kernel_ms", kernel_ms},
                            {"timing_ms", {{"median", t.median}, {"p90", t.p90}, {"runs", t.runs}}}};
  std::cout << j.dump(2) << "\n";
  return 0;
}

CommandRunner add_disparity_command(CLI::App& app) {
  auto o = std::make_shared<DisparityOptions>();
  CLI::App* cmd = app.add_subcommand("disparity", "disparity map of a rectified stereo pair, as a 16-bit PNG");
  cmd->add_option("--left", o->left, "left view (PNG/PPM/PGM; colour is converted to grey)")->required();
  cmd->add_option("--right", o->right, "right view, the same size")->required();
  cmd->add_option("--max-disparity", o->max_disparity,
                  "disparities searched: 0 .. N-1 pixels (bm: N <= 256; sgm: a multiple of 4, N <= 1024)")
      ->required();
  cmd->add_option("--block", o->block, "window side, odd (default 11)");
  cmd->add_option("--method", o->method, "bm (block matching) or sgm (default bm)");
  cmd->add_option("--cost", o->cost, "bm window cost: sad (x-Sobel prefiltered) or census (default sad)");
  cmd->add_option("--foreground", o->foreground, "8-bit mask of the left view: match only its nonzero pixels");
  cmd->add_option("--background", o->background,
                  "L0.png,R0.png: person-free views; match only what the background model calls foreground");
  cmd->add_flag("--lr-check", o->lr_check, "drop disparities that the right view's map does not confirm");
  add_backend_options(cmd, o->backend);
  cmd->add_option("--out", o->out, "disparity PNG: 16-bit, value = round(16 d), 0 = no match")
      ->required()
      ->check(writable_png_file());
  cmd->add_option("--repeat", o->repeat, "compute N times and report the median time")->check(CLI::Range(1, 100000));
  cmd->add_flag("--json", o->json, "print a JSON summary (size, method, valid fraction, timing, device)");
  return [o] { return run_disparity(*o); };
}

const CommandRegistration kRegistration("disparity", add_disparity_command);

}  // namespace
}  // namespace vkp::cli
