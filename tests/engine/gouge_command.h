#pragma once
// Runs the built `gouge` binary with arguments, for the tests of what a user sees.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace gouge::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline CommandResult run_gouge(const std::string& args) {
  const std::string cmd = std::string(GOUGE_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

}  // namespace gouge::testing
