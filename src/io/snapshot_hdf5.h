#pragma once
// The gouge snapshot file (docs/run-folder.md, "Snapshot files"): one HDF5 file per snapshot,
// readable with h5py. The writer and the reader are the two ends of that contract.
#include <filesystem>

#include "core/snapshot.h"

namespace gouge {

inline constexpr std::int64_t snapshot_format_version = 1;

// Writes `snapshot` to `path` atomically (temporary name, then rename): a crash or an error
// leaves either the previous file or none, never a half-written one.
void write_snapshot_hdf5(const std::filesystem::path& path, const Snapshot& snapshot);

// What read_snapshot_hdf5 fills. `analysis`: what the analysis reads, no more: no velocities,
// no overlaps, and contact points only when a contact touches the top or bottom wall (the
// network files draw those contacts to their contact point), of the bonds only their ids and
// grains (the fragments); the arrays left out are empty.
// On a million-grain snapshot that is a third of the file not read.
enum class SnapshotContent { everything, analysis };

// Reads a snapshot file. Throws gouge::Error naming the file and the object when the file is
// missing, not HDF5, truncated, of another format, or has inconsistent array lengths (of the
// datasets it reads).
Snapshot read_snapshot_hdf5(const std::filesystem::path& path,
                            SnapshotContent content = SnapshotContent::everything);

}  // namespace gouge
