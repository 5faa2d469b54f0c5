#include "campaign/command_output.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/child_process.h"
#include "core/error.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

CommandOutput run_command(const std::vector<std::string>& argv, double timeout_s) {
  CommandOutput result;
  std::string name = (fs::temp_directory_path() / "gouge-command-XXXXXX").string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    result.text = "cannot create a temporary file in " + fs::temp_directory_path().string();
    return result;
  }
  ::close(fd);
  ChildCommand command;
  command.argv = argv;
  command.output_file = name;
  command.timeout_s = timeout_s;
  try {
    const ChildResult r = run_child(command);
    result.started = true;
    result.exit_code = r.timed_out ? -1 : r.exit_code;
    std::ifstream in(name);
    std::stringstream text;
    text << in.rdbuf();
    result.text = text.str();
    if (r.timed_out) result.text += "\n(" + r.describe() + ")";
  } catch (const Error& e) {
    result.text = e.what();
  }
  std::error_code ignored;
  fs::remove(name, ignored);
  return result;
}

}  // namespace gouge::campaign
