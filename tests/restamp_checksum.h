#pragma once
// The checksum block of gouge's HDF5 files as io/hdf5_file documents it ("gouge-crc32 <crc>
// <bytes>\n" in the first 512 bytes, the CRC-32 of the bytes after them), made here
// independently with zlib: a test that edits a file on purpose stamps it again, so that what
// it checks is what reads the content, not the checksum.
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gouge::testing {

inline void restamp_checksum(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  in.close();
  std::string bytes = buffer.str();
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 512), static_cast<uInt>(bytes.size() - 512));
  char header[64];
  const int n = std::snprintf(header, sizeof header, "gouge-crc32 %08lx %zu\n", crc, bytes.size() - 512);
  std::fill(bytes.begin(), bytes.begin() + 512, '\0');
  std::copy(header, header + n, bytes.begin());
  std::ofstream(file, std::ios::binary) << bytes;
}

}  // namespace gouge::testing
