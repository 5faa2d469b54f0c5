#pragma once
// Where a running run is, from the last row of its timeseries.csv: "strain 0.43", "compaction",
// "starting". For the campaign's progress lines and its Slurm status.
#include <filesystem>
#include <string>

namespace gouge::campaign {

std::string run_position(const std::filesystem::path& run_dir);

}  // namespace gouge::campaign
