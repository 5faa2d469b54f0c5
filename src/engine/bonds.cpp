#include "engine/bonds.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

#include "core/error.h"
#include "engine/parallel.h"
#include "engine/slots_by_id.h"

namespace gouge {

namespace {

physics::BondState state_of(const ParticleStore& ps, const Box& box, std::int32_t a, std::int32_t b) {
  return {minimum_image(box, ps.position_m[a], ps.position_m[b]), ps.orientation[a], ps.orientation[b],
          ps.radius_m[a], ps.radius_m[b]};
}

template <class T>
void keep(std::vector<T>& v, const std::vector<std::uint8_t>& intact) {
  std::size_t out = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (intact[k]) v[out++] = v[k];
  v.resize(out);
}

}  // namespace

void Bonds::remap(const ParticleStore& ps, std::size_t local_count) {
  if (m_pending_removal > 0) {
    for_each_field([&](const char*, auto& v) { keep(v, m_intact); }, m_list);
    m_pending_removal = 0;
  }
  const std::size_t nb = m_list.size();
  const SlotsById slots(ps.id);  // (a local slot before a ghost of the same id)
  const auto local = [&](std::int32_t s) { return s >= 0 && static_cast<std::size_t>(s) < local_count; };
  m_local_count = local_count;
  m_slot_i.resize(nb);
  m_slot_j.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    std::int32_t a = slots.find(m_list.id_i[k]), b = slots.find(m_list.id_j[k]);
    if (!local(a) && !local(b)) {
      a = b = -1;  // another rank's bond
    } else if (a < 0 || b < 0) {
      throw Error("bond " + std::to_string(m_list.id_i[k]) + "-" + std::to_string(m_list.id_j[k]) +
                  " has particle " + std::to_string(a < 0 ? m_list.id_i[k] : m_list.id_j[k]) +
                  " beyond this rank's ghosts: the bond is stretched past the ghost reach (the run is "
                  "unstable, or use fewer ranks)");
    }
    m_slot_i[k] = a;
    m_slot_j[k] = b;
  }
  m_intact.assign(nb, 1);
  m_force.assign(nb, physics::BondForce{});
  // every slot's bonds and bonded partners (CSR), each particle's by its partner's id
  const std::size_t slots_total = ps.size();
  std::vector<std::int32_t> count(slots_total + 1, 0);
  for (std::size_t k = 0; k < nb; ++k) {
    if (m_slot_i[k] < 0) continue;
    ++count[static_cast<std::size_t>(m_slot_i[k]) + 1];
    ++count[static_cast<std::size_t>(m_slot_j[k]) + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  m_partner_first = count;
  m_partner_slots.assign(static_cast<std::size_t>(count.back()), 0);
  std::vector<std::int32_t> bond_of(static_cast<std::size_t>(count.back()), 0);
  std::vector<std::int32_t> fill(count.begin(), count.end() - 1);
  // (as j first, then as i: with the list sorted by (id_i, id_j), each particle's bonds as j
  // come in the order of id_i, those as i in the order of id_j, and every id_i < id_j)
  for (std::size_t k = 0; k < nb; ++k) {
    if (m_slot_j[k] < 0) continue;
    const auto j = static_cast<std::size_t>(m_slot_j[k]);
    bond_of[static_cast<std::size_t>(fill[j])] = static_cast<std::int32_t>(k);
    m_partner_slots[static_cast<std::size_t>(fill[j]++)] = m_slot_i[k];
  }
  for (std::size_t k = 0; k < nb; ++k) {
    if (m_slot_i[k] < 0) continue;
    const auto i = static_cast<std::size_t>(m_slot_i[k]);
    bond_of[static_cast<std::size_t>(fill[i])] = static_cast<std::int32_t>(k);
    m_partner_slots[static_cast<std::size_t>(fill[i]++)] = m_slot_j[k];
  }
  m_first_of.assign(count.begin(), count.begin() + static_cast<std::ptrdiff_t>(local_count) + 1);
  m_bonds_of.assign(bond_of.begin(), bond_of.begin() + count[local_count]);
}

void Bonds::drop_bonded_pairs(PairList& pairs) const {
  if (m_list.size() == 0) return;
  std::size_t out = 0;
  const auto bonded = [&](std::int32_t a, std::int32_t b) {
    const auto s = static_cast<std::size_t>(a);
    if (s + 1 >= m_partner_first.size()) return false;
    for (std::int32_t q = m_partner_first[s]; q < m_partner_first[s + 1]; ++q)
      if (m_partner_slots[static_cast<std::size_t>(q)] == b) return true;
    return false;
  };
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (bonded(pairs.i[k], pairs.j[k])) continue;
    pairs.i[out] = pairs.i[k];
    pairs.j[out] = pairs.j[k];
    for_each_field([&](const char*, auto& v) { if (v.size() == pairs.size()) v[out] = v[k]; }, pairs);
    ++out;
  }
  pairs.i.resize(out);
  pairs.j.resize(out);
  for_each_field([&](const char*, auto& v) { if (v.size() > out) v.resize(out); }, pairs);
}

void Bonds::prepare(const ParticleStore& ps, std::size_t, std::uint64_t) {
  const std::size_t nb = m_list.size();
  if (m_slot_i.size() != nb) throw Error("internal: the bonds were not remapped after their list changed");
  // every intact bond independently (so any thread count gives the same bits)
  const auto evaluate = [&](std::size_t first, std::size_t end) {
    for (std::size_t k = first; k < end; ++k) {
      if (!m_intact[k] || m_slot_i[k] < 0) continue;
      const physics::BondReference ref{m_list.rest_length_m[k], m_list.direction[k], m_list.orientation_i[k],
                                       m_list.orientation_j[k]};
      m_force[k] = physics::brittle_beam_bond_force(m_params, ref, state_of(ps, m_box, m_slot_i[k], m_slot_j[k]));
    }
    return false;
  };
  any_of_ranges(nb, nb, evaluate);
  // the breaks, in list order (the ids' order): recorded, and from now on no force
  if (!m_breaking) return;
  m_broke_in_last_pass = m_broke_here = false;
  m_reported_from = m_new_breaks.size();
  for (std::size_t k = 0; k < nb; ++k) {
    if (!m_intact[k] || m_slot_i[k] < 0) continue;
    const physics::BondForce f = m_force[k];
    const physics::BondBreak mode = physics::break_mode(f);
    if (mode == physics::BondBreak::intact) continue;
    m_intact[k] = 0;
    m_force[k] = physics::BondForce{};
    ++m_pending_removal;
    m_broke_here = m_broke_in_last_pass = true;
    if (!reports(k)) continue;  // (the rank of its first particle records it)
    BondBreakRecord r;
    r.step = m_step;
    r.time_s = m_time_s;
    r.id_i = m_list.id_i[k];
    r.id_j = m_list.id_j[k];
    r.grain = m_list.grain[k];
    const std::int32_t a = m_slot_i[k];
    r.bond_vector_m = minimum_image(m_box, ps.position_m[a], ps.position_m[m_slot_j[k]]);
    r.midpoint_m = ps.position_m[a] + r.bond_vector_m * 0.5;
    r.normal_force_n = f.normal_force_n;
    r.shear_force_n = f.shear_force_n;
    r.bending_moment_nm = f.bending_moment_nm;
    r.twisting_moment_nm = f.twisting_moment_nm;
    r.normal_term = f.normal_term;
    r.shear_term = f.shear_term;
    r.mode = static_cast<std::int32_t>(mode);
    r.elastic_energy_j = f.elastic_energy_j;
    m_new_breaks.push_back(r);
  }
}

void Bonds::sync_breaks(Communicator& comm, bool any) {
  m_broke_in_last_pass = any;
  if (comm.size() == 1 || !any) return;
  // this pass's records of every rank, to every rank (a break is reported by one rank only)
  Bytes mine;
  append_pod(mine, m_new_breaks.data() + m_reported_from, m_new_breaks.size() - m_reported_from);
  m_new_breaks.resize(m_reported_from);
  Bytes all;
  if (comm.is_root())
    for (const Bytes& part : comm.gather_to_root(mine)) all.insert(all.end(), part.begin(), part.end());
  else
    comm.gather_to_root(mine);
  std::vector<BondBreakRecord> got = pods_of<BondBreakRecord>(comm.broadcast_from_root(all));
  // in the order of one rank: the list's, which is that of the ids
  std::sort(got.begin(), got.end(), [](const BondBreakRecord& a, const BondBreakRecord& b) {
    return std::tuple(a.step, a.id_i, a.id_j) < std::tuple(b.step, b.id_i, b.id_j);
  });
  for (const BondBreakRecord& r : got) {
    // the list is sorted by (id_i, id_j) (make_bonds; removals keep the order)
    std::size_t lo = 0, hi = m_list.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (std::pair(m_list.id_i[mid], m_list.id_j[mid]) < std::pair(r.id_i, r.id_j)) lo = mid + 1; else hi = mid;
    }
    if (lo == m_list.size() || m_list.id_i[lo] != r.id_i || m_list.id_j[lo] != r.id_j)
      throw Error("internal: a rank broke bond " + std::to_string(r.id_i) + "-" + std::to_string(r.id_j) +
                  ", which is not in this rank's list");
    if (m_intact[lo]) {  // (a bond this rank does not evaluate)
      m_intact[lo] = 0;
      m_force[lo] = physics::BondForce{};
      ++m_pending_removal;
    }
    m_new_breaks.push_back(r);
  }
}

BondList Bonds::intact_list() const {
  BondList out = m_list;
  if (m_pending_removal > 0) for_each_field([&](const char*, auto& v) { keep(v, m_intact); }, out);
  return out;
}

double Bonds::add_to(const ForcePass& pass, const std::int32_t* list, std::size_t count) {
  Vec3* force = pass.particles.force_n.data();
  Vec3* torque = pass.particles.torque_n_m.data();
  for (std::size_t q = 0; q < count; ++q) {
    const auto p = static_cast<std::size_t>(list[q]);
    for (std::int32_t b = m_first_of[p]; b < m_first_of[p + 1]; ++b) {
      const auto k = static_cast<std::size_t>(m_bonds_of[static_cast<std::size_t>(b)]);
      if (!m_intact[k]) continue;
      const physics::BondForce& f = m_force[k];
      if (static_cast<std::size_t>(m_slot_i[k]) == p) {
        force[p] += f.force_i;
        torque[p] += f.torque_i;
      } else {
        force[p] -= f.force_i;
        torque[p] += f.torque_j;
      }
    }
  }
  return 0.0;
}

}  // namespace gouge
