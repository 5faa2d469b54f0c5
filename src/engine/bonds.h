#pragma once
// The bonds of breakable grains as an interaction of the force pass (engine/interaction.h): each
// intact bond of the list is evaluated by the brittle-beam law (physics/brittle_beam_bond.h) once
// a pass, bond-major and independently (any thread count: the same bits), and every local
// particle adds its bonds' forces and torques after its contacts and side walls, in the order of
// its partners' global ids. A bond found broken exerts no force from that step on: it leaves the
// list at the next remap and becomes a break record (which term broke it, its loads, the
// elastic energy released), and its pair becomes an ordinary contact of the run's law, with no
// tangential history, from the next neighbour-list build on (a break makes the next step build
// one). A bonded pair is never a contact: the pair list drops it (drop_bonded_pairs).
//
// On several ranks every rank holds the whole list (it is small next to the particles) and
// evaluates the bonds with a local particle, the other end a ghost: a bond across a brick face
// is evaluated on both sides from the same bits, so both decide the same break. The rank of the
// bond's first particle records it; sync_breaks gives every rank every break of the step, so the
// lists stay the same everywhere.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/bond_break.h"
#include "core/snapshot.h"
#include "engine/communicator.h"
#include "engine/interaction.h"
#include "engine/pair_list.h"
#include "model/bond_list.h"
#include "model/particle_store.h"
#include "physics/brittle_beam_bond.h"

namespace gouge {

class Bonds : public Interaction {
 public:
  Bonds() = default;
  Bonds(BondList list, const physics::BrittleBeamParams& params) : m_list(std::move(list)), m_params(params) {}

  const BondList& list() const { return m_list; }
  const physics::BrittleBeamParams& params() const { return m_params; }
  bool empty() const { return m_list.size() == 0; }
  // Replaces the list (a restore); remap must follow.
  void set_list(BondList list) { m_list = std::move(list); m_slot_i.clear(); }

  // After the slots changed (a list build, a sort, a restore): drops the bonds broken since the
  // last remap, finds every bond's two slots by id and lists each local particle's bonds in the
  // order of the partners' ids. A bond with a local particle must have the other among the
  // slots (a ghost: the ghost reach covers the longest bond); one with none is not evaluated here.
  void remap(const ParticleStore& particles, std::size_t local_count);
  // Removes the pairs of bonded particles from a pair list just built (before it is indexed).
  void drop_bonded_pairs(PairList& pairs) const;

  // (Interaction) Evaluates every bond (bond-major, threaded), notes the breaks.
  void prepare(const ParticleStore& particles, std::size_t local_count, std::uint64_t list_generation) override;
  // (Interaction) Adds each listed particle's bonds, by the partners' ids.
  double add_to(const ForcePass& pass, const std::int32_t* particles, std::size_t count) override;

  // The pass's box, step and time, for the break records (set before each pass).
  void set_clock(const Box& box, std::int64_t step, double time_s) {
    m_box = box;
    m_step = step;
    m_time_s = time_s;
  }
  // The breaks found since take_breaks was last called, by step, then in bond order (the ids').
  std::vector<BondBreakRecord> take_breaks() { return std::exchange(m_new_breaks, {}); }
  // Whether the last pass broke a bond on any rank (after sync_breaks; a restore sets it).
  bool broke_in_last_pass() const { return m_broke_in_last_pass; }
  // Whether the last pass broke a bond this rank evaluates (what sync_breaks is asked for).
  bool broke_here_in_last_pass() const { return m_broke_here; }
  // After a step's pass, on every rank: `any` says whether any rank broke a bond (all agree).
  // Then every rank gets every break record of the pass and marks those bonds broken.
  void sync_breaks(Communicator& comm, bool any);
  // Intact bonds now (those broken in the last pass no longer count).
  std::int64_t intact_count() const { return static_cast<std::int64_t>(m_list.size()) - m_pending_removal; }
  // The intact bonds (without those broken in the last pass): what a checkpoint keeps.
  BondList intact_list() const;
  // Off: a pass finds no break (a refresh of the forces, which is not a step).
  void set_breaking(bool on) { m_breaking = on; }
  // After a restore: whether the pass before the checkpoint broke a bond (the step after it builds).
  void set_broke_in_last_pass(bool broke) { m_broke_in_last_pass = broke; }
  // Per bond of list(): whether it was intact in the last pass.
  const std::vector<std::uint8_t>& intact_flags() const { return m_intact; }
  // The bonds' forces of the last pass, for snapshots: per bond of list(), zero for a broken one
  // and for one this rank does not evaluate.
  const std::vector<physics::BondForce>& last_forces() const { return m_force; }
  // Whether this rank holds bond k's first particle (as a local one): the rank that reports it.
  bool reports(std::size_t k) const { return m_slot_i[k] >= 0 && static_cast<std::size_t>(m_slot_i[k]) < m_local_count; }

 private:
  BondList m_list;
  physics::BrittleBeamParams m_params;
  // per bond: the two slots (remap; -1 both when this rank does not evaluate it), intact in the
  // last pass, the last pass's results
  std::vector<std::int32_t> m_slot_i, m_slot_j;
  std::vector<std::uint8_t> m_intact;
  std::vector<physics::BondForce> m_force;
  // per local particle: its bonds (first_of[p] .. first_of[p+1]) by partner id
  std::vector<std::int32_t> m_first_of, m_bonds_of;
  // per slot (local and ghost): its bonded partners' slots, for drop_bonded_pairs
  std::vector<std::int32_t> m_partner_first, m_partner_slots;
  std::size_t m_local_count = 0;
  std::int64_t m_pending_removal = 0;
  bool m_broke_in_last_pass = false, m_broke_here = false;
  std::size_t m_reported_from = 0;  // m_new_breaks from here on: this pass's, not yet synced
  bool m_breaking = true;
  std::vector<BondBreakRecord> m_new_breaks;
  Box m_box;
  std::int64_t m_step = 0;
  double m_time_s = 0.0;
};

}  // namespace gouge
