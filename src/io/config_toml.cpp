#include "io/config_toml.h"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/closest_name.h"
#include "io/config_schema.h"
#include "io/diameter_file.h"
#include "io/readers/text_file.h"

namespace gouge {

namespace {

bool is_table_name(std::string_view name) {
  for (const auto& table : config_tables())
    if (table.name == name) return true;
  return false;
}

std::string describe_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return fmt::format("string \"{}\"", node.as_string()->get());
    case toml::node_type::integer: return fmt::format("integer {}", node.as_integer()->get());
    case toml::node_type::floating_point:
      return fmt::format("float {}", format_toml_value(node.as_floating_point()->get()));
    case toml::node_type::boolean: return fmt::format("boolean {}", node.as_boolean()->get());
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += fmt::format("{}\"{}\"", text.empty() ? "" : ", ", name);
  return text;
}

std::string expected_text(const ConfigKey& key) {
  switch (key.type) {
    case ConfigValueType::real: return "a number";
    case ConfigValueType::integer: return "an integer";
    case ConfigValueType::boolean: return "true or false";
    case ConfigValueType::text: return "a string";
    case ConfigValueType::choice: return "one of " + quoted_list(key.choices);
  }
  return "?";
}

// " (did you mean table.key?)" for a key that does not exist, or "".
std::string key_suggestion(std::string_view table, std::string_view name) {
  std::vector<std::string> same_table;
  for (const auto& key : config_keys())
    if (key.table == table) same_table.emplace_back(key.name);
  if (auto guess = closest_name(name, same_table))
    return fmt::format(" (did you mean {}?)", table.empty() ? *guess : fmt::format("{}.{}", table, *guess));
  for (const auto& key : config_keys()) {  // the right name in the wrong table
    if (key.name != name) continue;
    if (key.table.empty())
      return fmt::format(" (did you mean the top-level key {}? it must come before the first [table])", key.name);
    return fmt::format(" (did you mean {}?)", key.full_name());
  }
  std::vector<std::string> all;
  for (const auto& key : config_keys()) all.push_back(key.full_name());
  const std::string typed = table.empty() ? std::string(name) : fmt::format("{}.{}", table, name);
  if (auto guess = closest_name(typed, all)) return fmt::format(" (did you mean {}?)", *guess);
  return "";
}

std::string table_suggestion(std::string_view name) {
  std::vector<std::string> tables;
  for (const auto& table : config_tables()) tables.emplace_back(table.name);
  if (auto guess = closest_name(name, tables)) return fmt::format(" (did you mean [{}]?)", *guess);
  return "";
}

bool is_integral_int64(double value) {
  // 2^63 is exact in double; every integral double in [-2^63, 2^63) fits an int64.
  return std::trunc(value) == value && value >= -9223372036854775808.0 &&
         value < 9223372036854775808.0;
}

// Builds a configuration from TOML documents and overrides, remembering where each key was
// set so that a message about inconsistent values can point at the line to change.
class ConfigBuilder {
 public:
  explicit ConfigBuilder(std::string source_name) : source_name_(std::move(source_name)) {}

  void apply_document(const toml::table& root, const std::filesystem::path& base_folder) {
    for (auto&& [toml_key, node] : root) {
      const std::string name(toml_key.str());
      const std::string where = location(toml_key.source());
      if (const ConfigKey* key = find_config_key(name); key && key->table.empty()) {
        set(*key, node, where, base_folder);
      } else if (is_table_name(name)) {
        const toml::table* table = node.as_table();
        if (!table)
          throw Error(fmt::format("{}: {}: expected a table [{}], got {}", where, name, name,
                                  describe_node(node)));
        for (auto&& [inner_key, inner_node] : *table) {
          const std::string inner_where = location(inner_key.source());
          const std::string full = fmt::format("{}.{}", name, inner_key.str());
          const ConfigKey* inner = find_config_key(full);
          if (!inner)
            throw Error(fmt::format("{}: unknown key {}{}", inner_where, full,
                                    key_suggestion(name, inner_key.str())));
          set(*inner, inner_node, inner_where, base_folder);
        }
      } else if (node.is_table()) {
        throw Error(fmt::format("{}: unknown table [{}]{}", where, name, table_suggestion(name)));
      } else {
        throw Error(fmt::format("{}: unknown key {}{}", where, name, key_suggestion("", name)));
      }
    }
  }

  void apply_override(const std::string& text) {
    const std::string where = fmt::format("--set {}", text);
    const auto equals = text.find('=');
    if (equals == std::string::npos)
      throw Error(fmt::format("{}: expected section.key=value", where));
    const std::string name = std::string(readers::trim(std::string_view(text).substr(0, equals)));
    const std::string value_text = std::string(readers::trim(std::string_view(text).substr(equals + 1)));
    const ConfigKey* key = find_config_key(name);
    if (!key) {
      const auto dot = name.rfind('.');
      const std::string_view table =
          dot == std::string::npos ? std::string_view() : std::string_view(name).substr(0, dot);
      const std::string_view bare =
          dot == std::string::npos ? std::string_view(name) : std::string_view(name).substr(dot + 1);
      throw Error(fmt::format("{}: unknown key {}{}", where, name, key_suggestion(table, bare)));
    }
    std::optional<toml::table> parsed;
    try {
      const std::string document = "value = " + value_text;
      parsed = toml::parse(std::string_view(document), std::string_view("--set"));
    } catch (const toml::parse_error&) {
      // Not TOML: taken as an unquoted string (and reported as one if a string is not expected).
    }
    const toml::node* node = parsed && parsed->size() == 1 ? parsed->get("value") : nullptr;
    const toml::value<std::string> literal(value_text);
    const bool wants_string = key->type == ConfigValueType::text || key->type == ConfigValueType::choice;
    if (!node || (wants_string && !node->is_string())) node = &literal;
    // A path on the command line means what the shell user means: relative to here.
    set(*key, *node, where, std::filesystem::current_path());
  }

  void check_consistency() {
    if (config_.run.kind == RunKind::wall_compression) {
      const CompressionConfig& c = config_.compression;
      if (c.block == CompressionBlock::files && c.particles_file.empty())
        fail({"compression.particles_file", "run.kind"},
             "run.kind = \"wall_compression\" needs compression.particles_file, the block's particles");
      if (c.block == CompressionBlock::aggregate_grain) {
        if (!(c.grain_diameter_m > 0.0))
          fail({"compression.grain_diameter_m", "compression.block"},
               "compression.block = \"aggregate_grain\" needs compression.grain_diameter_m > 0");
        else if (c.grain_diameter_m > c.wall_hi_y_m - c.wall_lo_y_m)
          fail({"compression.grain_diameter_m", "compression.wall_hi_y_m", "compression.wall_lo_y_m"},
               fmt::format("compression.grain_diameter_m = {} does not fit between the walls ({} apart)",
                           format_toml_value(c.grain_diameter_m),
                           format_toml_value(c.wall_hi_y_m - c.wall_lo_y_m)));
        if (!c.particles_file.empty() || !c.bonds_file.empty())
          fail({"compression.particles_file", "compression.bonds_file", "compression.block"},
               "compression.block = \"aggregate_grain\" makes its own particles and bonds: "
               "leave compression.particles_file and bonds_file out");
      }
      if (!(c.wall_hi_y_m > c.wall_lo_y_m))
        fail({"compression.wall_hi_y_m", "compression.wall_lo_y_m", "run.kind"},
             fmt::format("compression.wall_hi_y_m = {} must be above compression.wall_lo_y_m = {}",
                         format_toml_value(c.wall_hi_y_m), format_toml_value(c.wall_lo_y_m)));
    }
    // The in-run series and the drop trigger read the friction on the time series' step grid.
    const OutputConfig& out = config_.output;
    if (config_.analysis.every_steps % out.timeseries_every_steps != 0)
      fail({"analysis.every_steps", "output.timeseries_every_steps"},
           fmt::format("analysis.every_steps = {} must be a multiple of output.timeseries_every_steps = {} "
                       "(its rows join timeseries.csv by step), or 0 (off)",
                       config_.analysis.every_steps, out.timeseries_every_steps));
    if (out.snapshot_on_friction_drop > 0 && out.snapshot_before_drop_steps % out.timeseries_every_steps != 0)
      fail({"output.snapshot_before_drop_steps", "output.timeseries_every_steps"},
           fmt::format("output.snapshot_before_drop_steps = {} must be a multiple of "
                       "output.timeseries_every_steps = {} (the states kept are those of the time series' steps)",
                       out.snapshot_before_drop_steps, out.timeseries_every_steps));
    const PsdConfig& psd = config_.psd;
    switch (psd.kind) {
      case PsdKind::gaussian:
        if (psd.std_diameter_m >= psd.mean_diameter_m)
          fail({"psd.std_diameter_m", "psd.mean_diameter_m", "psd.kind"},
               fmt::format("psd.std_diameter_m = {} must be less than psd.mean_diameter_m = {}",
                           format_toml_value(psd.std_diameter_m), format_toml_value(psd.mean_diameter_m)));
        if (psd.truncation_sigmas * psd.std_diameter_m >= psd.mean_diameter_m)
          fail({"psd.truncation_sigmas", "psd.std_diameter_m", "psd.mean_diameter_m", "psd.kind"},
               fmt::format("the gaussian PSD could draw diameters <= 0: psd.mean_diameter_m - "
                           "psd.truncation_sigmas x psd.std_diameter_m = {} - {} x {} must be > 0",
                           format_toml_value(psd.mean_diameter_m), format_toml_value(psd.truncation_sigmas),
                           format_toml_value(psd.std_diameter_m)));
        break;
      case PsdKind::power_law:
        if (psd.min_diameter_m >= psd.max_diameter_m)
          fail({"psd.min_diameter_m", "psd.max_diameter_m", "psd.kind"},
               fmt::format("psd.min_diameter_m = {} must be less than psd.max_diameter_m = {}",
                           format_toml_value(psd.min_diameter_m), format_toml_value(psd.max_diameter_m)));
        break;
      case PsdKind::file:
        if (psd.file.empty())
          fail({"psd.file", "psd.kind"}, "psd.kind = \"file\" needs psd.file, the list of diameters");
        try {
          read_diameter_file(psd.file);
        } catch (const Error& error) {
          fail({"psd.file", "psd.kind"}, fmt::format("psd.file: {}", error.what()));
        }
        break;
    }
  }

  // Every value given outside its key's plausible range is refused unless the key is named in
  // checks.allow_implausible; run before the consistency checks, since a unit slip (std 44 for
  // 44 um) usually makes values inconsistent too.
  void check_plausibility() const {
    for (const auto& key : config_keys()) {
      if (!key.plausible.active() || allowed_implausible_.count(key.full_name())) continue;
      const auto where = where_set_.find(key.full_name());
      if (where == where_set_.end()) continue;  // a default: plausible by construction
      const ConfigValue value = key.get(config_);
      const double number = std::holds_alternative<double>(value)
                                ? std::get<double>(value)
                                : static_cast<double>(std::get<std::int64_t>(value));
      if (key.plausible.contains(number)) continue;
      const bool below = key.plausible.low && number < *key.plausible.low;
      const std::string guess = plausible_guess(key, number);
      throw Error(fmt::format(
          "{}: {} = {}: {} the plausible range {}{} To insist, name the key in {} (gouge run "
          "--allow-implausible {})",
          where->second, key.full_name(), human_number(number), below ? "below" : "above",
          describe_plausible(key), guess.empty() ? "." : "; " + guess, kAllowImplausibleKey,
          key.full_name()));
    }
  }

  const SimulationConfig& config() const { return config_; }

 private:
  // checks.allow_implausible: "a, b" or "a b"; every name must be a key with a plausible range.
  void allow_implausible(const ConfigKey& key, const std::string& list, const std::string& where) {
    std::vector<std::string> ranged;
    for (const auto& k : config_keys())
      if (k.plausible.active()) ranged.push_back(k.full_name());
    std::string name;
    const auto add = [&] {
      if (name.empty()) return;
      const ConfigKey* named = find_config_key(name);
      if (!named) {
        const auto guess = closest_name(name, ranged);
        wrong_value(where, key, fmt::format("unknown key {}{}", name,
                                            guess ? fmt::format(" (did you mean {}?)", *guess) : ""));
      }
      if (!named->plausible.active())
        wrong_value(where, key, fmt::format("{} has no plausible range to go outside (only its allowed "
                                            "range, which holds even so)", name));
      allowed_implausible_.insert(name);
      name.clear();
    };
    for (const char c : list) {
      if (c == ',' || std::isspace(static_cast<unsigned char>(c))) add();
      else name += c;
    }
    add();
  }

  std::string location(const toml::source_region& region) const {
    if (region.begin.line == 0) return source_name_;
    return fmt::format("{}:{}:{}", source_name_, region.begin.line, region.begin.column);
  }

  [[noreturn]] void fail(std::initializer_list<std::string_view> keys, const std::string& message) const {
    for (const auto key : keys)
      if (const auto found = where_set_.find(key); found != where_set_.end())
        throw Error(fmt::format("{}: {}", found->second, message));
    throw Error(fmt::format("{}: {}", source_name_, message));
  }

  [[noreturn]] static void wrong_value(const std::string& where, const ConfigKey& key,
                                       const std::string& message) {
    throw Error(fmt::format("{}: {}: {}", where, key.full_name(), message));
  }

  void set(const ConfigKey& key, const toml::node& node, const std::string& where,
           const std::filesystem::path& base_folder) {
    const auto wrong_type = [&] {
      wrong_value(where, key, fmt::format("expected {}, got {}", expected_text(key), describe_node(node)));
    };
    const auto check_range = [&](double number, const std::string& as_written) {
      if (key.range.contains(number)) return;
      const bool interval = key.range.low && key.range.high;
      const std::string guess = plausible_guess(key, number);
      wrong_value(where, key, fmt::format("must be {}{}, got {}{}", interval ? "in " : "",
                                          key.range.describe(), as_written,
                                          guess.empty() ? "" : "; " + guess));
    };
    ConfigValue value;
    switch (key.type) {
      case ConfigValueType::real: {
        double number = 0.0;
        if (const auto* real = node.as_floating_point()) number = real->get();
        else if (const auto* integer = node.as_integer()) number = static_cast<double>(integer->get());
        else wrong_type();
        if (!std::isfinite(number))
          wrong_value(where, key, fmt::format("expected a finite number, got {}", describe_node(node)));
        check_range(number, format_toml_value(number));
        value = number;
        break;
      }
      case ConfigValueType::integer: {
        std::int64_t number = 0;
        if (const auto* integer = node.as_integer()) number = integer->get();
        else if (const auto* real = node.as_floating_point(); real && is_integral_int64(real->get()))
          number = static_cast<std::int64_t>(real->get());
        else wrong_type();
        check_range(static_cast<double>(number), fmt::format("{}", number));
        value = number;
        break;
      }
      case ConfigValueType::boolean:
        if (const auto* boolean = node.as_boolean()) value = boolean->get();
        else wrong_type();
        break;
      case ConfigValueType::text: {
        const auto* text = node.as_string();
        if (!text) wrong_type();
        std::string resolved = text->get();
        if ((key.full_name() == "psd.file" || key.full_name() == "compression.particles_file" ||
             key.full_name() == "compression.bonds_file") && !resolved.empty())
          resolved = std::filesystem::absolute(base_folder / resolved).lexically_normal().string();
        if (key.full_name() == kAllowImplausibleKey) allow_implausible(key, resolved, where);
        value = resolved;
        break;
      }
      case ConfigValueType::choice: {
        const auto* text = node.as_string();
        if (!text) wrong_type();
        bool known = false;
        for (const auto& choice : key.choices) known = known || choice == text->get();
        if (!known) {
          const auto guess = closest_name(text->get(), key.choices);
          wrong_value(where, key,
                      fmt::format("expected {}, got \"{}\"{}", expected_text(key), text->get(),
                                  guess ? fmt::format(" (did you mean \"{}\"?)", *guess) : ""));
        }
        value = text->get();
        break;
      }
    }
    key.set(config_, value);
    where_set_[key.full_name()] = where;
  }

  std::string source_name_;
  SimulationConfig config_;
  std::map<std::string, std::string, std::less<>> where_set_;
  std::set<std::string, std::less<>> allowed_implausible_;  // every setting adds to it
};

constexpr std::string_view kExample = R"(# A wide (power-law) gouge at 30 MPa, sheared to a strain of 1.
# Keys not given keep their defaults; see the tables below.
seed = 7

[psd]
kind = "power_law"
min_diameter_m = 150e-6
max_diameter_m = 1200e-6
fractal_dimension = 2.6

[cell]
particles = 8000
length_x_diameters = 24.0
width_y_diameters = 10.0

[loading]
normal_stress_pa = 30e6
inertial_number = 1e-3

[run]
shear_strain = 1.0

[output]
snapshot_every_steps = 20000
snapshot_from_strain = 0.2
)";

std::string markdown_cell(std::string_view text) {
  std::string cell;
  for (const char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

std::string allowed_text(const ConfigKey& key) {
  switch (key.type) {
    case ConfigValueType::real:
    case ConfigValueType::integer: return key.range.describe();
    case ConfigValueType::boolean: return "true, false";
    case ConfigValueType::text: return "any";
    case ConfigValueType::choice: {
      std::string text;
      for (const auto& choice : key.choices)
        text += fmt::format("{}`\"{}\"`", text.empty() ? "" : ", ", choice);
      return text;
    }
  }
  return "?";
}

std::string markdown_key_table(std::string_view table) {
  std::string out =
      "| key | type | default | unit | allowed | plausible | meaning |\n"
      "|---|---|---|---|---|---|---|\n";
  const SimulationConfig defaults;
  for (const auto& key : config_keys()) {
    if (key.table != table) continue;
    out += fmt::format("| `{}` | {} | `{}` | {} | {} | {} | {} |\n", key.name, config_type_name(key.type),
                       markdown_cell(format_toml_value(key.get(defaults))),
                       key.unit.empty() ? "-" : markdown_cell(key.unit), allowed_text(key),
                       key.plausible.active() ? describe_plausible(key, false) : "-",
                       markdown_cell(key.doc));
  }
  return out;
}

}  // namespace

SimulationConfig parse_config_text(std::string_view toml_text, std::string_view source_name,
                                   const std::vector<std::string>& overrides) {
  ConfigBuilder builder{std::string(source_name)};
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& error) {
    throw Error(fmt::format("{}:{}:{}: TOML syntax error: {}", source_name,
                            error.source().begin.line, error.source().begin.column,
                            error.description()));
  }
  builder.apply_document(root, std::filesystem::path(source_name).parent_path());
  for (const auto& override_text : overrides) builder.apply_override(override_text);
  builder.check_plausibility();
  builder.check_consistency();
  return builder.config();
}

SimulationConfig parse_config_toml(const std::filesystem::path& file,
                                   const std::vector<std::string>& overrides) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    throw Error(fmt::format("{}: configuration file not found", file.string()));
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw Error(fmt::format("{}: cannot read the configuration file", file.string()));
  return parse_config_text(text.str(), file.string(), overrides);
}

SimulationConfig load_config(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides) {
  return file.empty() ? parse_config_text("", "<built-in default>", overrides)
                      : parse_config_toml(file, overrides);
}

std::string config_to_toml(const SimulationConfig& config) {
  std::string out =
      "# gouge run configuration, resolved: every key with the value this run used (SI units).\n"
      "# Every key is described in docs/config.md.\n";
  const auto write_keys = [&](std::string_view table) {
    for (const auto& key : config_keys()) {
      if (key.table != table) continue;
      const std::string assignment = fmt::format("{} = {}", key.name, format_toml_value(key.get(config)));
      const std::string comment =
          key.unit.empty() ? std::string(key.doc) : fmt::format("[{}] {}", key.unit, key.doc);
      out += fmt::format("{:<40} # {}\n", assignment, comment);
    }
  };
  write_keys("");
  for (const auto& table : config_tables()) {
    out += fmt::format("\n# {}\n[{}]\n", table.doc, table.name);
    write_keys(table.name);
  }
  return out;
}

std::string_view config_example_toml() { return kExample; }

std::string config_reference_markdown() {
  std::string out = R"(# Configuration reference

<!-- Generated by gouge::config_reference_markdown() from the key table in
     src/io/config_schema.cpp. Do not edit: change the table, then run
     GOUGE_UPDATE_DOCS=1 build/tests/test_config --gtest_filter='*Reference*' -->

`gouge run CONFIG -o RUN_DIR` reads a [TOML](https://toml.io) file whose tables mirror the
run's settings. Without CONFIG the built-in default runs (every key at its default below).
The run folder receives `config.toml`, the resolved configuration: every key with the value
the run used, "auto" values (0) replaced by what was derived, with units and meanings as
comments. It is itself a valid configuration, so a run can be repeated from it.

- The derived values are `run.timestep_s`, `loading.servo_layer_modulus_pa`,
  `plates.particle_diameter_m`, `contact.normal_stiffness_n_per_m` (linear model only; it stays
  0 for hertz_mindlin, which does not use it) and `loading.shear_velocity_m_per_s`. The first
  four are known when the cell is built and are in the file from the start; the shear velocity
  follows from `loading.inertial_number` and the thickness at the end of compaction, so the file
  is rewritten (to a temporary name, then renamed) when shear begins, before the checkpoint
  that starts it. While a run compacts, its `shear_velocity_m_per_s` is still 0.
- A run repeated from its `config.toml`, and `gouge run --resume`, give the same bits as the
  first run: the derived values are written with every digit, and a run given them explicitly
  uses exactly them. `run.threads` is not recorded (0 stays 0): the result does not depend on it.
- The file then fixes the shear velocity, not the inertial number (which is kept, but is
  ignored once a velocity is set). Repeating it with another normal stress or cell (`--set`)
  shears at that velocity and keeps the servo modulus and time step: to derive them again, set
  those keys back to 0 (`--set loading.shear_velocity_m_per_s=0`).
- `gouge campaign` and `gouge bench` treat a run folder as the run a configuration asks for
  when its `config.toml` equals the configuration apart from the values the run derived.

- Units are SI, and the unit is in the key's name (`normal_stress_pa`, `mean_diameter_m`).
- A key that is not given keeps its default. An unknown table or key is an error (with the
  closest known key), and so is a value of the wrong type or outside its allowed range.
- Every physical key also has a plausible range (the "plausible" column): a value outside it
  is far more likely a unit slip than meant, and is refused with what was probably meant,
  e.g. `loading.normal_stress_pa = 15: below the plausible range 1e3 .. 1e10 Pa; did you mean
  15e6 (15 MPa)?`. For the rare value that is meant, name its key in
  `checks.allow_implausible` (`[checks]` `allow_implausible = "loading.normal_stress_pa"`, or
  `--set checks.allow_implausible=loading.normal_stress_pa`, or `gouge run
  --allow-implausible loading.normal_stress_pa`; every setting adds to the list). The allowed
  range still holds: a negative diameter is an error even so. The resolved `config.toml`
  lists the keys of the run that are outside their plausible range, derived values included,
  so that it reads back.
- Float keys accept integers (`normal_stress_pa = 15000000`). Integer keys accept floats only
  when the value is a whole number (`particles = 1e4`); `particles = 1.5` is an error.
- Choices are strings: `kind = "power_law"`.
- `--set section.key=value` (repeatable) overrides a key after the file is read, e.g.
  `--set loading.normal_stress_pa=30e6 --set psd.kind=power_law --set seed=7`. The value is
  TOML; a string may be written without quotes.
- A value of 0 for an "auto" key means "derive it" (the meaning column says from what).

## Example

```toml
)";
  out += kExample;
  out += "```\n\n## Top level\n\n";
  out += markdown_key_table("");
  for (const auto& table : config_tables()) {
    out += fmt::format("\n## [{}]\n\n{}{}.\n\n", table.name,
                       static_cast<char>(std::toupper(static_cast<unsigned char>(table.doc[0]))),
                       table.doc.substr(1));
    out += markdown_key_table(table.name);
  }
  out += R"(
## Consistency rules

- gaussian: `std_diameter_m < mean_diameter_m` and
  `mean_diameter_m - truncation_sigmas * std_diameter_m > 0` (no diameter can be <= 0).
  Diameters are drawn from the normal distribution and redrawn while they fall outside
  mean +- truncation_sigmas x std (a truncated gaussian; its mean is mean_diameter_m).
- power_law: `min_diameter_m < max_diameter_m`. Diameters follow N(>d) ~ d^-D between the two
  (a truncated Pareto distribution, drawn by its inverse CDF).
- file: `file` must name a readable list of diameters (below).
- The keys of the PSD kinds not chosen are not checked against each other.

## Particle diameter files

`psd.kind = "file"` reads `psd.file`: one diameter in metres per line; `#` starts a comment
(a whole line or after the value); blank lines are ignored. Every value must be a finite
number > 0; a bad line is reported as `file:line`. A relative path is taken relative to the
folder of the configuration file (relative to the working directory when given with `--set`).

```
# sieved quartz sand, diameters in m
2.51e-4
3.02e-4   # one of the larger ones
```

When `cell.particles` equals the number of diameters in the file, the particles get exactly
those diameters. Otherwise each particle's diameter is drawn uniformly, with replacement, from
the list (with the run's seed): the list is then a sample of the distribution.

## Block files (run.kind = "wall_compression")

`compression.particles_file` holds one particle a line, `id x y z radius tag` (an integer
id >= 0, each id once; finite coordinates; radius > 0; an integer tag, read and not used), and
`compression.bonds_file` one bond a line, `id1 id2 tag` (two ids of the particles file, each
pair once). `#` starts a comment; blank lines are ignored; a bad line is reported as
`file:line`. Relative paths are taken as for `psd.file`. Every particle's centre must lie
between `compression.wall_lo_y_m` and `wall_hi_y_m`. With `compression.block =
"aggregate_grain"` there are no files: one grain sphere of `compression.grain_diameter_m` is
filled with bonded particles (`grains.particle_diameter_fraction` and `particle_diameter_spread`,
`[bonds]`, the seed) between the walls, for single-grain crushing. The run kind: docs/engine.md,
"Wall compression".

```
# id x y z radius tag
0 -2.8 2.2 -2.8 1.7035579070448876 0
1 -0.6 5.7925849560819955 -1.5298294077828232 0.6167632065713406 0
```
)";
  return out;
}

}  // namespace gouge
