// One libFuzzer target per input format (the GOUGE_FUZZ_<name> it is built with,
// tests/fuzz/CMakeLists.txt): the input as a file of that format, read by every gouge reader
// of it. A reader may refuse an input only with a gouge::Error (or another std::exception);
// a crash, a hang, a sanitizer report or any other exception fails the target.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/config_toml.h"
#include "io/diameter_file.h"
#include "io/readers/csv_reader.h"
#include "io/readers/esys_reader.h"
#include "io/readers/lammps_bonds.h"
#include "io/readers/lammps_contacts.h"
#include "io/readers/lammps_dump.h"
#include "io/readers/liggghts_contacts.h"
#include "io/readers/mercury_reader.h"
#include "io/readers/plate_force_file.h"
#include "io/timeseries_table.h"

namespace {

namespace fs = std::filesystem;
using namespace gouge;

// The input as a file (the readers take paths), one per process.
const fs::path& input_file() {
  static const fs::path path = fs::temp_directory_path() / ("gouge_fuzz_input_" + std::to_string(getpid()));
  return path;
}

template <class F>
void refused_cleanly(F&& read) {
  try {
    read();
  } catch (const std::exception&) {
    // (refused: what every malformed input must get)
  }
}

void read_all(const std::string& text) {
  const fs::path& file = input_file();
  { std::ofstream(file, std::ios::binary) << text; }
#if defined(GOUGE_FUZZ_config)
  refused_cleanly([&] { (void)parse_config_text(text, "<fuzz>", {}); });
  refused_cleanly([&] { (void)parse_config_text("", "<fuzz>", {text}); });  // as a --set
#elif defined(GOUGE_FUZZ_liggghts)
  refused_cleanly([&] { (void)readers::read_liggghts_contacts(file, {"id", "force", "contactPoint"}); });
  refused_cleanly([&] { (void)readers::read_liggghts_contacts(file, {"pos", "id", "force", "force_normal", "contactArea"}); });
#elif defined(GOUGE_FUZZ_lammps)
  refused_cleanly([&] { (void)readers::read_lammps_dump(file); });
  refused_cleanly([&] { (void)readers::read_lammps_atom_dump(file); });
  refused_cleanly([&] { (void)readers::read_lammps_data_file(file); });
  refused_cleanly([&] {
    (void)readers::read_lammps_pair_local(file, {"dist", "fx", "fy", "fz", "p1", "p2", "p3", "p4", "p10", "p11", "p12",
                                                 "patom1", "patom2", "ptype1", "ptype2"},
                                          "granular");
  });
  refused_cleanly([&] { (void)readers::read_lammps_broken_bonds(file, {"time", "id1", "id2", "x", "y", "z"}); });
  refused_cleanly([&] { (void)readers::read_lammps_bond_dump(file, {"batom1", "batom2", "btype"}); });
#elif defined(GOUGE_FUZZ_esys)
  refused_cleanly([&] { (void)readers::read_esys_checkpoint({file}); });
  refused_cleanly([&] { (void)readers::read_esys_master(file); });
  for (auto format : {readers::EsysFieldFormat::raw_with_id, readers::EsysFieldFormat::raw_with_pos_id})
    refused_cleanly([&] { (void)readers::read_esys_field(file, format, nullptr, std::nullopt, 0.0); });
#elif defined(GOUGE_FUZZ_mercury)
  refused_cleanly([&] { (void)readers::read_mercury_data(file); });
  refused_cleanly([&] { (void)readers::read_mercury_fstat(file); });
#elif defined(GOUGE_FUZZ_csv)
  refused_cleanly([&] { (void)readers::read_csv_particles(file); });
  refused_cleanly([&] { (void)readers::read_csv_contacts(file, false); });
  refused_cleanly([&] { (void)readers::read_csv_contacts(file, true); });
#elif defined(GOUGE_FUZZ_timeseries)
  refused_cleanly([&] { (void)read_timeseries_csv(file); });
  refused_cleanly([&] { (void)read_diameter_file(file); });
#elif defined(GOUGE_FUZZ_plate_forces)
  refused_cleanly([&] { (void)readers::read_plate_force_file(file, {"step", "shear_strain", "fx_top", "fz_top"}, 0.0); });
  refused_cleanly([&] { (void)readers::read_plate_force_file(file, {"time", "shear_strain"}, 1e-6); });
#else
#error "build with one GOUGE_FUZZ_<target> defined"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  read_all(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
