#include "io/run_status_json.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gouge {

void write_run_status(const std::filesystem::path& file, const RunStatus& status) {
  const nlohmann::json j = {{"state", status.state},
                            {"step", status.step},
                            {"shear_strain", status.shear_strain},
                            {"message", status.message}};
  write_text_atomically(file, j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

RunStatus read_run_status(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot be read");
  RunStatus s;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw Error(file.string() + ": not a run status file: expected a JSON object");
    s.state = j.value("state", s.state);
    s.step = j.value("step", s.step);
    s.shear_strain = j.value("shear_strain", s.shear_strain);
    s.message = j.value("message", s.message);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not a run status file: {}", file.string(), e.what()));
  }
  return s;
}

}  // namespace gouge
