#pragma once
// The one table of every configuration key: its TOML table and name (= the struct field's
// name), type, unit, allowed range and meaning, and how to read and write it in a
// SimulationConfig. Parsing, validation, the resolved-config writer and docs/config.md are all
// driven by it, so they cannot disagree.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/simulation_config.h"

namespace gouge {

enum class ConfigValueType { real, integer, boolean, text, choice };

// Name of a value type as the documentation and error messages say it ("float", ...).
std::string_view config_type_name(ConfigValueType type);

// An allowed interval for a number; a missing end is unbounded.
struct NumericRange {
  std::optional<double> low;
  bool low_inclusive = true;
  std::optional<double> high;
  bool high_inclusive = true;

  bool contains(double value) const;
  // "> 0", ">= 0", "(-1, 0.5)", "(0, 1]", or "any" when unbounded.
  std::string describe() const;
};

// Where a number is plausible: outside it, the value is far more likely a unit slip (15 for
// 15 MPa, 500 for 500 um) than meant, and parsing refuses it unless the key is named in
// checks.allow_implausible. Inside the hard `range` of its key; both ends inclusive; a missing
// end leaves only the hard range's end. `zero_means_auto`: 0 ("derive it", "off") is always
// plausible. `percent`: a dimensionless fraction, so that 50 is suggested as 0.5 (50 %).
struct PlausibleRange {
  std::optional<double> low;
  std::optional<double> high;
  bool zero_means_auto = false;
  bool percent = false;

  bool active() const { return low.has_value() || high.has_value(); }
  bool contains(double value) const;
};

using ConfigValue = std::variant<double, std::int64_t, bool, std::string>;

struct ConfigKey {
  std::string_view table;  // "" for a top-level key
  std::string_view name;
  ConfigValueType type;
  std::string_view unit;   // "" when dimensionless
  NumericRange range;      // real and integer keys
  std::vector<std::string> choices;  // choice keys: the allowed strings
  std::string_view doc;    // one line: meaning, and what 0 means for an "auto" value
  std::function<ConfigValue(const SimulationConfig&)> get;
  // The value must already have the key's type (integer for integer keys, ...) and lie in
  // range; the parser checks both before calling.
  std::function<void(SimulationConfig&, const ConfigValue&)> set;
  PlausibleRange plausible;  // real and integer keys; none (inactive) for counts and choices

  std::string full_name() const;  // "table.name", or "name" for a top-level key
};

struct ConfigTable {
  std::string_view name;
  std::string_view doc;
};

// The tables in the order they are written and documented.
const std::vector<ConfigTable>& config_tables();
// Every key, grouped by table in the order of config_tables(), top-level keys first.
const std::vector<ConfigKey>& config_keys();
// nullptr when there is no such key.
const ConfigKey* find_config_key(std::string_view full_name);

// The key that names the keys whose implausible values are meant (a comma-separated list).
inline constexpr std::string_view kAllowImplausibleKey = "checks.allow_implausible";

// The keys, in table order, whose value in `config` is outside their plausible range: what
// the resolved configuration writes as checks.allow_implausible, so that it reads back.
std::vector<std::string> implausible_keys(const SimulationConfig& config);

// "1e3 .. 1e10 Pa": the plausible range of a ranged key, its missing ends from the hard range;
// "(or 0)" added where 0 means "auto" or "off".
std::string describe_plausible(const ConfigKey& key, bool with_unit = true);

// Why `value` of `key` (outside its hard or plausible range) is likely a slip, and what was
// probably meant: "did you mean 15e6 (15 MPa)?", or "" when no unit prefix (kPa, MPa, um,
// mm, g/cm^3, %, ...) brings the number into the plausible (and the allowed) range.
std::string plausible_guess(const ConfigKey& key, double value);

// A number as a person reads it in a message: "15", "2650", "0.5", "1.5e-7".
std::string human_number(double value);

// A value as TOML writes it: floats with every digit needed to read back the same double
// (and always with a '.' or exponent, so that they stay floats), strings quoted and escaped.
std::string format_toml_value(const ConfigValue& value);

}  // namespace gouge
