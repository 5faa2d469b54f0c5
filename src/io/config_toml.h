#pragma once
// The run configuration in TOML: parsing (with --set overrides), validation, the resolved
// configuration written to a run folder, and the generated reference (docs/config.md).
// Every key, its type, unit, range and meaning come from one table: io/config_schema.h.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/simulation_config.h"

namespace gouge {

// Reads `file`, then applies `overrides` ("section.key=value", the value in TOML syntax;
// a string value may be written unquoted). Keys the file does not set keep the built-in
// default (SimulationConfig{}). Throws gouge::Error naming the file, line, column and key for
// a syntax error, an unknown table or key (with the closest known one), a value of the wrong
// type, a value outside its range, inconsistent values, or an unreadable psd.file.
SimulationConfig parse_config_toml(const std::filesystem::path& file,
                                   const std::vector<std::string>& overrides = {});

// `file`, or the built-in default when `file` is empty, with the overrides: what `gouge run`
// and `gouge demo` start from.
SimulationConfig load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// The same for TOML text; `source_name` is used in messages, and a relative psd.file is taken
// relative to its folder (the working directory when it has none, e.g. "<default>").
// parse_config_text("", "<default>", overrides) is the built-in default with the overrides.
SimulationConfig parse_config_text(std::string_view toml, std::string_view source_name,
                                   const std::vector<std::string>& overrides = {});

// Every key with its value, a comment with its unit and meaning; parses back to an identical
// configuration (floats are written with all the digits they need).
std::string config_to_toml(const SimulationConfig& config);

// The text of docs/config.md: an example file, then every key grouped by table.
std::string config_reference_markdown();

// The example configuration at the top of the reference (it is a valid configuration).
std::string_view config_example_toml();

}  // namespace gouge
