#include "engine/halo.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "engine/particle_transfer.h"

namespace gouge {

namespace {

struct ForwardState {
  Vec3 position_m, velocity_m_per_s, angular_velocity_rad_per_s;
};

// The local slots in layout order, gouge | bottom plate | top plate (each in slot order), and
// the cell's ranges set to match.
std::vector<std::size_t> layout_order(const ParticleStore& ps, ShearCell& cell) {
  std::vector<std::size_t> order;
  order.reserve(ps.size());
  std::size_t ends[3] = {0, 0, 0};
  int group = 0;
  for (Role role : {Role::gouge, Role::bottom, Role::top}) {
    for (std::size_t p = 0; p < ps.size(); ++p)
      if (ps.role[p] == role) order.push_back(p);
    ends[group++] = order.size();
  }
  cell.gouge_count = ends[0];
  cell.bottom_begin = ends[0];
  cell.bottom_end = cell.top_begin = ends[1];
  cell.top_end = ends[2];
  return order;
}

// The step (+1 up, -1 down, 0 stay) from brick `mine` to brick `target` along a direction of
// n bricks; a periodic direction of two bricks goes up both ways.
int brick_step(int mine, int target, int n, bool periodic) {
  int delta = target - mine;
  if (periodic) {
    delta = ((delta % n) + n) % n;
    if (delta == n - 1 && n > 2) delta = -1;
  }
  return delta;
}

}  // namespace

void Halo::keep_own(ShearCell& cell, SideWalls& walls) const {
  auto& ps = cell.particles;
  std::vector<std::size_t> mine;
  for (std::size_t p = 0; p < ps.size(); ++p)
    if (m_grid.owner_of(ps.position_m[p]) == m_comm->rank()) mine.push_back(p);
  reorder_particles(ps, walls, mine);
  reorder_particles(ps, walls, layout_order(ps, cell));
}

void Halo::migrate(ShearCell& cell, SideWalls& walls, std::vector<SpringRecord>& springs) {
  auto& ps = cell.particles;
  truncate_particles(ps, walls, cell.top_end);  // the ghosts go
  const int me = m_comm->rank();
  for (int dim = 0; dim < 2; ++dim) {
    const int n = m_grid.count(dim);
    if (n == 1) continue;
    const int mine = m_grid.index_of_rank(me, dim);
    for (int step : {+1, -1}) {
      std::vector<std::size_t> stay, leave;
      for (std::size_t p = 0; p < ps.size(); ++p) {
        const int delta = brick_step(mine, m_grid.index_along(dim, ps.position_m[p][dim]), n,
                                     m_grid.box.periodic[dim]);
        if (delta < -1 || delta > 1)
          throw Error("particle " + std::to_string(ps.id[p]) +
                      " moved further than one brick between two neighbour-list builds: the run "
                      "is unstable or the bricks are too narrow; use fewer ranks");
        (delta == step ? leave : stay).push_back(p);
      }
      std::vector<std::int64_t> leaving_ids;
      for (std::size_t p : leave) leaving_ids.push_back(ps.id[p]);
      std::sort(leaving_ids.begin(), leaving_ids.end());
      std::vector<SpringRecord> their_springs;
      for (const auto& s : springs)
        if (std::binary_search(leaving_ids.begin(), leaving_ids.end(), s.id_i) ||
            std::binary_search(leaving_ids.begin(), leaving_ids.end(), s.id_j))
          their_springs.push_back(s);
      const std::uint64_t counts[2] = {leave.size(), their_springs.size()};
      Bytes message(sizeof counts);
      std::memcpy(message.data(), counts, sizeof counts);
      for (std::size_t p : leave) append_particle_record(message, ps, &walls, p, ps.position_m[p]);
      append_pod(message, their_springs.data(), their_springs.size());
      const int to = m_grid.neighbour(me, dim, step), from = m_grid.neighbour(me, dim, -step);
      const Bytes got = m_comm->send_receive(message, to, from);
      reorder_particles(ps, walls, stay);
      if (got.size() < 2 * sizeof(std::uint64_t)) continue;
      std::uint64_t got_counts[2];
      std::memcpy(got_counts, got.data(), sizeof got_counts);
      const std::byte* at = got.data() + sizeof got_counts;
      for (std::uint64_t k = 0; k < got_counts[0]; ++k, at += particle_record_bytes())
        append_from_record(at, ps, walls.present ? &walls : nullptr);
      for (std::uint64_t k = 0; k < got_counts[1]; ++k, at += sizeof(SpringRecord)) {
        SpringRecord s;
        std::memcpy(&s, at, sizeof s);
        springs.push_back(s);
      }
    }
  }
  sort_unique(springs);
  reorder_particles(ps, walls, layout_order(ps, cell));
  m_local_count = ps.size();
}

void Halo::build_ghosts(ShearCell& cell, double reach_m) {
  auto& ps = cell.particles;
  m_local_count = cell.top_end;
  m_routes.clear();
  m_bin.assign(ps.position_m.begin(), ps.position_m.begin() + m_local_count);
  const int me = m_comm->rank();
  for (int dim = 0; dim < 2; ++dim) {
    const int n = m_grid.count(dim);
    if (n == 1) continue;
    const int mine = m_grid.index_of_rank(me, dim);
    const double lo = m_grid.lower(dim, mine), hi = m_grid.upper(dim, mine);
    const double length = m_grid.box.hi[dim] - m_grid.box.lo[dim];
    const std::size_t candidates = ps.size();  // not the ghosts this stage brings
    for (int step : {+1, -1}) {
      Route route;
      route.to = m_grid.neighbour(me, dim, step);
      route.from = m_grid.neighbour(me, dim, -step);
      Vec3 shift{};
      if (step > 0 && mine == n - 1) shift[dim] = -length;  // across the periodic boundary
      if (step < 0 && mine == 0) shift[dim] = length;
      Bytes message;
      if (route.to >= 0) {
        for (std::size_t p = 0; p < candidates; ++p) {
          const double b = m_bin[p][dim];
          if (step > 0 ? b >= hi - reach_m : b < lo + reach_m) {
            route.send_slots.push_back(static_cast<std::int32_t>(p));
            append_particle_record(message, ps, nullptr, p, m_bin[p] + shift);
          }
        }
      }
      const Bytes got = m_comm->send_receive(message, route.to, route.from);
      route.receive_begin = ps.size();
      for (std::size_t at = 0; at + particle_record_bytes() <= got.size(); at += particle_record_bytes())
        m_bin.push_back(append_from_record(got.data() + at, ps, nullptr));
      route.receive_end = ps.size();
      m_routes.push_back(std::move(route));
    }
  }
}

void Halo::forward(ParticleStore& ps) {
  // The routes of one direction (up and down) at once; y after x, since y passes x ghosts on.
  const std::size_t bytes = sizeof(ForwardState) + (m_forward_orientation ? sizeof(physics::Quaternion) : 0);
  m_exchanges.resize(2);
  m_received.resize(2);
  for (std::size_t first = 0; first < m_routes.size(); first += 2) {
    const std::size_t count = std::min<std::size_t>(2, m_routes.size() - first);
    for (std::size_t r = 0; r < count; ++r) {
      const Route& route = m_routes[first + r];
      Communicator::Exchange& e = m_exchanges[r];
      e.message.resize(route.send_slots.size() * bytes);
      std::byte* at = e.message.data();
      for (std::int32_t p : route.send_slots) {
        const ForwardState s{ps.position_m[p], ps.velocity_m_per_s[p], ps.angular_velocity_rad_per_s[p]};
        std::memcpy(at, &s, sizeof s);
        if (m_forward_orientation) std::memcpy(at + sizeof s, &ps.orientation[p], sizeof(physics::Quaternion));
        at += bytes;
      }
      e.to = route.to;
      e.from = route.from;
      e.expected_bytes = (route.receive_end - route.receive_begin) * bytes;
    }
    m_comm->send_receive_all(std::span(m_exchanges.data(), count), std::span(m_received.data(), count));
    for (std::size_t r = 0; r < count; ++r) {
      const Route& route = m_routes[first + r];
      const Bytes& got = m_received[r];
      const std::size_t expected = route.receive_end - route.receive_begin;
      if (got.size() != expected * bytes)
        throw Error("internal: a ghost exchange received " + std::to_string(got.size() / bytes) +
                    " particles where it expected " + std::to_string(expected));
      const std::byte* at = got.data();
      for (std::size_t g = route.receive_begin; g < route.receive_end; ++g, at += bytes) {
        ForwardState s;
        std::memcpy(&s, at, sizeof s);
        ps.position_m[g] = s.position_m;
        ps.velocity_m_per_s[g] = s.velocity_m_per_s;
        ps.angular_velocity_rad_per_s[g] = s.angular_velocity_rad_per_s;
        if (m_forward_orientation) std::memcpy(&ps.orientation[g], at + sizeof s, sizeof(physics::Quaternion));
      }
    }
  }
}

}  // namespace gouge
