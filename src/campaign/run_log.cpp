#include "campaign/run_log.h"

#include <fstream>

namespace gouge::campaign {

std::string last_error_line(const std::filesystem::path& log) {
  static const std::string prefix = "gouge run: error: ";
  std::ifstream in(log);
  std::string line, found;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) found = line.substr(prefix.size());
  return found;
}

}  // namespace gouge::campaign
