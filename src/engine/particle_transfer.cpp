#include "engine/particle_transfer.h"

#include <cstring>

namespace gouge {

namespace {

template <class T>
void reorder(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v = std::move(out);
}

// Byte offsets of the fields in a record, from the field lists.
struct RecordLayout {
  std::size_t role = 0, id = 0, position = 0, walls = 0, bin = 0, bytes = 0;
  RecordLayout() {
    ParticleStore ps;
    std::size_t at = 0;
    for_each_field([&](const char* name, auto& v) {
      const std::string_view n = name;
      if (n == "role") role = at;
      if (n == "id") id = at;
      if (n == "position") position = at;
      at += sizeof(typename std::decay_t<decltype(v)>::value_type);
    }, ps);
    walls = at;
    WallHistory w;
    for_each_field([&](const char*, auto& v) { at += sizeof(typename std::decay_t<decltype(v)>::value_type); }, w);
    bin = at;
    bytes = at + sizeof(Vec3);
  }
};

const RecordLayout& layout() {
  static const RecordLayout l;
  return l;
}

template <class T>
T read_at(const std::byte* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

}  // namespace

std::size_t particle_record_bytes() { return layout().bytes; }

bool walls_in_use(const ParticleStore& particles, const SideWalls& walls) {
  return walls.present && walls.spring_lo_m.size() == particles.size();
}

void append_particle_record(Bytes& out, const ParticleStore& ps, const SideWalls* walls, std::size_t p,
                            const Vec3& bin_position_m) {
  const std::size_t start = out.size();
  out.resize(start + layout().bytes);  // (zeros: value-initialised)
  std::byte* at = out.data() + start;
  const auto put = [&](const char*, const auto& v) {
    std::memcpy(at, &v[p], sizeof v[p]);
    at += sizeof v[p];
  };
  for_each_field(put, ps);
  if (walls && walls->present && p < walls->spring_lo_m.size()) for_each_field(put, *walls);
  std::memcpy(out.data() + start + layout().bin, &bin_position_m, sizeof bin_position_m);
}

Vec3 append_from_record(const std::byte* at, ParticleStore& ps, WallHistory* walls) {
  const std::byte* const start = at;
  const auto take = [&](const char*, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    v.push_back(read_at<T>(at));
    at += sizeof(T);
  };
  // (the walls' arrays before the store's grow: in use means one entry a particle)
  const bool with_walls = walls && walls->spring_lo_m.size() == ps.size();
  for_each_field(take, ps);
  if (with_walls) for_each_field(take, *walls);
  return read_at<Vec3>(start + layout().bin);
}

Role record_role(const std::byte* at) { return read_at<Role>(at + layout().role); }
std::int64_t record_id(const std::byte* at) { return read_at<std::int64_t>(at + layout().id); }
Vec3 record_position(const std::byte* at) { return read_at<Vec3>(at + layout().position); }

void truncate_particles(ParticleStore& ps, SideWalls& walls, std::size_t count) {
  for_each_field([&](const char*, auto& v) { v.resize(count); }, ps);
  if (walls.spring_lo_m.size() > count) for_each_field([&](const char*, auto& v) { v.resize(count); }, walls);
}

void reorder_particles(ParticleStore& ps, WallHistory* walls, const std::vector<std::size_t>& order) {
  const bool with_walls = walls && walls->spring_lo_m.size() == ps.size();
  const auto apply = [&](const char*, auto& v) { reorder(v, order); };
  for_each_field(apply, ps);
  if (with_walls) for_each_field(apply, *walls);
}

void reorder_particles(ParticleStore& ps, SideWalls& walls, const std::vector<std::size_t>& order) {
  reorder_particles(ps, walls_in_use(ps, walls) ? &walls : nullptr, order);
}

}  // namespace gouge
