// Every malformed foreign input stops with a gouge::Error naming the file and the line.
#include <gtest/gtest.h>

#include "io/foreign_input.h"
#include "io/readers/csv_reader.h"
#include "io/readers/esys_reader.h"
#include "io/readers/foreign_particles.h"
#include "io/readers/lammps_dump.h"
#include "io/readers/liggghts_contacts.h"
#include "io/readers/mercury_reader.h"
#include "reader_test_support.h"

namespace gouge {
namespace {

using test::expect_error_mentions;
using test::reader_data;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

const std::vector<std::string> kKeywords = {"id", "force", "contactPoint"};

ForeignInput liggghts_with(const std::filesystem::path& contacts) {
  ForeignInput in;
  in.format = ForeignFormat::liggghts;
  in.contact_files = {contacts};
  in.particle_files = {reader_data("liggghts/atoms.dump")};
  in.columns = kKeywords;
  in.assembly.boundaries.plate_types = {2};
  return in;
}

TEST(MalformedInput, TruncatedDumpNamesFileAndLine) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("liggghts/contacts_a_200.dump")));
  lines.resize(20);  // header of 9 lines + 11 of its 47 rows
  auto path = dir.write("cut.dump", join(lines));
  expect_error_mentions([&] { readers::read_liggghts_contacts(path, kKeywords); },
                        {"cut.dump:20:", "expected", "rows", "truncated"});
}

TEST(MalformedInput, RowWithAMissingColumnNamesFileAndLine) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("liggghts/contacts_a_200.dump")));
  lines[12] = lines[12].substr(0, lines[12].rfind(' ', lines[12].size() - 2));  // drop last value
  auto path = dir.write("short.dump", join(lines));
  expect_error_mentions([&] { readers::read_liggghts_contacts(path, kKeywords); },
                        {"short.dump:13:", "expected 9 values", "got 8"});
}

TEST(MalformedInput, NanInARowNamesFileLineAndColumn) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("liggghts/contacts_a_200.dump")));
  lines[10] = "1 37 0 nan -0.00653035 0.0455261 0.000208613 0.000200575 0.000251496";
  auto path = dir.write("nan.dump", join(lines));
  expect_error_mentions([&] { readers::read_liggghts_contacts(path, kKeywords); },
                        {"nan.dump:11:", "column 4", "finite number"});
}

TEST(MalformedInput, UnknownParticleIdNamesFileAndLine) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("liggghts/contacts_a_200.dump")));
  lines[9] = "1 9999 0 0.0178779 -0.00653035 0.0455261 0.000208613 0.000200575 0.000251496";
  auto path = dir.write("unknown.dump", join(lines));
  expect_error_mentions([&] { read_foreign(liggghts_with(path)); },
                        {"unknown.dump:10:", "unknown particle id 9999", "atoms.dump"});
}

TEST(MalformedInput, UnknownKeywordAndMissingColumnsListAreExplained) {
  expect_error_mentions([&] { readers::liggghts_layout({"id", "forces"}); },
                        {"unknown compute pair/gran/local keyword 'forces'", "contactPoint"});
  expect_error_mentions(
      [&] { readers::read_liggghts_contacts(reader_data("liggghts/contacts_a_200.dump"), {}); },
      {"contacts_a_200.dump", "--columns"});
  expect_error_mentions(
      [&] { readers::read_liggghts_contacts(reader_data("liggghts/contacts_a_200.dump"), {"id", "force"}); },
      {"c_cpg[7]", "only 6 values"});
}

TEST(MalformedInput, MissingHeaderNamesFileAndLine) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("liggghts/contacts_a_200.dump")));
  lines.erase(lines.begin() + 4, lines.begin() + 8);  // BOX BOUNDS block
  auto path = dir.write("nobox.dump", join(lines));
  expect_error_mentions([&] { readers::read_lammps_dump(path); }, {"nobox.dump:5:", "BOX BOUNDS"});
  auto csv = dir.write("contacts.csv", "2,3,1.0,0,0\n");
  expect_error_mentions([&] { readers::read_csv_contacts(csv, false); }, {"contacts.csv:1:", "header"});
}

TEST(MalformedInput, DataFileWithTooFewAtomsNamesFileAndLine) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("liggghts/tiny.data")));
  lines.erase(lines.begin() + 20);  // one Atoms row
  auto path = dir.write("short.data", join(lines));
  expect_error_mentions([&] { readers::read_lammps_data_file(path); },
                        {"short.data:", "125 rows", "126 atoms"});
}

TEST(MalformedInput, EsysFilesNameFileAndLine) {
  test::ScratchFolder dir;
  auto path = dir.write("snap_t=5_1.txt", "2\n0 0 0 0.5 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n");
  expect_error_mentions([&] { readers::read_esys_checkpoint({path}); },
                        {"snap_t=5_1.txt:2:", "1 of the 2 particles"});
  auto field = dir.write("force.3", "1 2 0 0 0 1 0 0\n1 2 0 0 0 1 0\n");
  expect_error_mentions([&] { readers::read_esys_field(field, readers::EsysFieldFormat::raw_with_id, nullptr, std::nullopt, 0); },
                        {"force.3:2:", "expected 8 values"});
}

TEST(MalformedInput, MercuryFstatWithAWrongRowNamesFileAndLine) {
  test::ScratchFolder dir;
  auto lines = lines_of(test::read_text(reader_data("mercury/tiny.fstat")));
  lines[4] = "0.001 0 1 0.0005 0.001";
  auto path = dir.write("bad.fstat", join(lines));
  expect_error_mentions([&] { readers::read_mercury_fstat(path); }, {"bad.fstat:5:", "expected 16 values"});
}

// A force file cut in the middle of its last row (no line end, the last value shorter than any
// before it) is refused with the line; whole rows, and a last row without its line end but with
// all its digits, are read.
TEST(MalformedInput, EsysForceFileCutMidRowIsRefusedWithTheLine) {
  test::ScratchFolder dir;
  const std::string rows = "1 2 0.1 0.2 0.3 -0.880445\n3 4 0.1 0.2 0.3 0.0124937\n5 6 0.1 0.2 0.3 0\n";
  const auto read = [](const std::filesystem::path& p) {
    return readers::read_esys_field(p, readers::EsysFieldFormat::raw_with_id, nullptr, std::nullopt, 0);
  };
  for (const std::string cut : {"7 8 0.1 0.2 0.3 -0", "7 8 0.1 0.2 0.3 -0.88", "7 8 0.1 0.2 0.3 0."}) {
    const auto path = dir.write("force_cut.dat", rows + cut);
    expect_error_mentions([&] { read(path); }, {"force_cut.dat:4:", "ends in the middle of this row"});
  }
  EXPECT_EQ(read(dir.write("force_whole.dat", rows + "7 8 0.1 0.2 0.3 -0.880445")).rows.size(), 4u);
  EXPECT_EQ(read(dir.write("force_zero.dat", rows + "7 8 0.1 0.2 0.3 0")).rows.size(), 4u);
  EXPECT_EQ(read(dir.write("force_ended.dat", rows + "7 8 0.1 0.2 0.3 -0.88\n")).rows.size(), 4u);
}

// A message that echoes input prints its control bytes escaped, not raw to the terminal.
TEST(MalformedInput, ControlBytesOfTheInputAreEscapedInMessages) {
  test::ScratchFolder dir;
  const auto path = dir.write("force_ctrl.dat", std::string("1 2 0 0 0 1\n1 2 0 \x1b[31m\x07 0 1\n"));
  try {
    readers::read_esys_field(path, readers::EsysFieldFormat::raw_with_id, nullptr, std::nullopt, 0);
    ADD_FAILURE() << "read";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\\x1b[31m\\x07"), std::string::npos) << what;
    for (const char c : what) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << what;
  }
}

}  // namespace
}  // namespace gouge
