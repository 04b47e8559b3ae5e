// The rules of the [walls.<name>] tables and of the wall_cosine source. A key that the
// wall's control does not read is refused, as the random_loose keys are with other packing
// types: a pressure target on a wall that cannot move would otherwise be silently unused.
#include <algorithm>
#include <array>
#include <utility>

#include "rules.hpp"

namespace granwave::config_detail {
namespace {

constexpr std::string_view kPressure = "pressure";
constexpr std::string_view kCosineStep = "cosine_step";

// The keys that only some controls read, and which.
struct ControlKey {
  std::string_view name;
  std::array<std::string_view, 2> controls;  // an empty entry: no second control
};
constexpr std::array<ControlKey, 8> kControlKeys = {{
    {"pressure", {kPressure, {}}},
    {"pressure_final", {kPressure, {}}},
    {"ramp_time", {kPressure, {}}},
    {"mass", {kPressure, {}}},
    {"damping", {kPressure, {}}},
    {"amplitude", {kCosineStep, {}}},
    {"period", {kCosineStep, {}}},
    {"start", {kPressure, kCosineStep}},
}};

// Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "\"" + s + "\"".
std::string quoted(std::string_view s) {
  std::string out(1, '"');
  out += s;
  out += '"';
  return out;
}

// A key the wall's control does not read.
void refuse_unread_keys(const Rules& r, std::size_t w, const WallInput& wall,
                        const Diagnostics& diag) {
  const std::string control = wall_key(w, "control");
  for (const ControlKey& k : kControlKeys) {
    const bool read = k.controls[0] == wall.control || k.controls[1] == wall.control;
    if (read) continue;
    std::string which = "control = " + quoted(k.controls[0]);
    if (!k.controls[1].empty()) which += " or " + quoted(k.controls[1]);
    const std::string why =
        k.name == "pressure"
            ? "a pressure target on a wall that does not move under pressure (" + control + " = " +
                  quoted(wall.control) + "): set control = \"pressure\" or remove it"
            : "is read only with " + which + ", not with " + control + " = " +
                  quoted(wall.control) + ": remove it";
    r.need(wall_key(w, k.name), diag.find(wall_key(w, k.name)) == nullptr, why, {});
  }
}

void validate_pressure_control(const Rules& r, std::size_t w, const WallInput& wall,
                               const Diagnostics& diag) {
  const std::string control = wall_key(w, "control");
  const std::string pressure = wall_key(w, "pressure"), mass = wall_key(w, "mass");
  const std::string for_control = " for " + control + " = \"pressure\"";
  r.need(pressure, diag.find(pressure) != nullptr, "is required" + for_control, control);
  r.require(pressure, wall.pressure > 0, "must be > 0" + for_control);
  r.need(mass, diag.find(mass) != nullptr,
         "is required" + for_control + ": the wall's inertia against the pressure", control);
  r.require(mass, wall.mass > 0, "must be > 0" + for_control);
  const std::string final_pressure = wall_key(w, "pressure_final");
  const std::string ramp = wall_key(w, "ramp_time");
  if (wall.pressure_final) {
    r.require(final_pressure, *wall.pressure_final >= 0, "must be >= 0");
    r.need(ramp, diag.find(ramp) != nullptr,
           "is required with " + final_pressure + ": the time the pressure takes to get there",
           final_pressure);
    r.require(ramp, wall.ramp_time > 0, "must be > 0 with " + final_pressure);
  } else {
    r.need(ramp, diag.find(ramp) == nullptr,
           "is read only with " + final_pressure + " (the pressure it ramps to): remove it", {});
  }
}

void validate_cosine_step(const Rules& r, std::size_t w, const WallInput& wall,
                          const Diagnostics& diag) {
  const std::string control = wall_key(w, "control");
  const std::string for_control = " for " + control + " = \"cosine_step\"";
  const std::string amplitude = wall_key(w, "amplitude"), period = wall_key(w, "period");
  r.need(amplitude, diag.find(amplitude) != nullptr, "is required" + for_control, control);
  r.require(amplitude, wall.amplitude != 0, "must not be 0" + for_control);
  r.need(period, diag.find(period) != nullptr, "is required" + for_control, control);
  r.require(period, wall.period > 0, "must be > 0" + for_control);
}

void validate_wall(const Rules& r, std::size_t w, const WallInput& wall, const PackingInput& p,
                   const Diagnostics& diag) {
  r.one_of(wall_key(w, "control"), wall.control, {"fixed", kPressure, kCosineStep});
  refuse_unread_keys(r, w, wall, diag);
  if (wall.control == kPressure) validate_pressure_control(r, w, wall, diag);
  if (wall.control == kCosineStep) validate_cosine_step(r, w, wall, diag);
  const std::array<std::pair<std::string_view, double>, 5> non_negative = {
      {{"mass", wall.mass},
       {"damping", wall.damping},
       {"start", wall.start},
       {"kt", wall.kt},
       {"mu", wall.mu}}};
  for (const auto& [name, value] : non_negative)
    r.require(wall_key(w, name), value >= 0, "must be >= 0");
  if (wall.kc) r.require(wall_key(w, "kc"), *wall.kc >= 0, "must be >= 0");
  // A packing file brings its own box; its periodic axes are checked when it is read.
  const std::size_t axis = w / 2;
  const std::string axis_name(1, static_cast<char>('x' + axis));
  if (p.type != "file")
    r.need(wall_table_names()[w], !p.periodic[axis],
           "a wall bounds the packing along " + axis_name +
               ", which packing.periodic makes periodic: remove \"" + axis_name +
               "\" from packing.periodic or the wall",
           {});
}

}  // namespace

void validate_walls(const Rules& r, const Input& in, const Diagnostics& diag) {
  for (std::size_t w = 0; w < kWallNames.size(); ++w)
    if (in.walls.wall[w].enabled) validate_wall(r, w, in.walls.wall[w], in.packing, diag);
}

void validate_wall_source(const Rules& r, const Input& in, const Diagnostics& diag) {
  const SourceInput& s = in.source;
  const std::string for_type = " for source.type = \"wall_cosine\"";
  r.need("source.period", diag.find("source.period") != nullptr, "is required" + for_type,
         "source.type");
  r.require("source.period", s.period > 0, "must be > 0" + for_type);
  r.one_of("source.wall", s.wall, {kWallNames.begin(), kWallNames.end()});
  const auto index = static_cast<std::size_t>(
      std::find(kWallNames.begin(), kWallNames.end(), s.wall) - kWallNames.begin());
  const std::string& table = wall_table_names()[index];
  const WallInput& wall = in.walls.wall[index];
  r.need("source.wall", wall.enabled,
         "names the wall " + table + ", which the input does not have: add a [" + table +
             "] table (control = \"fixed\"), the wall that the pulse moves",
         "source.type");
  r.need("source.wall", wall.control == "fixed",
         "names " + table + ", whose control is \"" + wall.control +
             "\": the pulse moves a wall with control = \"fixed\"",
         "source.type");
  const std::string& receiver = wall_table_names()[index ^ 1];
  r.need("source.wall", in.walls.wall[index ^ 1].enabled,
         "a wall pulse needs a receiver wall: " + receiver + ", the wall opposite " + table +
             ", is missing; add a [" + receiver + "] table",
         "source.type");
  r.need("source.wall_amplitude", diag.find("source.wall_amplitude") != nullptr,
         "is required" + for_type, "source.type");
  r.require("source.wall_amplitude", s.wall_amplitude != 0, "must not be 0" + for_type);
}

}  // namespace granwave::config_detail
