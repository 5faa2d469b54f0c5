#include "io/config_difference.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <map>
#include <sstream>

#include "core/error.h"

namespace gouge {

namespace {

constexpr const char* kAbsent = "(absent)";

// Every value of `table` by its dotted key, printed as TOML.
void flatten(const toml::table& table, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* inner = node.as_table()) {
      flatten(*inner, name, out);
      continue;
    }
    if (const auto* number = node.as_floating_point()) {  // (the shortest digits that read back)
      out[name] = fmt::format("{}", number->get());
      continue;
    }
    std::ostringstream text;
    node.visit([&](const auto& value) { text << value; });
    out[name] = text.str();
  }
}

std::map<std::string, std::string> flattened(std::string_view text, std::string_view name) {
  try {
    std::map<std::string, std::string> out;
    flatten(toml::parse(text, name), "", out);
    return out;
  } catch (const toml::parse_error& e) {
    throw Error(std::string(name) + ": not valid TOML: " + std::string(e.description()));
  }
}

}  // namespace

std::vector<ConfigDifference> config_differences(std::string_view before, std::string_view before_name,
                                                 std::string_view after, std::string_view after_name) {
  const auto a = flattened(before, before_name), b = flattened(after, after_name);
  std::vector<ConfigDifference> out;
  for (const auto& [key, value] : a) {
    const auto it = b.find(key);
    if (it == b.end()) out.push_back({key, value, kAbsent});
    else if (it->second != value) out.push_back({key, value, it->second});
  }
  for (const auto& [key, value] : b)
    if (!a.contains(key)) out.push_back({key, kAbsent, value});
  return out;
}

}  // namespace gouge
