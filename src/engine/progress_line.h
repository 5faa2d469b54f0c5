#pragma once
// One progress line while a run goes: stage, strain reached, friction now, speed, time left.
// Rewritten in place on a terminal; on a pipe or a log file, a new line every 15 seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace gouge {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  // `steps_left`: the run's steps still to go, estimated (< 0: unknown); `estimated`: a rough
  // guess (before shear: how long compaction takes is not known ahead), shown as "~".
  // The rate shown is the stepping rate since the previous line (the output written included).
  void update(const std::string& text, std::int64_t step, std::size_t particles, std::int64_t steps_left,
              bool estimated, bool force = false);
  void finish(const std::string& text);

 private:
  bool m_enabled, m_tty;
  std::chrono::steady_clock::time_point m_start, m_last_print, m_last_rate;
  std::int64_t m_last_step = -1;
  double m_rate = 0.0;  // particle-steps per second, smoothed
};

}  // namespace gouge
