// The simulated datasets a trainer reads (`vkpeople simulate` folders), opened and checked.
#pragma once
#include <string>
#include <vector>

#include <vkpeople/io.hpp>

namespace vkp {

// Throws Error naming `option` and the folder when it is not a dataset or its truth has no
// ground plane.
std::vector<SimDataset> open_datasets(const std::vector<std::string>& dirs, const std::string& option);

}  // namespace vkp
