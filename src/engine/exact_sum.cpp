#include "engine/exact_sum.h"

#include <algorithm>
#include <cmath>

namespace gouge {

namespace {
__extension__ typedef __int128 int128;  // GCC and Clang; exact integer sums of 2^81-sized terms
constexpr int kQuantumBits = 80;  // per-term resolution below the largest term
constexpr int kLimbBits = 42;     // limbs small enough for 2^20 ranks in an int64
constexpr double kCut = 1099511627776.0, kInverseCut = 1.0 / kCut;  // 2^40

// This rank's terms of one sum in units of 2^(exponent - 80), as an exact integer.
int128 quantized_total(const std::vector<double>& terms, int exponent) {
  const double scale = std::ldexp(1.0, kQuantumBits - exponent);  // (a power of two: exact)
  // The high parts and the low parts summed apart (integers: the same total): the low parts
  // are under 2^40 each, so 2^22 of them fit 64 bits; longer lists in runs of that many.
  constexpr std::size_t kLowRun = std::size_t(1) << 22;
  int128 high_total = 0, low_total = 0;
  for (std::size_t first = 0; first < terms.size(); first += kLowRun) {
    std::int64_t low = 0;
    for (std::size_t k = first, end = std::min(terms.size(), first + kLowRun); k < end; ++k) {
      // |v scale| < 2^100: cut at 2^40 into two parts that convert exactly to 64 bits
      const double scaled = terms[k] * scale;
      const double high = std::trunc(scaled * kInverseCut);
      high_total += static_cast<std::int64_t>(high);
      low += static_cast<std::int64_t>(scaled - high * kCut);
    }
    low_total += low;
  }
  return (high_total << 40) + low_total;
}

void to_limbs(int128 total, std::int64_t* limbs) {
  const int128 mask = (int128{1} << kLimbBits) - 1;
  limbs[0] = static_cast<std::int64_t>(total & mask);
  limbs[1] = static_cast<std::int64_t>((total >> kLimbBits) & mask);
  limbs[2] = static_cast<std::int64_t>(total >> (2 * kLimbBits));
}

double from_limbs(const std::int64_t* limbs, int exponent) {
  const int128 total = static_cast<int128>(limbs[0]) + (static_cast<int128>(limbs[1]) << kLimbBits) +
                       (static_cast<int128>(limbs[2]) << (2 * kLimbBits));
  return std::ldexp(static_cast<double>(total), exponent - kQuantumBits);
}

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
  for (std::size_t s = 0; s < n; ++s) {
    if (!(largest[s] > 0.0) || !std::isfinite(largest[s])) continue;
    exponent[s] = std::ilogb(largest[s]);
    to_limbs(quantized_total(terms[s], exponent[s]), &limbs[3 * s]);
  }
  comm.sum_in_place(limbs);

  std::vector<double> out(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    if (!(largest[s] > 0.0)) continue;
    // inf or NaN: the caller's stability checks say so
    out[s] = std::isfinite(largest[s]) ? from_limbs(&limbs[3 * s], exponent[s]) : largest[s];
  }
  return out;
}

std::vector<double> exact_sums_at(Communicator& comm, std::span<const std::vector<double>> terms,
                                  std::span<const int> exponents, std::span<std::int64_t> counts) {
  const std::size_t n = terms.size();
  std::vector<std::int64_t> limbs(3 * n + 1 + counts.size(), 0);
  std::int64_t& misfits = limbs[3 * n];  // terms too large (or not finite) for their scale
  for (std::size_t s = 0; s < n; ++s) {
    const double bound = std::ldexp(1.0, exponents[s] + 20);  // (the high part fits 64 bits)
    for (double v : terms[s])
      if (!(std::abs(v) < bound)) ++misfits;
    if (!misfits) to_limbs(quantized_total(terms[s], exponents[s]), &limbs[3 * s]);
  }
  std::copy(counts.begin(), counts.end(), limbs.begin() + 3 * n + 1);
  comm.sum_in_place(limbs);
  std::copy(limbs.begin() + 3 * n + 1, limbs.end(), counts.begin());
  if (limbs[3 * n] > 0) return exact_sums(comm, terms);
  std::vector<double> out(n);
  for (std::size_t s = 0; s < n; ++s) out[s] = from_limbs(&limbs[3 * s], exponents[s]);
  return out;
}

}  // namespace gouge
