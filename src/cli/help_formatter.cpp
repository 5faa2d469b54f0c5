#include "cli/help_formatter.h"

#include <sstream>

namespace gouge::cli {

std::string wrap_text(const std::string& text, std::size_t width) {
  std::string out;
  std::istringstream paragraphs(text);
  std::string paragraph;
  bool first_paragraph = true;
  while (std::getline(paragraphs, paragraph)) {
    if (!first_paragraph) out += '\n';
    first_paragraph = false;
    if (paragraph.size() <= width) {  // (a line that fits stays as it is: laid out by hand)
      out += paragraph;
      continue;
    }
    // (continuation lines keep the line's indentation)
    const std::string indent = paragraph.substr(0, paragraph.find_first_not_of(' '));
    std::istringstream words(paragraph);
    std::string word, line = indent;
    while (words >> word) {
      if (line.size() > indent.size() && line.size() + 1 + word.size() > width) {
        out += line + '\n';
        line = indent;
      }
      line += (line.size() > indent.size() ? " " : "") + word;
    }
    out += line;
  }
  return out;
}

std::string WrappingFormatter::make_description(const CLI::App* app) const {
  const std::string desc = CLI::Formatter::make_description(app);
  if (desc.empty()) return desc;
  return wrap_text(desc, kWidth) + "\n";
}

std::string WrappingFormatter::make_option_desc(const CLI::Option* opt) const {
  // (CLI11 indents every line after the first to the description column)
  return wrap_text(CLI::Formatter::make_option_desc(opt), kWidth - kNameColumn);
}

std::string WrappingFormatter::make_subcommand(const CLI::App* sub) const {
  std::string first = sub->get_description();
  first = first.substr(0, first.find('\n'));
  // up to the first ". " or ": " outside parentheses, after a few words, not of "incl." or "e.g."
  int depth = 0;
  for (std::size_t k = 0; k + 1 < first.size(); ++k) {
    depth += first[k] == '(' ? 1 : first[k] == ')' ? -1 : 0;
    if (depth != 0 || first[k + 1] != ' ' || (first[k] != '.' && first[k] != ':') || k < 25) continue;
    const std::size_t word = first.rfind(' ', k);
    const std::string last = first.substr(word == std::string::npos ? 0 : word + 1, k - word);
    if (last == "incl" || last == "e.g" || last == "i.e" || last == "vs") continue;
    first = first.substr(0, first[k] == '.' ? k + 1 : k);
    break;
  }
  std::stringstream out;
  CLI::detail::format_help(out, sub->get_display_name(true), wrap_text(first, kWidth - kNameColumn), column_width_);
  return out.str();
}

}  // namespace gouge::cli
