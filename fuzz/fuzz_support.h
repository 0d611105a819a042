// What every fuzz target shares: a private folder for the files of readers that take a path, the
// split of one fuzz input into the several files of a multi-file input, and the readers' contract
// checked on every input: bad input is answered by a vkp::Error of one line that names the file.
// Anything else (another exception, a crash, a sanitizer report, a hang) is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vkp::fuzz {

// Between the parts of a multi-file input: "\n--8<--\n". docs/fuzzing.md gives each target's parts.
inline constexpr std::string_view kPartMarker = "\n--8<--\n";

// The input as text (the readers take bytes as std::string).
std::string input_text(const std::uint8_t* data, std::size_t size);

// Splits the input at the first n - 1 markers into n parts; missing parts are empty, and the last
// part keeps any later markers.
std::vector<std::string> split_parts(const std::uint8_t* data, std::size_t size, std::size_t n);

// A folder of this process's own under $TMPDIR, made on first use, removed at exit.
const std::filesystem::path& scratch_dir();

// Writes bytes to scratch_dir()/name and returns its path.
std::string scratch_file(const std::string& name, std::string_view bytes);

// Runs read(). Returning, or a vkp::Error whose message is one line containing `names` (a file
// name or the scratch folder), with nothing printed on stderr meanwhile, is the right answer;
// anything else is reported on stderr and aborts, so that libFuzzer keeps the input. With VKP_FUZZ_SHOW_ERRORS set, each Error is printed
// (to see what a seed or a corpus input is refused for).
void expect_clean(const std::function<void()>& read, const std::string& names);

}  // namespace vkp::fuzz
