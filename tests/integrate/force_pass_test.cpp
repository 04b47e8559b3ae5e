// The force pass's bookkeeping: the pair plan's lo planes, padding and overflow items,
// and the three-phase gather, against a plain loop over the list entries that evaluates
// every pair in canonical orientation and sums in partner-id order. Bitwise.
#include "granwave/integrate/force_pass.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "granwave/contact/pair_kernel.hpp"
#include "granwave/neighbor/neighbor_list.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {
namespace {

// Da = 2 delta without relaxation: overlaps spread, some pairs open, and the number of
// pairs with a higher-id partner varies from particle to particle.
struct DisorderedBar {
  Packing bar;
  ContactList contacts{LinearFrictional::history_size};
  explicit DisorderedBar(std::uint64_t seed) {
    FccBarSpec spec;
    spec.layers = 12;
    spec.periodic = {true, true, true};
    spec.fixed_layers = {};
    spec.radius_half_width = 2.0e-6;
    spec.seed = seed;
    bar = build_fcc_bar(spec);
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleStore& p = bar.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int d = 0; d < 3; ++d) p.v[d][i] = 0.01 * u(random), p.w[d][i] = 20.0 * u(random);
    NeighborList(2e-5).build(p, bar.box, contacts);
  }
};

TEST(PairPlan, PlanesHoldTheFirstLoPairsAndPaddingIsUnreferenced) {
  DisorderedBar s(7);
  const ParticleStore& p = s.bar.particles;
  const ContactList& list = s.contacts;
  const PairPlan plan = plan_pairs(p, list);
  ASSERT_GE(plan.planes, 1u);
  EXPECT_EQ(plan.plane_width, list.n_owners());
  EXPECT_GE(plan.plane_stride, plan.plane_width);
  std::vector<int> references(plan.items(), 0);
  bool overflow = false;
  for (std::size_t i = 0; i < list.n_owners(); ++i) {
    std::size_t slot = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const bool lo = p.id[i] < list.partner_id[k];
      EXPECT_EQ(lo, k >= plan.first_lo_entry[i]);
      ++references[plan.item_of_entry[k]];
      if (!lo) continue;
      if (slot < plan.planes) {
        EXPECT_EQ(plan.item_of_entry[k], slot * plan.plane_stride + i);
      } else {
        EXPECT_GE(plan.item_of_entry[k], plan.planes * plan.plane_stride);
        overflow = true;
      }
      ++slot;
    }
  }
  EXPECT_TRUE(overflow) << "the packing should exercise the items beyond the planes";
  std::size_t padding = 0;
  for (std::size_t w = 0; w < plan.items(); ++w) {
    EXPECT_EQ(static_cast<std::uint64_t>(references[w]), plan.owned_entries[w]);
    if (plan.entry[w] == PairPlan::kNoEntry) {
      ++padding;
      EXPECT_EQ(references[w], 0);
    } else {
      EXPECT_EQ(references[w], 2);  // one process: every pair has both entries
    }
  }
  EXPECT_GT(padding, 0u);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ForcePass, GatherEqualsAPlainLoopOverTheEntries) {
  for (std::uint64_t seed : {3u, 11u}) {
    DisorderedBar s(seed);
    ParticleStore& p = s.bar.particles;
    const LinearFrictional law{{1e5, 0.05}, {2e4, 0.01, 0.5, 0.4}};
    const double dt = 2e-7;
    const ContactList before = s.contacts;
    // Plain passes and recording passes gather differently (gather_forces.hpp).
    ParticleStore plain = p;
    ContactList plain_contacts = s.contacts;
    compute_forces(law, {}, dt, plain, plain_contacts, nullptr);
    ContactRecord record;
    compute_forces(law, {}, dt, p, s.contacts, &record);

    std::size_t touching = 0;
    for (std::size_t i = 0; i < before.n_owners(); ++i) {
      double f[3] = {0, 0, 0}, t[3] = {0, 0, 0}, m[6] = {0, 0, 0, 0, 0, 0}, energy = 0.0;
      for (std::size_t k = before.begin(i); k < before.end(i); ++k) {
        const std::size_t j = before.partner[k];
        const bool lo = p.id[i] < before.partner_id[k];
        const std::size_t a = lo ? i : j, b = lo ? j : i;
        const double sign = lo ? 1.0 : -1.0;
        PairInput in{{(p.r[0][a] - p.r[0][b]) + sign * before.shift[0][k],
                      (p.r[1][a] - p.r[1][b]) + sign * before.shift[1][k],
                      (p.r[2][a] - p.r[2][b]) + sign * before.shift[2][k]},
                     p.radius[a],
                     p.radius[b],
                     {p.v[0][a], p.v[1][a], p.v[2][a]},
                     {p.v[0][b], p.v[1][b], p.v[2][b]},
                     {p.w[0][a], p.w[1][a], p.w[2][a]},
                     {p.w[0][b], p.w[1][b], p.w[2][b]}};
        double history[LinearFrictional::history_size] = {};  // a fresh list: all zero
        const PairOutput c = evaluate_pair(law, in, History{history}, dt);
        touching += c.touching;
        const double lever = lo ? -c.lever_self : -c.lever_other;
        const double* n = c.normal;
        const double cross[3] = {n[1] * c.tangential[2] - n[2] * c.tangential[1],
                                 n[2] * c.tangential[0] - n[0] * c.tangential[2],
                                 n[0] * c.tangential[1] - n[1] * c.tangential[0]};
        for (int d = 0; d < 3; ++d) {
          f[d] += lo ? c.force[d] : -c.force[d];
          t[d] += lever * cross[d];
        }
        const double* g = c.force;
        const double moment[6] = {lever * n[0] * g[0], lever * n[1] * g[1], lever * n[2] * g[2],
                                  lever * n[0] * g[2], lever * n[1] * g[2], lever * n[0] * g[1]};
        for (int q = 0; q < 6; ++q) m[q] += moment[q];
        energy += 0.5 * c.energy;
      }
      for (int d = 0; d < 3; ++d) {
        EXPECT_TRUE(same_bits(p.f[d][i], f[d])) << "particle " << i << " force " << d;
        EXPECT_TRUE(same_bits(p.t[d][i], t[d])) << "particle " << i << " torque " << d;
        EXPECT_TRUE(same_bits(plain.f[d][i], f[d])) << "plain pass, particle " << i;
        EXPECT_TRUE(same_bits(plain.t[d][i], t[d])) << "plain pass, particle " << i;
      }
      for (int q = 0; q < 6; ++q) EXPECT_TRUE(same_bits(record.moment[q][i], m[q]));
      EXPECT_TRUE(same_bits(record.energy[i], energy));
    }
    // Pairs that touch and pairs that do not, and forces that are not all zero.
    EXPECT_GT(touching, 0u);
    EXPECT_LT(touching, before.n_entries());
    EXPECT_EQ(s.contacts.count_touching(), touching);
  }
}

}  // namespace
}  // namespace granwave
