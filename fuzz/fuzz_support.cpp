#include "fuzz/fuzz_support.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <optional>
#include <sstream>
#include <typeinfo>

#include "engine/core/error.h"

namespace vkp::fuzz {

namespace fs = std::filesystem;

std::string input_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

std::vector<std::string> split_parts(const std::uint8_t* data, std::size_t size, std::size_t n) {
  const std::string text = input_text(data, size);
  std::vector<std::string> parts;
  std::size_t at = 0;
  while (parts.size() + 1 < n) {
    const std::size_t mark = text.find(kPartMarker, at);
    if (mark == std::string::npos) break;
    parts.push_back(text.substr(at, mark - at));
    at = mark + kPartMarker.size();
  }
  parts.push_back(text.substr(std::min(at, text.size())));
  parts.resize(n);
  return parts;
}

namespace {

struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "vkp-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror("vkp fuzz: mkdtemp");
      std::abort();
    }
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The report shows control and non-ASCII bytes as \xNN, so that it stays one readable line.
[[noreturn]] void finding(const std::string& what) {
  std::string shown;
  for (const char c : what) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
    shown += (c >= 0x20 && c < 0x7f) ? std::string(1, c) : std::string(hex);
  }
  std::fprintf(stderr, "vkp fuzz finding: %s\n", shown.c_str());
  std::abort();
}

// While alive, whatever the process writes on stderr goes to scratch_dir()/stderr.txt: the library
// never prints, so anything there after a read is a finding. (A crash during the read leaves the
// file behind with libFuzzer's lines; scripts/fuzz sends the sanitizers' reports to log files.)
class StderrCapture {
 public:
  StderrCapture() : path_((scratch_dir() / "stderr.txt").string()) {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (saved_ < 0 || fd < 0) finding("cannot capture stderr in " + path_);
    ::dup2(fd, 2);
    ::close(fd);
  }
  ~StderrCapture() { restore(); }

  // Restores stderr and returns what was written meanwhile.
  std::string restore() {
    if (saved_ < 0) return "";
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::string path_;
  int saved_ = -1;
};

}  // namespace

const fs::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path;
}

std::string scratch_file(const std::string& name, std::string_view bytes) {
  const fs::path path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) finding("cannot write the scratch file " + path.string());
  return path.string();
}

void expect_clean(const std::function<void()>& read, const std::string& names) {
  std::optional<std::string> error;  // the Error's message, when there was one
  std::string other;                  // what else escaped, when something did
  StderrCapture capture;
  try {
    read();
  } catch (const Error& e) {
    error = e.what();
  } catch (const std::exception& e) {
    other = std::string("exception other than vkp::Error (") + typeid(e).name() + "): " + e.what();
  } catch (...) {
    other = "exception other than vkp::Error, not even a std::exception";
  }
  const std::string printed = capture.restore();
  static const bool show = std::getenv("VKP_FUZZ_SHOW_ERRORS") != nullptr;
  if (show && error) std::fprintf(stderr, "vkp::Error: %s\n", error->c_str());
  if (!other.empty()) finding(other);
  if (!printed.empty()) finding("the reader printed on stderr: " + printed.substr(0, 300));
  if (!error) return;
  if (error->find('\n') != std::string::npos) finding("vkp::Error of more than one line: " + *error);
  if (error->find(names) == std::string::npos) finding("vkp::Error not naming " + names + ": " + *error);
}

}  // namespace vkp::fuzz
