#include "engine/progress_line.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace gouge {

ProgressLine::ProgressLine(bool enabled)
    : m_enabled(enabled), m_tty(::isatty(STDERR_FILENO) != 0),
      m_start(std::chrono::steady_clock::now()), m_last_print(m_start), m_last_rate(m_start) {}

void ProgressLine::update(const std::string& text, std::int64_t step, std::size_t particles, std::int64_t steps_left,
                          bool estimated, bool force) {
  if (!m_enabled) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - m_last_print).count();
  if (!force && since_print < (m_tty ? 0.5 : 15.0)) return;
  const double since_rate = std::chrono::duration<double>(now - m_last_rate).count();
  if (m_last_step >= 0 && since_rate > 0 && step > m_last_step) {
    const double rate = static_cast<double>(step - m_last_step) * particles / since_rate;
    m_rate = m_rate > 0 ? 0.7 * m_rate + 0.3 * rate : rate;
  }
  m_last_step = step;
  m_last_rate = now;
  m_last_print = now;
  std::string eta = "--:--";
  if (steps_left >= 0 && m_rate > 0) {
    const int s = static_cast<int>(static_cast<double>(steps_left) * static_cast<double>(particles) / m_rate);
    const std::string time = s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                                       : fmt::format("{}:{:02d}", s / 60, s % 60);
    eta = fmt::format("{}{}", estimated ? "~" : "", time);
  }
  // (no rate before two lines have been printed: "--", not 0)
  const std::string rate = m_rate > 0 ? fmt::format("{:.3g}", m_rate) : std::string("--");
  const std::string line = fmt::format("{}  step {}  {} particle-steps/s  left {}", text, step, rate, eta);
  if (m_tty) std::fprintf(stderr, "\r\033[K%s", line.c_str()); else std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

void ProgressLine::finish(const std::string& text) {
  if (!m_enabled) return;
  if (m_tty) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

}  // namespace gouge
