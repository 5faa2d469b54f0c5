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

// A value as TOML writes it: floats with every digit needed to read back the same double
// (and always with a '.' or exponent, so that they stay floats), strings quoted and escaped.
std::string format_toml_value(const ConfigValue& value);

}  // namespace gouge
