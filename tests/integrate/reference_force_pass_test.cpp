// The fast force pass (pair plan, item columns, three-phase gather) against the reference
// pass (a plain loop over the list entries): the same bits, for every law, on plain and
// recording passes, step after step with the history carried by the item columns and
// across neighbour-list rebuilds; on every SIMD target this CPU runs.
#include "granwave/integrate/reference_force_pass.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include "granwave/integrate/contact_state.hpp"
#include "granwave/integrate/integrator.hpp"
#include "granwave/integrate/simd_target.hpp"
#include "integrate/disordered_bar.hpp"

namespace granwave {
namespace {

constexpr double kDt = 2e-7;

template <class Column>
bool same_bits(const Column& a, const Column& b, std::size_t n) {
  // memcmp of empty columns would pass it null pointers (UBSan): compare those by size.
  if (n == 0) return true;
  return a.size() >= n && b.size() >= n && std::memcmp(a.data(), b.data(), n * sizeof a[0]) == 0;
}

void expect_same_loads(const ParticleStore& fast, const ParticleStore& plain) {
  const std::size_t n = plain.n_local();
  for (int d = 0; d < 3; ++d) {
    EXPECT_TRUE(same_bits(fast.f[d], plain.f[d], n)) << "force " << d;
    EXPECT_TRUE(same_bits(fast.t[d], plain.t[d], n)) << "torque " << d;
  }
}

void expect_same_record(const ContactRecord& fast, const ContactRecord& plain, std::size_t n) {
  EXPECT_TRUE(same_bits(fast.energy, plain.energy, n));
  EXPECT_TRUE(same_bits(fast.contacts, plain.contacts, n));
  for (int q = 0; q < 6; ++q) EXPECT_TRUE(same_bits(fast.moment[q], plain.moment[q], n)) << q;
}

// What the runs did, so that the test can tell it compared something.
struct Exercised {
  std::int64_t state_changes = 0;
  bool nonzero_history = false, torque = false;
};

// Velocity-Verlet steps of two copies of the bar, one through the fast pass, one through
// the reference, with a neighbour-list rebuild every fourth step and a recording pass
// every third; after each pass forces, torques, records, contact states and the history
// (handed back to the list) must be bitwise equal.
Exercised compare_passes(const AnyContactLaw& law, std::uint64_t seed,
                         const BackgroundDamping& damping) {
  DisorderedBar fast_bar(seed, history_size(law)), plain_bar(seed, history_size(law));
  ParticleStore &fast = fast_bar.bar.particles, &plain = plain_bar.bar.particles;
  ContactList& plain_list = plain_bar.contacts;
  ContactState state(std::move(fast_bar.contacts));
  state.replan(fast);
  ContactRecord fast_record, plain_record;
  Exercised seen;
  for (int step = 1; step <= 12; ++step) {
    for (ParticleStore* p : {&fast, &plain}) kick(*p, 0.5 * kDt), drift(*p, kDt);
    if (step % 4 == 0) {
      NeighborList(DisorderedBar::kSkin).build(fast, fast_bar.bar.box, state.edit());
      state.replan(fast);
      NeighborList(DisorderedBar::kSkin).build(plain, plain_bar.bar.box, plain_list);
    }
    const bool record = step % 3 == 0;
    const ForcePassStats a =
        compute_forces(law, damping, kDt, fast, state, record ? &fast_record : nullptr);
    const ForcePassStats b =
        reference_forces(law, damping, kDt, plain, plain_list, record ? &plain_record : nullptr);
    SCOPED_TRACE("step " + std::to_string(step));
    EXPECT_EQ(a.state_changes, b.state_changes);
    expect_same_loads(fast, plain);
    if (record) expect_same_record(fast_record, plain_record, plain.n_local());
    const ContactList& list = state.list();
    EXPECT_EQ(list.partner_id, plain_list.partner_id);
    EXPECT_EQ(list.touching, plain_list.touching);
    EXPECT_TRUE(same_bits(list.history, plain_list.history, plain_list.history.size()));
    seen.state_changes += b.state_changes;
    for (double h : plain_list.history) seen.nonzero_history |= h != 0.0;
    for (double t : plain.t[0]) seen.torque |= t != 0.0;
    for (ParticleStore* p : {&fast, &plain}) kick(*p, 0.5 * kDt);
  }
  return seen;
}

// Parameters that make every part work on the bar's 1e-6 overlaps: dashpots, friction
// that slides on some contacts, plastic loading and adhesion.
const LinearNormal kLinear{1e5, 0.05};
const HertzNormal kHertz{1e8, 0.05};
const LudingNormal kLuding{5e4, 1e5, 1e4, 0.05, 0.05};
const CoulombSpring kFriction{2e4, 0.01, 0.5, 0.4};

// Each test once per SIMD target: the scalar copy of the pass and every vector copy the
// CPU has must give the reference's bits.
class ReferenceForcePass : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    limit_simd_target(GetParam());
    ASSERT_EQ(active_simd_target(), GetParam());
  }
  void TearDown() override { limit_simd_target("best"); }
};

INSTANTIATE_TEST_SUITE_P(EveryTarget, ReferenceForcePass,
                         testing::ValuesIn(supported_simd_targets()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST_P(ReferenceForcePass, FrictionlessLawsGiveTheSameBits) {
  for (const AnyContactLaw& law : {AnyContactLaw{LinearFrictionless{kLinear, {}}},
                                   AnyContactLaw{HertzFrictionless{kHertz, {}}},
                                   AnyContactLaw{LudingFrictionless{kLuding, {}}}}) {
    SCOPED_TRACE("law " + std::to_string(law.index()));
    const Exercised seen = compare_passes(law, 3, {2e-3, 1e-3});
    if (history_size(law) > 0) {
      EXPECT_TRUE(seen.nonzero_history);
    }
  }
}

TEST_P(ReferenceForcePass, FrictionalLawsGiveTheSameBits) {
  for (const LeverArm arm : {LeverArm::contact_point, LeverArm::radius}) {
    const double share = lever_overlap_share(arm);
    for (const AnyContactLaw& law : {AnyContactLaw{LinearFrictional{kLinear, kFriction, share}},
                                     AnyContactLaw{HertzFrictional{kHertz, kFriction, share}},
                                     AnyContactLaw{LudingFrictional{kLuding, kFriction, share}}}) {
      SCOPED_TRACE("law " + std::to_string(law.index()) + ", share " + std::to_string(share));
      // Without background damping, whose torques would hide those of the contacts.
      const Exercised seen = compare_passes(law, 11, {});
      EXPECT_TRUE(seen.torque);
      EXPECT_TRUE(seen.nonzero_history);
    }
  }
}

TEST_P(ReferenceForcePass, ContactsOpenAndCloseAlongTheRun) {
  // The same runs must also see contacts change state, or the history's reset on opening
  // would go untested.
  const Exercised seen = compare_passes(LinearFrictional{kLinear, kFriction}, 11, {});
  EXPECT_GT(seen.state_changes, 0);
}

}  // namespace
}  // namespace granwave
