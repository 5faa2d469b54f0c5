// Plausible ranges: a value outside its key's plausible range (a likely unit slip: 15 for 15 MPa)
// is refused with what was probably meant, unless the key is named in checks.allow_implausible.
// The bound tests are generated from the schema table, so that a new ranged key is covered.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "campaign/campaign_file.h"
#include "core/error.h"
#include "io/config_schema.h"
#include "io/config_toml.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

std::string error_of(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config_text(toml, "run.toml", overrides);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

std::string assignment(const ConfigKey& key, double value) {
  if (key.type == ConfigValueType::integer)
    return fmt::format("{}={}", key.full_name(), static_cast<std::int64_t>(value));
  return fmt::format("{}={}", key.full_name(), format_toml_value(value));
}

// Other values a key's bound needs to be consistent with (the gaussian's std below its mean and
// mean - 2 std > 0): they are set explicitly and allowed, so that only the key under test
// decides. A new key whose bounds clash with a consistency rule fails below until it is added.
std::vector<std::string> context_for(const std::string& key, double value) {
  if (key == "psd.mean_diameter_m") return {"psd.std_diameter_m=0"};
  if (key == "psd.std_diameter_m" && value > 1e-4)
    return {"psd.mean_diameter_m=10", "psd.truncation_sigmas=1", "checks.allow_implausible=psd.mean_diameter_m"};
  return {};
}

struct BoundCase {
  const ConfigKey* key;
  double value;
  bool plausible;
  std::string what;  // "low bound", "just below the low bound", ...
};

std::vector<BoundCase> bound_cases() {
  std::vector<BoundCase> cases;
  for (const auto& key : config_keys()) {
    const PlausibleRange& p = key.plausible;
    if (!p.active()) continue;
    const bool integer = key.type == ConfigValueType::integer;
    const auto nudge = [&](double bound, int direction) {
      if (integer) return bound + direction;
      return bound + direction * (bound == 0.0 ? 1e-6 : std::abs(bound) * 1e-6);
    };
    if (p.low) {
      cases.push_back({&key, *p.low, true, "the low bound"});
      cases.push_back({&key, nudge(*p.low, +1), true, "just above the low bound"});
      cases.push_back({&key, nudge(*p.low, -1), false, "just below the low bound"});
    }
    if (p.high) {
      cases.push_back({&key, *p.high, true, "the high bound"});
      cases.push_back({&key, nudge(*p.high, -1), true, "just below the high bound"});
      cases.push_back({&key, nudge(*p.high, +1), false, "just above the high bound"});
    }
    if (p.zero_means_auto) {
      cases.push_back({&key, 0.0, true, "0 (auto)"});
      if (p.low && *p.low > 0) cases.push_back({&key, *p.low * 1e-3, false, "between 0 and the low bound"});
    }
  }
  return cases;
}

TEST(ConfigPlausible, EveryBoundOfEveryRangedKeyFromTheSchema) {
  const auto cases = bound_cases();
  ASSERT_GE(cases.size(), 150u);
  for (const BoundCase& c : cases) {
    const std::string name = c.key->full_name();
    SCOPED_TRACE(fmt::format("{} = {} ({})", name, format_toml_value(c.value), c.what));
    ASSERT_TRUE(c.key->range.contains(c.value)) << "a plausible bound must lie inside the allowed range";
    std::vector<std::string> overrides = context_for(name, c.value);
    overrides.push_back(assignment(*c.key, c.value));
    const std::string refused = error_of("", overrides);
    if (c.plausible) {
      EXPECT_EQ(refused, "");
      continue;
    }
    EXPECT_THAT(refused, AllOf(HasSubstr(fmt::format("--set {}: {} = ", overrides.back(), name)),
                               HasSubstr(" the plausible range "), HasSubstr(describe_plausible(*c.key)),
                               HasSubstr(std::string(kAllowImplausibleKey)),
                               HasSubstr("--allow-implausible " + name)));
    const bool below = c.value < c.key->plausible.low.value_or(-std::numeric_limits<double>::infinity());
    EXPECT_THAT(refused, HasSubstr(below ? "below" : "above"));
    // Insisting takes it, from --set and from the file.
    overrides.push_back(fmt::format("{}={}", kAllowImplausibleKey, name));
    EXPECT_EQ(error_of("", overrides), "");
    overrides.pop_back();
    EXPECT_EQ(error_of(fmt::format("[checks]\nallow_implausible = \"{}\"\n", name), overrides), "");
  }
}

TEST(ConfigPlausible, EveryRangeIsInsideTheAllowedRangeAndHoldsItsDefault) {
  const SimulationConfig defaults;
  int ranged = 0;
  for (const auto& key : config_keys()) {
    const PlausibleRange& p = key.plausible;
    if (!p.active()) continue;
    ++ranged;
    SCOPED_TRACE(key.full_name());
    EXPECT_TRUE(key.type == ConfigValueType::real || key.type == ConfigValueType::integer);
    // Each plausible end narrows the allowed range (else the allowed one already says it).
    if (p.low) {
      EXPECT_TRUE(key.range.contains(*p.low));
      EXPECT_TRUE(!key.range.low || *p.low > *key.range.low);
    }
    if (p.high) {
      EXPECT_TRUE(key.range.contains(*p.high));
      EXPECT_TRUE(!key.range.high || *p.high < *key.range.high);
    }
    if (p.low && p.high) {
      EXPECT_LT(*p.low, *p.high);
    }
    const ConfigValue value = key.get(defaults);
    EXPECT_TRUE(p.contains(std::holds_alternative<double>(value) ? std::get<double>(value)
                                                                 : static_cast<double>(std::get<std::int64_t>(value))));
  }
  EXPECT_EQ(ranged, 52);
  EXPECT_TRUE(implausible_keys(defaults).empty());
}

// Every key with a physical unit has a plausible range, but for the listed ones whose allowed
// range is already the plausible one (fractions of a diameter in [0, 1)).
TEST(ConfigPlausible, EveryPhysicalKeyIsRanged) {
  const std::vector<std::string> allowed_range_suffices = {"plates.jitter_xy_fraction",
                                                           "plates.jitter_z_fraction"};
  for (const auto& key : config_keys()) {
    if (key.type != ConfigValueType::real) continue;
    const bool exempt = std::find(allowed_range_suffices.begin(), allowed_range_suffices.end(),
                                  key.full_name()) != allowed_range_suffices.end();
    EXPECT_NE(key.plausible.active(), exempt) << key.full_name();
  }
}

TEST(ConfigPlausible, NormalStressInMegapascalsSuggestsPascals) {
  EXPECT_THAT(error_of("", {"loading.normal_stress_pa=15"}),
              HasSubstr("--set loading.normal_stress_pa=15: loading.normal_stress_pa = 15: below the plausible "
                        "range 1e3 .. 1e10 Pa; did you mean 15e6 (15 MPa)? To insist, name the key in "
                        "checks.allow_implausible (gouge run --allow-implausible loading.normal_stress_pa)"));
  EXPECT_THAT(error_of("[loading]\nnormal_stress_pa = 30\n"),
              HasSubstr("run.toml:2:1: loading.normal_stress_pa = 30: below the plausible range 1e3 .. 1e10 Pa; "
                        "did you mean 30e6 (30 MPa)?"));
  EXPECT_THAT(error_of("", {"loading.normal_stress_pa=15e12"}),
              AllOf(HasSubstr("= 1.5e13: above the plausible range"), Not(HasSubstr("did you mean"))));
}

TEST(ConfigPlausible, OtherUnitSlipsSuggestWhatWasMeant) {
  EXPECT_THAT(error_of("", {"psd.mean_diameter_m=500"}),
              HasSubstr("psd.mean_diameter_m = 500: above the plausible range 1e-6 .. 1 m; did you mean 500e-6 "
                        "(500 um)?"));
  EXPECT_THAT(error_of("[material]\ndensity_kg_m3 = 2.65\n"),
              HasSubstr("run.toml:2:1: material.density_kg_m3 = 2.65: below the plausible range 100 .. 3e4 kg/m^3; "
                        "did you mean 2650 (2.65 g/cm^3)?"));
  EXPECT_THAT(error_of("", {"material.shear_modulus_pa=22"}), HasSubstr("did you mean 22e9 (22 GPa)?"));
  EXPECT_THAT(error_of("", {"material.friction=50"}), HasSubstr("did you mean 0.5 (50 %)?"));
  // A slip that makes values inconsistent too is reported as the slip.
  EXPECT_THAT(error_of("", {"psd.std_diameter_m=44"}),
              AllOf(HasSubstr("psd.std_diameter_m = 44: above the plausible range 0 .. 1 m; did you mean 44e-6 "
                              "(44 um)?"),
                    Not(HasSubstr("must be less than"))));
  // Outside the allowed range the guess is added to the error, which insisting does not lift.
  EXPECT_THAT(error_of("", {"material.restitution=50"}),
              HasSubstr("material.restitution: must be in (0, 1], got 50.0; did you mean 0.5 (50 %)?"));
  EXPECT_THAT(error_of("", {"material.restitution=1.01"}), Not(HasSubstr("did you mean")));
}

TEST(ConfigPlausible, InertialNumberOutOfRangeHasNoUnitToGuess) {
  const std::string message = error_of("", {"loading.inertial_number=5"});
  EXPECT_THAT(message, HasSubstr("loading.inertial_number = 5: above the plausible range 1e-8 .. 1. To insist,"));
  EXPECT_THAT(message, Not(HasSubstr("did you mean")));
}

TEST(ConfigPlausible, InsistingTakesTheValueButNotAnImpossibleOne) {
  EXPECT_EQ(parse_config_text("", "<t>", {"loading.normal_stress_pa=15", "checks.allow_implausible=loading.normal_stress_pa"})
                .loading.normal_stress_pa,
            15.0);
  // Several keys in one list (commas and/or spaces); the file's and --set's lists add up.
  const auto config = parse_config_text(
      "[loading]\nnormal_stress_pa = 15\n[psd]\nmean_diameter_m = 2\nstd_diameter_m = 0.1\n"
      "[checks]\nallow_implausible = \"loading.normal_stress_pa, psd.mean_diameter_m\"\n",
      "run.toml", {"loading.inertial_number=5", "checks.allow_implausible=loading.inertial_number"});
  EXPECT_EQ(config.loading.normal_stress_pa, 15.0);
  EXPECT_EQ(config.psd.mean_diameter_m, 2.0);
  EXPECT_EQ(config.loading.inertial_number, 5.0);
  // The allowed range holds even so.
  EXPECT_THAT(error_of("", {"checks.allow_implausible=loading.normal_stress_pa", "loading.normal_stress_pa=-5"}),
              HasSubstr("loading.normal_stress_pa: must be > 0, got -5.0"));
  // Allowing one key does not allow another.
  EXPECT_THAT(error_of("", {"checks.allow_implausible=psd.mean_diameter_m", "loading.normal_stress_pa=15"}),
              HasSubstr("loading.normal_stress_pa = 15: below"));
}

TEST(ConfigPlausible, TheListNamesOnlyRangedKeys) {
  EXPECT_THAT(error_of("", {"checks.allow_implausible=loading.normal_stres_pa"}),
              HasSubstr("--set checks.allow_implausible=loading.normal_stres_pa: checks.allow_implausible: unknown "
                        "key loading.normal_stres_pa (did you mean loading.normal_stress_pa?)"));
  EXPECT_THAT(error_of("[checks]\nallow_implausible = \"cell.particles\"\n"),
              HasSubstr("run.toml:2:1: checks.allow_implausible: cell.particles has no plausible range"));
  EXPECT_THAT(error_of("[checks]\nallow_implausible = [\"loading.normal_stress_pa\"]\n"),
              HasSubstr("checks.allow_implausible: expected a string, got an array"));
}

TEST(ConfigPlausible, TheResolvedConfigurationListsItsImplausibleValuesAndReadsBack) {
  const auto insisted =
      parse_config_text("", "<t>", {"loading.normal_stress_pa=15", "checks.allow_implausible=loading.normal_stress_pa"});
  SimulationConfig resolved = insisted;
  resolved.run.timestep_s = 0.5;  // as if derived (from allowed inputs), and outside its range too
  const std::string text = config_to_toml(resolved);
  EXPECT_THAT(text, HasSubstr("\n[checks]\nallow_implausible = \"loading.normal_stress_pa, run.timestep_s\""));
  const auto back = parse_config_text(text, "config.toml");
  EXPECT_EQ(back.loading.normal_stress_pa, 15.0);
  EXPECT_EQ(back.run.timestep_s, 0.5);
  EXPECT_EQ(config_to_toml(back), text);
  // A plausible configuration lists none, whatever it allowed.
  EXPECT_THAT(config_to_toml(parse_config_text("", "<t>", {"checks.allow_implausible=loading.normal_stress_pa"})),
              HasSubstr("\nallow_implausible = \"\""));
}

// Every configuration in examples/ (and every run of every campaign there, with its --set
// overrides) is within the plausible ranges.
TEST(ConfigPlausible, EveryExampleIsPlausible) {
  int configs = 0, campaigns = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(GOUGE_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const std::string name = entry.path().filename().string();
    if (name.rfind("campaign", 0) == 0) {
      campaign::CampaignSpec spec;
      ASSERT_NO_THROW(spec = campaign::read_campaign_file(entry.path()));
      for (const auto& run : spec.runs) {
        const auto config = parse_config_toml(run.config, run.overrides);
        EXPECT_TRUE(implausible_keys(config).empty()) << run.name;
      }
      ++campaigns;
    } else {
      SimulationConfig config;
      ASSERT_NO_THROW(config = parse_config_toml(entry.path()));
      // (ESyS-Particle's rot_compress is in its dimensionless units: its values outside the SI
      // ranges are named in its checks.allow_implausible, or it would not have parsed)
      if (name != "esys_rot_compress.toml") {
        EXPECT_TRUE(implausible_keys(config).empty()) << name;
      }
      ++configs;
    }
  }
  EXPECT_GE(configs, 17);
  EXPECT_GE(campaigns, 7);
}

}  // namespace
}  // namespace gouge
