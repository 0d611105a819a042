// The command line's promise for bad input, held for every subcommand, option by option and file
// by file: one line on stderr ("vkpeople: ...") that names the option or the file, a non-zero exit
// that is not a signal, and nothing left in the output folder. Every input file is made here: a
// small cloud, depth PNG, camera file, stereo views, detections files and a two-frame simulated
// dataset, then cut short, emptied, made to lie about their sizes or filled with absurd values.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <vkpeople/io.hpp>

#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "synthetic_cloud.h"
#include "test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

// A bad command line: `args` with {in} (the folder of input files) and {out} (an empty folder of
// the case's own) put in; `names` is what the error line must contain (with {in} put in too), or
// one of what it must contain, split by '|'. With `after_reports`, the error may follow detect's
// reports of the frames before the bad one ("vkpeople: FRAME: N windows, M people, ...").
struct Case {
  std::string args, names;
  bool after_reports = false;
};

std::string filled(std::string text, const fs::path& in, const fs::path& out) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{in}", in.string()}, {"{out}", out.string()}})
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  return text;
}

// One case's vkpeople, started with stdout dropped and stderr kept in err; a CPU-time limit
// turns a hang into a signal.
struct Started {
  Case c;  // with {in} and {out} put in
  fs::path out, err;
  pid_t pid = -1;
};

Started start(const Case& c, const fs::path& in, const fs::path& scratch, int index) {
  Started s;
  s.out = scratch / ("case" + std::to_string(index));
  s.err = scratch / ("case" + std::to_string(index) + ".stderr");
  fs::create_directories(s.out);
  s.c = {filled(c.args, in, s.out), filled(c.names, in, s.out), c.after_reports};
  const std::string command = "exec " + std::string(VKP_BINARY_DIR) + "/bin/vkpeople " + s.c.args +
                              " </dev/null >/dev/null 2>" + s.err.string();
  s.pid = ::fork();
  if (s.pid == 0) {
    const rlimit cpu{120, 120};
    ::setrlimit(RLIMIT_CPU, &cpu);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return s;
}

// What must never reach the user: a crash's, a sanitizer's, an uncaught exception's or a
// library's own words.
constexpr const char* kForeign[] = {
    "internal error", "terminate called", "what()", "libpng", "libjpeg", "cv::", "Assertion", "AddressSanitizer",
    "runtime error:", "std::", "basic_string", "stoi", "stod", "filesystem error"};

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t at; (at = text.find(by, start)) != std::string::npos; start = at + 1)
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  return parts;
}

bool names_one_of(const std::string& line, const std::string& names) {
  const auto any = split(names, '|');
  return std::any_of(any.begin(), any.end(), [&](const std::string& n) { return line.find(n) != std::string::npos; });
}

void expect_refused(const Started& s) {
  int status = 0;
  ASSERT_TRUE(s.pid > 0 && ::waitpid(s.pid, &status, 0) == s.pid) << "could not run vkpeople " << s.c.args;
  const std::string err = test::read_bytes(s.err);
  SCOPED_TRACE("vkpeople " + s.c.args + "\nprinted on stderr:\n" + err);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_NE(WEXITSTATUS(status), 0);
  ASSERT_TRUE(!err.empty() && err.back() == '\n') << "no line";
  std::vector<std::string> lines = split(err.substr(0, err.size() - 1), '\n');
  const std::string error = lines.back();
  lines.pop_back();
  if (s.c.after_reports) {
    for (const std::string& line : lines)
      EXPECT_TRUE(line.find(" windows, ") != std::string::npos && line.find(" people, ") != std::string::npos)
          << "not a frame's report: " << line;
  } else {
    EXPECT_TRUE(lines.empty()) << "not one line";
  }
  EXPECT_TRUE(error.rfind("vkpeople: ", 0) == 0 && error.size() > 10) << "not our line";
  EXPECT_TRUE(names_one_of(error, s.c.names)) << "does not name " << s.c.names;
  for (const char* word : kForeign) EXPECT_EQ(error.find(word), std::string::npos) << "says " << word;
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(s.out)) left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
}

// --- The input files --------------------------------------------------------------------------

void write_text(const fs::path& p, const std::string& text) { test::write_bytes(p, text); }

// The first `keep` of `bytes` (a fraction of them when keep < 1).
std::string cut(const std::string& bytes, double keep) {
  return bytes.substr(0, static_cast<size_t>(static_cast<double>(bytes.size()) * keep));
}

// A PNG whose header claims width x height pixels, with a few bytes of image data.
std::string png_claiming(uint32_t width, uint32_t height, const std::string& real_png) {
  std::string png = real_png;
  for (int i = 0; i < 4; ++i) {
    png[16 + i] = static_cast<char>(width >> (24 - 8 * i));
    png[20 + i] = static_cast<char>(height >> (24 - 8 * i));
  }
  return png;  // the chunk's CRC no longer fits either
}

void write_cameras(const fs::path& in) {
  write_camera_file((in / "small.yml").string(), test::small_camera());
  const std::string good = test::read_bytes(in / "small.yml");
  write_text(in / "cam_truncated.yml", cut(good, 0.5));
  write_text(in / "cam_empty.yml", "");
  write_text(in / "cam_nan.yml", "%YAML:1.0\n---\nfx: .nan\nfy: 52.5\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n");
  write_text(in / "cam_inf.yml", "%YAML:1.0\n---\nfx: 52.5\nfy: 52.5\ncx: .inf\ncy: 23.5\nwidth: 64\nheight: 48\n");
  write_text(in / "cam_zero.yml", "%YAML:1.0\n---\nfx: 0\nfy: 0\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n");
  write_text(in / "cam_negative.yml", "%YAML:1.0\n---\nfx: 52.5\nfy: 52.5\ncx: 31.5\ncy: 23.5\nwidth: -64\nheight: 48\n");
  write_text(in / "cam_huge.yml",
             "%YAML:1.0\n---\nfx: 52.5\nfy: 52.5\ncx: 31.5\ncy: 23.5\nwidth: 4294967360\nheight: 4294967344\n");
  write_camera_file((in / "cam_other_size.yml").string(), Intrinsics{52.5, 52.5, 39.5, 29.5, 80, 60});
  fs::create_directories(in / "cam_folder.yml");
}

void write_depth_inputs(const fs::path& in) {
  const Intrinsics k = test::small_camera();
  const OrganizedCloud cloud = test::synthetic_cloud(k, false);
  write_pcd((in / "cloud.pcd").string(), cloud, PcdEncoding::Binary);
  write_pcd((in / "compressed.pcd").string(), cloud, PcdEncoding::BinaryCompressed);
  const std::string binary = test::read_bytes(in / "cloud.pcd");
  const size_t data = binary.find("DATA binary\n") + 12;
  write_text(in / "truncated.pcd", cut(binary, 0.6));
  write_text(in / "truncated_compressed.pcd", cut(test::read_bytes(in / "compressed.pcd"), 0.6));
  write_text(in / "header_only.pcd", binary.substr(0, data));
  write_text(in / "empty.pcd", "");
  std::string header = binary.substr(0, data), lying = header;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"WIDTH 64", "WIDTH 100000"},
                                 {"HEIGHT 48", "HEIGHT 100000"},
                                 {"POINTS 3072", "POINTS 10000000000"}})
    lying.replace(lying.find(from), from.size(), to);
  write_text(in / "lying.pcd", lying + binary.substr(data));
  std::string overflow = header;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"WIDTH 64", "WIDTH 4294967296"},
                                 {"HEIGHT 48", "HEIGHT 4294967296"},
                                 {"POINTS 3072", "POINTS 0"}})
    overflow.replace(overflow.find(from), from.size(), to);
  write_text(in / "overflow.pcd", overflow + binary.substr(data));
  OrganizedCloud holes = cloud;
  std::fill(holes.z.begin(), holes.z.end(), std::numeric_limits<float>::quiet_NaN());
  write_pcd((in / "no_readings.pcd").string(), holes, PcdEncoding::Binary);
  fs::create_directories(in / "folder.pcd");
  fs::create_directories(in / "empty_folder");
  write_text(in / "notes.txt", "not a frame\n");

  DepthFrame depth = depth_from_cloud(cloud);
  depth.camera = k;
  write_depth_png((in / "depth.png").string(), depth);
  const std::string png = test::read_bytes(in / "depth.png");
  write_text(in / "truncated.png", cut(png, 0.5));
  write_text(in / "empty.png", "");
  write_text(in / "huge.png", png_claiming(1u << 30, 1u << 30, png));
  write_text(in / "not_a_png.png", "\x89PNG\r\n\x1a\nthis is not a PNG at all");
  ASSERT_TRUE(cv::imwrite((in / "gray8.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(80))));
  ASSERT_TRUE(cv::imwrite((in / "colour.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3))));
  DepthFrame zero = depth;
  std::fill(zero.depth_m.begin(), zero.depth_m.end(), 0.0f);
  write_depth_png((in / "zero.png").string(), zero);
  write_text(in / "list_missing.json", R"({"frames": [{"depth": "gone.png", "camera": "small.yml"}]})");
  write_text(in / "list_truncated.json", R"({"frames": [{"depth": "depth.png", "cam)");
  write_text(in / "list_empty.json", R"({"frames": []})");
  write_text(in / "list_folder.json", R"({"frames": [{"depth": "folder.pcd", "camera": "small.yml"}]})");
}

void write_stereo_inputs(const fs::path& in) {
  cv::Mat left(48, 64, CV_8UC1), right;
  cv::RNG rng(7);
  rng.fill(left, cv::RNG::UNIFORM, 0, 255);
  right = left.clone();
  ASSERT_TRUE(cv::imwrite((in / "left.png").string(), left));
  ASSERT_TRUE(cv::imwrite((in / "right.png").string(), right));
  ASSERT_TRUE(cv::imwrite((in / "mask.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(255))));
  ASSERT_TRUE(cv::imwrite((in / "small_view.png").string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(9))));
  const std::string png = test::read_bytes(in / "left.png");
  write_text(in / "left_truncated.png", cut(png, 0.5));
  write_text(in / "left_huge.png", png_claiming(1u << 30, 1u << 30, png));
  write_text(in / "left_lying.png", png_claiming(640, 480, png));
}

void write_detection_inputs(const fs::path& in, const fs::path& dataset) {
  const std::string truth = test::read_bytes(dataset / "truth.json");
  write_text(in / "truth.json", truth);
  write_text(in / "truth_truncated.json", cut(truth, 0.5));
  write_text(in / "truth_empty.json", "");
  write_text(in / "truth_array.json", "[1, 2, 3]");
  const std::string plane = R"("ground_plane": [0, -1, 0, 1.2], )";
  const std::string person = R"({"center": [0.1, 0.2, 3.0], "height": 1.7, "box": [10, 5, 20, 40], "score": 1, )"
                             R"("method": "truth", "track_id": null, "id": 1, "visible": 1})";
  // Two frames, 0.1 s apart, of one person.
  const auto frames = [&](const std::string& head, const std::string& p) {
    return "{" + head + R"("frames": [{"frame": 0, "time_s": 0, "detections": [)" + p +
           R"(]}, {"frame": 1, "time_s": 0.1, "detections": [)" + p + "]}]}";
  };
  write_text(in / "dets.json", frames(plane, person));
  write_text(in / "dets_zero_normal.json", frames(R"("ground_plane": [0, 0, 0, 1.2], )", person));
  write_text(in / "dets_long_normal.json", frames(R"("ground_plane": [0, -2, 0, 1.2], )", person));
  write_text(in / "dets_huge_number.json", frames(plane, std::string(person).replace(12, 3, "1e999")));
  write_text(in / "dets_no_plane.json", frames("", person));
  fs::create_directories(in / "dets_folder.json");
}

void write_model_inputs(const fs::path& in) {
  const std::string model = test::read_bytes(fs::path(VKP_SOURCE_DIR) / "models" / "rdsf.json");
  write_text(in / "model_truncated.json", cut(model, 0.5));
  std::string wrong = model;
  wrong.replace(wrong.find("\"bins\": 25"), 10, "\"bins\": 2500000000");
  write_text(in / "model_huge_bins.json", wrong);
  fs::create_directories(in / "model_folder.json");
  const std::string slices = test::read_bytes(fs::path(VKP_SOURCE_DIR) / "models" / "slices.json");
  write_text(in / "slices_truncated.json", cut(slices, 0.5));
  std::string inverted = slices;
  inverted.replace(inverted.find("\"far_m\""), 7, "\"far_x\"");
  write_text(in / "slices_no_far.json", inverted);
}

// A two-frame corridor dataset (176x144 ToF, the smallest scenario) and broken copies of it.
void write_datasets(const fs::path& in) {
  const fs::path ds = in / "ds";
  sim::write_dataset(sim::make_scenario("corridor", 31, 2), ds.string(), {});
  const auto broken = [&](const std::string& name, const std::function<void(const fs::path&)>& harm) {
    fs::copy(ds, in / name, fs::copy_options::recursive);
    harm(in / name);
  };
  broken("ds_truncated_scenario", [](const fs::path& d) {
    write_text(d / "scenario.json", cut(test::read_bytes(d / "scenario.json"), 0.5));
  });
  broken("ds_no_camera", [](const fs::path& d) { fs::remove(d / "camera.yml"); });
  broken("ds_truncated_truth", [](const fs::path& d) {
    write_text(d / "truth.json", cut(test::read_bytes(d / "truth.json"), 0.5));
  });
  broken("ds_truncated_frame", [](const fs::path& d) {
    write_text(d / "000000_depth.png", cut(test::read_bytes(d / "000000_depth.png"), 0.5));
  });
  broken("ds_truncated_later_frame", [](const fs::path& d) {
    write_text(d / "000001_depth.png", cut(test::read_bytes(d / "000001_depth.png"), 0.5));
  });
  broken("ds_frame_is_folder", [](const fs::path& d) {
    fs::remove(d / "000000_depth.png");
    fs::create_directories(d / "000000_depth.png");
  });
}

const fs::path& inputs() {
  static const fs::path in = [] {
    const fs::path d = test::temp_dir("bad-input-files");
    write_cameras(d);
    write_depth_inputs(d);
    write_stereo_inputs(d);
    write_datasets(d);
    write_detection_inputs(d, d / "ds");
    write_model_inputs(d);
    return d;
  }();
  return in;
}

void expect_all_refused(const std::string& command, const std::vector<Case>& cases) {
  const fs::path& in = inputs();
  const fs::path scratch =
      test::temp_dir(std::string("bad-input-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ::testing::Test::RecordProperty("cases", static_cast<int>(cases.size()));
  // Two at a time, as the build runs: each case is mostly the dynamic loader's work.
  constexpr size_t kAtOnce = 2;
  for (size_t first = 0; first < cases.size(); first += kAtOnce) {
    std::vector<Started> running;
    for (size_t k = first; k < std::min(cases.size(), first + kAtOnce); ++k)
      running.push_back(start({command + " " + cases[k].args, cases[k].names, cases[k].after_reports}, in, scratch,
                              static_cast<int>(k)));
    for (const Started& s : running) expect_refused(s);
  }
}

// --- The cases, by subcommand -----------------------------------------------------------------

// Bad values for floating-point options: the first flag gets them all (not a number, infinite,
// overflowing, empty); the others, which one shared check holds to the same, NaN alone.
std::vector<Case> non_finite(const std::vector<std::string>& flags, const std::string& rest = "") {
  std::vector<Case> out;
  for (const char* v : {"nan", "-inf", "1e999", "''"}) out.push_back({rest + " " + flags.front() + " " + v, flags.front()});
  for (size_t k = 1; k < flags.size(); ++k) out.push_back({rest + " " + flags[k] + " nan", flags[k]});
  return out;
}

// Bad values for integer options: the first flag gets negative, fractional and overflowing; the
// others, negative.
std::vector<Case> bad_integer(const std::vector<std::string>& flags, const std::string& rest = "") {
  std::vector<Case> out;
  for (const char* v : {"-1", "1.5", "99999999999999999999"})
    out.push_back({rest + " " + flags.front() + " " + v, flags.front()});
  for (size_t k = 1; k < flags.size(); ++k) out.push_back({rest + " " + flags[k] + " -1", flags[k]});
  return out;
}

void append(std::vector<Case>& to, const std::vector<Case>& more) { to.insert(to.end(), more.begin(), more.end()); }

// The CPU backend wherever a case does not choose one: the cases run on any machine, quickly.
std::vector<Case> on_cpu(std::vector<Case> cases) {
  for (Case& c : cases)
    if (c.args.find("--backend ") == std::string::npos) c.args += " --backend cpu";
  return cases;
}

// Output options given a path that cannot be a file: under a regular file, a folder, a missing
// folder, a folder that does not take files.
std::vector<Case> unwritable(const std::string& flag, const std::string& name, const std::string& rest = "") {
  return {{rest + " " + flag + " {in}/notes.txt/" + name, "notes.txt"},
          {rest + " " + flag + " {in}/empty_folder", "empty_folder"},
          {rest + " " + flag + " {in}/no/such/folder/" + name, name},
          {rest + " " + flag + " /proc/vkpeople-" + name, "vkpeople-" + name}};
}

TEST(BadInputCli, Detect) {
  const std::string pcd = "--input {in}/cloud.pcd --camera {in}/small.yml", png = "--camera {in}/small.yml --input ";
  std::vector<Case> cases = {
      {"--input {in}/empty.pcd", "empty.pcd"},
      {"--input {in}/truncated.pcd", "truncated.pcd"},
      {"--input {in}/truncated_compressed.pcd", "truncated_compressed.pcd"},
      {"--input {in}/header_only.pcd", "header_only.pcd"},
      {"--input {in}/lying.pcd", "lying.pcd"},
      {"--input {in}/overflow.pcd", "overflow.pcd"},
      {"--input {in}/folder.pcd", "folder.pcd"},
      {"--input {in}/empty_folder", "empty_folder"},
      {"--input {in}/notes.txt", "notes.txt"},
      {"--input '{in}/nothing*.pcd'", "nothing*.pcd"},
      {"--input {in}/depth.png", "--camera"},
      {png + "{in}/truncated.png", "truncated.png"},
      {png + "{in}/empty.png", "empty.png"},
      {png + "{in}/huge.png", "huge.png"},
      {png + "{in}/not_a_png.png", "not_a_png.png"},
      {png + "{in}/gray8.png", "gray8.png"},
      {png + "{in}/colour.png", "colour.png"},
      {"--input {in}/depth.png --camera {in}/missing.yml", "missing.yml"},
      {"--input {in}/depth.png --camera {in}/cam_truncated.yml", "cam_truncated.yml"},
      {"--input {in}/depth.png --camera {in}/cam_empty.yml", "cam_empty.yml"},
      {"--input {in}/depth.png --camera {in}/cam_nan.yml", "cam_nan.yml"},
      {"--input {in}/depth.png --camera {in}/cam_inf.yml", "cam_inf.yml"},
      {"--input {in}/depth.png --camera {in}/cam_zero.yml", "cam_zero.yml"},
      {"--input {in}/depth.png --camera {in}/cam_negative.yml", "cam_negative.yml"},
      {"--input {in}/depth.png --camera {in}/cam_huge.yml", "cam_huge.yml"},
      {"--input {in}/depth.png --camera {in}/cam_other_size.yml", "depth.png"},
      {"--input {in}/depth.png --camera {in}/cam_folder.yml", "cam_folder.yml"},
      {"--input {in}/cloud.pcd --camera {in}/cam_other_size.yml", "cloud.pcd"},
      {"--input {in}/list_missing.json", "gone.png"},
      {"--input {in}/list_truncated.json", "list_truncated.json"},
      {"--input {in}/list_empty.json", "list_empty.json"},
      {"--input {in}/list_folder.json", "folder.pcd"},
      {"--input {in}/ds_truncated_scenario", "scenario.json"},
      {"--input {in}/ds_no_camera", "camera.yml"},
      {"--input {in}/ds_truncated_truth", "truth.json"},
      {"--input {in}/ds_truncated_frame", "000000_depth.png"},
      {"--input {in}/ds_truncated_later_frame", "000001_depth.png", true},
      {"--input {in}/ds_frame_is_folder", "000000_depth.png"},
      {pcd + " --model {in}/missing.json", "missing.json"},
      {pcd + " --model {in}/model_truncated.json", "model_truncated.json"},
      {pcd + " --model {in}/model_huge_bins.json", "model_huge_bins.json"},
      {pcd + " --model {in}/model_folder.json", "model_folder.json"},
      {pcd + " --model {in}/truth.json", "truth.json"},
      {pcd + " --method slices --model {in}/slices_truncated.json", "slices_truncated.json"},
      {pcd + " --method slices --model {in}/slices_no_far.json", "slices_no_far.json"},
      {pcd + " --method slices --model {in}/model_truncated.json", "model_truncated.json"},
      {pcd + " --method RDSF", "--method"},
      {pcd + " --backend gpu", "--backend"},
      {pcd + " --backend vulkan --device 99", "--device|Vulkan"},
      {pcd + " --threads 5000", "--threads"},
      {pcd + " --threads 99999999999999999999", "--threads"},
      {pcd + " --ground nan,0,0,1", "--ground"},
      {pcd + " --ground 0,0,0,1", "--ground"},
      {pcd + " --ground 1e-300,0,0,1", "--ground"},
      {pcd + " --ground 0,-1,0", "--ground"},
      {pcd + " --ground 0,-1,0,1,1", "--ground"},
      {pcd + " --ground 0,-1,0,", "--ground"},
      {pcd + " --ground ''", "--ground"},
      {pcd + " --grid-step 0", "--grid-step"},
      {pcd + " --grid-step 100", "--grid-step"},
      {pcd + " --max-occluded 1.5", "--max-occluded"},
      {pcd + " --decimate 0", "--decimate"},
      {pcd + " --decimate 1000", "--decimate"},
      {pcd + " --repeat 1000000000", "--repeat"},
      {pcd + " --draw {out}/picture.txt", "picture.txt"},
  };
  append(cases, non_finite({"--grid-step", "--max-occluded"}, pcd));
  append(cases, bad_integer({"--decimate", "--histogram-step", "--repeat", "--threads", "--device"}, pcd));
  append(cases, unwritable("--out", "d.json", pcd));
  append(cases, unwritable("--draw", "d.png", pcd));
  append(cases, unwritable("--windows", "w.csv", pcd));
  // A bad input with every output asked for: none of them is written.
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/d.json";
  for (Case& c : cases)
    if (c.args.find(" --draw ") == std::string::npos && c.args.find("--input {in}/ds") != std::string::npos)
      c.args += " --draw {out}/d.png --windows {out}/w.csv";
  expect_all_refused("detect", on_cpu(cases));
}

TEST(BadInputCli, Disparity) {
  const std::string pair = "--left {in}/left.png --right {in}/right.png", bm = pair + " --max-disparity 16";
  std::vector<Case> cases = {
      {"--left {in}/left_truncated.png --right {in}/right.png --max-disparity 16", "left_truncated.png"},
      {"--left {in}/left.png --right {in}/left_truncated.png --max-disparity 16", "left_truncated.png"},
      {"--left {in}/left_huge.png --right {in}/right.png --max-disparity 16", "left_huge.png"},
      {"--left {in}/left_lying.png --right {in}/right.png --max-disparity 16", "left_lying.png"},
      {"--left {in}/empty.png --right {in}/right.png --max-disparity 16", "empty.png"},
      {"--left {in}/empty_folder --right {in}/right.png --max-disparity 16", "empty_folder"},
      {"--left {in}/notes.txt --right {in}/right.png --max-disparity 16", "notes.txt"},
      {"--left {in}/left.png --right {in}/missing.png --max-disparity 16", "missing.png"},
      {"--left {in}/left.png --right {in}/small_view.png --max-disparity 16", "small_view.png"},
      {pair + " --max-disparity -16", "--max-disparity"},
      {pair + " --max-disparity 2000000000", "--max-disparity"},
      {pair + " --max-disparity 2000000000 --method sgm", "--max-disparity"},
      {bm + " --block 0", "--block"},
      {bm + " --block -11", "--block"},
      {bm + " --block 99", "--block"},
      {bm + " --block 2000000001", "--block"},
      {bm + " --method ''", "--method"},
      {bm + " --method SGM", "--method"},
      {bm + " --cost ''", "--cost"},
      {bm + " --foreground {in}/missing.png", "missing.png"},
      {bm + " --foreground {in}/left_truncated.png", "left_truncated.png"},
      {bm + " --foreground {in}/empty_folder", "empty_folder"},
      {bm + " --foreground {in}/empty.png", "empty.png"},
      {bm + " --background {in}/left.png", "--background"},
      {bm + " --background {in}/left.png,", "--background"},
      {bm + " --background ,{in}/right.png", "--background"},
      {bm + " --background {in}/left.png,{in}/right.png,{in}/right.png", "--background"},
      {bm + " --background {in}/left.png,{in}/missing.png", "missing.png"},
      {bm + " --background {in}/left_truncated.png,{in}/right.png", "left_truncated.png"},
      {bm + " --background {in}/small_view.png,{in}/small_view.png", "--background"},
      {bm + " --foreground {in}/mask.png --background {in}/left.png,{in}/right.png", "--foreground"},
      {bm + " --backend gpu", "--backend"},
      {bm + " --backend vulkan --device 99", "--device|Vulkan"},
      {bm + " --out {out}/d", "d"},
  };
  append(cases, bad_integer({"--max-disparity", "--block", "--repeat", "--threads"}, bm));
  append(cases, unwritable("--out", "d.png", bm));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/d.png";
  // `--out {out}/d` names just "d": the output path itself must be named.
  for (Case& c : cases)
    if (c.names == "d") c.names = "{out}/d";
  expect_all_refused("disparity", on_cpu(cases));
}

TEST(BadInputCli, Eval) {
  const std::string both = "--truth {in}/truth.json --pred {in}/truth.json";
  std::vector<Case> cases = {
      {"--truth {in}/truth_truncated.json --pred {in}/truth.json", "truth_truncated.json"},
      {"--truth {in}/truth_empty.json --pred {in}/truth.json", "truth_empty.json"},
      {"--truth {in}/truth_array.json --pred {in}/truth.json", "truth_array.json"},
      {"--truth {in}/dets_folder.json --pred {in}/truth.json", "dets_folder.json"},
      {"--truth {in}/truth.json --pred {in}/truth_truncated.json", "truth_truncated.json"},
      {"--truth {in}/truth.json --pred {in}/dets_folder.json", "dets_folder.json"},
      {"--truth {in}/truth.json --pred {in}/dets_huge_number.json", "dets_huge_number.json"},
      {"--truth {in}/dets_long_normal.json --pred {in}/dets.json", "dets_long_normal.json"},
      {"--truth {in}/dets_zero_normal.json --pred {in}/dets.json", "dets_zero_normal.json"},
      {"--truth {in}/dets_huge_number.json --pred {in}/dets.json", "dets_huge_number.json"},
      {"--truth {in}/truth.json --pred {in}/ds", "ds"},
      {both + " --min-visible -0.1", "--min-visible"},
      {both + " --match-distance -1e-9", "--match-distance"},
      {both + " --plot {out}/curve.PNG.txt", "--plot"},
      {"--truth {in}/truth_truncated.json --pred {in}/truth.json --plot {out}/curve.png", "truth_truncated.json"},
  };
  append(cases, non_finite({"--min-visible", "--match-distance"}, both));
  append(cases, unwritable("--plot", "curve.png", both));
  expect_all_refused("eval", cases);
}

// ground reads its frame through the loader that detect's cases cover file by file: here, one of
// each kind, and what only ground refuses (a frame without readings).
TEST(BadInputCli, Ground) {
  const std::string png = "--camera {in}/small.yml --input ";
  const std::vector<Case> cases = {
      {"--input {in}/empty.pcd", "empty.pcd"},
      {"--input {in}/truncated.pcd", "truncated.pcd"},
      {"--input {in}/lying.pcd", "lying.pcd"},
      {"--input {in}/no_readings.pcd --camera {in}/small.yml", "no_readings.pcd"},
      {"--input {in}/folder.pcd", "folder.pcd"},
      {"--input {in}/ds", "ds"},
      {"--input {in}/depth.png", "--camera"},
      {png + "{in}/zero.png", "zero.png"},
      {png + "{in}/huge.png", "huge.png"},
      {png + "{in}/gray8.png", "gray8.png"},
      {"--input {in}/depth.png --camera {in}/cam_nan.yml", "cam_nan.yml"},
      {"--input {in}/depth.png --camera {in}/cam_huge.yml", "cam_huge.yml"},
      {"--input {in}/depth.png --camera {in}/cam_other_size.yml", "depth.png"},
      {"--input {in}/depth.png --camera {in}/cam_folder.yml", "cam_folder.yml"},
  };
  expect_all_refused("ground", cases);
}

TEST(BadInputCli, Histogram) {
  const std::string gen = "--generate 64x48";
  std::vector<Case> cases = {
      {"", "--input"},
      {"--input {in}/truncated.pcd", "truncated.pcd"},
      {"--input {in}/lying.pcd", "lying.pcd"},
      {"--input {in}/folder.pcd", "folder.pcd"},
      {"--input {in}/depth.png --camera {in}/cam_nan.yml", "cam_nan.yml"},
      {"--generate ''", "--generate"},
      {"--generate 64", "--generate"},
      {"--generate 9000x10", "--generate"},
      {"--generate 8192x8192 --bins 64", "--generate"},
      {"--generate 64x48:-1", "--generate"},
      {"--generate 64x48:99999999999999999999", "--generate"},
      {"--generate -64x48", "--generate"},
      {gen + " --bins -1", "--bins"},
      {gen + " --bins 65", "--bins"},
      {gen + " --bin-width 0", "--bin-width"},
      {gen + " --bin-width -0.1", "--bin-width"},
      {gen + " --bin-width 1e-40", "--bin-width"},
      {gen + " --min-depth 1e38 --bin-width 1e37", "--min-depth"},
      {gen + " --backend gpu", "--backend"},
  };
  append(cases, non_finite({"--min-depth", "--bin-width"}, gen));
  append(cases, bad_integer({"--bins", "--repeat", "--threads"}, gen));
  expect_all_refused("histogram", on_cpu(cases));
}

TEST(BadInputCli, Info) {
  std::vector<Case> cases = {{"--device 99", "--device"}, {"--json --device 99", "--device"}};
  append(cases, bad_integer({"--device"}));
  expect_all_refused("info", cases);
}

TEST(BadInputCli, Perturb) {
  const std::string truth = "--truth {in}/truth.json";
  std::vector<Case> cases = {
      {"--truth {in}/truth_truncated.json", "truth_truncated.json"},
      {"--truth {in}/truth_empty.json", "truth_empty.json"},
      {"--truth {in}/dets_folder.json", "dets_folder.json"},
      {"--truth {in}/missing.json", "missing.json"},
      {"--truth {in}/dets_no_plane.json", "dets_no_plane.json"},
      {"--truth {in}/dets_zero_normal.json", "dets_zero_normal.json"},
      {truth + " --drop -0.1", "--drop"},
      {truth + " --drop 1.5", "--drop"},
      {truth + " --false-per-frame -1", "--false-per-frame"},
      {truth + " --false-per-frame 1e9", "--false-per-frame"},
      {truth + " --jitter -1", "--jitter"},
      {truth + " --seed -1", "--seed"},
      {truth + " --seed 1.5", "--seed"},
      {truth + " --seed 99999999999999999999", "--seed"},
  };
  append(cases, non_finite({"--drop", "--false-per-frame", "--jitter"}, truth));
  append(cases, unwritable("--out", "p.json", truth));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/p.json";
  expect_all_refused("perturb", cases);
}

// The tracker's options, as `track` and `run` take them.
std::vector<Case> tracking_cases(const std::string& rest) {
  std::vector<Case> cases = {
      {rest + " --tracker ''", "--tracker"},
      {rest + " --tracker KALMAN", "--tracker"},
      {rest + " --fps 0", "--fps"},
      {rest + " --fps -10", "--fps"},
      {rest + " --appearance-weight -1", "--appearance-weight"},
      {rest + " --birth-hits 0", "--birth-hits"},
      {rest + " --birth-window -1", "--birth-window"},
      {rest + " --max-unseen -1", "--max-unseen"},
      {rest + " --max-occluded -1", "--max-occluded"},
      {rest + " --coast -1", "--coast"},
      {rest + " --accel-sigma 0", "--accel-sigma"},
      {rest + " --noise-base 0", "--noise-base"},
      {rest + " --noise-range2 -1", "--noise-range2"},
      {rest + " --gate 0", "--gate"},
      {rest + " --high-score 0.2 --low-score 0.5", "--low-score"},
  };
  append(cases, non_finite({"--fps", "--appearance-weight", "--high-score", "--low-score", "--birth-window",
                            "--max-unseen", "--max-occluded", "--coast", "--accel-sigma", "--noise-base",
                            "--noise-range2", "--gate"},
                           rest));
  append(cases, bad_integer({"--birth-hits"}, rest));
  return cases;
}

TEST(BadInputCli, Track) {
  const std::string dets = "--detections {in}/dets.json";
  std::vector<Case> cases = {
      {"--detections {in}/truth_truncated.json", "truth_truncated.json"},
      {"--detections {in}/truth_empty.json", "truth_empty.json"},
      {"--detections {in}/truth_array.json", "truth_array.json"},
      {"--detections {in}/dets_folder.json", "dets_folder.json"},
      {"--detections {in}/missing.json", "missing.json"},
      {"--detections {in}/dets_zero_normal.json", "dets_zero_normal.json"},
      {"--detections {in}/dets_huge_number.json", "dets_huge_number.json"},
      {"--detections {in}/dets_long_normal.json", "dets_long_normal.json"},
      {"--detections {in}/dets_no_plane.json", "dets_no_plane.json"},
  };
  append(cases, tracking_cases(dets));
  append(cases, unwritable("--out", "t.json", dets));
  append(cases, unwritable("--mot", "t.csv", dets));
  for (Case& c : cases) {
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/t.json";
    if (c.args.find(" --mot ") == std::string::npos) c.args += " --mot {out}/t.csv";
  }
  expect_all_refused("track", cases);
}

TEST(BadInputCli, Run) {
  const std::string ds = "--input {in}/ds";
  std::vector<Case> cases = {
      {"--input {in}/ds_truncated_scenario", "scenario.json"},
      {"--input {in}/ds_no_camera", "camera.yml"},
      {"--input {in}/ds_truncated_truth", "truth.json"},
      {"--input {in}/ds_truncated_frame", "000000_depth.png"},
      {"--input {in}/ds_truncated_later_frame", "000001_depth.png"},
      {"--input {in}/ds_frame_is_folder", "000000_depth.png"},
      {"--input {in}/truncated.pcd", "truncated.pcd"},
      {"--input {in}/empty_folder", "empty_folder"},
      {"--input {in}/depth.png", "--camera"},
      {"--input {in}/depth.png --camera {in}/cam_nan.yml", "cam_nan.yml"},
      {"--input {in}/ds --input {in}/truncated.pcd", "truncated.pcd"},
      {ds + " --camera {in}/missing.yml", "missing.yml"},
      {ds + " --method ''", "--method"},
      {ds + " --method rdsf,", "--method"},
      {ds + " --method hog", "hog"},
      {ds + " --model {in}/model_truncated.json", "model_truncated.json"},
      {ds + " --model {in}/model_folder.json", "model_folder.json"},
      {ds + " --in-flight 0", "--in-flight"},
      {ds + " --resources-every 99999999999999999999", "--resources-every"},
      {ds + " --in-flight 65", "--in-flight"},
      {ds + " --weak -0.1", "--weak"},
      {ds + " --weak 1", "--weak"},
      {ds + " --backend gpu", "--backend"},
      {ds + " --backend vulkan --device 99", "--device|Vulkan"},
      {ds + " --draw-dir {in}/notes.txt", "notes.txt"},
      {ds + " --draw-dir {in}/notes.txt/pics", "notes.txt"},
  };
  append(cases, non_finite({"--weak"}, ds));
  append(cases, bad_integer({"--in-flight", "--resources-every", "--threads"}, ds));
  // The tracker's options are track's, case by case; here, that run hands them over.
  append(cases, {{ds + " --fps nan", "--fps"}, {ds + " --gate 0", "--gate"}, {ds + " --tracker ''", "--tracker"}});
  append(cases, unwritable("--out", "t.json", ds));
  append(cases, unwritable("--mot", "t.csv", ds));
  for (Case& c : cases) {
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/t.json";
    if (c.args.find(" --mot ") == std::string::npos) c.args += " --mot {out}/t.csv";
    if (c.args.find(" --draw-dir ") == std::string::npos && c.args.find("--input {in}/ds --input") == std::string::npos)
      c.args += " --draw-dir {out}/pics";
  }
  expect_all_refused("run", on_cpu(cases));
}

TEST(BadInputCli, Simulate) {
  const std::string one = "--scenario corridor --frames 1";
  std::vector<Case> cases = {
      {"--scenario nowhere --frames 1", "--scenario"},
      {"--scenario '' --frames 1", "--scenario"},
      {"--frames 1", "--scenario"},
      {one, "--out"},
      {"--scenario corridor --frames 0", "--frames"},
      {"--scenario corridor --frames -5", "--frames"},
      {"--scenario corridor --frames 2000000000", "--frames"},
      {one + " --seed 1.5", "--seed"},
      {one + " --seed 99999999999999999999", "--seed"},
      {one + " --seed x", "--seed"},
      {one + " --out {in}/notes.txt", "notes.txt"},
      {one + " --out {in}/notes.txt/ds", "notes.txt"},
      {one + " --out {in}/no/such/folder/ds", "ds"},
      {one + " --out {in}", "--out"},
      {one + " --out /proc/vkpeople-ds", "vkpeople-ds"},
      {one + " --preview {out}/p.jpg", "--preview"},
      {one + " --preview {in}/notes.txt/p.png", "notes.txt"},
      {one + " --preview {in}/empty_folder", "empty_folder"},
      {one + " --preview {in}/no/such/folder/p.png", "p.png"},
      // The preview is checked with the dataset's folder, before either is written.
      {one + " --preview {out}/p.png --out {in}/notes.txt/ds", "notes.txt"},
      {one + " --out {out}/ds --preview {in}/notes.txt/p.png", "notes.txt"},
  };
  append(cases, bad_integer({"--frames"}, "--scenario corridor"));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos && c.names != "--out") c.args += " --out {out}/ds";
  expect_all_refused("simulate", cases);
}

TEST(BadInputCli, TrainRdsf) {
  const std::string data = "--data {in}/ds --rounds 2 --mining-rounds 0";
  std::vector<Case> cases = {
      {"--data {in}/missing", "missing"},
      {"--data {in}/notes.txt", "notes.txt"},
      {"--data {in}/empty_folder", "empty_folder"},
      {"--data {in}/ds_truncated_scenario", "scenario.json"},
      {"--data {in}/ds_truncated_truth", "truth.json"},
      {"--data {in}/ds_no_camera", "camera.yml"},
      {data + " --held-out {in}/missing", "missing"},
      {data + " --held-out {in}/ds_truncated_truth", "truth.json"},
      {data + " --rounds 0", "--rounds"},
      {data + " --rounds 2000000000", "--rounds"},
      {data + " --mining-rounds 1000000", "--mining-rounds"},
      {data + " --mined-per-frame 0", "--mined-per-frame"},
      {data + " --frame-step 0", "--frame-step"},
      {data + " --calibration-every 0", "--calibration-every"},
      {data + " --calibration-every 1", "--calibration-every"},
      {data + " --cascade-keep 0", "--cascade-keep"},
      {data + " --cascade-keep 1.5", "--cascade-keep"},
      {data + " --cascade-loss 0.7", "--cascade-loss"},
      {data + " --stage-loss -0.1", "--stage-loss"},
      {data + " --relative-bins 25", "--relative-bins"},
      {data + " --histogram-step 9", "--histogram-step"},
      {data + " --shrinkage 0", "--shrinkage"},
      {data + " --backend gpu", "--backend"},
      {data + " --seed -1", "--seed"},
      {data + " --seed 99999999999999999999", "--seed"},
  };
  append(cases,
         non_finite({"--cascade-keep", "--cascade-margin", "--cascade-loss", "--stage-loss", "--shrinkage"}, data));
  append(cases, bad_integer({"--rounds", "--mining-rounds", "--mined-per-frame", "--frame-step", "--calibration-every",
                             "--relative-bins", "--histogram-step"},
                            data));
  append(cases, unwritable("--out", "m.json", data));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/m.json";
  expect_all_refused("train rdsf", cases);
}

TEST(BadInputCli, TrainPlanview) {
  const std::string data = "--data {in}/ds";
  std::vector<Case> cases = {
      {"--data {in}/missing", "missing"},
      {"--data {in}/notes.txt", "notes.txt"},
      {"--data {in}/ds_truncated_truth", "truth.json"},
      {"--data {in}/ds_no_camera", "camera.yml"},
      {data + " --held-out {in}/missing", "missing"},
      {data + " --folds 1", "--folds"},
      {data + " --folds 21", "--folds"},
      {data + " --frame-step 0", "--frame-step"},
      {data + " --backend gpu", "--backend"},
      {data + " --seed -1", "--seed"},
  };
  append(cases, bad_integer({"--folds", "--frame-step"}, data));
  append(cases, unwritable("--out", "m.json", data));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/m.json";
  expect_all_refused("train planview", cases);
}

TEST(BadInputCli, TrainSlices) {
  const std::string data = "--data {in}/ds";
  std::vector<Case> cases = {
      {"--data {in}/missing", "missing"},
      {"--data {in}/notes.txt", "notes.txt"},
      {"--data {in}/ds_truncated_truth", "truth.json"},
      {"--data {in}/ds_no_camera", "camera.yml"},
      {data + " --held-out {in}/missing", "missing"},
      {data + " --held-out {in}/ds_truncated_truth", "truth.json"},
      {data + " --frame-step 0", "--frame-step"},
      {data + " --backend gpu", "--backend"},
  };
  append(cases, bad_integer({"--frame-step"}, data));
  append(cases, unwritable("--out", "m.json", data));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/m.json";
  expect_all_refused("train slices", cases);
}

TEST(BadInputCli, TrainTemplate) {
  // ds is a ToF corridor: a dataset, but no stereo rig and no person-free views.
  const std::string data = "--data {in}/ds --calibration {in}/ds";
  std::vector<Case> cases = {
      {"--data {in}/ds", "--calibration"},
      {"--data {in}/missing --calibration {in}/ds", "missing"},
      {"--data {in}/notes.txt --calibration {in}/ds", "notes.txt"},
      {"--data {in}/ds_truncated_truth --calibration {in}/ds", "truth.json"},
      {data, "stereo"},
      {data + " --frame-step 0", "--frame-step"},
      {data + " --decimation 5", "--decimation"},
      {data + " --backend gpu", "--backend"},
  };
  append(cases, bad_integer({"--frame-step", "--decimation"}, data));
  append(cases, unwritable("--out", "m.json", data));
  for (Case& c : cases)
    if (c.args.find(" --out ") == std::string::npos) c.args += " --out {out}/m.json";
  expect_all_refused("train template", cases);
}

TEST(BadInputCli, TheCommandItself) {
  expect_all_refused("", {{"frobnicate", "frobnicate"},
                          {"train", "rdsf"},
                          {"train nosuchmethod --data {in}/ds --out {out}/m.json", "nosuchmethod"},
                          {"detect --input {in}/cloud.pcd --frobnicate", "--frobnicate"},
                          {"detect --input", "--input"}});
}

}  // namespace
}  // namespace vkp
