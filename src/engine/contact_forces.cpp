#include "engine/parallel.h"
#include "engine/contact_forces.h"

#include "engine/brick_balance.h"
#include "engine/lane_kernels.h"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace gouge {

namespace {

// Particles per block of the force pass, and how many blocks after its own a particle's sum
// may wait for its pairs: the spatial sort keeps a pair's two slots a few hundred apart
// (about 5 blocks), and the pairs of kSumLag + 1 blocks are about 300 kB, meant to fit a
// core's L2 cache (lags of 6 to 12 measured alike: bench/RESULTS-engine.md).
constexpr std::size_t kSumBlock = 64;
constexpr std::size_t kSumLag = 8;

// Where the force pass's blocks of pairs start: block b evaluates the pairs from its first
// particle's first pair, rounded down to a multiple of 8 pairs (so that every SIMD block of
// pairs is aligned), to the next block's start; after the last block, the pairs of local first
// members end (the pairs of ghost first members are evaluated before the blocks).
std::size_t block_pairs_start(const PairList& pairs, std::size_t n, std::size_t block) {
  constexpr std::size_t kAlign = 8;
  const std::size_t first_particle = block * kSumBlock;
  if (first_particle >= n) return static_cast<std::size_t>(pairs.first_of_i[n]);
  return static_cast<std::size_t>(pairs.first_of_i[first_particle]) / kAlign * kAlign;
}

// For each local particle, the first and last block of pairs its sum reads.
void list_sum_needs(PairList& pairs, std::size_t n) {
  auto& lo = pairs.sum_needs_first_block;
  auto& hi = pairs.sum_needs_last_block;
  lo.resize(n);
  hi.resize(n);
  const std::size_t local_pairs = static_cast<std::size_t>(pairs.first_of_i[n]);
  const auto block_of_pair = [&](std::int32_t k) {
    // the block of its first particle, or a later one where the rounding moved it (past
    // blocks with fewer than 8 pairs, such as a run of plate particles)
    std::size_t block = static_cast<std::size_t>(pairs.i[k]) / kSumBlock;
    while (static_cast<std::size_t>(k) >= block_pairs_start(pairs, n, block + 1)) ++block;
    return static_cast<std::int32_t>(block);
  };
  for (std::size_t p = 0; p < n; ++p) {
    std::int32_t first = static_cast<std::int32_t>(p / kSumBlock), last = first;
    const auto take = [&](std::int32_t k) {
      if (static_cast<std::size_t>(k) >= local_pairs) return;
      const std::int32_t block = block_of_pair(k);
      first = std::min(first, block);
      last = std::max(last, block);
    };
    for (std::int32_t q = pairs.first_of_j[p]; q < pairs.first_of_j[p + 1]; ++q) take(pairs.pairs_of_j[q]);
    if (pairs.first_of_i[p + 1] > pairs.first_of_i[p]) take(pairs.first_of_i[p + 1] - 1);
    lo[p] = first;
    hi[p] = last;
  }
  pairs.sum_needs_generation = pairs.generation;
}

}  // namespace

ForcePassResult compute_contact_forces(const ContactLaw& law, double dt_s, const Box& box,
                                       ParticleStore& particles, std::size_t local_count,
                                       PairList& pairs, SideWalls& walls, ThreadShares* shares) {
  Interaction* const added[1] = {&walls};
  return compute_forces(law, dt_s, box, particles, local_count, pairs,
                        std::span<Interaction* const>(added, walls.present ? 1 : 0), shares);
}

ForcePassResult compute_forces(const ContactLaw& law, double dt_s, const Box& box, ParticleStore& particles,
                               std::size_t local_count, PairList& pairs, std::span<Interaction* const> added,
                               ThreadShares* shares) {
  const std::size_t n = local_count;
  for (Interaction* interaction : added) interaction->prepare(particles, n, pairs.generation);
  if (pairs.sum_needs_generation != pairs.generation) list_sum_needs(pairs, n);
  const PairPass pass(law, dt_s, box, particles, pairs);
  const ForcePass context{dt_s, box, particles, n, pass};
  const std::size_t local_pairs = static_cast<std::size_t>(pairs.first_of_i[n]);
  // the pairs of ghost first members first: no block waits for them
  double worst = pass.evaluate_threaded(local_pairs, pairs.size());

  const std::int32_t* need_lo = pairs.sum_needs_first_block.data();
  const std::int32_t* need_hi = pairs.sum_needs_last_block.data();
  // the contacts' sums of these particles, then each added interaction's terms in turn (the
  // same order of additions on every rank); returns their largest overlap / radius
  const auto sum_particles = [&](const std::int32_t* list, std::size_t count) {
    pass.sum(list, count, particles);
    double added_worst = 0.0;
    for (Interaction* interaction : added) added_worst = std::max(added_worst, interaction->add_to(context, list, count));
    return added_worst;
  };
  const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
  // Each thread evaluates the pairs of its run of blocks in order and sums each particle as
  // soon as every pair it reads is done, kSumLag blocks later at most, while those pairs are in
  // cache; a particle whose pairs lie further or on another thread's blocks waits for the end.
  const int threads = worth_parallel(n) ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<double> cuts(static_cast<std::size_t>(threads) + 1);
  for (int t = 0; t <= threads; ++t) cuts[static_cast<std::size_t>(t)] = static_cast<double>(t) / threads;
  if (shares && shares->cuts.size() == cuts.size()) cuts = shares->cuts;
  std::vector<double> busy_s(static_cast<std::size_t>(threads), 0.0);
  // (on each thread, with its own `worst`: the region reduces them)
  const auto sweep = [&](double& worst) {
    const double start = omp_get_wtime();
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
    const auto cut = [&](std::size_t t) {
      if (team + 1 != cuts.size()) return blocks * t / team;  // (fewer threads than asked)
      return std::min(blocks, static_cast<std::size_t>(std::llround(cuts[t] * static_cast<double>(blocks))));
    };
    const std::size_t b0 = cut(me), b1 = std::max(b0, cut(me + 1));
    thread_local std::vector<std::int32_t> late;
    late.clear();
    const auto sum_block = [&](std::size_t b) {
      const auto last_ready = static_cast<std::int32_t>(std::min(b + kSumLag, b1 - 1));
      std::int32_t ready[kSumBlock];
      std::size_t count = 0;
      for (std::size_t p = b * kSumBlock, end = std::min(n, (b + 1) * kSumBlock); p < end; ++p) {
        if (need_lo[p] >= static_cast<std::int32_t>(b0) && need_hi[p] <= last_ready)
          ready[count++] = static_cast<std::int32_t>(p);
        else
          late.push_back(static_cast<std::int32_t>(p));
      }
      worst = std::max(worst, sum_particles(ready, count));
    };
    for (std::size_t b = b0; b < b1; ++b) {
      worst = std::max(worst, pass.evaluate(block_pairs_start(pairs, n, b), block_pairs_start(pairs, n, b + 1)));
      if (b >= b0 + kSumLag) sum_block(b - kSumLag);
    }
    for (std::size_t b = std::max(b0, b1 >= kSumLag ? b1 - kSumLag : 0); b < b1; ++b) sum_block(b);
    if (me < busy_s.size()) busy_s[me] = omp_get_wtime() - start;
#pragma omp barrier
    worst = std::max(worst, sum_particles(late.data(), late.size()));
  };
  if (threads == 1) {
    sweep(worst);  // (no region: see worth_parallel)
  } else {
#pragma omp parallel num_threads(threads) reduction(max : worst)
    sweep(worst);
  }
  if (shares) {
    // (at most a twentieth of the blocks a pass, none of the threads under a tenth of its share)
    shares->cuts = threads > 1 ? balanced_faces(cuts, busy_s, 0.1 / threads, 0.05) : std::vector<double>{};
  }
  return {worst};
}

}  // namespace gouge
