#pragma once
// A text file read line by line, with the file name and line number at hand so that every
// parse error can say where it happened ("contacts_200.dump:14: ...").
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gouge::readers {

class TextFile {
 public:
  explicit TextFile(const std::filesystem::path& path);  // reads it all; throws if unreadable
  // Text that is not (yet) a file; `name` stands for the file in messages.
  TextFile(std::string name, std::string text) : m_name(std::move(name)), m_text(std::move(text)) {}

  // The next line (without its end-of-line), or false at the end of the file.
  bool next_line(std::string_view& line);
  // The next line that is not blank; false at the end of the file.
  bool next_nonblank_line(std::string_view& line);
  // Puts the last line read back, so that next_line returns it again.
  void unread_line();
  // Whether the last line read ended with a newline (a file still being written may end in a
  // line that does not yet).
  bool last_line_terminated() const { return m_pos <= m_text.size(); }

  std::size_t line_number() const { return m_line_number; }  // of the last line read, from 1
  const std::string& name() const { return m_name; }

  // "<file>:<line>: what" for the last line read (or the given line).
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const;

 private:
  std::string m_name;
  std::string m_text;
  std::size_t m_pos = 0;
  std::size_t m_line_number = 0;
  std::size_t m_last_start = 0;
};

// `text` with its control bytes (tab, line ends, other bytes below 0x20, DEL) written as \t,
// \r, \n, \xNN: what a message echoes from an input file prints as it is, whatever the file
// holds (TextFile::fail escapes its messages so).
std::string escape_control_bytes(std::string_view text);

// Refuses (TextFile::fail) a last row that looks cut mid-row: the file ends without a line end
// after it and its last value is a zero no writer prints ("-0", "0.") or has fewer digits than
// every earlier nonzero value of the last column (a writer that prints a fixed number of
// significant digits, as ESyS-Particle's savers do, never writes fewer but for zeros). Rows
// go through check() in order.
class CutRowCheck {
 public:
  void check(const TextFile& file, std::string_view row);

 private:
  std::size_t m_fewest_digits = 0;  // of the last column's nonzero values so far
  std::size_t m_rows = 0;           // rows with a nonzero last value so far
};

std::vector<std::string_view> split_whitespace(std::string_view line);
// The one CSV splitter of gouge: fields separated by commas, each trimmed of white space (a
// "\r" of a CRLF line end too); a field in double quotes may hold commas and is returned
// without its quotes (a doubled quote inside stays doubled: gouge writes none).
std::vector<std::string_view> split_csv(std::string_view line);
std::string_view trim(std::string_view s);
std::string lowercase(std::string_view s);

// Finite doubles and integers; errors name the file, line and the column (1-based) and what
// it should hold.
double parse_double(std::string_view token, const TextFile& file, std::size_t column,
                    std::string_view meaning);
std::int64_t parse_int(std::string_view token, const TextFile& file, std::size_t column,
                       std::string_view meaning);
// An integer written as a floating-point number (LIGGGHTS dumps ids as doubles).
std::int64_t integral_value(double value, const TextFile& file, std::size_t line,
                            std::size_t column, std::string_view meaning);

// Parses a whole token as a number without any file context; false if it is not one.
bool try_parse_double(std::string_view token, double& value);

}  // namespace gouge::readers
