#include "campaign/run_position.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>

#include "io/readers/text_file.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

// The last row of a run's timeseries.csv, as "strain 0.43" or "compaction". Only the end of
// the file is read (this runs every few seconds on files that grow for days); the cells are
// split as io/timeseries_table splits them, and a row still being written is left out.
std::string run_position(const fs::path& dir) {
  std::ifstream in(dir / "timeseries.csv", std::ios::binary);
  std::string header;
  if (!in || !std::getline(in, header)) return "starting";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(std::max<std::streamoff>(0, size - 4096));
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto end = tail.rfind('\n');
  tail.erase(end == std::string::npos ? 0 : end);  // the final newline and anything after it
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  const auto nl = tail.rfind('\n');
  const std::string last = nl == std::string::npos ? tail : tail.substr(nl + 1);
  if (last == header) return "starting";
  const auto names = readers::split_csv(header);
  const auto cells = readers::split_csv(last);
  std::map<std::string, std::string, std::less<>> row;
  for (std::size_t k = 0; k < std::min(names.size(), cells.size()); ++k) row[std::string(names[k])] = cells[k];
  if (row["stage"] != "shear") return row["stage"].empty() ? "starting" : row["stage"];
  double strain = 0;
  if (!readers::try_parse_double(row["shear_strain"], strain)) return "shear";
  return fmt::format("strain {:.3f}", strain);
}

}  // namespace gouge::campaign
