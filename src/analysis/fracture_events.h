#pragma once
// Fracture events of breakable grains (docs/analysis.md, "Fracture events"): the run's bond
// breaks (RUN_DIR/bond_breaks.h5) grouped in space and time, each break told whether it split a
// fragment in two, and the events set against the run's friction.
//
// Two breaks belong to one event when they are at most max_gap_steps apart in time and their
// midpoints at most max_distance_m apart (minimum image): single linkage, so that a crack that
// runs through a grain bond by bond is one event however long it is. Whether a break split a
// fragment is exact, not guessed from the geometry: the breaks are replayed backwards from a
// snapshot's intact bonds (a union-find that adds each broken bond back, latest first); a bond
// that joins two components there is one whose breaking cut a fragment in two.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/friction_series.h"
#include "core/bond_break.h"
#include "core/snapshot.h"

namespace gouge::analysis {

struct FractureEventOptions {
  // A stress wave (speed sqrt(E / rho)) crosses one bonded particle in about 9 steps at the
  // bonds' default time step (dt = 0.2 sqrt(m* / k_r), docs/engine.md): 100 steps is about 11
  // particle crossings, enough for a crack through a grain of tens of particles.
  std::int64_t max_gap_steps = 100;
  // Breaks further apart are separate events; 0: twice the median bond length of the breaks.
  double max_distance_m = 0.0;
};

// What replaying the breaks says about one of them.
struct BreakSplit {
  bool known = false;  // false: after the reference snapshot, or its bond still there
  bool split = false;  // its breaking made one fragment two
  // The two fragments it left (particles), larger first; 0 when it split nothing.
  std::uint32_t larger_particles = 0, smaller_particles = 0;
};

// breaks: in step order (as bond_breaks.h5 holds them). reference: a snapshot whose intact
// bonds are the state after every break at or before its step. Throws gouge::Error for a break
// that names a particle the snapshot does not hold.
std::vector<BreakSplit> replay_breaks(const std::vector<BondBreakRecord>& breaks,
                                      const Snapshot& reference);

struct FractureEvent {
  std::int64_t first_step = 0, last_step = 0;
  double time_s = 0.0, shear_strain = 0.0;  // of the first break
  Vec3 centre_m;                            // mean midpoint, back inside the box on periodic axes
  double extent_m = 0.0;                    // largest midpoint distance from the centre
  std::size_t breaks = 0, tension_breaks = 0, shear_breaks = 0;
  std::size_t grains = 0;                   // distinct parent grains (-1 counts as one)
  double energy_released_j = 0.0;
  std::string dominant_mode;                // "tension", "shear" or "mixed" (equal counts)
  // From replay_breaks: breaks that split a fragment (-1: not all known), and the largest piece
  // any of them split off (the smaller side: 1-2 particles is a chip, more is a split grain).
  std::int64_t splits = -1;
  std::uint32_t largest_piece_split_off = 0;
  // Friction at the timeseries rows around the first break (NaN without timeseries.csv), and
  // the stage of the row before it (empty without a stage column).
  double friction_before = NAN, friction_after = NAN;
  std::string stage;
};

struct FractureEvents {
  double max_distance_m = 0.0;          // as used (the default resolved)
  std::int64_t max_gap_steps = 0;
  std::vector<FractureEvent> events;    // by first step
  std::vector<std::uint32_t> event_of_break;  // by break index
};

// splits: replay_breaks' answer (same length as breaks) or empty when there is no reference.
FractureEvents group_fracture_events(const std::vector<BondBreakRecord>& breaks, const Box& box,
                                     const std::vector<BreakSplit>& splits,
                                     const FractureEventOptions& options = {},
                                     const FrictionSeries* friction = nullptr);

// Do the events come with friction drops more often than chance? An event falls in a drop when
// the friction falls over the timeseries interval holding its first break; chance is the share
// of the intervals (between the first and the last event) in which the friction falls.
struct EventsAgainstFriction {
  std::size_t events = 0;           // with friction known on both sides
  std::size_t in_drops = 0;         // of those, in an interval of falling friction
  double drop_share = NAN;          // of the intervals in the events' span: the chance rate
  double binomial_p = NAN;          // two-sided exact test of in_drops against drop_share
};
EventsAgainstFriction events_against_friction(const FractureEvents& events,
                                              const FrictionSeries& friction);

// analysis/fracture_events.csv: one row an event (docs/analysis-files.md).
std::string fracture_events_csv(const FractureEvents& events);

}  // namespace gouge::analysis
