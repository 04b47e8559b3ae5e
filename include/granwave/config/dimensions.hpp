#pragma once
// The physical dimension of every real-valued input key, as powers of length, mass and
// time. An input in reduced units ([units] system = "reduced") is converted to SI with
// them right after loading; reports that show reduced values label them with them too.
// The table itself lives next to the schema (src/config/dimensions.cpp); the contact
// laws' keys take theirs from the unit their part declares (LawKey::unit).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "granwave/config/input.hpp"

namespace granwave {

// length^length x mass^mass x time^time; all zero: dimensionless. Powers need not be
// whole: the Hertz stiffness kh is N/m^1.5 = kg m^-0.5 s^-2.
struct Dimension {
  double length = 0.0, mass = 0.0, time = 0.0;
  bool operator==(const Dimension&) const = default;
};

// The dimension of a real-valued input key ("contact.kn", "walls.x_lower.pressure");
// nullopt for a key without a declared dimension (not real-valued, unknown, or forgotten:
// the config tests make sure every real-valued key has one). The [units] keys are SI
// sizes themselves and are never converted: they report nullopt too.
std::optional<Dimension> input_key_dimension(std::string_view key);

// The size in SI of one reduced unit of `dimension`: length^l x mass^m x time^t.
double si_per_reduced_unit(const Dimension& dimension, const UnitsInput& units);

// The dimension of an SI unit as the contact-law parts write it: "N/m", "N/m^1.5", "kg/s",
// "" (dimensionless). Symbols: m, kg, s, N, Pa, J, Hz, rad; one "/" and "^power". Throws
// std::invalid_argument for anything else.
Dimension dimension_of_si_unit(std::string_view unit);

// Every key of the schema whose value is a number or a vector of numbers, and every key
// the dimension table declares (with wall names filled in), for the completeness tests.
std::vector<std::string> real_valued_input_keys();
std::vector<std::string> dimension_table_keys();

}  // namespace granwave
