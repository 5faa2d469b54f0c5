#pragma once
// `--help` of every gouge command wrapped at 100 columns: descriptions as paragraphs, option
// texts in the column beside the option names (CLI11 prints each as one long line).
#include <CLI/CLI.hpp>

#include <string>

namespace gouge::cli {

class WrappingFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kWidth = 100;
  static constexpr std::size_t kNameColumn = 30;
  WrappingFormatter() { column_width(kNameColumn); }
  std::string make_description(const CLI::App* app) const override;
  std::string make_option_desc(const CLI::Option* opt) const override;
  // In the list of commands: the first sentence of each (`gouge COMMAND --help` has the rest).
  std::string make_subcommand(const CLI::App* sub) const override;
};

// Every line of `text` longer than `width` broken at spaces into lines of at most `width`
// characters (a longer word stays whole), continued at its indentation; a line that fits stays
// as it is (a layout made by hand).
std::string wrap_text(const std::string& text, std::size_t width);

}  // namespace gouge::cli
