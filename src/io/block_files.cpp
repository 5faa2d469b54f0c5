#include "io/block_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>

#include "core/error.h"
#include "io/readers/text_file.h"

namespace gouge {

namespace {

// The whitespace-separated fields of a line, its comment cut off.
std::vector<std::string_view> fields_of(std::string_view line) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    const std::size_t start = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

template <class T>
bool parse(std::string_view text, T& value) {
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  return status == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::vector<BlockParticleRow> read_block_particles(const std::filesystem::path& file) {
  readers::TextFile in(file);
  std::vector<BlockParticleRow> rows;
  std::unordered_set<std::int64_t> ids;
  std::string_view line;
  while (in.next_line(line)) {
    const auto f = fields_of(line);
    if (f.empty()) continue;
    if (f.size() != 6)
      in.fail(fmt::format("expected 6 fields \"id x y z radius tag\", got {}", f.size()));
    BlockParticleRow r{};
    if (!parse(f[0], r.id) || r.id < 0) in.fail(fmt::format("the id must be an integer >= 0, got \"{}\"", f[0]));
    double v[4];
    const char* names[4] = {"x", "y", "z", "radius"};
    for (int k = 0; k < 4; ++k)
      if (!parse(f[1 + k], v[k]) || !std::isfinite(v[k]))
        in.fail(fmt::format("{} must be a finite number, got \"{}\"", names[k], f[1 + k]));
    if (v[3] <= 0.0) in.fail(fmt::format("the radius must be > 0, got {}", f[4]));
    if (!parse(f[5], r.tag)) in.fail(fmt::format("the tag must be an integer, got \"{}\"", f[5]));
    r.position_m = {v[0], v[1], v[2]};
    r.radius_m = v[3];
    if (!ids.insert(r.id).second) in.fail(fmt::format("particle id {} appears twice", r.id));
    rows.push_back(r);
  }
  if (rows.empty()) throw Error(fmt::format("{}: holds no particle", file.string()));
  return rows;
}

std::vector<BlockBondRow> read_block_bonds(const std::filesystem::path& file) {
  readers::TextFile in(file);
  std::vector<BlockBondRow> rows;
  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  std::string_view line;
  while (in.next_line(line)) {
    const auto f = fields_of(line);
    if (f.empty()) continue;
    if (f.size() != 3) in.fail(fmt::format("expected 3 fields \"id1 id2 tag\", got {}", f.size()));
    BlockBondRow r{};
    if (!parse(f[0], r.id_a) || !parse(f[1], r.id_b))
      in.fail(fmt::format("the two ids must be integers, got \"{}\" and \"{}\"", f[0], f[1]));
    if (!parse(f[2], r.tag)) in.fail(fmt::format("the tag must be an integer, got \"{}\"", f[2]));
    if (r.id_a == r.id_b) in.fail(fmt::format("a bond joins particle {} to itself", r.id_a));
    if (!pairs.insert(std::minmax(r.id_a, r.id_b)).second)
      in.fail(fmt::format("the bond {}-{} appears twice", r.id_a, r.id_b));
    r.line = in.line_number();
    rows.push_back(r);
  }
  return rows;
}

}  // namespace gouge
