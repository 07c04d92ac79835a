// One stack per DDS domain (own domains 126-129): a held domain is refused naming the holder,
// a released one can be claimed again, fsnav participants on a domain make the claim fail
// naming them, and an automatic pick passes over both.
#include <gtest/gtest.h>
#include <unistd.h>

#include <optional>

#include "support/temp_dir.hpp"
#include "fsnav/common/dds/participant.hpp"
#include "fsnav/common/domain_claim.hpp"

namespace fsnav {
namespace {

using namespace std::chrono_literals;

TEST(DomainClaim, AHeldDomainIsRefusedNamingTheHolder) {
  testing::TempDir locks;
  auto first = DomainClaim::claim(locks.path(), 126, 0ms);
  ASSERT_TRUE(first) << first.error();
  EXPECT_EQ(first->domain(), 126);
  // flock is per open file: a second claim, even from this process, is another claimant.
  auto second = DomainClaim::claim(locks.path(), 126, 0ms);
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().find("DDS domain 126 is held by another fsnav stack"), std::string::npos) << second.error();
  EXPECT_NE(second.error().find("pid " + std::to_string(::getpid())), std::string::npos) << second.error();
  EXPECT_NE(second.error().find("domain-126.lock"), std::string::npos) << second.error();
}

TEST(DomainClaim, AReleasedDomainCanBeClaimedAgain) {
  testing::TempDir locks;
  { auto held = DomainClaim::claim(locks.path(), 126, 0ms); ASSERT_TRUE(held); }
  auto again = DomainClaim::claim(locks.path(), 126, 0ms);
  EXPECT_TRUE(again) << (again ? "" : again.error());
  // A moved claim is still one claim, released once.
  DomainClaim moved = std::move(*again);
  EXPECT_FALSE(DomainClaim::claim(locks.path(), 126, 0ms));
}

TEST(DomainClaim, FsnavParticipantsOnTheDomainAreNamedAndRefused) {
  testing::TempDir locks;
  std::optional<dds::Participant> running_sim;
  running_sim.emplace(127, "sim_bridge");
  auto claim = DomainClaim::claim(locks.path(), 127, 2000ms);
  ASSERT_FALSE(claim);
  EXPECT_NE(claim.error().find("DDS domain 127 already has fsnav participants: sim_bridge (guid "), std::string::npos)
      << claim.error();
  // The refused claim let its lock go: once the stack is gone the domain can be claimed.
  running_sim.reset();
  auto after = DomainClaim::claim(locks.path(), 127, 200ms);
  EXPECT_TRUE(after) << (after ? "" : after.error());
}

TEST(DomainClaim, AnAutomaticPickPassesOverHeldAndOccupiedDomains) {
  testing::TempDir locks;
  auto held = DomainClaim::claim(locks.path(), 127, 0ms);
  ASSERT_TRUE(held);
  dds::Participant occupant(128, "deliberator");
  auto picked = claim_free_domain(locks.path(), 127, 129, 0, 1000ms);
  ASSERT_TRUE(picked) << picked.error();
  EXPECT_EQ(picked->domain(), 129);
  auto none = claim_free_domain(locks.path(), 127, 128, 1, 1000ms);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("no free DDS domain in [127, 128]"), std::string::npos) << none.error();
}

}  // namespace
}  // namespace fsnav
