// gouge bench's peers: the --peers list.
#include <gtest/gtest.h>

#include "bench/peer_set.h"
#include "core/error.h"

namespace gouge::bench {
namespace {

std::vector<std::string> names(const std::vector<PeerSpec>& peers) {
  std::vector<std::string> out;
  for (const auto& p : peers) out.push_back(p.name);
  return out;
}

TEST(PeerList, DefaultIsAllThreeWithTheClassicLammpsStyle) {
  EXPECT_EQ(names(all_peers()), (std::vector<std::string>{"liggghts", "lammps-granular", "lammps-classic"}));
  EXPECT_EQ(all_peers()[2].label, "LAMMPS (gran/hertz/history)");
  EXPECT_EQ(all_peers()[2].extra_args, (std::vector<std::string>{"-var", "pstyle", "classic"}));
  EXPECT_EQ(all_peers()[1].extra_args, (std::vector<std::string>{"-var", "pstyle", "granular"}));
  EXPECT_EQ(names(parse_peer_list("all")), names(all_peers()));
}

TEST(PeerList, KeepsTheTableOrderAndAcceptsNone) {
  EXPECT_EQ(names(parse_peer_list("lammps-classic,liggghts")),
            (std::vector<std::string>{"liggghts", "lammps-classic"}));
  EXPECT_TRUE(parse_peer_list("none").empty());
}

TEST(PeerList, UnknownNamesAreAnErrorNamingTheOptionAndTheChoices) {
  try {
    parse_peer_list("liggghts,lammps");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--peers: unknown peer 'lammps'"), std::string::npos) << m;
    EXPECT_NE(m.find("lammps-classic"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_peer_list(""), Error);
}

}  // namespace
}  // namespace gouge::bench
