// The outputs a command has written so far, taken back when it then fails: a command that fails
// leaves none of its outputs behind, not even the whole ones it wrote before the failure (each
// file is written atomically on its own; this makes the set of them all or nothing).
#pragma once
#include <filesystem>
#include <mutex>
#include <vector>

namespace vkp::cli {

class WrittenOutputs {
 public:
  WrittenOutputs() = default;
  WrittenOutputs(const WrittenOutputs&) = delete;
  WrittenOutputs& operator=(const WrittenOutputs&) = delete;
  // Unless done() was called: removes every path given to wrote(), newest first.
  ~WrittenOutputs();

  // `path` was written by this command: a file, or a folder it made (removed with its content).
  // Safe to call from several threads.
  void wrote(const std::filesystem::path& path);
  // The command succeeded: its outputs stay.
  void done();

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> paths_;
};

}  // namespace vkp::cli
