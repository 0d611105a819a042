#include "host/cli/train_outputs.h"

#include <iostream>

#include "engine/io/file_io.h"
#include "host/cli/written_outputs.h"

namespace vkp::cli {

std::string report_path(const std::string& model_path) {
  const std::string ext = lower_extension(model_path);
  const std::string stem = ext == ".json" ? model_path.substr(0, model_path.size() - ext.size()) : model_path;
  return stem + ".report.json";
}

void write_model_and_report(const std::string& out, const std::function<void(const std::string&)>& write_model,
                            const nlohmann::json& report) {
  WrittenOutputs written;
  write_model(out);
  written.wrote(out);
  const std::string path = report_path(out);
  replace_file_atomically(path, path + ".tmp",
                          [&](const std::filesystem::path& tmp) { write_file_bytes(tmp, report.dump(1) + "\n"); });
  written.done();
  std::cout << "wrote " << out << " and " << path << "\n";
}

}  // namespace vkp::cli
