#include "engine/io/json_text.h"

#include "engine/core/error.h"
#include "engine/io/file_io.h"

namespace vkp {

namespace {

// nlohmann's parser does not recurse, but copying, comparing and printing a value do, once per
// level, so a file of a million brackets would overflow the stack after it parsed. The project's
// files nest a few levels deep; for JSON that parses, this count is exact.
constexpr int kMaxNesting = 64;

bool nested_too_deep(const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& name) {
  if (nested_too_deep(text))
    throw io_error(name + ": not valid here: JSON nested deeper than " + std::to_string(kMaxNesting) + " levels");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw io_error(name + ": not valid JSON (" + e.what() + ")");
  }
}

nlohmann::json read_json_file(const std::string& path) { return parse_json(read_file_bytes(path), path); }

}  // namespace vkp
