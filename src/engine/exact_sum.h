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

}  // namespace gouge
