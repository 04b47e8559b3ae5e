#include "granwave/simulation/wall_setup.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "granwave/simulation/setup.hpp"

namespace granwave {
namespace {

WallControl control_of(const std::string& control) {
  if (control == "pressure") return WallControl::pressure;
  if (control == "cosine_step") return WallControl::cosine_step;
  return WallControl::fixed;
}

AnyContactLaw wall_law(const ContactInput& particle_law, const WallInput& wall) {
  ContactInput law = particle_law;
  if (wall.kc) law.parameters["kc"] = *wall.kc;
  law.parameters["kt"] = wall.kt;
  law.parameters["mu_s"] = wall.mu;
  law.parameters["mu_d"] = wall.mu;
  return make_contact_law(law);
}

std::string text_of(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string key_of(std::string_view wall, const char* key) {
  return "walls." + std::string(wall) + "." + key;
}

std::vector<std::string> split_names(const std::string& joined) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start < joined.size()) {
    const std::size_t comma = std::min(joined.find(',', start), joined.size());
    names.push_back(joined.substr(start, comma - start));
    start = comma + 1;
  }
  return names;
}

// Wall `index` of kWallNames as the input describes it, at `extent` unless it has a
// position; the wall_cosine source's wall gets the pulse.
WallSpec wall_spec(const Input& input, std::size_t index, double extent) {
  const WallInput& in = input.walls.wall[index];
  WallSpec s;
  s.name = std::string(kWallNames[index]);
  s.axis = static_cast<int>(index / 2);
  s.upper = index % 2 == 1;
  s.position = in.position.value_or(extent);
  s.control = control_of(in.control);
  s.pressure = in.pressure;
  s.pressure_final = in.pressure_final.value_or(in.pressure);
  s.ramp_time = in.pressure_final ? in.ramp_time : 0.0;
  s.mass = in.mass;
  s.damping = in.damping;
  s.amplitude = in.amplitude;
  s.period = in.period;
  s.start = in.start;
  if (input.source.type == "wall_cosine" && input.source.wall == s.name) {
    s.control = WallControl::cosine_pulse;
    s.amplitude = input.source.wall_amplitude;
    s.period = input.source.period;
    s.start = 0.0;
  }
  s.law = wall_law(input.contact, in);
  return s;
}

}  // namespace

WallSet make_walls(const Input& input, const ParticleStore& p, const Box& box, Communicator& comm,
                   const SavedWalls& saved) {
  if (!input.walls.any()) return {};
  // The input's rules check packing.periodic; a packing file brings its own box.
  for (std::size_t index = 0; index < kWallNames.size(); ++index)
    if (input.walls.wall[index].enabled && box.periodic[index / 2])
      throw input.error("walls." + std::string(kWallNames[index]),
                        std::string("the packing is periodic along ") + "xyz"[index / 2] +
                            ", so a wall there would cut it: remove the wall or use a packing "
                            "that is not periodic along that axis");
  const std::vector<std::string> saved_names = split_names(saved.names);
  const bool saved_whole = saved.state.size() == WallSet::kSavedPerWall * saved_names.size() + 1;
  std::vector<std::pair<std::size_t, std::size_t>> continued;  // (spec, saved) indices
  // The packing's extent along each axis: lowest r - a and highest r + a.
  std::array<double, 6> reach;
  reach.fill(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (int d = 0; d < 3; ++d) {
      reach[2 * d] = std::max(reach[2 * d], p.radius[i] - p.r[d][i]);
      reach[2 * d + 1] = std::max(reach[2 * d + 1], p.r[d][i] + p.radius[i]);
    }
  for (double& value : reach) value = comm.max_all(value);

  std::vector<WallSpec> specs;
  for (std::size_t index = 0; index < kWallNames.size(); ++index) {
    const WallInput& in = input.walls.wall[index];
    if (!in.enabled) continue;
    const double extent = index % 2 == 1 ? reach[index] : -reach[index];
    WallSpec s = wall_spec(input, index, extent);
    const auto found = std::find(saved_names.begin(), saved_names.end(), s.name);
    if (!in.position && saved_whole && found != saved_names.end()) {
      const std::size_t j = static_cast<std::size_t>(found - saved_names.begin());
      s.position = saved.state[WallSet::kSavedPerWall * j];
      continued.emplace_back(specs.size(), j);
      specs.push_back(std::move(s));
      continue;
    }
    // How deep the deepest particle reaches through the wall at start (decided from a
    // reduced value, alike on every rank).
    const auto deepest_overlap = [&] {
      double deepest = 0.0;
      for (std::size_t i = 0; i < p.n_local(); ++i)
        deepest = std::max(deepest, p.radius[i] - s.sign() * (p.r[s.axis][i] - s.position));
      return comm.max_all(deepest);
    };
    double deepest = deepest_overlap();
    // A wall placed at the extent may still overlap by the round-off of r + a: step it
    // out by that much (a few ulps at most).
    for (int nudge = 0; !in.position && deepest > 0.0 && nudge < 8; ++nudge) {
      s.position -= s.sign() * std::max(deepest, std::abs(s.position) * 1e-15);
      deepest = deepest_overlap();
    }
    if (deepest > 0.0)
      throw input.error(in.position ? key_of(s.name, "position") : "walls." + s.name,
                        "particles overlap the wall at start (by up to " + text_of(deepest) +
                            " m): place it at or " + (s.upper ? "above " : "below ") +
                            text_of(extent) + " m, where the packing ends, or leave it unset");
    specs.push_back(std::move(s));
  }
  WallSet walls(std::move(specs));
  for (const auto& [w, j] : continued) {
    const double* state = saved.state.data() + WallSet::kSavedPerWall * j;
    // Only a pressure wall carries its motion on; any other starts at rest where it was
    // (a scheduled one moves on its schedule from there).
    const bool moving = walls.spec(w).control == WallControl::pressure;
    walls.restore_wall(w, state[0], moving ? state[1] : 0.0, moving ? state[2] : 0.0);
  }
  return walls;
}

std::vector<std::string> wall_signal_names(const WallSet& walls) {
  std::vector<std::string> names;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::string prefix = "wall_" + walls.spec(w).name + "_";
    for (const char* q : {"position", "velocity", "force_x", "force_y", "force_z", "stress",
                          "contacts", "target_pressure"})
      names.push_back(prefix + q);
  }
  return names;
}

std::vector<double> wall_signal_values(const WallSet& walls) {
  std::vector<double> values;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const WallState& s = walls.state(w);
    values.insert(values.end(),
                  {s.position, s.velocity, s.force[0], s.force[1], s.force[2], walls.stress(w),
                   static_cast<double>(s.contacts), s.target_pressure});
  }
  return values;
}

}  // namespace granwave
