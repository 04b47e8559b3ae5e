// The keys of the [walls.<name>] tables and of [units] (docs/input-reference.md). Each wall
// table has the same keys; their names are built once from kWallNames and kept for the
// program's life, since a Field holds a view of its key.
#include <array>

#include "detail.hpp"

namespace granwave::config_detail {
namespace {

constexpr std::array<std::string_view, 13> kWallKeys = {
    "control", "position", "pressure",  "pressure_final", "ramp_time",
    "mass",    "damping",  "amplitude", "period",         "start",
    "kc",      "kt",       "mu"};

// The members of one wall, in kWallKeys order.
std::array<Target, kWallKeys.size()> wall_targets(WallInput& w) {
  return {&w.control, &w.position, &w.pressure,  &w.pressure_final, &w.ramp_time,
          &w.mass,    &w.damping,  &w.amplitude, &w.period,         &w.start,
          &w.kc,      &w.kt,       &w.mu};
}

}  // namespace

const std::vector<std::string>& wall_table_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::string_view wall : kWallNames) out.push_back("walls." + std::string(wall));
    return out;
  }();
  return names;
}

std::string wall_key(std::size_t wall, std::string_view name) {
  return wall_table_names()[wall] + "." + std::string(name);
}

std::vector<Field> wall_fields(WallsInput& walls) {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (std::size_t w = 0; w < kWallNames.size(); ++w)
      for (std::string_view name : kWallKeys) out.push_back(wall_key(w, name));
    return out;
  }();
  std::vector<Field> fields;
  for (std::size_t w = 0; w < kWallNames.size(); ++w) {
    const auto targets = wall_targets(walls.wall[w]);
    for (std::size_t k = 0; k < kWallKeys.size(); ++k)
      fields.push_back({keys[w * kWallKeys.size() + k], targets[k]});
  }
  return fields;
}

std::vector<Field> unit_fields(UnitsInput& units) {
  return {{"units.system", &units.system},
          {"units.length", &units.length},
          {"units.mass", &units.mass},
          {"units.time", &units.time}};
}

void mark_present_walls(WallsInput& walls, const Diagnostics& diag) {
  for (std::size_t w = 0; w < kWallNames.size(); ++w)
    walls.wall[w].enabled = diag.find(wall_table_names()[w]) != nullptr;
}

}  // namespace granwave::config_detail
