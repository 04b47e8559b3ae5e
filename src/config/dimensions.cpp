// The dimension of every real-valued input key: the one table reduced units are converted
// with (docs/input-reference.md, [units]). A number key added to the schema without a row
// here fails the config tests (every real-valued key must have one) and, in a reduced
// input, stops the load with a logic_error rather than going through unconverted.
#include "granwave/config/dimensions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "detail.hpp"
#include "granwave/contact/registry.hpp"

namespace granwave {
namespace {

constexpr Dimension kNone{0, 0, 0};
constexpr Dimension kLength{1, 0, 0};
constexpr Dimension kMass{0, 1, 0};
constexpr Dimension kTime{0, 0, 1};
constexpr Dimension kFrequency{0, 0, -1};  // Hz, rad/s
constexpr Dimension kVelocity{1, 0, -1};   // m/s
constexpr Dimension kDensity{-3, 1, 0};    // kg/m^3
constexpr Dimension kStiffness{0, 1, -2};  // N/m
constexpr Dimension kDamping{0, 1, -1};    // kg/s (also gamma_br: T = gamma_br a^2 omega)
constexpr Dimension kStress{-1, 1, -2};    // Pa

struct KeyDimension {
  std::string_view key;  // "walls.<wall>." stands for each of the six walls
  Dimension dimension;
};

// Every real-valued key but the contact laws' (from the registry) and [units]'s (SI).
constexpr KeyDimension kDimensions[] = {
    {"particles.density", kDensity},
    {"packing.radius", kLength},
    {"packing.overlap", kLength},
    {"packing.lattice_spacing", kLength},
    {"packing.velocity_std", kVelocity},
    {"packing.polydispersity.half_width", kLength},
    {"packing.polydispersity.std_dev", kLength},
    {"packing.polydispersity.min_radius", kLength},
    {"packing.polydispersity.max_radius", kLength},
    {"background.gamma_b", kDamping},
    {"background.gamma_br", kDamping},
    {"relax.ekin_epot_ratio", kNone},
    {"relax.force_residual", kNone},  // a fraction of the mean contact force
    {"relax.max_time", kTime},
    {"relax.gamma_b", kDamping},
    {"relax.gamma_br", kDamping},
    {"source.velocity", kVelocity},
    {"source.angular_velocity", kFrequency},
    {"source.displacement", kLength},
    {"source.amplitude", kVelocity},  // standing_wave: a velocity amplitude
    {"source.period", kTime},
    {"source.wall_amplitude", kLength},
    {"walls.<wall>.position", kLength},
    {"walls.<wall>.pressure", kStress},
    {"walls.<wall>.pressure_final", kStress},
    {"walls.<wall>.ramp_time", kTime},
    {"walls.<wall>.mass", kMass},
    {"walls.<wall>.damping", kDamping},
    {"walls.<wall>.amplitude", kLength},
    {"walls.<wall>.period", kTime},
    {"walls.<wall>.start", kTime},
    {"walls.<wall>.kc", kStiffness},
    {"walls.<wall>.kt", kStiffness},
    {"walls.<wall>.mu", kNone},
    {"run.dt", kTime},
    {"run.duration", kTime},
    {"neighbor.skin", kLength},
    {"output.interval", kTime},
    {"eigen.f_min", kFrequency},
    {"eigen.f_max", kFrequency},
    {"eigen.kpm_count_error", kNone},  // a fraction of the number of DOFs
    {"analysis.window", kTime},
    {"analysis.phi", kNone},
    {"analysis.cutoff_factor", kNone},
    {"analysis.noise_floor", kNone},
    {"analysis.arrival_threshold", kNone},
};

constexpr std::string_view kAnyWall = "walls.<wall>.";

// "walls.x_lower.mass" -> "walls.<wall>.mass"; other keys as they are.
std::string table_form(std::string_view key) {
  for (std::string_view wall : kWallNames) {
    const std::string prefix = "walls." + std::string(wall) + ".";
    if (key.starts_with(prefix))
      return std::string(kAnyWall) + std::string(key.substr(prefix.size()));
  }
  return std::string(key);
}

// One factor of a unit: "m", "kg", "N^2", "m^1.5".
Dimension symbol_dimension(std::string_view factor, std::string_view unit) {
  double power = 1.0;
  const auto caret = factor.find('^');
  if (caret != std::string_view::npos) {
    const std::string text(factor.substr(caret + 1));
    std::size_t used = 0;
    try {
      power = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size())
      throw std::invalid_argument("bad power in unit '" + std::string(unit) + "'");
    factor = factor.substr(0, caret);
  }
  static constexpr std::array<std::pair<std::string_view, Dimension>, 8> kSymbols = {{
      {"m", kLength},
      {"kg", kMass},
      {"s", kTime},
      {"N", {1, 1, -2}},
      {"Pa", kStress},
      {"J", {2, 1, -2}},
      {"Hz", kFrequency},
      {"rad", kNone},
  }};
  for (const auto& [symbol, d] : kSymbols)
    if (symbol == factor) return {d.length * power, d.mass * power, d.time * power};
  throw std::invalid_argument("unknown symbol '" + std::string(factor) + "' in unit '" +
                              std::string(unit) + "'");
}

// A product of factors separated by spaces or '*'; `sign` -1 for a denominator.
void add_product(std::string_view text, double sign, std::string_view unit, Dimension& out) {
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = text.find_first_of(" *", start);
    const std::string_view factor = text.substr(start, end - start);
    if (!factor.empty()) {
      const Dimension d = symbol_dimension(factor, unit);
      out.length += sign * d.length;
      out.mass += sign * d.mass;
      out.time += sign * d.time;
    }
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
}

// base^power by multiplications and a square root, which IEEE arithmetic rounds the same
// everywhere (std::pow need not), so a reduced input converts to the same SI bits on every
// machine.
double whole_or_half_power(double base, double power) {
  const double twice = 2.0 * power;
  if (twice != std::round(twice))
    throw std::logic_error("unit power " + std::to_string(power) + " is not a multiple of 1/2");
  const long halves = std::lround(std::abs(twice));
  double value = halves % 2 == 1 ? std::sqrt(base) : 1.0;
  for (long i = 0; i < halves / 2; ++i) value *= base;
  return power < 0 ? 1.0 / value : value;
}

}  // namespace

Dimension dimension_of_si_unit(std::string_view unit) {
  Dimension out;
  const auto slash = unit.find('/');
  if (slash != std::string_view::npos && unit.find('/', slash + 1) != std::string_view::npos)
    throw std::invalid_argument("unit '" + std::string(unit) + "' has more than one '/'");
  add_product(unit.substr(0, slash), 1.0, unit, out);
  if (slash != std::string_view::npos) add_product(unit.substr(slash + 1), -1.0, unit, out);
  return out;
}

std::optional<Dimension> input_key_dimension(std::string_view key) {
  const std::string form = table_form(key);
  for (const KeyDimension& row : kDimensions)
    if (row.key == form) return row.dimension;
  for (const LawKey& law_key : registered_law_keys())
    if (config_detail::contact_key(law_key.name) == key) return dimension_of_si_unit(law_key.unit);
  return std::nullopt;
}

double si_per_reduced_unit(const Dimension& d, const UnitsInput& units) {
  return whole_or_half_power(units.length, d.length) * whole_or_half_power(units.mass, d.mass) *
         whole_or_half_power(units.time, d.time);
}

std::vector<std::string> real_valued_input_keys() {
  Input scratch;
  std::vector<std::string> keys;
  for (const config_detail::Field& field : config_detail::fields_of(scratch)) {
    const bool real = std::holds_alternative<double*>(field.target) ||
                      std::holds_alternative<std::optional<double>*>(field.target) ||
                      std::holds_alternative<config_detail::Vec3*>(field.target);
    if (real) keys.emplace_back(field.key);
  }
  return keys;
}

std::vector<std::string> dimension_table_keys() {
  std::vector<std::string> keys;
  for (const KeyDimension& row : kDimensions) {
    if (!row.key.starts_with(kAnyWall)) {
      keys.emplace_back(row.key);
      continue;
    }
    for (std::size_t w = 0; w < kWallNames.size(); ++w)
      keys.push_back(config_detail::wall_key(w, row.key.substr(kAnyWall.size())));
  }
  for (const std::string& key : config_detail::contact_law_key_names()) keys.push_back(key);
  return keys;
}

}  // namespace granwave
