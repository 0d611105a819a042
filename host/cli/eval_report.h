// What `vkpeople eval` prints: one JSON object (--json, docs/formats.md) or a short summary.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "eval/evaluation.h"

namespace vkp::cli {

// Undefined ratios (a zero denominator, NaN in Evaluation) are JSON null.
nlohmann::json eval_json(const Evaluation& e, const EvalOptions& options);

std::string eval_summary(const Evaluation& e, const EvalOptions& options, const EvalSources& sources);

}  // namespace vkp::cli
