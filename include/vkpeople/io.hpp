// Readers and writers of the formats of DESIGN.md (docs/formats.md): camera files, organized PCD
// clouds, 16-bit depth PNGs, stereo views, disparity PNGs, detections files, and the datasets
// `vkpeople simulate` writes. Every reader throws Error (ErrorCode::Io for a missing, unreadable
// or malformed file) naming the file and, where there is one, the key at fault; every writer
// writes a temporary file beside the target and renames it, so no half-written file is left.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp {

// --- Camera files ---
// Camera files (OpenCV FileStorage YAML or JSON): fx fy cx cy width height, or camera_matrix.
// Accepts top-level fx fy cx cy width height, or OpenCV's camera_matrix (3x3) with
// image_width/image_height (or width/height). Throws Error naming the file and the key.
Intrinsics read_camera_file(const std::string& path);

// Writes fx fy cx cy width height (YAML or JSON by extension), atomically.
void write_camera_file(const std::string& path, const Intrinsics& k);

// The whole sensor head: the intrinsics above plus optional sections
//   distortion: [k1, k2, p1, p2, k3]            (or OpenCV's distortion_coefficients matrix)
//   stereo: { baseline: metres }                (a rectified pair; left = the top-level camera)
//   thermal: { fx, fy, cx, cy, width, height, rotation: [9, row-major], translation: [3] }
//            (p_thermal = rotation * p_depth + translation)
//   camera_to_world: { rotation: [9], translation: [3] }
// Throws Error naming the file and the section/key at fault.
CameraSetup read_camera_setup(const std::string& path);
void write_camera_setup(const std::string& path, const CameraSetup& setup);

// --- Point clouds (PCD) ---
// Reads organized PCD files (v0.7: ascii, binary, binary_compressed) into a cloud.
// Fields x y z (type F, size 4) are required; rgb (F or U, size 4) or rgba (U, size 4) is
// optional; any other field is skipped. Throws Error naming the file on anything truncated,
// malformed or inconsistent (e.g. POINTS != WIDTH*HEIGHT, an unorganized cloud).
OrganizedCloud read_pcd(const std::string& path);
// The same from the file's bytes in memory; errors name `name_for_errors`.
OrganizedCloud parse_pcd(std::string_view bytes, const std::string& name_for_errors);

// The cloud's z as a depth frame (NaN where any coordinate is NaN or infinite, or z <= 0),
// colour copied; no camera.
DepthFrame depth_from_cloud(const OrganizedCloud& cloud);

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

// Writes FIELDS x y z [rgba] in the given encoding, atomically (temp file then rename).
void write_pcd(const std::string& path, const OrganizedCloud& cloud, PcdEncoding encoding);

// --- Depth PNGs ---
// 16-bit depth PNGs in millimetres (0 = no reading), the sensors' native format.
// Reads a single-channel 16-bit PNG; its size must match the camera's width and height.
DepthFrame read_depth_png(const std::string& path, const Intrinsics& camera);

// Writes depth (metres) as millimetres rounded, 0 for no reading or beyond 65.535 m; atomically.
void write_depth_png(const std::string& path, const DepthFrame& frame);

// --- Any depth input ---
// A depth frame with its camera from one file. .pcd: read; the camera from camera_path if given,
// else recovered from the points (said through the log callback, at Info). .png: needs
// camera_path. Anything else: Error naming the file.
DepthFrame load_depth_frame(const std::string& path, const std::optional<std::string>& camera_path);

struct SimDataset;

// A list of depth frames named by one path: a single .pcd or depth .png, a folder of them, a
// shell pattern (frames/*.png), a dataset folder made by `vkpeople simulate` (its depth frames
// with its camera file, and per frame the time and camera pose of its truth), or a frame list: a
// .json file whose "frames" array names each frame's "depth" and "camera" files (paths relative
// to the list), its "name" and its "time_s" (docs/formats.md; the truth files of recorded frames
// have this shape).
class FrameSource {
 public:
  // Throws Error naming `input` when it matches nothing loadable. camera_path, when given,
  // applies to every frame (a frame list's own camera files win).
  FrameSource(const std::string& input, const std::optional<std::string>& camera_path);

  size_t size() const { return paths_.size(); }
  const std::string& path(size_t i) const { return paths_.at(i); }
  // What to call frame i in outputs: the frame list's name, else the file name.
  std::string name(size_t i) const;
  // Frame i with its camera; Error naming the file on bad input.
  DepthFrame load(size_t i) const;
  // Frame i with the whole camera setup of its camera file (stereo, thermal, camera_to_world),
  // where it has one; timestamp_s from time_s(i) (0 without one), and the frame's own
  // camera_to_world(i) in place of the camera file's where the input gives one; a dataset's
  // colour image (rendered from the depth camera) as the depth frame's registered rgb.
  SensorFrame load_frame(size_t i) const;
  // Frame i's time in seconds where the input says it: a dataset's truth time_s (frame / fps for
  // a dataset whose truth has none), a frame list's "time_s"; nullopt for plain files, folders
  // and patterns.
  std::optional<double> time_s(size_t i) const;
  // Where the camera was at frame i (p_world = R p_camera + t) where the input gives a pose per
  // frame: a dataset whose camera moves (its truth's per-frame camera_to_world); nullopt otherwise
  // (a fixed camera's pose is its camera file's camera_to_world).
  std::optional<Pose> camera_to_world(size_t i) const;
  // Frame number to report: the dataset's own index, else the position in the list.
  int frame_number(size_t i) const { return numbers_.empty() ? static_cast<int>(i) : numbers_.at(i); }

 private:
  std::optional<std::string> camera_of(size_t i) const;
  void read_frame_list(const std::string& list);
  void read_dataset_frames(const SimDataset& d);

  std::vector<std::string> paths_;
  std::vector<std::string> colours_;  // datasets only: each frame's registered colour image, or ""
  std::vector<int> numbers_;
  std::vector<std::string> names_;    // frame lists only
  std::vector<std::string> cameras_;  // frame lists only: each frame's camera file
  std::vector<std::optional<double>> times_;  // per frame, or empty when the input has no times
  std::vector<std::optional<Pose>> poses_;    // per frame, or empty when the camera does not move
  std::optional<std::string> camera_;
};

// --- Detections files (include/vkpeople/detections.hpp) ---
// Throws Error naming the file and the offending key (with its frame index) on anything that
// does not fit the format.
DetectionsFile read_detections(const std::string& path);
DetectionsFile parse_detections(const std::string& json_text, const std::string& name_for_errors);
// Writes atomically (never a partial file).
void write_detections(const std::string& path, const DetectionsFile& file);
std::string detections_to_json(const DetectionsFile& file, int indent = -1);

// --- Datasets written by `vkpeople simulate`: camera setup, truth, each frame's files by kind ---
struct SimFrameFiles {
  int index = 0;
  std::map<std::string, std::string> files;  // kind ("depth", "color", "left", ...) -> full path

  // The path of one kind; throws Error naming the frame and kind when the dataset has none.
  const std::string& path(const std::string& kind) const;
  bool has(const std::string& kind) const { return files.count(kind) != 0; }
};

struct SimDataset {
  std::string dir;
  std::string scenario;
  unsigned long long seed = 0;
  double fps = 0;
  std::vector<std::string> sensors;
  CameraSetup camera;
  DetectionsFile truth;
  std::vector<SimFrameFiles> frames;
  // Person-free views (stereo scenarios): kind ("background_left", "background_right") -> path.
  std::map<std::string, std::string> background;
};

// Throws Error naming the folder, or the file that is missing or malformed. A folder of several
// cameras (office_two_cameras: DIR/cam0, DIR/cam1, ...) is refused with a message naming them:
// each camera's folder is a dataset of its own.
SimDataset open_dataset(const std::string& dir);

// The dataset's person-free views (background_left, background_right), as read_stereo_pair reads
// them. Throws Error naming the folder when the dataset has none (a scenario without stereo).
StereoPair read_background_views(const SimDataset& d);

// The simulator's thermal frames are kelvin x 100 (ThermalImage::kelvin_per_unit).
inline constexpr double kSimulatorKelvinPerUnit = 0.01;

// Frame i of a stereo dataset as a SensorFrame: its left and right views, its thermal image where
// the dataset has one (kelvin x 100), the dataset's camera setup, the left view's path as source.
// Throws Error naming the file that is missing or unreadable.
SensorFrame read_dataset_stereo_frame(const SimDataset& d, size_t i);

// Whether dir looks like a simulate dataset (has scenario.json): `detect` can tell it from a
// folder of images.
bool is_dataset_dir(const std::string& dir);

// --- Stereo views and disparity maps ---
// Reads PNG/PPM/PGM (anything OpenCV decodes) as 8-bit grey; colour is converted by OpenCV's
// luminance weights, 16-bit images are rejected. Throws Error "path: ..." (missing, unreadable,
// empty, wrong depth).
GrayImage read_gray_image(const std::string& path);

// Both views, checked to have the same size.
StereoPair read_stereo_pair(const std::string& left_path, const std::string& right_path);

// Writes the map as a single-channel 16-bit PNG, atomically (never a partial file).
void write_disparity_png(const std::string& path, const DisparityMap& map);

// Reads a 16-bit disparity PNG as write_disparity_png writes it.
DisparityMap read_disparity_png(const std::string& path);

// --- Thermal and colour images ---
// An 8- or 16-bit grey image (PNG, JPEG, ...; a grey image stored in three equal colour channels
// is read as one; one whose channels differ is refused) as raw values with their kelvin scale
// (ThermalImage::kelvin_per_unit: 0.01 for the simulator's kelvin x 100 PNGs, 0 for a camera
// that gives intensity only, such as LLVIP's infrared frames).
ThermalImage read_thermal_image(const std::string& path, double kelvin_per_unit = 0);
// Any image OpenCV decodes, as RGB.
ColorImage read_color_image(const std::string& path);

}  // namespace vkp
