// The pair plan's bookkeeping: lo planes, padding and overflow items. The pass itself is
// checked bitwise against the reference pass (reference_force_pass_test.cpp).
#include "granwave/integrate/pair_plan.hpp"

#include <gtest/gtest.h>

#include "integrate/disordered_bar.hpp"

namespace granwave {
namespace {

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

}  // namespace
}  // namespace granwave
