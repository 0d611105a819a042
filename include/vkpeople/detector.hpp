// One interface for every people detector. A detector is made by its registered name, owns its
// model and its floor tracker, says which sensors it needs, and turns one SensorFrame into the
// people in it.
//
//   auto detector = vkp::PeopleDetector::create("rdsf");          // the shipped model, best backend
//   vkp::Detections d = detector->detect(vkp::SensorFrame::from_depth(vkp::load_depth_frame(path, {})));
//   for (const vkp::Detection& p : d.people) ...                  // p.center: metres, camera frame
#pragma once
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/backend.hpp>
#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

// Where the shipped models are: set by the CMake package (find_package(vkpeople)) to the
// installed models, and in the source tree to its models/ folder.
#ifndef VKPEOPLE_MODELS_DIR
#define VKPEOPLE_MODELS_DIR ""
#endif

namespace vkp {

// Seed 001's Relational Depth Similarity Features detector ("rdsf"; depth frames).
struct RdsfParams {
  double grid_step_m = 0.1;  // floor grid of the 3D raster scan, metres; 0.02..0.5
  bool occlusion = true;     // occlusion-weighted scoring (seed 001 eq. 11); false: the plain sum (eq. 6)
  // Histograms and windows at 1/decimation of the frame's resolution (every decimation-th pixel
  // in each direction, the intrinsics scaled with it); 1..4. Boxes are reported in the frame's
  // pixels. 1 (default): full resolution; docs/methods/rdsf.md measures 2.
  int decimation = 1;
  // The integral histogram's lattice pitch in pixels, 1..8: every window cell edge is rounded to
  // the nearest multiple of it, and the histogram to write and read shrinks by its square. The
  // pixels all count, unlike decimation. 0 (default): the step the model was trained at
  // (its histogram_step). docs/methods/rdsf.md measures 1 to 4.
  int histogram_step = 0;
  // Drop a detection when more than this fraction of its classified part's readings lie in front
  // of it (hidden behind something nearer), 0..1; 1 (default) keeps every detection.
  // docs/methods/rdsf.md measures what it removes.
  double max_occluded = 1.0;
};

// Seed 000's gradient-template and asc detector ("template"; stereo frames).
enum class TemplateClassifier { Both, TemplateOnly, AscOnly };
struct TemplateParams {
  // The person-free views the background model learns before the first frame (required): what
  // subtraction stereo subtracts. A dataset written by `simulate` has them (SimDataset::background).
  std::optional<StereoPair> background;
  // The full multi-scale scan of the image instead of one window per foreground pixel (seed
  // 000's comparison; slower, for measuring what the foreground scan gives).
  bool full_scan = false;
  // Both: the seed's cascade (template, then asc inside the band); or one of them alone.
  TemplateClassifier classifier = TemplateClassifier::Both;
  int max_disparity = 32;  // block matching's disparity candidates, pixels; 4..256
};

// Seed 002's stereo detectors ("stereo-segments": stereo frames; "stereo-thermal": stereo frames
// with a thermal image and the camera setup's thermal section).
struct StereoSegmentsParams {
  // The head-shoulder verification (eqs. 31-43); false: every segment is reported (seed 002's
  // segmentation alone, for measuring what the verification gives).
  bool verify = true;
};

struct DetectorParams {
  // Where the kernels run; default (null): create_backend(BackendKind::Auto). Share one backend
  // between detectors that run on the same device.
  std::shared_ptr<Backend> backend;
  // The model file; default (empty): models_dir / "<name>.json", the model the project trained.
  std::filesystem::path model_path;
  std::filesystem::path models_dir = VKPEOPLE_MODELS_DIR;
  // A fixed floor plane; default: found in each frame by RANSAC and kept while it still holds,
  // started from the camera setup's camera_to_world where the frame has one, and kept across
  // frames that show no floor.
  std::optional<FloorPlane> floor;
  // Detections::windows gets every scanned window with its score (for looking at what the
  // classifier saw; costs a copy per window). Default off.
  bool keep_windows = false;
  // Report people scored above this instead of above the detector's own threshold
  // (PeopleDetector::detection_threshold()): a tracker keeps its tracks alive with the weak
  // ones (and starts none from them). Default: the detector's threshold.
  std::optional<double> min_score;
  RdsfParams rdsf;
  TemplateParams template_asc;
  StereoSegmentsParams stereo_segments;
};

// One scanned window, where the detector reports them (DetectorParams::keep_windows).
struct ScoredWindow {
  Eigen::Vector3d floor_point = Eigen::Vector3d::Zero();  // where it stands, camera frame, metres
  Eigen::Vector3d vote = Eigen::Vector3d::Zero();         // where it voted (its floor point if it did not)
  ImageBox box;                                           // the whole window's image box, pixels
  double score = 0;                                       // the classifier's sum
  int evaluated = 0;                                      // weak classifiers evaluated before the cascade stopped
  bool rejected = false;                                  // stopped by the cascade
};

struct Detections {
  std::vector<Detection> people;
  FloorPlane floor;                       // the floor the people stand on in this frame
  // Where `floor` came from. Missing: the frame showed no floor and nothing earlier gave one, so
  // nothing was detected (a warning says so through the log callback; the stream goes on).
  FloorOrigin floor_origin = FloorOrigin::Estimated;
  size_t windows_scanned = 0;             // candidate windows the detector scored
  std::vector<ScoredWindow> windows;      // DetectorParams::keep_windows only
  // Stereo detectors with DetectorParams::keep_windows: the left view's foreground (nonzero),
  // where subtraction stereo matched.
  std::optional<GrayImage> foreground;
  std::vector<KernelTime> kernel_times;   // device time of each kernel of this frame
};

// A frame handed to PeopleDetector::submit, whose device work may still be running. Move-only.
// It must be waited on (or dropped) before its detector is destroyed.
class PendingDetections {
 public:
  // What a detector splits one frame's work into: fetch() collects the device's results
  // (waiting for the device), finish() does the host work that follows them.
  class Job {
   public:
    virtual ~Job() = default;
    // Once; a failure is kept and thrown again by every later call.
    void fetch() {
      if (fetched_) {
        if (failure_) std::rethrow_exception(failure_);
        return;
      }
      fetched_ = true;
      try {
        run_fetch();
      } catch (...) {
        failure_ = std::current_exception();
        throw;
      }
    }
    virtual Detections finish() = 0;

   protected:
    virtual void run_fetch() {}

   private:
    bool fetched_ = false;
    std::exception_ptr failure_;
  };

  explicit PendingDetections(std::shared_ptr<Job> job) : job_(std::move(job)) {}
  PendingDetections(PendingDetections&&) noexcept = default;
  PendingDetections& operator=(PendingDetections&&) noexcept = default;

  // The people in the frame, the same as PeopleDetector::detect would give. Once: a second call
  // is an Error.
  Detections wait();

 private:
  std::shared_ptr<Job> job_;
};

class PeopleDetector {
 public:
  virtual ~PeopleDetector() = default;

  // The detector registered under `name` ("rdsf", "planview"; registered() lists them). Throws Error
  // naming the field at fault (DetectorParams::model_path for a missing or malformed model).
  static std::unique_ptr<PeopleDetector> create(const std::string& name, const DetectorParams& params = {});
  static std::vector<std::string> registered();

  // The people in the frame. Throws Error (ErrorCode::InvalidArgument) naming the sensors the
  // frame lacks, or what else it lacks (the depth camera's intrinsics).
  Detections detect(const SensorFrame& frame);
  // Starts detecting `frame` and returns while the device works on it; wait() on the result
  // gives the people. A detector keeps one frame on the device: submitting the next frame first
  // collects the previous one's device results and leaves its host work to its wait(), so that
  //   auto next = detector->submit(frame_i);   // device: frame i
  //   Detections d = pending.wait();           // host: frame i-1, while the device runs
  // overlaps the two. Frames go through the detector's floor tracker in submission order.
  PendingDetections submit(SensorFrame frame);

  virtual std::string name() const = 0;
  virtual std::vector<Sensor> required_sensors() const = 0;
  // Where the kernels run.
  virtual BackendInfo backend() const = 0;
  // The score above which this detector calls a detection a person (RDSF: its model's).
  virtual double detection_threshold() const { return 0; }
  // Forgets what was learned from earlier frames (the tracked floor): for a new stream.
  virtual void reset() = 0;

 protected:
  virtual Detections run_detect(const SensorFrame& frame) = 0;
  // Detectors that split their work between device and host override this; the default runs
  // run_detect at once and leaves nothing to fetch.
  virtual std::shared_ptr<PendingDetections::Job> run_submit(SensorFrame frame);
  // Collects the frame still on the device, if any. A detector whose jobs use its own members
  // calls this from its destructor, so that no device work outlives what it uses.
  void settle() noexcept;

 private:
  void require_sensors(const SensorFrame& frame) const;
  std::shared_ptr<PendingDetections::Job> on_device_;  // the last submitted frame, until fetched
};

// Adds a detector under `name` for PeopleDetector::create (the library's own are registered
// from the start); replacing a registered name is an Error.
using DetectorFactory = std::function<std::unique_ptr<PeopleDetector>(const DetectorParams& params)>;
void register_detector(const std::string& name, DetectorFactory factory);

}  // namespace vkp
