#include "engine/io/pcd_header.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <map>

#include "engine/core/error.h"

namespace vkp {

namespace {

using Tokens = std::vector<std::string_view>;

constexpr std::array<std::string_view, 10> kKeys = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                                     "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

Tokens split(std::string_view line) {
  Tokens tokens;
  std::size_t pos = 0;
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  while (pos < line.size()) {
    while (pos < line.size() && is_space(line[pos])) ++pos;
    const std::size_t start = pos;
    while (pos < line.size() && !is_space(line[pos])) ++pos;
    if (pos > start) tokens.push_back(line.substr(start, pos - start));
  }
  return tokens;
}

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  PcdHeader parse() {
    read_lines();
    PcdHeader h;
    check_version();
    read_fields(h);
    read_dimensions(h);
    check_viewpoint();
    read_data_kind(h);
    h.data_offset = data_offset_;
    return h;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw io_error(path_ + ": " + what); }

  // Collects KEY -> values up to and including the DATA line; the data follows that line.
  void read_lines() {
    if (bytes_.empty()) fail("empty file");
    std::size_t pos = 0;
    while (pos < bytes_.size()) {
      const std::size_t nl = bytes_.find('\n', pos);
      const std::size_t end = nl == std::string_view::npos ? bytes_.size() : nl;
      const Tokens tokens = split(bytes_.substr(pos, end - pos));
      pos = nl == std::string_view::npos ? bytes_.size() : nl + 1;
      if (tokens.empty() || tokens[0].front() == '#') continue;
      add_key(tokens);
      if (tokens[0] == "DATA") {
        data_offset_ = pos;
        return;
      }
    }
    fail("header truncated: no DATA line");
  }

  void add_key(const Tokens& tokens) {
    const std::string_view key = tokens[0];
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      fail("bad PCD header: unknown key '" + printable(key) + "'");
    if (keys_.count(key)) fail("bad PCD header: " + std::string(key) + " given twice");
    keys_[key] = Tokens(tokens.begin() + 1, tokens.end());
  }

  const Tokens* values(std::string_view key) const {
    const auto it = keys_.find(key);
    return it == keys_.end() ? nullptr : &it->second;
  }

  const Tokens& required(std::string_view key) const {
    const Tokens* v = values(key);
    if (v == nullptr) fail("bad PCD header: no " + std::string(key) + " line");
    if (v->empty()) fail("bad PCD header: " + std::string(key) + " has no value");
    return *v;
  }

  std::string_view single(std::string_view key) const {
    const Tokens& v = required(key);
    if (v.size() != 1) fail("bad PCD header: " + std::string(key) + " needs one value, has " + std::to_string(v.size()));
    return v[0];
  }

  std::uint64_t number(std::string_view key, std::string_view text, std::uint64_t max) const {
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value > max)
      fail("bad PCD header: " + std::string(key) + " value '" + printable(text) + "' is not an integer in 0.." +
           std::to_string(max));
    return value;
  }

  void check_version() const {
    if (values("VERSION") == nullptr) return;  // v0.5/v0.6-style headers may omit it
    const std::string_view v = single("VERSION");
    for (std::string_view ok : {"0.7", ".7", "0.6", ".6", "0.5", ".5"})
      if (v == ok) return;
    fail("unsupported PCD VERSION '" + printable(v) + "'");
  }

  // The per-field lists must agree in length, or every offset after the mismatch is wrong.
  const Tokens& per_field(std::string_view key, std::size_t n) const {
    const Tokens& v = required(key);
    if (v.size() != n)
      fail("bad PCD header: " + std::string(key) + " has " + std::to_string(v.size()) + " values for " +
           std::to_string(n) + " FIELDS");
    return v;
  }

  void read_fields(PcdHeader& h) const {
    const Tokens& names = required("FIELDS");
    if (names.size() > kPcdMaxFields) fail("bad PCD header: " + std::to_string(names.size()) + " FIELDS");
    const Tokens& sizes = per_field("SIZE", names.size());
    const Tokens& types = per_field("TYPE", names.size());
    const Tokens* counts = values("COUNT") ? &per_field("COUNT", names.size()) : nullptr;
    for (std::size_t i = 0; i < names.size(); ++i) {
      PcdField f{std::string(names[i]), type_of(types[i]), size_of(sizes[i]),
                 counts ? count_of((*counts)[i]) : 1, h.record_bytes};
      if (f.type == 'F' && f.size != 4 && f.size != 8)
        fail("bad PCD header: field " + printable(f.name) + " is TYPE F with SIZE " + std::to_string(f.size));
      h.record_bytes += f.bytes();  // <= 8 * kPcdMaxCount * kPcdMaxFields: no overflow
      h.fields.push_back(std::move(f));
    }
  }

  char type_of(std::string_view t) const {
    if (t == "I" || t == "U" || t == "F") return t[0];
    fail("bad PCD header: TYPE '" + printable(t) + "' (expected I, U or F)");
  }

  std::uint32_t size_of(std::string_view s) const {
    const std::uint64_t v = number("SIZE", s, 8);
    if (v != 1 && v != 2 && v != 4 && v != 8) fail("bad PCD header: SIZE " + std::to_string(v) + " (expected 1, 2, 4 or 8)");
    return static_cast<std::uint32_t>(v);
  }

  std::uint64_t count_of(std::string_view c) const {
    const std::uint64_t v = number("COUNT", c, kPcdMaxCount);
    if (v == 0) fail("bad PCD header: COUNT 0");
    return v;
  }

  void read_dimensions(PcdHeader& h) const {
    h.width = number("WIDTH", single("WIDTH"), kPcdMaxPoints);
    h.height = number("HEIGHT", single("HEIGHT"), kPcdMaxPoints);
    if (h.width == 0 || h.height == 0) fail("bad PCD header: WIDTH and HEIGHT must be positive");
    if (h.height == 1) fail("not an organized cloud (HEIGHT 1)");
    if (h.width > kPcdMaxPoints / h.height)
      fail("bad PCD header: WIDTH*HEIGHT over " + std::to_string(kPcdMaxPoints) + " points");
    h.points = h.width * h.height;
    if (values("POINTS") == nullptr) return;  // v0.6-style: implied by WIDTH*HEIGHT
    const std::uint64_t points = number("POINTS", single("POINTS"), UINT64_MAX);
    if (points != h.points)
      fail("bad PCD header: POINTS " + std::to_string(points) + " != WIDTH*HEIGHT " + std::to_string(h.points));
  }

  void check_viewpoint() const {
    const Tokens* v = values("VIEWPOINT");
    if (v == nullptr) return;
    if (v->size() != 7) fail("bad PCD header: VIEWPOINT needs 7 values, has " + std::to_string(v->size()));
    for (std::string_view t : *v) {
      double d = 0;
      const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), d);
      if (ec != std::errc() || ptr != t.data() + t.size()) fail("bad PCD header: VIEWPOINT value '" + printable(t) + "'");
    }
  }

  void read_data_kind(PcdHeader& h) const {
    const std::string_view d = single("DATA");
    if (d == "ascii") h.data = PcdData::Ascii;
    else if (d == "binary") h.data = PcdData::Binary;
    else if (d == "binary_compressed") h.data = PcdData::BinaryCompressed;
    else fail("bad PCD header: DATA '" + printable(d) + "' (expected ascii, binary or binary_compressed)");
  }

  std::string_view bytes_;
  const std::string& path_;
  std::map<std::string_view, Tokens, std::less<>> keys_;
  std::size_t data_offset_ = 0;
};

}  // namespace

PcdHeader parse_pcd_header(std::string_view bytes, const std::string& path) {
  return Parser(bytes, path).parse();
}

}  // namespace vkp
