// Tracks as a MOTChallenge CSV (the layout of MOT15/16's result files): one row per tracked
// person per frame, `frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z`, frames counted from
// 1, the image box in pixels, conf = the detection's score, and x, y, z its centre (metres,
// camera frame; the world frame for a file whose detections are in it). Rows by frame, then id.
#pragma once
#include <string>

#include <vkpeople/detections.hpp>

namespace vkp::tracking {

std::string mot_csv(const DetectionsFile& tracks);
// Writes atomically (never a partial file); Error naming the path.
void write_mot_csv(const std::string& path, const DetectionsFile& tracks);

}  // namespace vkp::tracking
