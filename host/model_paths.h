// Where the shipped models are found: $VKPEOPLE_MODELS, else models/ of the checkout the binary
// was built in (build/bin/vkpeople -> models/), else ./models.
#pragma once
#include <string>

namespace vkp {

std::string default_model_path(const std::string& file_name);

}  // namespace vkp
