#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <toml++/toml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/config_schema.h"
#include "io/config_toml.h"
#include "same_config.h"
#include "temp_folder.h"

namespace gouge {
namespace {

using ::testing::HasSubstr;
using test::expect_same_config;

// Every field away from its default, with floats that need all 17 digits.
SimulationConfig config_with_every_field_changed(const std::string& psd_file) {
  SimulationConfig c;
  c.seed = 9223372036854775807ull;
  c.material = {2500.5, 29e9, 0.1 + 0.2, 1.0 / 3.0, 0.05, 0.123456789012345678};
  c.contact = {ContactModel::linear, DampingCalibration::liggghts, 1.2345e7, 0.3};
  c.psd.kind = PsdKind::file;
  c.psd.mean_diameter_m = 254e-6;
  c.psd.std_diameter_m = 2.0 / 3.0 * 1e-5;
  c.psd.truncation_sigmas = 2.5;
  c.psd.min_diameter_m = 1.1e-4;
  c.psd.max_diameter_m = 1.7e-3;
  c.psd.fractal_dimension = 2.58;
  c.psd.file = psd_file;
  c.cell = {1234, 20.5, 8.25, true, 0.3141592653589793};
  c.plates = {6e-4, 0.15, 0.25};
  c.loading = {5e6, 1e-4, 0.01, 4.0, 3e9, 500.0, 1.5, 0.01, 1000, 300000};
  c.run = {1.25, 4.9e-8, 0.15, 0.2, 3, 0.05};
  c.output = {100, 5000, 0.1 + 0.05, 0.25, false, 10000, true, false};
  return c;
}

TEST(ConfigResolved, DefaultWritesAndParsesBackIdentically) {
  const SimulationConfig defaults;
  expect_same_config(parse_config_text(config_to_toml(defaults), "resolved.toml"), defaults);
}

TEST(ConfigResolved, EveryFieldChangedWritesAndParsesBackIdentically) {
  test::TempFolder folder;
  const auto list = folder.write("sizes with \"quotes\" and \\.txt", "3e-4\n");
  const auto config = config_with_every_field_changed(std::filesystem::absolute(list).string());
  const auto text = config_to_toml(config);
  expect_same_config(parse_config_text(text, "resolved.toml"), config);
  // Writing the parsed configuration again gives the same text.
  EXPECT_EQ(config_to_toml(parse_config_text(text, "resolved.toml")), text);
}

TEST(ConfigResolved, EveryKeyIsWrittenOnceWithItsUnitAndMeaning) {
  const auto text = config_to_toml(SimulationConfig{});
  for (const auto& key : config_keys()) {
    // (within the key's own table: two tables may have keys of one name, such as kind)
    const std::string table = key.full_name().substr(0, key.full_name().size() - std::string(key.name).size());
    const auto table_start = table.empty() ? 0 : text.find(fmt::format("\n[{}]\n", table.substr(0, table.size() - 1)));
    ASSERT_NE(table_start, std::string::npos) << key.full_name();
    const auto line_start = text.find(fmt::format("\n{} = ", key.name), table_start);
    ASSERT_NE(line_start, std::string::npos) << key.full_name();
    const auto line = text.substr(line_start + 1, text.find('\n', line_start + 1) - line_start - 1);
    EXPECT_THAT(line, HasSubstr("# ")) << line;
    EXPECT_THAT(line, HasSubstr(std::string(key.doc))) << line;
    if (!key.unit.empty()) {
      EXPECT_THAT(line, HasSubstr(fmt::format("[{}]", key.unit))) << line;
    }
  }
  EXPECT_THAT(text, HasSubstr("normal_stress_pa = 1.5e7 "));
  EXPECT_THAT(text, HasSubstr("kind = \"gaussian\""));
  EXPECT_THAT(text, HasSubstr("particles = 4800 "));
}

TEST(ConfigResolved, FloatsAreWrittenAsFloatsWithTheShortestExactDigits) {
  EXPECT_EQ(format_toml_value(2650.0), "2650.0");
  EXPECT_EQ(format_toml_value(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_toml_value(0.25), "0.25");
  EXPECT_EQ(format_toml_value(5e-4), "5e-4");
  EXPECT_EQ(format_toml_value(22e9), "2.2e10");
  EXPECT_EQ(format_toml_value(-4.4e-5), "-4.4e-5");
  for (const double awkward : {1.0 / 3.0 * 1e-6, 0.1 + 0.2, 2.0 / 7.0, 1e300 / 3.0, 2.2250738585072014e-308,
                               -1.7976931348623157e308, 123456.789, 0.000999}) {
    const auto text = format_toml_value(awkward);
    const auto parsed = toml::parse("v = " + text);
    ASSERT_TRUE(parsed["v"].is_floating_point()) << text;
    EXPECT_EQ(parsed["v"].value<double>(), awkward) << text;
  }
  EXPECT_EQ(format_toml_value(0.0), "0.0");
  EXPECT_EQ(format_toml_value(std::int64_t{42}), "42");
  EXPECT_EQ(format_toml_value(std::string("a\"b\\c")), "\"a\\\"b\\\\c\"");
}

TEST(ConfigReference, DocsConfigMdIsTheGeneratedReference) {
  const auto path = std::filesystem::path(GOUGE_SOURCE_DIR) / "docs" / "config.md";
  const auto generated = config_reference_markdown();
  if (std::getenv("GOUGE_UPDATE_DOCS")) std::ofstream(path) << generated;
  std::ifstream in(path);
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), generated)
      << "docs/config.md is stale: run GOUGE_UPDATE_DOCS=1 build/tests/test_config "
         "--gtest_filter='*Reference*'";
}

TEST(ConfigReference, DocumentsEveryKeyWithItsDefaultAndRange) {
  const auto markdown = config_reference_markdown();
  for (const auto& table : config_tables()) EXPECT_THAT(markdown, HasSubstr(fmt::format("## [{}]", table.name)));
  EXPECT_THAT(markdown, HasSubstr("| `normal_stress_pa` | float | `1.5e7` | Pa | > 0 |"));
  EXPECT_THAT(markdown, HasSubstr("| `poisson_ratio` | float | `0.25` | - | (-1, 0.5) |"));
  EXPECT_THAT(markdown, HasSubstr("| `particles` | integer | `4800` | - | >= 1 |"));
  EXPECT_THAT(markdown, HasSubstr("`\"gaussian\"`, `\"power_law\"`, `\"file\"`"));
  EXPECT_THAT(markdown, HasSubstr(std::string(config_example_toml())));
}

}  // namespace
}  // namespace gouge
