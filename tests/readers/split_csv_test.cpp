// The one CSV splitter (readers::split_csv) that timeseries.csv, the CSV reader, the paper's
// tables and the analysis tables all use: commas, trimmed fields, CRLF, quoted fields.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/readers/text_file.h"

namespace gouge::readers {
namespace {

std::vector<std::string> fields(std::string_view line) {
  const auto v = split_csv(line);
  return {v.begin(), v.end()};
}

TEST(SplitCsv, commas_trimmed_fields_and_empty_fields) {
  EXPECT_EQ(fields("a,b ,  c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(fields("1,,3,"), (std::vector<std::string>{"1", "", "3", ""}));
  EXPECT_EQ(fields(""), (std::vector<std::string>{""}));
}

TEST(SplitCsv, crlf_line_end_is_not_part_of_the_last_field) {
  EXPECT_EQ(fields("step,friction\r"), (std::vector<std::string>{"step", "friction"}));
}

TEST(SplitCsv, quoted_field_keeps_its_commas_and_loses_its_quotes) {
  EXPECT_EQ(fields("om014,\"as printed, probably 0.0139\",1"),
            (std::vector<std::string>{"om014", "as printed, probably 0.0139", "1"}));
  EXPECT_EQ(fields(" \"x\" ,y"), (std::vector<std::string>{"x", "y"}));
}

}  // namespace
}  // namespace gouge::readers
