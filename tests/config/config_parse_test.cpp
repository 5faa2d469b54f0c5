#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/error.h"
#include "io/config_schema.h"
#include "io/config_toml.h"
#include "same_config.h"
#include "temp_folder.h"

namespace gouge {
namespace {

using test::expect_same_config;

TEST(ConfigParse, EmptyTextGivesTheBuiltInDefault) {
  expect_same_config(parse_config_text("", "<default>"), SimulationConfig{});
}

TEST(ConfigParse, OverridesApplyToTheDefault) {
  const auto config = parse_config_text(
      "", "<default>",
      {"loading.normal_stress_pa=30e6", "psd.kind=power_law", "seed=7", "output.progress=false",
       "cell.particles = 1200"});
  SimulationConfig expected;
  expected.loading.normal_stress_pa = 30e6;
  expected.psd.kind = PsdKind::power_law;
  expected.seed = 7;
  expected.output.progress = false;
  expected.cell.particles = 1200;
  expect_same_config(config, expected);
}

TEST(ConfigParse, QuotedAndUnquotedStringOverridesAgree) {
  const auto quoted = parse_config_text("", "<default>", {"contact.model=\"linear\""});
  const auto unquoted = parse_config_text("", "<default>", {"contact.model=linear"});
  EXPECT_EQ(quoted.contact.model, ContactModel::linear);
  EXPECT_EQ(unquoted.contact.model, ContactModel::linear);
}

TEST(ConfigParse, SnapshotEveryStrainFromTheFileAndFromSet) {
  EXPECT_EQ(SimulationConfig{}.output.snapshot_every_strain, 0.0);
  EXPECT_EQ(parse_config_text("[output]\nsnapshot_every_strain = 0.05\n", "run.toml").output.snapshot_every_strain,
            0.05);
  EXPECT_EQ(parse_config_text("", "<default>", {"output.snapshot_every_strain=0.1"}).output.snapshot_every_strain,
            0.1);
}

TEST(ConfigParse, FileValuesReplaceDefaultsAndOverridesReplaceFileValues) {
  const auto config = parse_config_text(R"(
seed = 3
[material]
friction = 0.3
restitution = 0.8
[contact]
model = "linear"
damping = "liggghts"
[cell]
particles = 500
periodic_y = true
)",
                                        "test.toml", {"material.friction=0.6"});
  SimulationConfig expected;
  expected.seed = 3;
  expected.material.friction = 0.6;
  expected.material.restitution = 0.8;
  expected.contact.model = ContactModel::linear;
  expected.contact.damping = DampingCalibration::liggghts;
  expected.cell.particles = 500;
  expected.cell.periodic_y = true;
  expect_same_config(config, expected);
}

TEST(ConfigParse, DottedKeysAtTopLevelAreTheSameAsTables) {
  const auto config = parse_config_text("loading.normal_stress_pa = 5e6\n", "test.toml");
  EXPECT_EQ(config.loading.normal_stress_pa, 5e6);
}

TEST(ConfigParse, FloatKeysAcceptIntegers) {
  const auto config = parse_config_text("[loading]\nnormal_stress_pa = 15000000\n", "test.toml");
  EXPECT_EQ(config.loading.normal_stress_pa, 15e6);
}

TEST(ConfigParse, IntegerKeysAcceptWholeNumberFloats) {
  const auto config = parse_config_text("[cell]\nparticles = 1e4\n", "test.toml");
  EXPECT_EQ(config.cell.particles, 10000);
}

TEST(ConfigParse, ParsesAConfigFileFromDisk) {
  test::TempFolder folder;
  const auto file = folder.write("run.toml", "[run]\nshear_strain = 1.5\n");
  EXPECT_EQ(parse_config_toml(file).run.shear_strain, 1.5);
  EXPECT_EQ(parse_config_toml(file, {"run.shear_strain=2"}).run.shear_strain, 2.0);
}

TEST(ConfigParse, RelativePsdFileIsResolvedAgainstTheConfigFolder) {
  test::TempFolder folder;
  folder.write("sizes/list.txt", "3e-4\n4e-4\n");
  const auto file = folder.write("setup/run.toml", "[psd]\nkind = \"file\"\nfile = \"../sizes/list.txt\"\n");
  const auto config = parse_config_toml(file);
  const auto expected = std::filesystem::absolute(folder.path() / "sizes" / "list.txt").lexically_normal();
  EXPECT_EQ(config.psd.file, expected.string());
  EXPECT_TRUE(std::filesystem::path(config.psd.file).is_absolute());
}

TEST(ConfigParse, AbsolutePsdFileIsKept) {
  test::TempFolder folder;
  const auto list = folder.write("list.txt", "3e-4\n");
  const auto absolute = std::filesystem::absolute(list).lexically_normal().string();
  const auto config = parse_config_text(
      "[psd]\nkind = \"file\"\nfile = \"" + absolute + "\"\n", "/somewhere/else/run.toml");
  EXPECT_EQ(config.psd.file, absolute);
}

TEST(ConfigParse, RelativePsdFileInAnOverrideIsResolvedAgainstTheWorkingDirectory) {
  const auto config = parse_config_text("", "/elsewhere/run.toml", {"psd.file=sizes/list.txt"});
  EXPECT_EQ(config.psd.file,
            (std::filesystem::current_path() / "sizes" / "list.txt").lexically_normal().string());
}

TEST(ConfigParse, ExampleOfTheReferenceIsAValidConfiguration) {
  const auto config = parse_config_text(config_example_toml(), "example.toml");
  EXPECT_EQ(config.psd.kind, PsdKind::power_law);
  EXPECT_EQ(config.loading.normal_stress_pa, 30e6);
  EXPECT_EQ(config.cell.particles, 8000);
}

TEST(ConfigSchema, EveryKeyNameIsUniqueAndRangesHoldTheirDefaults) {
  const SimulationConfig defaults;
  std::set<std::string> names;
  for (const auto& key : config_keys()) {
    EXPECT_TRUE(names.insert(key.full_name()).second) << key.full_name();
    EXPECT_FALSE(key.doc.empty()) << key.full_name();
    const auto value = key.get(defaults);
    if (const auto* real = std::get_if<double>(&value)) {
      EXPECT_TRUE(key.range.contains(*real)) << key.full_name();
    }
    if (const auto* integer = std::get_if<std::int64_t>(&value)) {
      EXPECT_TRUE(key.range.contains(static_cast<double>(*integer))) << key.full_name();
    }
  }
  // 53 fields and checks.allow_implausible (not a field: config_plausible_test.cpp).
  EXPECT_EQ(names.size(), 83u) << "a field was added: add it to the schema and to same_config.h";
}

TEST(ConfigSchema, RangesDescribeThemselvesAsWritten) {
  EXPECT_EQ(find_config_key("material.poisson_ratio")->range.describe(), "(-1, 0.5)");
  EXPECT_EQ(find_config_key("material.restitution")->range.describe(), "(0, 1]");
  EXPECT_EQ(find_config_key("material.friction")->range.describe(), ">= 0");
  EXPECT_EQ(find_config_key("loading.normal_stress_pa")->range.describe(), "> 0");
  EXPECT_EQ(find_config_key("psd.file")->range.describe(), "any");
}

}  // namespace
}  // namespace gouge
