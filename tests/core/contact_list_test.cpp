// Contact list: periodic offsets kept as indices into a table of distinct offsets.
#include "granwave/core/contact_list.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace granwave {
namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(ContactListShifts, EveryEntryGivesBackTheExactBitsItWasGiven) {
  const double length = 0.1 / 3.0;  // not a round number: products must stay exact
  const Vec3 offsets[] = {{0.0, 0.0, 0.0},          {-length, 0.0, 0.0},   {length, -length, 0.0},
                          {0.0, 0.0, -0.0},         {-0.0, 0.0, 0.0},      {-length, 0.0, 0.0},
                          {0.0, 3.0 * length, 0.0}, {length, -length, 0.0}};
  ContactList list(1);
  list.reset({1, 2});
  for (std::uint32_t k = 0; k < 4; ++k) list.add_partner(k, 10 + k, offsets[k]);
  list.close_owner();
  for (std::uint32_t k = 4; k < 8; ++k) list.add_partner(k, 10 + k, offsets[k]);
  list.close_owner();

  ASSERT_EQ(list.n_entries(), 8u);
  for (std::size_t k = 0; k < 8; ++k)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(bits(list.shift(k)[d]), bits(offsets[k][d])) << k << d;
  // Repeated offsets share a slot; +0.0 and -0.0 do not, so a sign of zero survives too.
  EXPECT_EQ(list.shift_values().size(), 6u);
  EXPECT_EQ(list.shift_index[1], list.shift_index[5]);
  EXPECT_EQ(list.shift_index[2], list.shift_index[7]);
  EXPECT_NE(list.shift_index[0], list.shift_index[3]);
  EXPECT_NE(list.shift_index[0], list.shift_index[4]);
}

TEST(ContactListShifts, CopiedAndSavedEntriesKeepTheirOffsets) {
  ContactList from(2);
  from.reset({4});
  from.add_partner(0, 7, {0.0, 0.25, 0.0});
  from.add_partner(1, 9, {-0.5, 0.0, 0.0});
  from.close_owner();
  from.history_of(1)[1] = 3.5;
  from.touching[1] = 1;

  // Another list, whose table has its offsets in another order.
  ContactList to(2);
  to.reset({4, 5});
  to.add_saved_partner(8, {-0.5, 0.0, 0.0}, 0, from.history_of(0));
  to.close_owner();
  to.add_saved_partner_from(from, 0);
  to.add_saved_partner_from(from, 1);
  to.close_owner();
  EXPECT_EQ(to.shift(0).x, -0.5);
  EXPECT_EQ(to.shift(1).y, 0.25);
  EXPECT_EQ(to.shift(2).x, -0.5);
  EXPECT_EQ(to.shift_index[0], to.shift_index[2]);
  EXPECT_EQ(to.partner_id[2], 9);
  EXPECT_EQ(to.touching[2], 1);
  EXPECT_EQ(to.history_of(2)[1], 3.5);

  // A rebuild starts a new table.
  to.reset({4});
  EXPECT_TRUE(to.shift_values().empty());
}

}  // namespace
}  // namespace granwave
