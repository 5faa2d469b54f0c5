#pragma once
// CRC-32 (zlib's, the one of gzip and PNG) of a byte range, continued from an earlier one:
// the checksums gouge keeps of its HDF5 files and of timeseries.csv.
#include <cstddef>
#include <cstdint>

namespace gouge {

std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace gouge
