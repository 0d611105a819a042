#include "host/tracking/mot_csv.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "engine/io/file_io.h"

namespace vkp::tracking {

std::string mot_csv(const DetectionsFile& tracks) {
  std::string out;
  char row[256];
  for (const FrameDetections& f : tracks.frames) {
    std::vector<const Detection*> tracked;
    for (const Detection& d : f.detections)
      if (d.track_id) tracked.push_back(&d);
    std::sort(tracked.begin(), tracked.end(), [](const Detection* a, const Detection* b) { return *a->track_id < *b->track_id; });
    for (const Detection* d : tracked) {
      std::snprintf(row, sizeof row, "%d,%d,%.2f,%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f\n", f.frame + 1, *d->track_id,
                    d->box.u, d->box.v, d->box.w, d->box.h, d->score, d->center.x(), d->center.y(), d->center.z());
      out += row;
    }
  }
  return out;
}

void write_mot_csv(const std::string& path, const DetectionsFile& tracks) {
  const std::string text = mot_csv(tracks);
  write_file_atomically(path, text);
}

}  // namespace vkp::tracking
