#include "core/crc32.h"

#include <zlib.h>

#include <algorithm>

namespace gouge {

std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t crc) {
  const auto* bytes = static_cast<const Bytef*>(data);
  while (size > 0) {  // (zlib takes a 32-bit length)
    const auto piece = static_cast<uInt>(std::min<std::size_t>(size, std::size_t{1} << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes, piece));
    bytes += piece;
    size -= piece;
  }
  return crc;
}

}  // namespace gouge
