// Whole-file reads and atomic replacement: readers parse from memory, and writers never leave
// a partial output file behind (the command line promises that).
#pragma once
#include <filesystem>
#include <functional>
#include <string>

namespace vkp {

// Whether anything exists at path; false (not an exception) when it cannot be checked.
bool file_exists(const std::string& path);

// The extension in lower case with its dot (".pcd"), "" if none: inputs are typed by name.
std::string lower_extension(const std::string& path);

// Every byte of a regular file, read in one go. Throws Error "path: no such file" (or naming
// why it could not be read).
std::string read_file_bytes(const std::string& path);

// Calls write(temp), then renames temp over path. If write throws or the rename fails, temp
// is removed and the error propagates (as an Error naming path).
void replace_file_atomically(const std::filesystem::path& path, const std::filesystem::path& temp,
                             const std::function<void(const std::filesystem::path&)>& write);

// "dir/name.tmp.ext" beside "dir/name.ext": a temp name for writers (OpenCV) that pick the
// format from the extension.
std::filesystem::path temp_path_keeping_extension(const std::filesystem::path& path);

// Writes bytes to path (not atomically; use inside replace_file_atomically). Throws Error.
void write_file_bytes(const std::filesystem::path& path, const std::string& bytes);

// Writes bytes to "path.tmp" and renames it over path: never a partial file. Throws Error.
void write_file_atomically(const std::filesystem::path& path, const std::string& bytes);

}  // namespace vkp
