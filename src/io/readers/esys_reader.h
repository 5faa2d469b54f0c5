#pragma once
// ESyS-Particle outputs (checked against real ESyS-Particle 2.3.5 files: tests/data/readers/esys_real).
//
// Checkpoints (CheckPointer): per saved step a master file <prefix>_t=<step>_0.txt and one
// file per worker process <prefix>_t=<step>_<rank>.txt (rank >= 1).
//   master:  "V <version>", total steps, dt, step, the code's version string,
//            "BoundingBox xlo ylo zlo xhi yhi zhi", "PeriodicBoundaries px py pz",
//            "Dimension 3D", and on its last line the worker files' names.
//   workers: a line with the particle count, then one line per particle
//            x y z radius id tag mass x0 y0 z0 xold yold zold vx vy vz fx fy fz
//            shift(3) [quaternion(4) angular-velocity(3)], then the bonded groups (the intact
//            bonds: ForeignParticles::bonds) and the meshes (skipped).
//            A position may lie slightly outside the periodic box: ESyS wraps at neighbour
//            rebuilds only.
//
// Contacts (InteractionFieldSaver, one file per saved step, <name>.<n>[.dat]):
//   RAW_WITH_ID      id1 id2 ipx ipy ipz v
//   RAW_WITH_POS_ID  id1 id2 p1(3) p2(3) ip(3) v
//   RAW2             p1(3) r1 p2(3) r2 ip(3) v   (no ids: matched to the checkpoint's particles by
//                    position modulo the periodic box, since ESyS writes the position of the
//                    periodic image the interaction sees, within the rounding of the printed digits)
// v: a vector field (the "force" of a frictional group: the total force on the first particle
// from the second, CRotFrictionInteraction::getForce) or a scalar (a normal force magnitude).
// The rows are every pair of the neighbour list: pairs that do not touch carry exactly zero force
// and are not contacts.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/readers/foreign_contacts.h"
#include "io/readers/foreign_particles.h"

namespace gouge::readers {

enum class EsysFieldFormat { raw_with_id, raw_with_pos_id, raw2 };

// The master file of one checkpoint.
struct EsysCheckpointHeader {
  std::string file;
  std::int64_t total_steps = 0;
  double timestep_s = 0.0;
  std::int64_t step = 0;
  std::string code_version;
  Box box;  // with the periodic flags
  std::vector<std::filesystem::path> worker_files;  // beside the master file
};

// Whether the file is a checkpoint master file (its first line is "V <number>").
bool is_esys_master_file(const std::filesystem::path& path);
EsysCheckpointHeader read_esys_master(const std::filesystem::path& path);

// The particles of one checkpoint (one time step). `files` may hold the master file, the worker
// files, or both: a master file brings its workers, and worker files given alone bring the master
// beside them when it exists (it holds the box and the periodic axes). Without a master, box is
// empty and step comes from "t=<step>" in the names.
ForeignParticles read_esys_checkpoint(const std::vector<std::filesystem::path>& files);

// The checkpoint step in a file name ("snap_t=129000_1.txt" -> 129000), -1 if none.
std::int64_t esys_checkpoint_step(const std::filesystem::path& path);

// box: the periodic box for RAW2 matching (from the checkpoint or the options; none: no axis is
// periodic). position_tolerance_m > 0 replaces the tolerance derived from the printed digits.
// `particles` is needed for RAW2 only.
RawContacts read_esys_field(const std::filesystem::path& path, EsysFieldFormat format,
                            const ForeignParticles* particles, const std::optional<Box>& box,
                            double position_tolerance_m);

// Half a unit of the last digit a number was printed with: "0.00421045" -> 5e-9,
// "9.37123e-06" -> 5e-12, "12" -> 0.5. What a value read from text may differ from the
// value that was printed.
double printed_half_unit(std::string_view token);

}  // namespace gouge::readers
