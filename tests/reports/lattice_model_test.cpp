// The lattice theory takes the contact law's parameters, lever arm included.
#include "granwave/reports/lattice_model.hpp"

#include <gtest/gtest.h>

#include <string>

namespace granwave {
namespace {

Input fcc_input(std::vector<std::string> overrides) {
  return load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_s_wave_kt02.toml", overrides);
}

TEST(LatticeModel, LeverArmFollowsTheContactLaw) {
  const Input point = fcc_input({});
  const double a = point.packing.radius, delta = point.packing.overlap;
  EXPECT_DOUBLE_EQ(lattice_parameters(point).lever, a - 0.5 * delta);
  const Input radius = fcc_input({"contact.lever_arm=\"radius\""});
  EXPECT_EQ(lattice_parameters(radius).lever, a);
}

}  // namespace
}  // namespace granwave
