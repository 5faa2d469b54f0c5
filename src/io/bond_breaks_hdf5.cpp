#include "io/bond_breaks_hdf5.h"

#include <string>
#include <type_traits>

#include "io/hdf5_file.h"

namespace gouge {

namespace {

// A column as the HDF5 wrapper writes it: int64, double or N x 3 doubles.
template <class T>
using Stored = std::conditional_t<std::is_integral_v<T>, std::int64_t, T>;

}  // namespace

void write_bond_breaks(const std::filesystem::path& path, const std::vector<BondBreakRecord>& breaks) {
  h5::write_file(path, [&](const h5::Location& f) {
    f.set_attribute("format", std::string("gouge-bond-breaks"));
    f.set_attribute("format_version", std::int64_t{1});
    f.set_attribute("mode_1", std::string("tension: N > T"));
    f.set_attribute("mode_2", std::string("shear: S > 1 - N"));
    for_each_column([&](const char* name, auto member) {
      using T = std::decay_t<decltype(breaks[0].*member)>;
      std::vector<Stored<T>> column;
      column.reserve(breaks.size());
      for (const auto& r : breaks) column.push_back(static_cast<Stored<T>>(r.*member));
      f.write(name, column);
    });
  });
}

std::vector<BondBreakRecord> read_bond_breaks(const std::filesystem::path& path) {
  const h5::Location f = h5::open_file(path);
  if (!f.has_attribute("format") || f.string_attribute("format") != "gouge-bond-breaks")
    f.fail("not a gouge bond-break file");
  std::vector<BondBreakRecord> out(static_cast<std::size_t>(f.read_int64s("step").size()));
  for_each_column([&](const char* name, auto member) {
    using T = std::decay_t<decltype(out[0].*member)>;
    std::vector<Stored<T>> column;
    if constexpr (std::is_same_v<Stored<T>, std::int64_t>) column = f.read_int64s(name);
    else if constexpr (std::is_same_v<T, double>) column = f.read_doubles(name);
    else column = f.read_vec3s(name);
    if (column.size() != out.size()) f.fail(std::string("column '") + name + "' has another length than 'step'");
    for (std::size_t k = 0; k < out.size(); ++k) out[k].*member = static_cast<T>(column[k]);
  });
  return out;
}

}  // namespace gouge
