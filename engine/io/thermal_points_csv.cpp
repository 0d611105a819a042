#include "engine/io/thermal_points_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/printable_text.h"

namespace vkp {

namespace {

constexpr std::array<std::string_view, 5> kColumns = {"x", "y", "z", "u", "v"};

std::string_view trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trimmed(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

void check_header(std::string_view line, const std::string& where) {
  const std::vector<std::string_view> f = fields_of(line);
  bool ok = f.size() == kColumns.size();
  for (std::size_t i = 0; ok && i < f.size(); ++i) ok = f[i] == kColumns[i];
  require_io(ok, where + "the header must be x,y,z,u,v, is \"" + printable(trimmed(line)) + "\"");
}

double number(std::string_view field, std::string_view column, const std::string& where) {
  double value = 0;
  // from_chars takes no leading '+', which spreadsheets and C's "%+f" format write.
  const char* begin = field.data() + (field.size() > 1 && field[0] == '+' && field[1] != '-' ? 1 : 0);
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  require_io(ec == std::errc() && ptr == end && !field.empty() && std::isfinite(value),
             where + std::string(column) + " is not a finite number: \"" + printable(field) + "\"");
  return value;
}

ThermalCorrespondence correspondence(std::string_view line, const std::string& where) {
  const std::vector<std::string_view> f = fields_of(line);
  require_io(f.size() == kColumns.size(),
             where + "expected 5 comma-separated numbers x,y,z,u,v, found " + std::to_string(f.size()) + " fields");
  double v[5];
  for (std::size_t i = 0; i < f.size(); ++i) v[i] = number(f[i], kColumns[i], where);
  return {{v[0], v[1], v[2]}, {v[3], v[4]}};
}

std::string shortest(double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

}  // namespace

std::vector<ThermalCorrespondence> parse_thermal_points_csv(const std::string& text, const std::string& name) {
  std::vector<ThermalCorrespondence> out;
  bool header = false;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_number;
    if (trimmed(line).empty()) continue;
    const std::string where = name + ": line " + std::to_string(line_number) + ": ";
    if (!header) {
      check_header(line, where);
      header = true;
    } else {
      out.push_back(correspondence(line, where));
    }
  }
  require_io(header, name + ": empty: expected the header x,y,z,u,v and one correspondence per line");
  return out;
}

std::vector<ThermalCorrespondence> read_thermal_points_csv(const std::string& path) {
  return parse_thermal_points_csv(read_file_bytes(path), path);
}

std::string thermal_points_csv(const std::vector<ThermalCorrespondence>& points) {
  std::string s = "x,y,z,u,v\n";
  for (const auto& c : points) {
    s += shortest(c.stereo.x()) + "," + shortest(c.stereo.y()) + "," + shortest(c.stereo.z()) + "," +
         shortest(c.pixel.x()) + "," + shortest(c.pixel.y()) + "\n";
  }
  return s;
}

void write_thermal_points_csv(const std::string& path, const std::vector<ThermalCorrespondence>& points) {
  write_file_atomically(path, thermal_points_csv(points));
}

}  // namespace vkp
