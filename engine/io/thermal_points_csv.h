// The stereo–thermal correspondences file (docs/formats.md): a header line "x,y,z,u,v", then one
// correspondence per line: the point in the stereo (left camera) frame in metres and its thermal
// pixel. What `vkpeople calibrate stereo-thermal --points` reads and the thermal-calibration
// scenario of `vkpeople simulate` writes.
#pragma once
#include <string>
#include <vector>

#include "engine/geometry/stereo_thermal_calibration.h"

namespace vkp {

// Throws Error (ErrorCode::Io) "path: line N: what" for a missing or unreadable file, a wrong
// header, a line without exactly five fields, or a field that is not a finite number. Spaces
// around fields, CRLF line ends and blank lines are accepted.
std::vector<ThermalCorrespondence> read_thermal_points_csv(const std::string& path);
// The same for text already in memory; `name` stands for the file in messages.
std::vector<ThermalCorrespondence> parse_thermal_points_csv(const std::string& text, const std::string& name);

// The file's text: every number written so that reading it back gives the same double.
std::string thermal_points_csv(const std::vector<ThermalCorrespondence>& points);
// Written atomically: never a partial file at path.
void write_thermal_points_csv(const std::string& path, const std::vector<ThermalCorrespondence>& points);

}  // namespace vkp
