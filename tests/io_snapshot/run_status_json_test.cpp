// run_status.json round-trips any message and folder name: quotes, backslashes, newlines,
// control characters and non-ASCII text (checked with an independent JSON parser, too).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "io/run_status_json.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  std::random_device rd;
  return fs::temp_directory_path() / ("gouge-test-" + name + "-" + std::to_string(rd()));
}

TEST(RunStatusJson, message_and_folder_with_newlines_controls_and_non_ascii_round_trip) {
  // A run folder named in Greek with a newline in it, and a message that quotes it.
  const fs::path dir = fresh_folder("status") / "σ_n \"15\" MPa\nrun";
  fs::create_directories(dir);
  const std::string message = "line 1\nline 2\t\"quoted\" back\\slash \x01\x1f bell\a "
                              "μ = 0.5, 摩擦 " + dir.string();
  const RunStatus written{"failed", 123456789012, 0.0512345678901234, message};
  write_run_status(dir / "run_status.json", written);

  const RunStatus read = read_run_status(dir / "run_status.json");
  EXPECT_EQ(read.state, "failed");
  EXPECT_EQ(read.step, 123456789012);
  EXPECT_EQ(read.shear_strain, 0.0512345678901234);
  EXPECT_EQ(read.message, message);

  // One line of valid JSON: the control characters are escaped, not written raw.
  std::ifstream in(dir / "run_status.json");
  std::string first, rest;
  std::getline(in, first);
  EXPECT_FALSE(std::getline(in, rest) && !rest.empty()) << "more than one line";
  EXPECT_EQ(first.find('\x01'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(first)["message"], message);
  fs::remove_all(dir.parent_path());
}

TEST(RunStatusJson, invalid_utf8_is_replaced_not_refused) {
  const fs::path dir = fresh_folder("status-latin1");
  fs::create_directories(dir);
  write_run_status(dir / "run_status.json", {"failed", 1, 0.0, "caf\xe9 (latin-1)"});
  EXPECT_EQ(read_run_status(dir / "run_status.json").message, "caf\xef\xbf\xbd (latin-1)");
  fs::remove_all(dir);
}

TEST(RunStatusJson, a_file_that_is_not_a_status_is_an_error_naming_it) {
  const fs::path dir = fresh_folder("status-bad");
  fs::create_directories(dir);
  std::ofstream(dir / "run_status.json") << "{\"state\": \"running\", \"step\": \"many\"}";
  try {
    read_run_status(dir / "run_status.json");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run_status.json"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gouge
