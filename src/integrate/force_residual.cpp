#include "granwave/integrate/force_residual.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "granwave/core/exact_sum.hpp"

namespace granwave {

namespace {

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

struct LocalResidual {
  double max_force = 0.0, max_torque_per_radius = 0.0;
  ExactSum lever_weighted_force, lever_length;
};

void scan_particles(const ParticleStore& p, const ContactRecord& record,
                    const BackgroundDamping& damping, LocalResidual& out) {
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    // -tr(sum_c (x_c - r_i) (x) f_c) = sum_c a'_i f_n,c over the particle's contacts.
    out.lever_weighted_force.add(
        -(record.moment[0][i] + record.moment[1][i] + record.moment[2][i]));
    out.lever_length.add(p.radius[i] * record.contacts[i]);
    if (p.fixed[i]) continue;
    const double rotational = damping.gamma_br * p.radius[i] * p.radius[i];
    double f[3], t[3];
    for (int d = 0; d < 3; ++d) {
      f[d] = p.f[d][i] + damping.gamma_b * p.v[d][i];
      t[d] = p.t[d][i] + rotational * p.w[d][i];
    }
    out.max_force = std::max(out.max_force, norm3(f[0], f[1], f[2]));
    out.max_torque_per_radius =
        std::max(out.max_torque_per_radius, norm3(t[0], t[1], t[2]) / p.radius[i]);
  }
}

double reduced_sum(ExactSum& sum, Communicator& comm) {
  sum.normalize();
  std::vector<std::int64_t> words(sum.words().begin(), sum.words().end());
  comm.sum_all(words);
  std::copy(words.begin(), words.end(), sum.words().begin());
  return sum.round();
}

}  // namespace

ForceResidual force_residual(const ParticleStore& particles, const ContactRecord& record,
                             const BackgroundDamping& damping, Communicator& communicator) {
  LocalResidual local;
  scan_particles(particles, record, damping, local);
  // The same collectives in the same order on every rank, whatever it holds.
  const double max_force = communicator.max_all(local.max_force);
  const double max_torque = communicator.max_all(local.max_torque_per_radius);
  const double weighted = reduced_sum(local.lever_weighted_force, communicator);
  const double length = reduced_sum(local.lever_length, communicator);
  ForceResidual out;
  if (!(weighted > 0.0) || !(length > 0.0)) return out;
  out.mean_force = weighted / length;
  out.force = max_force / out.mean_force;
  out.torque = max_torque / out.mean_force;
  return out;
}

}  // namespace granwave
