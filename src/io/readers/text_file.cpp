#include "io/readers/text_file.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace gouge::readers {

TextFile::TextFile(const std::filesystem::path& path) : m_name(path.string()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the file for reading", m_name));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  m_text = buffer.str();
}

bool TextFile::next_line(std::string_view& line) {
  if (m_pos >= m_text.size()) return false;
  m_last_start = m_pos;
  std::size_t end = m_text.find('\n', m_pos);
  if (end == std::string::npos) end = m_text.size();
  std::size_t stop = end;
  if (stop > m_pos && m_text[stop - 1] == '\r') --stop;  // files written on Windows
  line = std::string_view(m_text).substr(m_pos, stop - m_pos);
  m_pos = end + 1;
  ++m_line_number;
  return true;
}

bool TextFile::next_nonblank_line(std::string_view& line) {
  while (next_line(line)) {
    if (!trim(line).empty()) return true;
  }
  return false;
}

void TextFile::unread_line() {
  m_pos = m_last_start;
  --m_line_number;
}

void TextFile::fail(const std::string& what) const { fail_at(m_line_number, what); }

void TextFile::fail_at(std::size_t line, const std::string& what) const {
  throw Error(fmt::format("{}:{}: {}", m_name, line, escape_control_bytes(what)));
}

std::string escape_control_bytes(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto b = static_cast<unsigned char>(ch);
    if (b == '\t') out += "\\t";
    else if (b == '\r') out += "\\r";
    else if (b == '\n') out += "\\n";
    else if (b < 0x20 || b == 0x7f) out += fmt::format("\\x{:02x}", b);
    else out += ch;
  }
  return out;
}

namespace {
std::size_t digit_count(std::string_view token) {
  std::size_t n = 0;
  for (const char ch : token) n += ch >= '0' && ch <= '9';
  return n;
}
}  // namespace

void CutRowCheck::check(const TextFile& file, std::string_view row) {
  const auto tokens = split_whitespace(row);
  if (tokens.empty()) return;
  const std::string_view last = tokens.back();
  const std::size_t digits = digit_count(last);
  const bool zero = last.find_first_of("123456789") == std::string_view::npos ||
                    last.find_first_of("123456789") > last.find_first_of("eE");
  if (!file.last_line_terminated()) {
    // "-0", "0." or "-": no writer prints a zero so; a nonzero value with fewer digits than
    // every nonzero value of its column before it lost its end
    const bool cut_zero = zero && last != "0";
    const bool cut_value = !zero && m_rows > 0 && digits < m_fewest_digits;
    if (cut_zero || cut_value)
      file.fail(fmt::format("the file ends in the middle of this row: it has no line end, and its last value '{}' "
                            "{}. It was cut (a run still writing it, a full disk, a copy that stopped): read it "
                            "again once it is whole",
                            last, cut_zero ? "is no number a writer prints"
                                           : fmt::format("has {} digits where every earlier row's has at least {}",
                                                         digits, m_fewest_digits)));
  }
  if (!zero) {
    m_fewest_digits = m_rows == 0 ? digits : std::min(m_fewest_digits, digits);
    ++m_rows;
  }
}

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> out;
  const auto add = [&](std::string_view field) {
    field = trim(field);
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
      field = field.substr(1, field.size() - 2);
    out.push_back(field);
  };
  std::size_t start = 0, at = 0;
  bool quoted = false;
  while ((at = line.find_first_of(",\"", at)) != std::string_view::npos) {
    if (line[at] == '"') quoted = !quoted;
    else if (!quoted) {
      add(line.substr(start, at - start));
      start = at + 1;
    }
    ++at;
  }
  add(line.substr(start));
  return out;
}

bool try_parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* first = token.data();
  const char* last = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last;
}

double parse_double(std::string_view token, const TextFile& file, std::size_t column,
                    std::string_view meaning) {
  double value = 0.0;
  if (!try_parse_double(token, value)) {
    file.fail(fmt::format("column {} ({}): expected a number, got '{}'", column, meaning, token));
  }
  if (!std::isfinite(value)) {
    file.fail(fmt::format("column {} ({}): expected a finite number, got '{}'", column, meaning,
                          token));
  }
  return value;
}

std::int64_t parse_int(std::string_view token, const TextFile& file, std::size_t column,
                       std::string_view meaning) {
  std::int64_t value = 0;
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec == std::errc() && ptr == t.data() + t.size()) return value;
  // Integers are sometimes written as 1.0 or 1e+03: accept them when exact.
  double d = 0.0;
  if (try_parse_double(token, d) && std::isfinite(d)) {
    return integral_value(d, file, file.line_number(), column, meaning);
  }
  file.fail(fmt::format("column {} ({}): expected an integer, got '{}'", column, meaning, token));
}

std::int64_t integral_value(double value, const TextFile& file, std::size_t line,
                            std::size_t column, std::string_view meaning) {
  const double rounded = std::nearbyint(value);
  if (!std::isfinite(value) || std::fabs(value - rounded) > 1e-9 * std::max(1.0, std::fabs(value)) ||
      std::fabs(rounded) > 9.0e15) {
    file.fail_at(line, fmt::format("column {} ({}): expected an integer, got {}", column, meaning,
                                   value));
  }
  return static_cast<std::int64_t>(rounded);
}

}  // namespace gouge::readers
