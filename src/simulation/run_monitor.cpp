#include "granwave/simulation/run_monitor.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

namespace granwave {

namespace {

// Whether a comes before b in the order every rank applies: precedence of the quantity,
// then the worse value (the larger ratio; non-finite values are all alike), then the
// smaller particle id. Decomposition-independent, as each breach is one particle's.
bool precedes(const MonitorBreach& a, const MonitorBreach& b) {
  if (!a) return false;
  if (!b) return true;
  if (a.quantity != b.quantity) return a.quantity < b.quantity;
  const bool ratio = a.quantity >= MonitorQuantity::step_displacement;
  if (ratio && a.value != b.value) return a.value > b.value;
  return a.particle < b.particle;
}

// The first non-finite value of particle i, if any, as a breach.
MonitorBreach non_finite(const ParticleStore& p, std::size_t i) {
  const std::array<const ParticleStore::Column*, 5> columns{p.r.data(), p.v.data(), p.w.data(),
                                                            p.f.data(), p.t.data()};
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(columns[c][d][i]))
        return {MonitorQuantity(int(c) + 1), p.id[i], -1, columns[c][d][i], INFINITY};
  return {};
}

// Whether every value is finite: an exponent of all ones is inf or NaN. Integer flags
// (no floating-point reduction) let the loops vectorise.
bool all_finite(const ParticleStore& p) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ull;
  const std::size_t n = p.n_local();
  std::uint64_t bad = 0;
  for (const auto* column : {&p.r, &p.v, &p.w, &p.f, &p.t})
    for (int d = 0; d < 3; ++d) {
      const double* x = (*column)[d].data();
      for (std::size_t i = 0; i < n; ++i)
        bad |= (~std::bit_cast<std::uint64_t>(x[i]) & kExponent) == 0;
    }
  return bad == 0;
}

MonitorBreach first_non_finite(const ParticleStore& p) {
  MonitorBreach worst;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const MonitorBreach here = non_finite(p, i);
    if (precedes(here, worst)) worst = here;
  }
  return worst;
}

MonitorBreach fastest(const ParticleStore& p, double dt, const MonitorLimits& limits) {
  const std::size_t n = p.n_local();
  const double bound = limits.step_bound(), v_bound = bound / dt;
  const double* vx = p.v[0].data();
  const double* vy = p.v[1].data();
  const double* vz = p.v[2].data();
  int fast = 0;
  for (std::size_t i = 0; i < n; ++i)
    fast |= vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i] > v_bound * v_bound;
  if (fast == 0) return {};
  MonitorBreach worst;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::hypot(vx[i], vy[i], vz[i]);
    const MonitorBreach here{MonitorQuantity::step_displacement, p.id[i], -1, v * dt, bound};
    if (v * dt > bound && precedes(here, worst)) worst = here;
  }
  return worst;
}

double pair_distance2(const ParticleStore& p, const PairPlan& plan, std::size_t w) {
  const std::size_t lo = plan.lo[w], hi = plan.hi[w];
  const double dx = p.r[0][lo] - p.r[0][hi] + plan.sx[w];
  const double dy = p.r[1][lo] - p.r[1][hi] + plan.sy[w];
  const double dz = p.r[2][lo] - p.r[2][hi] + plan.sz[w];
  return dx * dx + dy * dy + dz * dz;
}

// Overlap beyond f a_min means centres closer than a_lo + a_hi - f a_min: the fast pass
// compares squares (padding items are a metre apart and never count), the slow one (only
// after a breach) computes the ratio.
MonitorBreach deepest_overlap(const ParticleStore& p, const PairPlan& plan, double fraction) {
  const std::size_t items = plan.items();
  const double* x = p.r[0].data();
  const double* y = p.r[1].data();
  const double* z = p.r[2].data();
  int deep = 0;
  for (std::size_t w = 0; w < items; ++w) {
    const double a = plan.radius_lo[w], b = plan.radius_hi[w];
    const double reach = a + b - fraction * std::min(a, b);
    const std::size_t lo = plan.lo[w], hi = plan.hi[w];
    const double dx = x[lo] - x[hi] + plan.sx[w];
    const double dy = y[lo] - y[hi] + plan.sy[w];
    const double dz = z[lo] - z[hi] + plan.sz[w];
    deep |= dx * dx + dy * dy + dz * dz < reach * reach;
  }
  if (deep == 0) return {};
  MonitorBreach worst;
  for (std::size_t w = 0; w < items; ++w) {
    if (plan.entry[w] == PairPlan::kNoEntry) continue;
    const double a_min = std::min(plan.radius_lo[w], plan.radius_hi[w]);
    const double overlap =
        plan.radius_lo[w] + plan.radius_hi[w] - std::sqrt(pair_distance2(p, plan, w));
    const std::int64_t a = p.id[plan.lo[w]], b = p.id[plan.hi[w]];
    const MonitorBreach here{MonitorQuantity::overlap, std::min(a, b), std::max(a, b),
                             overlap / a_min, fraction};
    if (overlap / a_min > fraction && precedes(here, worst)) worst = here;
  }
  return worst;
}

}  // namespace

MonitorLimits monitor_limits(const Input& input, double min_radius) {
  MonitorLimits limits;
  limits.min_radius = min_radius;
  if (input.contact.normal == "luding") {
    // The plastic overlap grows with the loading up to phi_f k2 / (k2 - k1) of the radius,
    // where the unloading stiffness reaches k2, and further under a large load (the
    // thesis's sintering pressure: up to 2 a_ij of a small and a large particle, twice a
    // small radius); allow four times that.
    const LawParameters& c = input.contact.parameters;
    const double plastic = c["phi_f"] * c["k2"] / (c["k2"] - c["k1"]);
    limits.overlap_fraction = std::clamp(4.0 * plastic, limits.overlap_fraction, 0.5);
  }
  return limits;
}

MonitorBreach check_particles(const ParticleStore& p, const PairPlan* pairs, double dt,
                              const MonitorLimits& limits) {
  if (!all_finite(p)) return first_non_finite(p);
  if (MonitorBreach fast = fastest(p, dt, limits)) return fast;
  return pairs ? deepest_overlap(p, *pairs, limits.overlap_fraction) : MonitorBreach{};
}

MonitorBreach check_energy(double energy, double e0, const MonitorLimits& limits) {
  if (!std::isfinite(energy)) return {MonitorQuantity::energy, -1, -1, energy, DBL_MAX};
  // The tolerance is a share of the energy's size: a cohesive packing's energy is
  // negative, and (1 + tol) e0 would then lie below e0 (a breach at rest).
  const double growth = e0 >= 0.0 ? 1.0 + limits.energy_tolerance : 1.0 - limits.energy_tolerance;
  const double bound = growth * e0 + limits.energy_floor;
  if (energy > bound) return {MonitorQuantity::energy, -1, -1, energy, bound};
  return {};
}

MonitorBreach first_breach(std::span<const MonitorBreach> breaches) {
  MonitorBreach first;
  for (const MonitorBreach& b : breaches)
    if (precedes(b, first)) first = b;
  return first;
}

MonitorBreach agree_on_breach(Communicator& comm, const MonitorBreach& local) {
  // Five doubles per rank (ids below 2^53 are exact): one collective, and every rank
  // picks the same breach from the same numbers.
  constexpr int kWidth = 5;
  const std::array<double, kWidth> mine{double(int(local.quantity)), double(local.particle),
                                        double(local.partner), local.value, local.bound};
  const std::vector<int> counts(comm.size(), kWidth);
  std::vector<double> all;
  comm.all_gather(mine, counts, all);
  std::vector<MonitorBreach> breaches(comm.size());
  for (int r = 0; r < comm.size(); ++r) {
    const double* d = all.data() + r * kWidth;
    breaches[r] = {MonitorQuantity(int(d[0])), std::int64_t(d[1]), std::int64_t(d[2]), d[3], d[4]};
  }
  return first_breach(breaches);
}

std::string breach_text(const MonitorBreach& b) {
  static constexpr const char* names[] = {"",      "position", "velocity", "angular velocity",
                                          "force", "torque",   "",         ""};
  const auto id = static_cast<long long>(b.particle);
  char text[320];
  switch (b.quantity) {
    case MonitorQuantity::none:
      return "no breach";
    case MonitorQuantity::energy:
      if (!std::isfinite(b.value))
        return "total energy E_kin + E_pot of the bar = " + std::to_string(b.value) +
               " J exceeds the largest finite value";
      std::snprintf(text, sizeof text,
                    "total energy E_kin + E_pot of the bar = %.6g J exceeds %.6g J (the energy "
                    "at the stage's start plus %g of its size and %g J: nothing in the bar adds "
                    "energy after t = 0)",
                    b.value, b.bound, MonitorLimits{}.energy_tolerance,
                    MonitorLimits{}.energy_floor);
      return text;
    case MonitorQuantity::step_displacement:
      std::snprintf(text, sizeof text,
                    "distance |v| dt moved in one step of particle %lld = %.6g m exceeds %.6g m "
                    "(a tenth of the smallest radius: particles would pass through each other)",
                    id, b.value, b.bound);
      return text;
    case MonitorQuantity::overlap:
      std::snprintf(text, sizeof text,
                    "overlap / smaller radius of particle %lld with particle %lld = %.6g exceeds "
                    "%.6g",
                    id, static_cast<long long>(b.partner), b.value, b.bound);
      return text;
    default:
      std::snprintf(text, sizeof text, "%s of particle %lld = %g exceeds the largest finite value",
                    names[int(b.quantity)], id, b.value);
      return text;
  }
}

namespace {
std::string headline_text(const std::string& stage, long step, double time) {
  char text[160];
  std::snprintf(text, sizeof text, "%s stopped at step %ld (t = %.6g s)", stage.c_str(), step,
                time);
  return text;
}
}  // namespace

RunStopped::RunStopped(const std::string& stage, long step, double time,
                       const MonitorBreach& breach)
    : std::runtime_error(headline_text(stage, step, time) + ": " + breach_text(breach)),
      headline_(headline_text(stage, step, time)),
      detail_(breach_text(breach)) {}

MonitorBreach RunMonitor::energy(double energy) {
  if (!has_e0_) {
    has_e0_ = true;
    e0_ = energy;
    return std::isfinite(energy) ? MonitorBreach{} : check_energy(energy, energy, limits_);
  }
  return check_energy(energy, e0_, limits_);
}

}  // namespace granwave
