// [units]: an input written in reduced units is converted to SI right after its keys are
// read, so the rules, the engine and every file see SI only. Only keys the input sets are
// converted: a default is an SI value whatever the system. A value that converts to
// something no granular sample has is taken for an SI value typed into a reduced input.
#include <array>
#include <stdexcept>

#include "granwave/config/dimensions.hpp"
#include "rules.hpp"

namespace granwave::config_detail {
namespace {

struct Converter {
  double factor;
  void operator()(double* v) const { *v *= factor; }
  void operator()(std::optional<double>* v) const {
    if (*v) **v *= factor;
  }
  void operator()(Vec3* v) const {
    for (double& x : *v) x *= factor;
  }
  template <class Other>
  void operator()(Other*) const {}  // not a number: nothing to convert
};

bool is_real_valued(const Target& target) {
  return std::holds_alternative<double*>(target) ||
         std::holds_alternative<std::optional<double>*>(target) ||
         std::holds_alternative<Vec3*>(target);
}

// The SI range a value of `key` must fall in when the input is in reduced units.
struct PlausibleRange {
  std::string_view key;  // "walls.<wall>." stands for each wall
  double low, high;
  std::string_view unit;
  std::string_view why;
};

constexpr std::array kPlausible = {
    PlausibleRange{"particles.density", 100.0, 30000.0, "kg/m^3",
                   "grain materials, from cork to osmium"},
    PlausibleRange{"packing.radius", 1e-8, 1.0, "m",
                   "granular particles, from 10 nm powders to boulders"},
    PlausibleRange{"packing.polydispersity.min_radius", 1e-8, 1.0, "m",
                   "granular particles, from 10 nm powders to boulders"},
    PlausibleRange{"packing.polydispersity.max_radius", 1e-8, 1.0, "m",
                   "granular particles, from 10 nm powders to boulders"},
    PlausibleRange{"walls.<wall>.pressure", 0.0, 1e10, "Pa", "10 GPa crushes any grain"},
    PlausibleRange{"walls.<wall>.pressure_final", 0.0, 1e10, "Pa", "10 GPa crushes any grain"},
};

void check_plausible(const Diagnostics& diag, const std::string& key, double value,
                     const PlausibleRange& range, double factor) {
  // Zero and negative values are the range rules' to report, with their usual message.
  if (value <= 0.0 || (value >= range.low && value <= range.high)) return;
  diag.fail(key, "is " + num(value) + " " + std::string(range.unit) + " in SI (" +
                     num(value / factor) + " x " + num(factor) + " " + std::string(range.unit) +
                     " per reduced unit), outside [" + num(range.low) + ", " + num(range.high) +
                     "] " + std::string(range.unit) + " (" + std::string(range.why) +
                     "): it looks like an SI value in an input in reduced units "
                     "(units.system = \"reduced\"); write it in reduced units");
}

}  // namespace

void validate_units(const UnitsInput& u, const Diagnostics& diag) {
  const Rules r(diag);
  r.one_of("units.system", u.system, {"si", "reduced"});
  if (u.system == "si") {
    for (const char* key : {"units.length", "units.mass", "units.time"})
      r.need(key, diag.find(key) == nullptr,
             "is read only with units.system = \"reduced\": an SI input has no unit sizes; "
             "remove it",
             {});
    return;
  }
  r.require("units.length", u.length > 0, "must be > 0 (the SI size of the length unit, m)");
  r.require("units.mass", u.mass > 0, "must be > 0 (the SI size of the mass unit, kg)");
  r.require("units.time", u.time > 0, "must be > 0 (the SI size of the time unit, s)");
}

SiFactors convert_to_si(Input& in, const Diagnostics& diag) {
  SiFactors factors;
  if (in.units.system != "reduced") return factors;
  const UnitsInput units = in.units;
  for (const Field& field : fields_of(in)) {
    if (!is_real_valued(field.target) || field.key.starts_with("units.")) continue;
    if (diag.find(field.key) == nullptr) continue;  // a default is SI already
    const std::optional<Dimension> dimension = input_key_dimension(field.key);
    if (!dimension)
      throw std::logic_error("input key '" + std::string(field.key) +
                             "' has no dimension (src/config/dimensions.cpp)");
    const double factor = si_per_reduced_unit(*dimension, units);
    std::visit(Converter{factor}, field.target);
    factors.emplace(std::string(field.key), factor);
  }
  return factors;
}

void check_plausibly_reduced(const Input& in, const Diagnostics& diag, const SiFactors& factors) {
  if (in.units.system != "reduced") return;
  Input copy = in;  // fields_of wants a mutable Input; values are only read
  for (const Field& field : fields_of(copy)) {
    const auto factor = factors.find(field.key);
    if (factor == factors.end()) continue;
    const std::string key(field.key);
    std::string form = key;
    for (std::size_t w = 0; w < kWallNames.size(); ++w)
      if (key.starts_with(wall_table_names()[w] + "."))
        form = "walls.<wall>." + key.substr(wall_table_names()[w].size() + 1);
    for (const PlausibleRange& range : kPlausible) {
      if (range.key != form) continue;
      double value = 0.0;
      if (auto* const* v = std::get_if<double*>(&field.target)) value = **v;
      if (auto* const* v = std::get_if<std::optional<double>*>(&field.target))
        value = (*v)->value_or(0.0);
      check_plausible(diag, key, value, range, factor->second);
    }
  }
}

}  // namespace granwave::config_detail
