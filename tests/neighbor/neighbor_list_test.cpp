// The cell-based Verlet list equals a brute-force list; history survives rebuilds.
#include "granwave/neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <random>

namespace granwave {
namespace {

ParticleStore random_gas(int n, const Box& box, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleStore p;
  for (int i = 0; i < n; ++i) {
    ParticleSpec s;
    s.id = 1000 - 7 * i;  // ids not in storage order
    s.radius = 1e-3 * (0.8 + 0.4 * u(rng));
    s.density = 2000;
    // Unwrapped positions: some particles sit outside the periodic box.
    s.position = {box.lo.x + box.length(0) * (1.4 * u(rng) - 0.2),
                  box.lo.y + box.length(1) * u(rng), box.lo.z + box.length(2) * u(rng)};
    p.add_local(s);
  }
  return p;
}

void expect_same_lists(const ContactList& a, const ContactList& b) {
  ASSERT_EQ(a.n_owners(), b.n_owners());
  for (std::size_t o = 0; o < a.n_owners(); ++o) {
    ASSERT_EQ(a.end(o) - a.begin(o), b.end(o) - b.begin(o)) << "owner " << o;
    for (std::size_t k = a.begin(o), m = b.begin(o); k < a.end(o); ++k, ++m) {
      EXPECT_EQ(a.partner_id[k], b.partner_id[m]);
      EXPECT_EQ(a.partner[k], b.partner[m]);
      for (int d = 0; d < 3; ++d) EXPECT_EQ(a.shift(k)[d], b.shift(m)[d]);
    }
  }
}

class NeighborListVsBruteForce : public ::testing::TestWithParam<std::array<bool, 3>> {};

TEST_P(NeighborListVsBruteForce, SameEntries) {
  Box box{{0, 0, 0}, {1.2e-2, 1.0e-2, 3.0e-2}, GetParam()};
  ParticleStore p = random_gas(400, box, 3);
  const double skin = 2e-4;
  ContactList cells, brute;
  NeighborList list(skin);
  list.build(p, box, cells);
  build_brute_force(p, box, skin, brute);
  EXPECT_GT(cells.n_entries(), 100u);
  expect_same_lists(cells, brute);
}

INSTANTIATE_TEST_SUITE_P(Periodicity, NeighborListVsBruteForce,
                         ::testing::Values(std::array<bool, 3>{false, false, false},
                                           std::array<bool, 3>{true, true, false},
                                           std::array<bool, 3>{true, true, true}));

TEST(NeighborList, PartnersSortedByIdAndSymmetric) {
  Box box{{0, 0, 0}, {1e-2, 1e-2, 1e-2}, {true, true, true}};
  ParticleStore p = random_gas(300, box, 5);
  ContactList c;
  NeighborList(1e-4).build(p, box, c);
  std::size_t pairs_seen = 0;
  for (std::size_t i = 0; i < c.n_owners(); ++i)
    for (std::size_t k = c.begin(i); k < c.end(i); ++k) {
      if (k + 1 < c.end(i)) {
        EXPECT_LT(c.partner_id[k], c.partner_id[k + 1]);
      }
      // The partner lists i back, with the opposite shift.
      const std::size_t j = c.partner[k];
      bool found = false;
      for (std::size_t m = c.begin(j); m < c.end(j); ++m)
        if (c.partner_id[m] == p.id[i]) {
          found = true;
          for (int d = 0; d < 3; ++d) EXPECT_EQ(c.shift(m)[d], -c.shift(k)[d]);
        }
      EXPECT_TRUE(found);
      ++pairs_seen;
    }
  EXPECT_EQ(pairs_seen % 2, 0u);
}

TEST(NeighborList, HistorySurvivesRebuildKeyedByIds) {
  Box box{{0, 0, 0}, {1e-2, 1e-2, 1e-2}, {true, true, false}};
  ParticleStore p = random_gas(200, box, 9);
  ContactList c(2);
  NeighborList list(3e-4);
  list.build(p, box, c);
  // Tag every entry's history with its pair of ids.
  for (std::size_t i = 0; i < c.n_owners(); ++i)
    for (std::size_t k = c.begin(i); k < c.end(i); ++k) {
      c.history_of(k)[0] = double(p.id[i]);
      c.history_of(k)[1] = double(c.partner_id[k]);
      c.touching[k] = 1;
    }
  // Move particles a little (less than the skin) and rebuild.
  for (std::size_t i = 0; i < p.size(); ++i) p.r[0][i] += 1e-4 * ((i % 3) - 1.0);
  list.build(p, box, c);
  std::size_t carried = 0;
  for (std::size_t i = 0; i < c.n_owners(); ++i)
    for (std::size_t k = c.begin(i); k < c.end(i); ++k) {
      if (c.touching[k] == 0) {
        EXPECT_EQ(c.history_of(k)[0], 0.0);  // a new pair starts clean
        continue;
      }
      EXPECT_EQ(c.history_of(k)[0], double(p.id[i]));
      EXPECT_EQ(c.history_of(k)[1], double(c.partner_id[k]));
      ++carried;
    }
  EXPECT_GT(carried, 50u);
  EXPECT_EQ(list.builds(), 2u);
}

TEST(NeighborList, StaleAfterHalfSkin) {
  Box box{{0, 0, 0}, {1e-2, 1e-2, 1e-2}, {true, true, true}};
  ParticleStore p = random_gas(50, box, 1);
  ContactList c;
  NeighborList list(2e-4);
  list.build(p, box, c);
  EXPECT_FALSE(list.stale(list.max_displacement2(p)));
  p.r[2][7] += 0.99e-4;
  EXPECT_FALSE(list.stale(list.max_displacement2(p)));
  p.r[2][7] += 0.02e-4;
  EXPECT_TRUE(list.stale(list.max_displacement2(p)));
}

TEST(NeighborList, RejectsPeriodicBoxTooSmall) {
  Box box{{0, 0, 0}, {3e-3, 1e-2, 1e-2}, {true, false, false}};
  ParticleStore p = random_gas(10, box, 1);
  ContactList c;
  EXPECT_THROW(NeighborList(1e-4).build(p, box, c), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
