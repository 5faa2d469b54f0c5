#include "engine/bonds.h"

#include <algorithm>
#include <numeric>
#include <string>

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
  const SlotsById slots(ps.id);
  m_slot_i.resize(nb);
  m_slot_j.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    m_slot_i[k] = slots.find(m_list.id_i[k]);
    m_slot_j[k] = slots.find(m_list.id_j[k]);
    if (m_slot_i[k] < 0 || m_slot_j[k] < 0)
      throw Error("internal: bond " + std::to_string(m_list.id_i[k]) + "-" + std::to_string(m_list.id_j[k]) +
                  " names a particle this process does not hold");
  }
  m_intact.assign(nb, 1);
  m_force.assign(nb, physics::BondForce{});
  // every slot's bonds and bonded partners (CSR), each particle's by its partner's id
  const std::size_t slots_total = ps.size();
  std::vector<std::int32_t> count(slots_total + 1, 0);
  for (std::size_t k = 0; k < nb; ++k) {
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
    const auto j = static_cast<std::size_t>(m_slot_j[k]);
    bond_of[static_cast<std::size_t>(fill[j])] = static_cast<std::int32_t>(k);
    m_partner_slots[static_cast<std::size_t>(fill[j]++)] = m_slot_i[k];
  }
  for (std::size_t k = 0; k < nb; ++k) {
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
      if (!m_intact[k]) continue;
      const physics::BondReference ref{m_list.rest_length_m[k], m_list.direction[k], m_list.orientation_i[k],
                                       m_list.orientation_j[k]};
      m_force[k] = physics::brittle_beam_bond_force(m_params, ref, state_of(ps, m_box, m_slot_i[k], m_slot_j[k]));
    }
    return false;
  };
  any_of_ranges(nb, nb, evaluate);
  // the breaks, in list order (the ids' order): recorded, and from now on no force
  if (!m_breaking) return;
  m_broke_in_last_pass = false;
  for (std::size_t k = 0; k < nb; ++k) {
    if (!m_intact[k]) continue;
    const physics::BondForce& f = m_force[k];
    const physics::BondBreak mode = physics::break_mode(f);
    if (mode == physics::BondBreak::intact) continue;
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
    m_intact[k] = 0;
    m_force[k] = physics::BondForce{};
    ++m_pending_removal;
    m_broke_in_last_pass = true;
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
