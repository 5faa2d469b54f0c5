#include "engine/exact_sum.h"

#include <algorithm>
#include <cmath>

namespace gouge {

namespace {
__extension__ typedef __int128 int128;  // GCC and Clang; exact integer sums of 2^81-sized terms
constexpr int kQuantumBits = 80;  // per-term resolution below the largest term
constexpr int kLimbBits = 42;     // limbs small enough for 2^20 ranks in an int64
}  // namespace

std::vector<double> exact_sums(Communicator& comm, std::span<const std::vector<double>> terms,
                               std::span<double> maxima) {
  const std::size_t n = terms.size();
  std::vector<double> largest(n + maxima.size(), 0.0);
  std::copy(maxima.begin(), maxima.end(), largest.begin() + n);
  for (std::size_t s = 0; s < n; ++s)
    for (double v : terms[s]) {
      const double a = std::abs(v);
      largest[s] = std::isfinite(a) ? std::max(largest[s], a) : HUGE_VAL;  // NaN stays visible
    }
  comm.max_in_place(largest);
  std::copy(largest.begin() + n, largest.end(), maxima.begin());

  std::vector<int> exponent(n, 0);
  std::vector<std::int64_t> limbs(3 * n, 0);
  const int128 mask = (int128{1} << kLimbBits) - 1;
  for (std::size_t s = 0; s < n; ++s) {
    if (!(largest[s] > 0.0) || !std::isfinite(largest[s])) continue;
    exponent[s] = std::ilogb(largest[s]);
    // (multiplying by a power of two is exact)
    const double scale = std::ldexp(1.0, kQuantumBits - exponent[s]);
    constexpr double kCut = 1099511627776.0, kInverseCut = 1.0 / kCut;  // 2^40
    int128 total = 0;
    for (double v : terms[s]) {
      // |v scale| < 2^81: cut at 2^40 into two parts that convert exactly to 64 bits
      const double scaled = v * scale;
      const double high = std::trunc(scaled * kInverseCut);
      total += (static_cast<int128>(static_cast<std::int64_t>(high)) << 40) +
               static_cast<std::int64_t>(scaled - high * kCut);
    }
    limbs[3 * s] = static_cast<std::int64_t>(total & mask);
    limbs[3 * s + 1] = static_cast<std::int64_t>((total >> kLimbBits) & mask);
    limbs[3 * s + 2] = static_cast<std::int64_t>(total >> (2 * kLimbBits));
  }
  comm.sum_in_place(limbs);

  std::vector<double> out(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    if (!(largest[s] > 0.0)) continue;
    if (!std::isfinite(largest[s])) {
      out[s] = largest[s];  // inf or NaN: the caller's stability checks say so
      continue;
    }
    const int128 total = static_cast<int128>(limbs[3 * s]) +
                           (static_cast<int128>(limbs[3 * s + 1]) << kLimbBits) +
                           (static_cast<int128>(limbs[3 * s + 2]) << (2 * kLimbBits));
    out[s] = std::ldexp(static_cast<double>(total), exponent[s] - kQuantumBits);
  }
  return out;
}

}  // namespace gouge
