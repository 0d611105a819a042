// What every `vkpeople train METHOD` writes: the model and MODEL.report.json beside it, both or
// neither.
#pragma once
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace vkp::cli {

// MODEL.json -> MODEL.report.json (any other name gets ".report.json" appended).
std::string report_path(const std::string& model_path);

// write_model(out), then the report; a report that cannot be written takes the model back.
// Prints the "wrote" line.
void write_model_and_report(const std::string& out, const std::function<void(const std::string&)>& write_model,
                            const nlohmann::json& report);

}  // namespace vkp::cli
