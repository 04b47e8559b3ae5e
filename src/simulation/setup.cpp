#include "granwave/simulation/setup.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "granwave/simulation/packing_state.hpp"

namespace granwave {

const NormalLawEntry& normal_law_of(const ContactInput& c) {
  const NormalLawEntry* law = find_normal_law(c.normal);
  // Reached only with inputs that skipped load_input's checks.
  if (law == nullptr) throw std::invalid_argument("unknown contact.normal '" + c.normal + "'");
  return *law;
}

AnyContactLaw make_contact_law(const ContactInput& c) {
  const double lever = lever_overlap_share(lever_arm_named(c.lever_arm));
  return normal_law_of(c).make(c.parameters, lever);
}

namespace {

// More steps than a run could take in a year at 3e7 steps per second: a mistyped duration.
constexpr double kMostSteps = 1e15;

// Peak resident memory per particle of a run, contacts, history, output buffers and the
// whole-bar build every rank still does included: 5.8-6.5 kB measured on 100k and 400k
// particles (docs/performance.md, "Memory per particle").
constexpr double kBytesPerParticle = 6.0e3;

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// Refuses, before anything is allocated, a bar that cannot fit in this machine's memory.
void check_memory(const Input& input) {
  const PackingInput& p = input.packing;
  const double particles = double(p.nx) * double(p.ny) * double(p.layers);
  const double need = particles * kBytesPerParticle, have = physical_memory_bytes();
  if (have <= 0.0 || need <= have) return;
  std::ostringstream msg;
  msg << "packing.nx x packing.ny x packing.layers = " << p.nx << " x " << p.ny << " x " << p.layers
      << " = " << particles << " particles need about " << need / 1e9 << " GB on every rank ("
      << kBytesPerParticle / 1e3 << " kB per particle), more than the " << have / 1e9
      << " GB of this machine";
  const std::string key = p.layers >= p.nx * std::int64_t{p.ny} ? "packing.layers" : "packing.nx";
  throw input.error(key, msg.str());
}

}  // namespace

TimeStepChoice choose_time_step(const Input& input, double smallest_mass) {
  // A Hertz contact with no overlap has no stiffness; use a thousandth of the radius.
  const double overlap =
      input.packing.overlap > 0.0 ? input.packing.overlap : 1.0e-3 * input.packing.radius;
  TimeStepChoice out;
  out.contact_duration = contact_duration(normal_law_of(input.contact), input.contact.parameters,
                                          overlap, 0.5 * smallest_mass);
  const double interval = input.output.interval;
  if (input.run.dt) {
    out.dt = *input.run.dt;
    if (out.dt > out.contact_duration / 10.0 && !input.run.allow_large_dt) {
      std::ostringstream msg;
      msg << "dt = " << out.dt << " s exceeds t_c/10 = " << out.contact_duration / 10.0
          << " s (t_c = contact duration); set run.allow_large_dt = true to force it";
      throw input.error("run.dt", msg.str());
    }
    const double ratio = interval / out.dt;
    out.steps_per_sample = std::lround(ratio);
    if (out.steps_per_sample < 1 || std::abs(ratio - out.steps_per_sample) > 1e-6 * ratio) {
      std::ostringstream msg;
      msg << "output.interval = " << interval
          << " s is not a whole number of steps of dt = " << out.dt << " s";
      throw input.error("output.interval", msg.str());
    }
  } else {
    out.steps_per_sample =
        static_cast<long>(std::ceil(interval / (out.contact_duration / 50.0) - 1e-9));
    out.steps_per_sample = std::max(1L, out.steps_per_sample);
    out.dt = interval / out.steps_per_sample;
  }
  const double steps = input.run.duration / out.dt;
  if (!(steps < kMostSteps)) {
    std::ostringstream msg;
    msg << "run.duration = " << input.run.duration << " s would take " << steps
        << " steps of dt = " << out.dt << " s, more than " << kMostSteps;
    throw input.error("run.duration", msg.str());
  }
  out.steps = std::lround(steps);
  if (out.steps < 1) {
    std::ostringstream msg;
    msg << "run.duration = " << input.run.duration << " s is less than half a time step (" << out.dt
        << " s): the run would take no step";
    throw input.error("run.duration", msg.str());
  }
  return out;
}

void check_available(const Input& input) {
  if (input.packing.type != "fcc" && input.packing.type != "file")
    throw input.error("packing.type",
                      "packing type '" + input.packing.type + "' is not available in this version");
  const std::string& source = input.source.type;
  if (source != "velocity_pulse" && source != "layer_shift" && source != "standing_wave")
    throw input.error("source.type",
                      "source type '" + source + "' is not available in this version");
  if (source == "standing_wave" && !input.packing.periodic[2])
    throw input.error(
        "packing.periodic",
        "a standing wave needs a bar periodic along z: add \"z\" to packing.periodic");
}

Packing build_packing(const Input& input) {
  check_available(input);
  const PackingInput& p = input.packing;
  if (p.type == "file") {
    try {
      return packing_from_file(read_packing_file(p.path));
    } catch (const std::runtime_error& e) {
      throw input.error("packing.path", e.what());
    }
  }
  check_memory(input);
  FccBarSpec spec;
  spec.nx = p.nx;
  spec.ny = p.ny;
  spec.layers = p.layers;
  spec.radius = p.radius;
  spec.overlap = p.overlap;
  spec.density = input.particles.density;
  spec.periodic = p.periodic;
  spec.fixed_layers = p.fixed_layers;
  if (p.polydispersity.enabled) {
    spec.radius_half_width = p.polydispersity.half_width;
    spec.seed = p.polydispersity.seed;
  }
  Packing packing;
  try {
    packing = build_fcc_bar(spec);
  } catch (const std::invalid_argument& e) {
    throw input.error("packing.layers", e.what());
  }
  // Nearest-image pairs need a periodic length of at least twice the interaction range.
  const double skin = input.neighbor.skin.value_or(0.1 * p.radius);
  const double range = 2.0 * (p.radius + spec.radius_half_width) + skin;
  const char* count_key[3] = {"packing.nx", "packing.ny", "packing.layers"};
  for (int d = 0; d < 3; ++d)
    if (packing.box.periodic[d] && packing.box.length(d) < 2.0 * range) {
      std::ostringstream msg;
      msg << "the periodic box along "
          << "xyz"[d] << " (" << packing.box.length(d)
          << " m) is shorter than twice the interaction range (" << 2.0 * range
          << " m); use more particles along "
          << "xyz"[d];
      throw input.error(count_key[d], msg.str());
    }
  return packing;
}

}  // namespace granwave
