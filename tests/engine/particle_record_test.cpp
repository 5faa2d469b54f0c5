// A particle's record (what travels between ranks and to rank 0) is made from the store's field
// list: every field of the store and of the side walls' history must come back bit for bit,
// whatever fields the lists hold (filled here through the lists themselves, so a field added
// to a list is covered without a change here), and a ghost's record carries no wall history.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <type_traits>

#include "engine/particle_transfer.h"

namespace gouge {
namespace {

// A value of each field type, different for every (particle, field).
template <class T>
T value_of(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if constexpr (std::is_same_v<T, Vec3>) return Vec3{u(rng), u(rng), u(rng)};
  else if constexpr (std::is_same_v<T, Role>) return static_cast<Role>(rng() % 3);
  else if constexpr (std::is_floating_point_v<T>) return static_cast<T>(u(rng));
  else return static_cast<T>(rng() >> 2);
}

template <class Fields>
void fill(Fields& fields, std::size_t n, std::mt19937_64& rng) {
  for_each_field([&](const char*, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    v.clear();
    for (std::size_t p = 0; p < n; ++p) v.push_back(value_of<T>(rng));
  }, fields);
}

template <class Fields>
void expect_same_bits(const Fields& a, const Fields& b) {
  for_each_field([](const char* name, const auto& x, const auto& y) {
    ASSERT_EQ(x.size(), y.size()) << name;
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0]))) << name;
  }, a, b);
}

TEST(ParticleRecord, every_field_of_the_lists_comes_back_bit_for_bit) {
  std::mt19937_64 rng(5);
  constexpr std::size_t n = 40;
  ParticleStore ps;
  SideWalls walls;
  walls.present = true;
  fill(ps, n, rng);
  fill(walls, n, rng);
  std::size_t field_bytes = sizeof(Vec3);  // (the grid position)
  for_each_field([&](const char*, auto& v) { field_bytes += sizeof(v[0]); }, ps);
  for_each_field([&](const char*, auto& v) { field_bytes += sizeof(v[0]); }, walls);
  EXPECT_EQ(particle_record_bytes(), field_bytes);

  Bytes message;
  for (std::size_t p = 0; p < n; ++p) append_particle_record(message, ps, &walls, p, ps.position_m[p] * 2.0);
  ASSERT_EQ(message.size(), n * particle_record_bytes());
  ParticleStore back;
  WallHistory back_walls;
  for (std::size_t p = 0; p < n; ++p) {
    const std::byte* at = message.data() + p * particle_record_bytes();
    EXPECT_EQ(record_id(at), ps.id[p]);
    EXPECT_EQ(record_role(at), ps.role[p]);
    EXPECT_EQ(record_position(at), ps.position_m[p]);
    EXPECT_EQ(append_from_record(at, back, &back_walls), ps.position_m[p] * 2.0);
  }
  expect_same_bits(back, ps);
  expect_same_bits(back_walls, static_cast<const WallHistory&>(walls));

  // a ghost's record (no walls given) has zero wall fields; a store without walls takes none
  Bytes ghost;
  append_particle_record(ghost, ps, nullptr, 3, ps.position_m[3]);
  WallHistory ghost_walls;
  ParticleStore one;
  append_from_record(ghost.data(), one, &ghost_walls);
  ASSERT_EQ(ghost_walls.spring_lo_m.size(), 1u);
  EXPECT_EQ(ghost_walls.spring_lo_m[0], Vec3{});
  EXPECT_EQ(ghost_walls.force_hi_n[0], Vec3{});
  ParticleStore alone;
  append_from_record(ghost.data(), alone, nullptr);
  EXPECT_EQ(alone.id.at(0), ps.id[3]);
}

TEST(ParticleRecord, reorder_moves_every_field_with_the_particle) {
  std::mt19937_64 rng(9);
  constexpr std::size_t n = 25;
  ParticleStore ps;
  SideWalls walls;
  walls.present = true;
  fill(ps, n, rng);
  fill(walls, n, rng);
  const ParticleStore before = ps;
  const WallHistory walls_before = walls;
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; k += 2) order.push_back(n - 1 - k);  // reversed, every other one dropped
  reorder_particles(ps, walls, order);
  for_each_field([&](const char* name, const auto& now, const auto& was) {
    ASSERT_EQ(now.size(), order.size()) << name;
    for (std::size_t k = 0; k < order.size(); ++k)
      EXPECT_EQ(0, std::memcmp(&now[k], &was[order[k]], sizeof now[k])) << name << " " << k;
  }, ps, before);
  for_each_field([&](const char* name, const auto& now, const auto& was) {
    for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(now[k], was[order[k]]) << name << " " << k;
  }, static_cast<WallHistory&>(walls), walls_before);
}

}  // namespace
}  // namespace gouge
