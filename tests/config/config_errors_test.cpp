#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "io/config_toml.h"
#include "temp_folder.h"

namespace gouge {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// The message of the gouge::Error that parsing throws ("" if it does not throw).
std::string error_of(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config_text(toml, "run.toml", overrides);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(ConfigErrors, UnknownKeyNamesFileLineAndSuggestsTheClosestKey) {
  const auto message = error_of("[material]\nfriction = 0.5\ndensity = 2650\n");
  EXPECT_THAT(message, AllOf(HasSubstr("run.toml:3:1"), HasSubstr("unknown key material.density"),
                             HasSubstr("did you mean material.density_kg_m3?")));
}

TEST(ConfigErrors, MisspeltKeySuggestsTheKeyWithinFewEdits) {
  EXPECT_THAT(error_of("[loading]\nnormal_stres_pa = 1e6\n"),
              HasSubstr("did you mean loading.normal_stress_pa?"));
}

TEST(ConfigErrors, KeyInTheWrongTableSuggestsItsTable) {
  EXPECT_THAT(error_of("[contact]\nfriction = 0.5\n"),
              AllOf(HasSubstr("unknown key contact.friction"), HasSubstr("did you mean material.friction?")));
  EXPECT_THAT(error_of("particles = 100\n"), HasSubstr("did you mean cell.particles?"));
  EXPECT_THAT(error_of("[output]\nseed = 3\n"),
              HasSubstr("did you mean the top-level key seed? it must come before the first [table]"));
}

TEST(ConfigErrors, UnknownTableNamesLineAndSuggestsTheClosestTable) {
  EXPECT_THAT(error_of("seed = 1\n\n[materials]\nfriction = 0.5\n"),
              AllOf(HasSubstr("run.toml:3:"), HasSubstr("unknown table [materials]"),
                    HasSubstr("did you mean [material]?")));
}

TEST(ConfigErrors, NothingCloseGivesNoSuggestion) {
  EXPECT_THAT(error_of("[cell]\nxyzzy_quux = 1\n"), Not(HasSubstr("did you mean")));
}

TEST(ConfigErrors, WrongTypeNamesKeyExpectedTypeAndWhatWasGiven) {
  EXPECT_THAT(error_of("[cell]\nparticles = \"many\"\n"),
              AllOf(HasSubstr("run.toml:2:1"),
                    HasSubstr("cell.particles: expected an integer, got string \"many\"")));
  EXPECT_THAT(error_of("[cell]\nparticles = 1.5\n"), HasSubstr("expected an integer, got float 1.5"));
  EXPECT_THAT(error_of("[loading]\nnormal_stress_pa = true\n"),
              HasSubstr("loading.normal_stress_pa: expected a number, got boolean true"));
  EXPECT_THAT(error_of("[output]\nprogress = 1\n"),
              HasSubstr("output.progress: expected true or false, got integer 1"));
  EXPECT_THAT(error_of("[psd]\nfile = 3\n"), HasSubstr("psd.file: expected a string, got integer 3"));
  EXPECT_THAT(error_of("[material]\nfriction = [0.5]\n"), HasSubstr("got an array"));
  EXPECT_THAT(error_of("material = 3\n"), HasSubstr("material: expected a table [material]"));
}

TEST(ConfigErrors, UnknownChoiceListsTheChoicesAndSuggestsOne) {
  EXPECT_THAT(error_of("[psd]\nkind = \"powerlaw\"\n"),
              AllOf(HasSubstr("psd.kind: expected one of \"gaussian\", \"power_law\", \"file\""),
                    HasSubstr("got \"powerlaw\""), HasSubstr("did you mean \"power_law\"?")));
}

TEST(ConfigErrors, NonFiniteNumbersAreRejected) {
  EXPECT_THAT(error_of("[loading]\nnormal_stress_pa = nan\n"), HasSubstr("expected a finite number"));
  EXPECT_THAT(error_of("[loading]\nnormal_stress_pa = inf\n"), HasSubstr("expected a finite number"));
}

struct ImpossibleValue {
  const char* toml;
  const char* expected;
};

class ConfigImpossibleValues : public ::testing::TestWithParam<ImpossibleValue> {};

TEST_P(ConfigImpossibleValues, AreRejectedNamingKeyAndAllowedRange) {
  EXPECT_THAT(error_of(GetParam().toml), HasSubstr(GetParam().expected)) << GetParam().toml;
}

INSTANTIATE_TEST_SUITE_P(
    Ranges, ConfigImpossibleValues,
    ::testing::Values(
        ImpossibleValue{"[psd]\nmean_diameter_m = -1e-4\n", "run.toml:2:1: psd.mean_diameter_m: must be > 0, got -1e-4"},
        ImpossibleValue{"[psd]\nmean_diameter_m = 0\n", "psd.mean_diameter_m: must be > 0, got 0.0"},
        ImpossibleValue{"[psd]\nmin_diameter_m = 0.0\n", "psd.min_diameter_m: must be > 0"},
        ImpossibleValue{"[plates]\nparticle_diameter_m = -1e-3\n", "plates.particle_diameter_m: must be >= 0"},
        ImpossibleValue{"[material]\npoisson_ratio = 0.5\n", "material.poisson_ratio: must be in (-1, 0.5), got 0.5"},
        ImpossibleValue{"[material]\npoisson_ratio = -1\n", "material.poisson_ratio: must be in (-1, 0.5)"},
        ImpossibleValue{"[material]\nrestitution = 0\n", "material.restitution: must be in (0, 1], got 0.0"},
        ImpossibleValue{"[material]\nrestitution = 1.01\n", "material.restitution: must be in (0, 1]"},
        ImpossibleValue{"[material]\nfriction = -0.1\n", "material.friction: must be >= 0, got -0.1"},
        ImpossibleValue{"[material]\ndensity_kg_m3 = 0\n", "material.density_kg_m3: must be > 0"},
        ImpossibleValue{"[psd]\nfractal_dimension = 0\n", "psd.fractal_dimension: must be > 0"},
        ImpossibleValue{"[cell]\nparticles = 0\n", "cell.particles: must be >= 1, got 0"},
        ImpossibleValue{"[run]\ntimestep_safety = 1.5\n", "run.timestep_safety: must be in (0, 1], got 1.5"},
        ImpossibleValue{"[run]\ntimestep_safety = 0\n", "run.timestep_safety: must be in (0, 1]"},
        ImpossibleValue{"[run]\nthreads = -2\n", "run.threads: must be in [0, 65536], got -2"},
        ImpossibleValue{"[loading]\nnormal_stress_pa = 0\n", "loading.normal_stress_pa: must be > 0"},
        ImpossibleValue{"[output]\nsnapshot_every_steps = -1\n", "output.snapshot_every_steps: must be >= 0"},
        ImpossibleValue{"[output]\nsnapshot_every_strain = -0.1\n", "output.snapshot_every_strain: must be >= 0, got -0.1"},
        ImpossibleValue{"[output]\ncheckpoint_every_steps = -100\n", "output.checkpoint_every_steps: must be >= 0"},
        ImpossibleValue{"[output]\ntimeseries_every_steps = 0\n", "output.timeseries_every_steps: must be >= 1"},
        ImpossibleValue{"seed = -1\n", "seed: must be >= 0, got -1"},
        ImpossibleValue{"[psd]\nstd_diameter_m = 6e-4\nmean_diameter_m = 5e-4\n",
                        "run.toml:2:1: psd.std_diameter_m = 6e-4 must be less than psd.mean_diameter_m = 5e-4"},
        ImpossibleValue{"[psd]\nstd_diameter_m = 3e-4\n", "could draw diameters <= 0"},
        ImpossibleValue{"[psd]\nkind = \"power_law\"\nmin_diameter_m = 2e-3\n",
                        "run.toml:3:1: psd.min_diameter_m = 2e-3 must be less than psd.max_diameter_m = 1e-3"},
        ImpossibleValue{"[psd]\nkind = \"file\"\n", "run.toml:2:1: psd.kind = \"file\" needs psd.file"}));

TEST(ConfigErrors, InconsistentValuesOfAnInactivePsdKindAreIgnored) {
  EXPECT_EQ(error_of("[psd]\nkind = \"gaussian\"\nmin_diameter_m = 2e-3\n"), "");
  EXPECT_EQ(error_of("[psd]\nkind = \"power_law\"\nstd_diameter_m = 6e-4\n"), "");
}

TEST(ConfigErrors, SyntaxErrorNamesLineAndColumn) {
  EXPECT_THAT(error_of("[cell]\nparticles = 10\nlength_x_diameters = = 3\n"),
              AllOf(HasSubstr("run.toml:3:"), HasSubstr("TOML syntax error")));
  EXPECT_THAT(error_of("[cell]\nparticles = 1\nparticles = 2\n"), HasSubstr("run.toml:3:"));
}

TEST(ConfigErrors, MissingConfigFileIsNamed) {
  try {
    parse_config_toml("/nonexistent/folder/run.toml");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr("/nonexistent/folder/run.toml: configuration file not found"));
  }
}

TEST(ConfigErrors, OverrideOfAnUnknownKeyNamesTheOverride) {
  EXPECT_THAT(error_of("", {"loading.normal_stres_pa=30e6"}),
              AllOf(HasSubstr("--set loading.normal_stres_pa=30e6: unknown key loading.normal_stres_pa"),
                    HasSubstr("did you mean loading.normal_stress_pa?")));
  EXPECT_THAT(error_of("", {"bogus.key=1"}), HasSubstr("--set bogus.key=1: unknown key bogus.key"));
}

TEST(ConfigErrors, OverrideWithAWrongValueNamesTheOverride) {
  EXPECT_THAT(error_of("", {"cell.particles=many"}),
              HasSubstr("--set cell.particles=many: cell.particles: expected an integer, got string \"many\""));
  EXPECT_THAT(error_of("", {"loading.normal_stress_pa=-5"}),
              HasSubstr("--set loading.normal_stress_pa=-5: loading.normal_stress_pa: must be > 0"));
  EXPECT_THAT(error_of("", {"psd.kind=lognormal"}), HasSubstr("psd.kind: expected one of"));
  EXPECT_THAT(error_of("", {"psd.kind"}), HasSubstr("--set psd.kind: expected section.key=value"));
}

TEST(ConfigErrors, InconsistencyCausedByAnOverrideNamesTheOverride) {
  EXPECT_THAT(error_of("[psd]\nmean_diameter_m = 5e-4\n", {"psd.std_diameter_m=6e-4"}),
              HasSubstr("--set psd.std_diameter_m=6e-4: psd.std_diameter_m = 6e-4 must be less"));
}

TEST(ConfigErrors, MissingPsdFileIsNamedWithTheKeyThatSetIt) {
  test::TempFolder folder;
  const auto config = folder.write("run.toml", "[psd]\nkind = \"file\"\nfile = \"sizes.txt\"\n");
  try {
    parse_config_toml(config);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), AllOf(HasSubstr("run.toml:3:1: psd.file:"),
                                    HasSubstr((folder.path() / "sizes.txt").string()),
                                    HasSubstr("cannot open")));
  }
}

TEST(ConfigErrors, BadLineOfThePsdFileIsNamedFileColonLine) {
  test::TempFolder folder;
  folder.write("sizes.txt", "# diameters\n3e-4\n\n4e-4 5e-4\n");
  const auto config = folder.write("run.toml", "[psd]\nkind = \"file\"\nfile = \"sizes.txt\"\n");
  try {
    parse_config_toml(config);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr((folder.path() / "sizes.txt").string() + ":4: expected one diameter"));
  }
}

}  // namespace
}  // namespace gouge
