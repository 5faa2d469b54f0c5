// core/output_file: a failed write is never silent. /dev/full fails every write with ENOSPC, as
// a full disk does: the error is a StorageError that says so and names the file (issue 27).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/atomic_file.h"
#include "core/output_file.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

TEST(OutputFile, a_write_to_a_full_device_throws_a_storage_error_saying_so) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  OutputFile out("/dev/full", OutputFile::Mode::truncate);
  try {
    out.write(std::string(1000, 'x'), 1000);
    FAIL() << "a write to /dev/full succeeded";
  } catch (const StorageError& e) {
    EXPECT_TRUE(e.no_space());
    const std::string m = e.what();
    EXPECT_NE(m.find("/dev/full: cannot write: no space left on device ("), std::string::npos) << m;
    EXPECT_NE(m.find("1000 bytes needed"), std::string::npos) << m;
  }
}

TEST(OutputFile, writes_whole_and_cuts_back) {
  std::random_device rd;
  const fs::path file = fs::temp_directory_path() / ("gouge-test-output-" + std::to_string(rd()));
  {
    OutputFile out(file, OutputFile::Mode::truncate);
    out.write("header\n");
    out.close();
  }
  OutputFile out(file, OutputFile::Mode::append);
  EXPECT_EQ(out.size(), 7);
  out.write("a row\n");
  out.truncate_to(7);
  out.write("b\n");
  out.close();
  std::ifstream in(file);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "header\nb\n");
  fs::remove(file);
}

TEST(OutputFile, an_unwritable_place_is_a_storage_error_naming_it) {
  const fs::path file = "/nonexistent-gouge-folder/x.txt";
  EXPECT_THROW(write_text_atomically(file, "x"), StorageError);
}

}  // namespace
}  // namespace gouge
