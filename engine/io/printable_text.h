// Text from a file quoted in an error message: the message stays one line whatever the file holds.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace vkp {

// At most `max` characters, control and non-ASCII bytes shown as '?' (a binary file misnamed .pcd
// or .png must not garble a terminal or break the message's one line), "..." when cut.
std::string printable(std::string_view text, std::size_t max = 32);

}  // namespace vkp
