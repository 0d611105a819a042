#include "engine/io/json_text.h"

#include "engine/core/error.h"
#include "engine/io/file_io.h"

namespace vkp {

nlohmann::json parse_json(const std::string& text, const std::string& name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw io_error(name + ": not valid JSON (" + e.what() + ")");
  }
}

nlohmann::json read_json_file(const std::string& path) { return parse_json(read_file_bytes(path), path); }

}  // namespace vkp
