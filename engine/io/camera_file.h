// Camera files (OpenCV FileStorage YAML or JSON): fx fy cx cy width height, or camera_matrix.
#pragma once
#include <string>

#include "engine/geometry/camera.h"
#include "engine/geometry/intrinsics.h"

namespace vkp {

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

}  // namespace vkp
