// Writes organized PCD files; used by tests, the simulator and tools that export clouds.
#pragma once
#include <string>

#include "engine/core/depth_frame.h"

namespace vkp {

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

// Writes FIELDS x y z [rgba] in the given encoding, atomically (temp file then rename).
void write_pcd(const std::string& path, const OrganizedCloud& cloud, PcdEncoding encoding);

}  // namespace vkp
