#pragma once
// Sums over all ranks that are the same bits however the terms are split between ranks and in
// whatever order they come, which is what makes a run's plate forces, thickness and energies
// independent of the rank count. Each term is cut to a fixed quantum, 2^-80 of the largest
// term of its sum on any rank (far below the double rounding of the sum itself), and the
// integers are added exactly (128 bits locally, three 42-bit limbs across ranks).
#include <span>
#include <vector>

#include "engine/communicator.h"

namespace gouge {

// terms[s] holds this rank's terms of sum s; returns the sums over all ranks (on every rank).
// `maxima` are replaced by their maxima over all ranks on the way (no extra message).
std::vector<double> exact_sums(Communicator& comm, std::span<const std::vector<double>> terms,
                               std::span<double> maxima = {});

// The same sums in one message when the scale of each is known beforehand: sum s is cut at
// 2^(exponents[s] - 80), for terms below 2^(exponents[s] + 20). `counts` are integers summed on
// the way. Should a term anywhere be larger, every rank falls back to exact_sums (the same
// bits as exact_sums would give are not promised: the quantum differs, but it is the same on
// every rank and for any split of the terms).
std::vector<double> exact_sums_at(Communicator& comm, std::span<const std::vector<double>> terms,
                                  std::span<const int> exponents, std::span<std::int64_t> counts = {});

}  // namespace gouge
