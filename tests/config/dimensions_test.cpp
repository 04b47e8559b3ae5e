// The dimension table of the input keys (src/config/dimensions.cpp): complete, without stale
// rows, and the contact laws' units read right.
#include "granwave/config/dimensions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granwave {
namespace {

bool is_units_key(const std::string& key) { return key.rfind("units.", 0) == 0; }

TEST(Dimensions, EveryRealValuedKeyOfTheSchemaHasOne) {
  const std::vector<std::string> keys = real_valued_input_keys();
  ASSERT_GT(keys.size(), 100u);  // the schema's numbers, six walls included
  for (const std::string& key : keys) {
    if (is_units_key(key)) {
      // The unit sizes are SI whatever the system: never converted.
      EXPECT_FALSE(input_key_dimension(key).has_value()) << key;
      continue;
    }
    EXPECT_TRUE(input_key_dimension(key).has_value())
        << key << " has no dimension: add a row to src/config/dimensions.cpp";
  }
}

TEST(Dimensions, EveryRowOfTheTableIsARealValuedKey) {
  const std::vector<std::string> keys = real_valued_input_keys();
  const std::vector<std::string> rows = dimension_table_keys();
  for (const std::string& row : rows)
    EXPECT_NE(std::find(keys.begin(), keys.end(), row), keys.end())
        << row << " is in the dimension table but not a real-valued key of the schema";
  EXPECT_EQ(rows.size() + 3, keys.size());  // all but units.length, units.mass, units.time
}

TEST(Dimensions, IntegerAndStringKeysAreNotRealValued) {
  const std::vector<std::string> keys = real_valued_input_keys();
  for (const char* key : {"packing.nx", "packing.type", "source.modes", "output.snapshot_every",
                          "walls.x_lower.control", "units.system"})
    EXPECT_EQ(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
}

TEST(Dimensions, SiUnitsOfTheContactLawsAreRead) {
  EXPECT_EQ(dimension_of_si_unit("N/m"), (Dimension{0, 1, -2}));
  EXPECT_EQ(dimension_of_si_unit("N/m^1.5"), (Dimension{-0.5, 1, -2}));
  EXPECT_EQ(dimension_of_si_unit("kg/s"), (Dimension{0, 1, -1}));
  EXPECT_EQ(dimension_of_si_unit(""), (Dimension{}));
  EXPECT_EQ(dimension_of_si_unit("Pa"), (Dimension{-1, 1, -2}));
  EXPECT_EQ(dimension_of_si_unit("J"), (Dimension{2, 1, -2}));
  EXPECT_EQ(dimension_of_si_unit("kg m^2"), (Dimension{2, 1, 0}));
  EXPECT_EQ(dimension_of_si_unit("rad/s"), (Dimension{0, 0, -1}));
  EXPECT_THROW(dimension_of_si_unit("furlong"), std::invalid_argument);
  EXPECT_THROW(dimension_of_si_unit("m/s/s"), std::invalid_argument);
  EXPECT_THROW(dimension_of_si_unit("m^x"), std::invalid_argument);
}

TEST(Dimensions, ContactKeysTakeTheUnitTheirPartDeclares) {
  EXPECT_EQ(input_key_dimension("contact.kn"), (Dimension{0, 1, -2}));
  EXPECT_EQ(input_key_dimension("contact.kh"), (Dimension{-0.5, 1, -2}));
  EXPECT_EQ(input_key_dimension("contact.k2"), (Dimension{0, 1, -2}));
  EXPECT_EQ(input_key_dimension("contact.gamma_n"), (Dimension{0, 1, -1}));
  EXPECT_EQ(input_key_dimension("contact.mu_s"), (Dimension{}));
  EXPECT_EQ(input_key_dimension("contact.phi_f"), (Dimension{}));
}

TEST(Dimensions, EachWallHasTheSameDimensions) {
  for (const char* wall : {"x_lower", "y_upper", "z_upper"}) {
    const std::string prefix = std::string("walls.") + wall + ".";
    EXPECT_EQ(input_key_dimension(prefix + "pressure"), (Dimension{-1, 1, -2}));
    EXPECT_EQ(input_key_dimension(prefix + "mass"), (Dimension{0, 1, 0}));
    EXPECT_EQ(input_key_dimension(prefix + "kc"), (Dimension{0, 1, -2}));
    EXPECT_EQ(input_key_dimension(prefix + "mu"), (Dimension{}));
  }
  EXPECT_FALSE(input_key_dimension("walls.w_lower.pressure").has_value());
}

// Thesis Table 4.1's units (mm, mg, 100 us) and its reduced-to-SI factors.
TEST(Dimensions, ReducedUnitSizesOfTheThesis) {
  const UnitsInput u{"reduced", 1e-3, 1e-6, 1e-4};
  const auto factor = [&](Dimension d) { return si_per_reduced_unit(d, u); };
  EXPECT_NEAR(factor({1, 0, 0}), 1e-3, 1e-18);
  EXPECT_NEAR(factor({1, 0, -1}), 10.0, 1e-13);                       // velocity: mm / 100 us
  EXPECT_NEAR(factor({1, 1, -2}), 0.1, 1e-15);                        // force
  EXPECT_NEAR(factor({0, 1, -2}), 100.0, 1e-12);                      // stiffness
  EXPECT_NEAR(factor({-1, 1, -2}), 1e5, 1e-9);                        // stress
  EXPECT_NEAR(factor({2, 1, -2}), 1e-4, 1e-19);                       // energy
  EXPECT_NEAR(factor({0, 1, -1}), 1e-2, 1e-17);                       // damping
  EXPECT_NEAR(factor({-3, 1, 0}), 1000.0, 1e-10);                     // density
  EXPECT_NEAR(factor({-0.5, 1, -2}), 100.0 / std::sqrt(1e-3), 1e-9);  // Hertz kh
  EXPECT_EQ(factor({}), 1.0);
}

}  // namespace
}  // namespace granwave
