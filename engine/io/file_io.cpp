#include "engine/io/file_io.h"

#include <cctype>
#include <fstream>
#include <system_error>

#include "engine/core/error.h"

namespace vkp {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool file_exists(const std::string& path) {
  std::error_code ec;  // the throwing overload would escape as filesystem_error, not Error
  return fs::exists(path, ec);
}

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  require_io(!ec || ec == std::errc::no_such_file_or_directory, path + ": cannot access: " + ec.message());
  require_io(fs::exists(status), path + ": no such file");
  require_io(fs::is_regular_file(status), path + ": not a regular file");
  const auto size = fs::file_size(path, ec);
  require_io(!ec, path + ": cannot read: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  require_io(in.is_open(), path + ": cannot open for reading");
  std::string bytes(size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  // A file that shrank between file_size and read must not pass as complete.
  require_io(static_cast<std::uintmax_t>(in.gcount()) == size, path + ": cannot read (short read)");
  return bytes;
}

void write_file_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  require_io(out.is_open(), path.string() + ": cannot open for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  require_io(!out.fail(), path.string() + ": write failed");
}

void write_file_atomically(const fs::path& path, const std::string& bytes) {
  replace_file_atomically(path, fs::path(path.string() + ".tmp"), [&](const fs::path& tmp) { write_file_bytes(tmp, bytes); });
}

void replace_file_atomically(const fs::path& path, const fs::path& temp,
                             const std::function<void(const fs::path&)>& write) {
  std::error_code ec;
  // Said here in one line, rather than by whichever library fails to open the temp file.
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  require_io(fs::is_directory(dir, ec), path.string() + ": cannot write: no directory " + dir.string());
  try {
    write(temp);
    fs::rename(temp, path, ec);
    require_io(!ec, path.string() + ": cannot replace with " + temp.string() + ": " + ec.message());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

fs::path temp_path_keeping_extension(const fs::path& path) {
  fs::path temp = path;
  temp.replace_filename(path.stem().string() + ".tmp" + path.extension().string());
  return temp;
}

}  // namespace vkp
