// Seed 000's Table 1 on simulated stereo sequences, every row in one run on the same frames:
// template only, asc only and both (the cascade), each with the full multi-scale scan and with
// the subtraction-stereo scan, and OpenCV's HOG people detector on the left view as the
// reference. Columns: TP rate, FD rate, precision (eval's tp_rate, fd_rate, seed_precision; image
// boxes matched at IoU >= --iou, people less visible than --min-visible neither to find nor
// false), and the median ms per frame with the device named.
//
//   build/bin/vkpeople_template_table --data DIR... [--backend cpu|vulkan] [--model M] [--json OUT]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <vkpeople/detector.hpp>
#include <vkpeople/io.hpp>

#include "bench/hog_people_peer.h"
#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "eval/evaluation.h"
#include "host/backend_factory.h"

namespace vkp {
namespace {

struct Row {
  std::string name;
  bool hog = false;
  double upscale = 1;
  bool full_scan = false;
  TemplateClassifier classifier = TemplateClassifier::Both;
};

struct Totals {
  int truths = 0, tp = 0, fp = 0, frames = 0;
  std::vector<double> ms;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void add(Totals& t, const Evaluation& e) {
  t.truths += e.truths;
  t.tp += e.tp;
  t.fp += e.fp;
  t.frames += e.frames;
}

int run(const std::vector<std::string>& dirs, const std::string& backend_name, const std::string& model,
        double iou, double min_visible, const std::string& json_out) {
  const std::vector<Row> rows = {
      {"HOG (full scan, OpenCV default SVM)", true, 1},
      {"HOG (full scan, view upscaled 2x)", true, 2},
      {"Template (full scan)", false, 1, true, TemplateClassifier::TemplateOnly},
      {"Template (proposed)", false, 1, false, TemplateClassifier::TemplateOnly},
      {"asc (full scan)", false, 1, true, TemplateClassifier::AscOnly},
      {"asc (proposed)", false, 1, false, TemplateClassifier::AscOnly},
      {"Both (full scan)", false, 1, true, TemplateClassifier::Both},
      {"Both (proposed)", false, 1, false, TemplateClassifier::Both},
  };
  std::shared_ptr<Backend> backend = make_backend(BackendChoice{backend_name});
  const std::string device = describe(*backend).description;
  std::vector<Totals> totals(rows.size());
  EvalOptions eo;
  eo.rule.kind = MatchRule::Kind::box_iou;
  eo.rule.min_iou = iou;
  eo.min_visible = min_visible;
  for (const std::string& dir : dirs) {
    const SimDataset d = open_dataset(dir);
    require(d.camera.stereo.has_value() && d.camera.camera_to_world.has_value(),
            dir + ": needs a stereo rig and its mount (a stereo scenario)");
    const StereoPair background = read_background_views(d);
    const FloorPlane floor = floor_from_camera_to_world(*d.camera.camera_to_world);
    for (size_t r = 0; r < rows.size(); ++r) {
      const Row& row = rows[r];
      std::unique_ptr<PeopleDetector> detector;
      std::unique_ptr<bench::HogPeoplePeer> hog;
      if (row.hog) {
        hog = std::make_unique<bench::HogPeoplePeer>(row.upscale);
      } else {
        DetectorParams p;
        p.backend = backend;
        if (!model.empty()) p.model_path = model;
        p.template_asc.background = background;
        p.template_asc.full_scan = row.full_scan;
        p.template_asc.classifier = row.classifier;
        detector = PeopleDetector::create("template", p);
      }
      DetectionsFile pred;
      pred.camera = d.camera.depth.intrinsics();
      pred.ground_plane = floor;
      for (size_t i = 0; i < d.frames.size(); ++i) {
        const SimFrameFiles& f = d.frames[i];
        const SensorFrame frame = read_dataset_stereo_frame(d, i);
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<Detection> people =
            row.hog ? hog->detect(frame.stereo->left, d.camera.stereo->left, floor) : detector->detect(frame).people;
        totals[r].ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        pred.frames.push_back({f.index, f.path("left"), std::move(people), std::nullopt, std::nullopt});
      }
      add(totals[r], evaluate(d.truth, pred, eo, {dir + "/truth.json", rows[r].name}));
    }
    std::cerr << "template_table: " << dir << " done\n";
  }
  nlohmann::json out = {{"device", device}, {"iou", iou}, {"min_visible", min_visible}, {"datasets", dirs}};
  std::printf("| method | TP rate (%%) | FD rate (%%) | precision (%%) | ms per frame |\n|---|---|---|---|---|\n");
  for (size_t r = 0; r < rows.size(); ++r) {
    const Totals& t = totals[r];
    const double tp_rate = t.truths ? 100.0 * t.tp / t.truths : 0, fd_rate = t.truths ? 100.0 * t.fp / t.truths : 0;
    const double precision = t.tp + t.fp ? 100.0 * t.tp / (t.tp + t.fp) : 0;
    const double ms = median(t.ms);
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f |\n", rows[r].name.c_str(), tp_rate, fd_rate, precision, ms);
    out["rows"].push_back({{"method", rows[r].name}, {"tp_rate", tp_rate / 100}, {"fd_rate", fd_rate / 100},
                           {"seed_precision", precision / 100}, {"ms_median", ms}, {"truths", t.truths},
                           {"tp", t.tp}, {"fp", t.fp}, {"frames", t.frames}});
  }
  std::printf("\n%d frames; template rows on %s; HOG on the CPU (OpenCV %s)\n", totals[0].frames, device.c_str(),
              CV_VERSION);
  if (!json_out.empty()) write_file_atomically(json_out, out.dump(1) + "\n");
  return 0;
}

}  // namespace
}  // namespace vkp

int main(int argc, char** argv) {
  CLI::App app("Seed 000's Table 1 on simulated stereo sequences");
  std::vector<std::string> data;
  std::string backend = "cpu", model, json;
  double iou = 0.5, min_visible = 0.3;
  app.add_option("--data", data, "stereo dataset folders (vkpeople simulate --scenario overhead)")->required()->expected(1, -1);
  app.add_option("--backend", backend, "backend of the template rows: cpu|vulkan|auto")
      ->check(CLI::IsMember({"cpu", "vulkan", "auto"}));
  app.add_option("--model", model, "template model (default: models/template.json)");
  app.add_option("--iou", iou, "image-box overlap that makes a match")->check(CLI::Range(0.05, 1.0));
  app.add_option("--min-visible", min_visible, "people less visible are neither to find nor false")->check(CLI::Range(0.0, 1.0));
  app.add_option("--json", json, "also write the table as JSON here");
  CLI11_PARSE(app, argc, argv);
  try {
    return vkp::run(data, backend, model, iou, min_visible, json);
  } catch (const std::exception& e) {
    std::cerr << "vkpeople_template_table: " << e.what() << "\n";
    return 1;
  }
}
