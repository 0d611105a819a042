#include "engine/io/camera_text_check.h"

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

namespace vkp {

namespace {

// Nesting cannot exceed the number of places that could open a level (a bracket or brace, an XML
// tag, a YAML block indented deeper or opened by "- "), counted everywhere, inside quotes and
// comments too, so that no quoting hides one. A camera file has a few dozen, OpenCV's calibration
// output a few hundred at most; 1024 levels of OpenCV's recursion fit any thread's stack.
constexpr int kMaxStructureMarks = 1024;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    lines.push_back(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
  }
  return lines;
}

std::size_t indent_of(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  return i;
}

bool is_empty_line(std::string_view line) {
  const std::size_t i = indent_of(line);
  return i == line.size() || line[i] == '\r' || line[i] == '#';
}

int structure_marks(std::string_view text) {
  int marks = 0;
  std::size_t previous_indent = 0;
  for (const std::string_view line : lines_of(text)) {
    if (is_empty_line(line)) continue;
    if (indent_of(line) > previous_indent) ++marks;
    previous_indent = indent_of(line);
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '[' || c == '{' || c == '<') ++marks;
      if (c == '-' && (i + 1 == line.size() || is_blank(line[i + 1]))) ++marks;
    }
  }
  return marks;
}

bool starts_with(std::string_view line, std::string_view prefix) { return line.substr(0, prefix.size()) == prefix; }

// OpenCV's YAML parser ends a document at "...", at a line left of where the document began, or
// at "---"; it then steps three bytes on and, on a line starting with '-', loops forever (or reads
// past its buffer). So a camera file is one document, a map of keys starting in column 0 after the
// directives and one optional "---" line, that ends at the end of the file (or a last "...").
std::string yaml_document_problem(std::string_view text) {
  const std::vector<std::string_view> lines = lines_of(text);
  bool in_document = false;
  bool ended = false;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string_view line = lines[n];
    const std::string where = "line " + std::to_string(n + 1) + ": ";
    if (is_empty_line(line)) continue;
    if (ended) return where + "text after the end of the YAML document (\"...\")";
    const bool marker = starts_with(line, "---");
    if (!in_document && line[0] == '%') continue;
    if (!in_document && marker) {
      if (!is_empty_line(line.substr(3))) return where + "\"---\" must be alone on its line";
      continue;
    }
    if (marker) return where + "a second YAML document (one camera per file)";
    if (starts_with(line, "...")) {
      ended = true;
      continue;
    }
    if (!in_document && (indent_of(line) != 0 || line[0] == '-'))
      return where + "the top level must be a map of keys starting in column 0";
    in_document = true;
  }
  return "";
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_word(char c) { return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.'; }

// OpenCV reads a number written as a whole one into an int and keeps its low 32 bits, so that
// "width: 4294967360" would be read as 64. Whole numbers (outside comments and quotes) that do
// not fit are refused before they can lie.
std::string oversized_whole_number(std::string_view text) {
  int line = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      quoted = false;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == '#' && !quoted && (i == 0 || is_blank(text[i - 1]))) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (is_digit(c) && !quoted && (i == 0 || !is_word(text[i - 1]))) {
      std::size_t end = i;
      unsigned long long value = 0;
      bool big = false;
      for (; end < text.size() && is_digit(text[end]); ++end) {
        value = value * 10 + static_cast<unsigned>(text[end] - '0');
        big = big || value > 2147483647ull;
      }
      const bool real = end < text.size() && (text[end] == '.' || text[end] == 'e' || text[end] == 'E');
      if (big && !real)
        return "line " + std::to_string(line) + ": the whole number " +
               std::string(text.substr(i, std::min<std::size_t>(end - i, 24))) + " does not fit in 32 bits";
      i = end - 1;
    }
  }
  return "";
}

}  // namespace

std::string camera_text_problem(const std::string& text) {
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    return "not a camera file: a NUL byte at offset " + std::to_string(nul) + " (camera files are text)";
  if (structure_marks(text) > kMaxStructureMarks)
    return "malformed camera file: more than " + std::to_string(kMaxStructureMarks) +
           " brackets, tags, list items or indented blocks (a camera file has a few dozen)";
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool yaml = first != std::string::npos && text[first] != '{' && text[first] != '<';
  if (yaml) {
    if (const std::string why = yaml_document_problem(text); !why.empty()) return "malformed camera file: " + why;
  }
  if (const std::string why = oversized_whole_number(text); !why.empty()) return "malformed camera file: " + why;
  return "";
}

}  // namespace vkp
