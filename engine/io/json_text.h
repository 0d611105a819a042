// JSON text as the readers of the project's files parse it: one error shape for every file that
// is not JSON at all, so each reader only checks the keys it needs.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace vkp {

// Throws Error (ErrorCode::Io) "name: not valid JSON (...)" naming where the parser stopped, or
// naming the nesting when the text is nested deeper than any of the project's files.
nlohmann::json parse_json(const std::string& text, const std::string& name);

// parse_json of every byte of the file at path, the path as its name.
nlohmann::json read_json_file(const std::string& path);

}  // namespace vkp
