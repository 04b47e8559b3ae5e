// Particle store: masses, ghosts as exact copies, compaction and ordering.
#include "granwave/core/particles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "granwave/core/contact_list.hpp"

namespace granwave {
namespace {

ParticleStore three_particles() {
  ParticleStore p;
  for (GlobalId id : {5, 2, 9}) {
    ParticleSpec s;
    s.id = id;
    s.layer = static_cast<int>(id);
    s.fixed = id == 9;
    s.radius = 1e-3 * (1 + 0.01 * id);
    s.density = 2000;
    s.position = {1.0 * id, 2.0 * id, 3.0 * id};
    s.velocity = {0.1 * id, 0, 0};
    p.add_local(s);
  }
  return p;
}

TEST(ParticleStore, MassInertiaAndFixedParticles) {
  const ParticleStore p = three_particles();
  const double a = p.radius[0], m = 2000 * 4.0 / 3.0 * std::numbers::pi * a * a * a;
  EXPECT_DOUBLE_EQ(p.mass[0], m);
  EXPECT_DOUBLE_EQ(p.inertia[0], 0.4 * m * a * a);
  EXPECT_DOUBLE_EQ(p.inv_mass[0], 1.0 / m);
  EXPECT_EQ(p.inv_mass[2], 0.0);
  EXPECT_EQ(p.inv_inertia[2], 0.0);
}

TEST(ParticleStore, GhostsAreExactCopiesAndClearable) {
  ParticleStore p = three_particles();
  p.f[1][0] = 3.25;
  p.add_ghost_from(p, 0);
  EXPECT_EQ(p.n_local(), 3u);
  EXPECT_EQ(p.n_ghost(), 1u);
  const auto columns = p.double_columns();
  for (const auto* c : columns) EXPECT_EQ((*c)[3], (*c)[0]);
  EXPECT_EQ(p.id[3], 5);
  EXPECT_THROW(p.add_local(ParticleSpec{}), std::logic_error);
  p.clear_ghosts();
  EXPECT_EQ(p.size(), 3u);
}

TEST(ParticleStore, KeepAndSortLocals) {
  ParticleStore p = three_particles();
  p.sort_locals_by_id();
  EXPECT_EQ(p.id, (std::vector<GlobalId>{2, 5, 9}));
  EXPECT_EQ(p.r[0][1], 5.0);
  EXPECT_EQ(p.v[0][2], 0.1 * 9);
  EXPECT_EQ(p.fixed[2], 1);
  p.keep_locals({1, 0, 1});
  EXPECT_EQ(p.id, (std::vector<GlobalId>{2, 9}));
  EXPECT_EQ(p.r[2][1], 27.0);
  ParticleStore q;
  q.add_local_from(p, 1);
  EXPECT_EQ(q.id[0], 9);
  EXPECT_EQ(q.inv_mass[0], 0.0);
}

TEST(ParticleStore, ReferenceState) {
  ParticleStore p = three_particles();
  p.phi[2][1] = 1.0;
  p.r[0][0] += 1.0;
  p.set_reference_state();
  EXPECT_EQ(p.r0[0][0], p.r[0][0]);
  EXPECT_EQ(p.phi[2][1], 0.0);
}

TEST(ContactList, CarriesHistoryByIdPairsWhateverTheOrder) {
  ContactList before(2);
  before.reset({7, 3});
  before.add_partner(1, 3, {0, 0, 0});
  before.add_partner(4, 11, {0.5, 0, 0});
  before.close_owner();
  before.add_partner(0, 7, {0, 0, 0});
  before.close_owner();
  before.history_of(0)[0] = 1.5;  // pair (7, 3)
  before.history_of(1)[1] = 2.5;  // pair (7, 11)
  before.history_of(2)[0] = 1.5;  // pair (3, 7)
  for (auto& t : before.touching) t = 1;

  // Owners now in another order, one old pair gone, one new.
  ContactList after(2);
  after.reset({3, 7});
  after.add_partner(1, 7, {0, 0, 0});
  after.close_owner();
  after.add_partner(0, 3, {0, 0, 0});
  after.add_partner(2, 8, {0, 0, 0});
  after.close_owner();
  after.carry_history_from(before);
  EXPECT_EQ(after.history_of(0)[0], 1.5);
  EXPECT_EQ(after.history_of(1)[0], 1.5);
  EXPECT_EQ(after.history_of(2)[0], 0.0);
  EXPECT_EQ(after.touching[2], 0);
  EXPECT_EQ(after.count_touching(), 2u);
  ContactList wrong(3);
  EXPECT_THROW(wrong.carry_history_from(before), std::logic_error);
}

}  // namespace
}  // namespace granwave
