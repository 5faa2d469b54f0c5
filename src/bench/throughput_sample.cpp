#include "bench/throughput_sample.h"

#include <algorithm>

namespace gouge::bench {

nlohmann::json to_json(const ThroughputSample& s) {
  return {{"particles", s.particles},
          {"steps", s.steps},
          {"wall_seconds", s.wall_seconds},
          {"particle_steps_per_second", s.particle_steps_per_second},
          {"mean_contacts", s.mean_contacts},
          {"contacts_per_second", s.contacts_per_second},
          {"cpu_share", s.cpu_share},
          {"peak_rss_bytes", s.peak_rss_bytes},
          {"ranks", s.ranks},
          {"log", s.log}};
}

ThroughputSample sample_from_json(const nlohmann::json& j) {
  ThroughputSample s;
  s.particles = j.at("particles").get<std::int64_t>();
  s.steps = j.at("steps").get<std::int64_t>();
  s.wall_seconds = j.at("wall_seconds").get<double>();
  s.particle_steps_per_second = j.at("particle_steps_per_second").get<double>();
  s.mean_contacts = j.value("mean_contacts", 0.0);
  s.contacts_per_second = j.value("contacts_per_second", 0.0);
  s.cpu_share = j.value("cpu_share", 0.0);
  s.peak_rss_bytes = j.value("peak_rss_bytes", std::int64_t{0});
  s.ranks = j.value("ranks", 1);
  s.log = j.value("log", std::string());
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

template <class Get>
double median_of(const std::vector<ThroughputSample>& samples, Get get) {
  std::vector<double> v;
  for (const auto& s : samples) v.push_back(get(s));
  return median(std::move(v));
}

}  // namespace

std::string ThroughputSeries::status() const {
  return failure.empty() ? std::string("measured") : failure.substr(0, failure.find('\n'));
}

double ThroughputSeries::median_particle_steps_per_second() const {
  return median_of(samples, [](const ThroughputSample& s) { return s.particle_steps_per_second; });
}

double ThroughputSeries::median_contacts_per_second() const {
  return median_of(samples, [](const ThroughputSample& s) { return s.contacts_per_second; });
}

double ThroughputSeries::median_cpu_share() const {
  return median_of(samples, [](const ThroughputSample& s) { return s.cpu_share; });
}

std::int64_t ThroughputSeries::max_peak_rss_bytes() const {
  std::int64_t m = 0;
  for (const auto& s : samples) m = std::max(m, s.peak_rss_bytes);
  return m;
}

nlohmann::json to_json(const ThroughputSeries& series) {
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& s : series.samples) samples.push_back(to_json(s));
  nlohmann::json j{{"code", series.code},
                   {"version", series.version},
                   {"workers", series.workers},
                   {"workers_are", series.kind == WorkerKind::threads ? "OpenMP threads" : "MPI ranks"},
                   {"median_particle_steps_per_second", series.median_particle_steps_per_second()},
                   {"median_contacts_per_second", series.median_contacts_per_second()},
                   {"median_cpu_share", series.median_cpu_share()},
                   {"max_peak_rss_bytes", series.max_peak_rss_bytes()},
                   {"samples", samples}};
  // "measured", or why not: "not installed: lmp not in PATH", "failed: ..." (the table's words)
  j["status"] = series.status();
  if (!series.failure.empty()) j["failure"] = series.failure;
  return j;
}

}  // namespace gouge::bench
