#include "granwave/simulation/setup.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "granwave/core/message_text.hpp"
#include "granwave/domain/slab_decomposition.hpp"
#include "granwave/simulation/packing_state.hpp"
#include "granwave/simulation/random_loose_setup.hpp"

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

// Peak resident memory of a rank per particle of its share of the bar, contacts, history
// and output buffers included, measured on 1M particles (docs/performance.md, "Memory per
// rank"): 2.26 kB without contact history, 3.24 kB with a tangential spring (three values
// per contact entry and pair item, and per-side torques); with some margin.
constexpr double kBytesPerParticle = 2.5e3, kHistoryBytesPerValue = 0.35e3;

double bytes_per_particle(const Input& input) {
  return kBytesPerParticle + kHistoryBytesPerValue * history_size(make_contact_law(input.contact));
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// Refuses, before anything is allocated, a bar whose share per rank cannot fit in this
// machine's memory.
void check_memory(const Input& input, int ranks) {
  const PackingInput& p = input.packing;
  const double particles = double(p.nx) * double(p.ny) * double(p.layers);
  const double per_particle = bytes_per_particle(input);
  const double need = particles / ranks * per_particle, have = physical_memory_bytes();
  if (have <= 0.0 || need <= have) return;
  std::ostringstream msg;
  msg << "packing.nx x packing.ny x packing.layers = " << p.nx << " x " << p.ny << " x " << p.layers
      << " = " << particles << " particles need about " << need / 1e9 << " GB on each of "
      << count_text(ranks, "rank") << " (" << per_particle / 1e3
      << " kB per particle of its share), more than the " << have / 1e9 << " GB of this machine";
  const std::string key = p.layers >= p.nx * std::int64_t{p.ny} ? "packing.layers" : "packing.nx";
  throw input.error(key, msg.str());
}

// The fastest decay rate (1/s) among the dashpots and background damping, and its key. An
// explicit step is stable only while rate x dt < 2 for every mode; in the FCC bar the mode
// in which neighbours move against each other damps 4x faster than a single pair (measured:
// gamma_n dt / m_ij = 0.5 blows up), and a tangential dashpot also turns the spheres, which
// makes their relative motion 3.5x lighter. Torques are damped as gamma_br a^2 w.
struct DampingRate {
  double rate = 0.0;
  const char* key = nullptr;
};

DampingRate fastest_damping(const Input& input, double smallest_mass) {
  const double m = smallest_mass, pair_mass = 0.5 * smallest_mass, inertia_share = 0.4 * m;
  DampingRate out;
  const auto consider = [&](double rate, const char* key) {
    if (rate > out.rate) out = {rate, key};
  };
  consider(4.0 * input.contact.parameters["gamma_n"] / pair_mass, "contact.gamma_n");
  consider(4.0 * 3.5 * input.contact.parameters["gamma_t"] / pair_mass, "contact.gamma_t");
  consider(input.background.gamma_b / m, "background.gamma_b");
  consider(input.background.gamma_br / inertia_share, "background.gamma_br");
  if (input.relax.enabled && input.relax.method == "damped") {
    consider(input.relax.gamma_b / m, "relax.gamma_b");
    if (input.relax.gamma_br) consider(*input.relax.gamma_br / inertia_share, "relax.gamma_br");
  }
  return out;
}

// rate x dt at most this: a quarter of the stability limit, the margin t_c/10 leaves the springs.
constexpr double kDampingStepLimit = 0.5;
// More steps per sample than this means a stiffness or damping far outside any granular
// material (e.g. contact.kn = 1e300): refused rather than run for ever.
constexpr double kMostStepsPerSample = 1e9;

}  // namespace

TimeStepChoice choose_time_step(const Input& input, double smallest_mass) {
  // A Hertz contact with no overlap has no stiffness; use a thousandth of the radius.
  const double overlap =
      input.packing.overlap > 0.0 ? input.packing.overlap : 1.0e-3 * input.packing.radius;
  TimeStepChoice out;
  out.contact_duration = contact_duration(normal_law_of(input.contact), input.contact.parameters,
                                          overlap, 0.5 * smallest_mass);
  const DampingRate damping = fastest_damping(input, smallest_mass);
  const double damping_dt = damping.rate > 0.0 ? kDampingStepLimit / damping.rate
                                               : std::numeric_limits<double>::infinity();
  const double interval = input.output.interval;
  if (input.run.dt) {
    out.dt = *input.run.dt;
    std::ostringstream msg;
    if (out.dt > out.contact_duration / 10.0) {
      msg << "dt = " << out.dt << " s exceeds t_c/10 = " << out.contact_duration / 10.0
          << " s (t_c = contact duration)";
      if (!input.run.allow_large_dt)
        throw input.error("run.dt", msg.str() + "; set run.allow_large_dt = true to force it");
      out.warning = msg.str() + " (run.allow_large_dt = true): expect the energy not to be kept";
    }
    if (out.dt > damping_dt) {
      msg.str("");
      msg << "dt = " << out.dt << " s exceeds " << kDampingStepLimit << " / " << damping.rate
          << " 1/s = " << damping_dt << " s: the damping of " << damping.key
          << " would make the explicit step unstable; lower it or set run.dt smaller";
      if (!input.run.allow_large_dt) throw input.error(damping.key, msg.str());
      out.warning += (out.warning.empty() ? "" : "; ") + msg.str();
    }
    const double ratio = interval / out.dt;
    out.steps_per_sample = std::lround(ratio);
    if (out.steps_per_sample < 1 || std::abs(ratio - out.steps_per_sample) > 1e-6 * ratio) {
      msg.str("");
      msg << "output.interval = " << interval
          << " s is not a whole number of steps of dt = " << out.dt << " s";
      throw input.error("output.interval", msg.str());
    }
  } else {
    const double target = std::min(out.contact_duration / 50.0, damping_dt);
    const double per_sample = std::ceil(interval / target - 1e-9);
    if (!(per_sample <= kMostStepsPerSample)) {
      std::ostringstream msg;
      msg << "the automatic time step (" << target << " s, from t_c = " << out.contact_duration
          << " s" << (target == damping_dt ? std::string(" and ") + damping.key : std::string())
          << ") needs " << per_sample << " steps per output.interval = " << interval
          << " s, more than " << kMostStepsPerSample;
      const char* stiffness = input.contact.normal == "linear" ? "contact.kn" : "contact.normal";
      throw input.error(target < out.contact_duration / 50.0 ? damping.key : stiffness, msg.str());
    }
    out.steps_per_sample = std::max(1L, static_cast<long>(per_sample));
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
  const std::string& packing = input.packing.type;
  if (packing != "fcc" && packing != "file" && packing != "random_loose")
    throw input.error("packing.type",
                      "packing type '" + input.packing.type + "' is not available in this version");
  const std::string& source = input.source.type;
  if (source != "velocity_pulse" && source != "layer_shift" && source != "standing_wave" &&
      source != "wall_cosine")
    throw input.error("source.type",
                      "source type '" + source + "' is not available in this version");
  if (source == "standing_wave" && !input.packing.periodic[2])
    throw input.error(
        "packing.periodic",
        "a standing wave needs a bar periodic along z: add \"z\" to packing.periodic");
  // FIRE's steps change dt and its velocity mixing knows nothing of a wall's mass.
  if (input.walls.any() && input.relax.enabled && input.relax.method == "fire")
    throw input.error("relax.method",
                      "\"fire\" does not move walls: use \"damped\" with [walls.*] tables");
}

namespace {

FccBarSpec fcc_spec(const Input& input) {
  const PackingInput& p = input.packing;
  FccBarSpec spec;
  spec.axis = p.orientation == "x" ? CrystalAxis::x : CrystalAxis::z;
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
  return spec;
}

// The frame of the FCC bar the input asks for, checked against the interaction range.
Packing checked_fcc_frame(const Input& input, const FccBarSpec& spec) {
  Packing frame;
  try {
    frame = fcc_bar_frame(spec);
  } catch (const std::invalid_argument& e) {
    throw input.error("packing.layers", e.what());
  }
  check_periodic_lengths(input, frame.box, input.packing.radius + spec.radius_half_width, "");
  return frame;
}

}  // namespace

void check_periodic_lengths(const Input& input, const Box& box, double largest_radius,
                            const std::string& hint) {
  // Nearest-image pairs need a periodic length of at least twice the interaction range.
  const double skin = input.neighbor.skin.value_or(0.1 * input.packing.radius);
  const double range = 2.0 * largest_radius + skin;
  const char* count_key[3] = {"packing.nx", "packing.ny", "packing.layers"};
  for (int d = 0; d < 3; ++d) {
    if (!box.periodic[d] || box.length(d) >= 2.0 * range) continue;
    std::ostringstream msg;
    msg << "the periodic box along "
        << "xyz"[d] << " (" << box.length(d) << " m) is shorter than twice the interaction range ("
        << 2.0 * range << " m); use more particles along "
        << "xyz"[d] << hint;
    throw input.error(count_key[d], msg.str());
  }
}

Packing build_packing(const Input& input) { return build_packing_share(input, 0, 1); }

Packing build_packing_share(const Input& input, int rank, int ranks) {
  check_available(input);
  const PackingInput& p = input.packing;
  if (p.type == "file") {
    try {
      return packing_from_file(read_packing_file(p.path));
    } catch (const std::runtime_error& e) {
      throw input.error("packing.path", e.what());
    }
  }
  check_memory(input, ranks);
  if (p.type == "random_loose") return build_random_loose_share(input, rank, ranks);
  const FccBarSpec spec = fcc_spec(input);
  const Packing frame = checked_fcc_frame(input, spec);
  const Slab slab = layer_share(input, frame, rank, ranks);
  return build_fcc_bar_layers(spec, slab.first_layer, slab.end_layer);
}

Slab layer_share(const Input& input, const Packing& frame, int rank, int ranks) {
  if (ranks > frame.n_layers)
    throw input.error("packing.layers", "cannot split " + count_text(frame.n_layers, "layer") +
                                            " over " + count_text(ranks, "rank"));
  const std::int64_t per_layer = std::int64_t{input.packing.nx} * input.packing.ny;
  const std::vector<std::int64_t> counts(frame.n_layers, per_layer);
  const SlabDecomposition slabs(counts, frame.layer_z, frame.box.lo.z, frame.box.hi.z, ranks);
  return slabs.slab(rank);
}

}  // namespace granwave
