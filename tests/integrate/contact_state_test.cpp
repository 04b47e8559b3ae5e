// The one owner of contact history: a force pass leaves the new history in the item
// columns, and whoever looks at the list sees it, mirrors included; editing the list drops
// the plan, so that old items can never be written over a rebuilt list.
#include "granwave/integrate/contact_state.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "integrate/disordered_bar.hpp"

namespace granwave {
namespace {

const LinearFrictional kLaw{{1e5, 0.05}, {2e4, 0.01, 0.5, 0.4}};

TEST(ContactState, TheListShowsTheHistoryOfTheLastPass) {
  DisorderedBar s(5);
  ParticleStore& p = s.bar.particles;
  ContactList by_hand = s.contacts;
  ParticleStore q = p;
  compute_forces(kLaw, {}, 2e-7, q, by_hand);  // plans, passes and hands back itself
  ContactState state(s.contacts);
  state.replan(p);
  EXPECT_EQ(state.list().history, s.contacts.history);  // nothing has happened yet
  compute_forces(kLaw, {}, 2e-7, p, state);
  const ContactList& list = state.list();
  EXPECT_NE(list.history, s.contacts.history);
  EXPECT_EQ(list.history, by_hand.history);
  EXPECT_EQ(list.touching, by_hand.touching);
  // Every entry holds its pair's history: the mirror of each lo entry too.
  std::size_t pairs = 0;
  const std::size_t h = LinearFrictional::history_size;
  for (std::size_t i = 0; i < list.n_owners(); ++i)
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t j = list.partner[k];
      if (list.partner_id[k] < list.owner_id[i]) continue;
      for (std::size_t m = list.begin(j); m < list.end(j); ++m) {
        if (list.partner_id[m] != list.owner_id[i]) continue;
        ++pairs;
        EXPECT_EQ(list.touching[m], list.touching[k]);
        for (std::size_t v = 0; v < h; ++v)
          EXPECT_EQ(list.history[m * h + v], list.history[k * h + v]);
      }
    }
  EXPECT_EQ(2 * pairs, list.n_entries());
}

TEST(ContactState, EditingTheListDropsThePlan) {
  DisorderedBar s(5);
  ParticleStore& p = s.bar.particles;
  ContactState state(s.contacts);
  EXPECT_THROW(compute_forces(kLaw, {}, 2e-7, p, state), std::logic_error);
  state.replan(p);
  compute_forces(kLaw, {}, 2e-7, p, state);
  const std::vector<double> after_pass = state.list().history;
  ContactList& list = state.edit();
  EXPECT_EQ(list.history, after_pass);  // handed back before the edit
  EXPECT_FALSE(state.planned());
  EXPECT_THROW(compute_forces(kLaw, {}, 2e-7, p, state), std::logic_error);
  state.replan(p);
  EXPECT_TRUE(state.planned());
  EXPECT_EQ(state.release().history, after_pass);
  EXPECT_EQ(state.list().n_entries(), 0u);
}

}  // namespace
}  // namespace granwave
