#include "analysis/streamed_run_analysis.h"

#include <algorithm>
#include <exception>

#include <omp.h>

#include "core/memory_reuse.h"

namespace gouge::analysis {

StreamedRunAnalysis::StreamedRunAnalysis(std::optional<FrictionSeries> timeseries, RunOptions options,
                                         std::optional<std::filesystem::path> network_dir)
    : m_timeseries(std::move(timeseries)), m_options(std::move(options)), m_network_dir(std::move(network_dir)) {
  m_batch_size = std::size_t(m_options.threads > 0 ? m_options.threads : omp_get_max_threads());
  m_batch.reserve(m_batch_size);
}

void StreamedRunAnalysis::add(std::string name, Snapshot&& snapshot) {
  m_batch.emplace_back(std::move(name), std::move(snapshot));
  ++m_added;
  if (m_batch.size() >= m_batch_size) analyze_batch();
}

void StreamedRunAnalysis::analyze_batch() {
  const std::size_t n = m_batch.size(), first = m_analysed.size();
  m_analysed.resize(first + n);
  std::vector<std::exception_ptr> errors(n);
  const int threads = int(std::min(n, m_batch_size));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < n; ++k) {
    try {
      // The index in arrival order picks the network files, as the file index does for a run
      // folder: the same snapshots when they arrive in step order.
      advise_huge_pages_in_heap();
      const bool network = m_network_dir && writes_network_file(m_options, first + k);
      m_analysed[first + k] = analyze_run_snapshot(m_batch[k].second, m_batch[k].first, m_timeseries,
                                                   m_options, network ? m_network_dir : std::nullopt);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
  m_batch.clear();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (m_options.progress) m_options.progress(m_analysed.size(), 0);
}

RunAnalysis StreamedRunAnalysis::finish(const std::string& run_name) {
  if (!m_batch.empty()) analyze_batch();
  return summarize_run(std::move(m_analysed), m_options, run_name);
}

}  // namespace gouge::analysis
