#include "granwave/integrate/fire.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "granwave/domain/layer_reducer.hpp"

namespace granwave {

FireMinimizer::FireMinimizer(double dt, FireParameters parameters)
    : par_(parameters),
      dt_(dt),
      dt_max_(parameters.dt_max_factor * dt),
      alpha_(parameters.alpha_start) {}

double FireMinimizer::update(ParticleStore& p, Communicator& comm, int n_layers) {
  const std::size_t n = p.n_local();
  // Per particle: F.v, v.v, F.F (fixed particles contribute nothing).
  std::vector<double> rows(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.inv_mass[i] == 0.0) continue;
    double fv = 0.0, vv = 0.0, ff = 0.0;
    for (int d = 0; d < 3; ++d) {
      fv += p.f[d][i] * p.v[d][i];
      vv += p.v[d][i] * p.v[d][i];
      ff += p.f[d][i] * p.f[d][i];
    }
    rows[3 * i] = fv;
    rows[3 * i + 1] = vv;
    rows[3 * i + 2] = ff;
  }
  const std::vector<double> by_layer =
      layer_sums(comm, rows, 3, std::span(p.layer.data(), n), std::span(p.id.data(), n), n_layers);
  double power = 0.0, vv = 0.0, ff = 0.0;
  for (int l = 0; l < n_layers; ++l) {
    power += by_layer[3 * l];
    vv += by_layer[3 * l + 1];
    ff += by_layer[3 * l + 2];
  }
  ++since_stop_;
  if (power > 0.0) {
    const double mix = ff > 0.0 ? alpha_ * std::sqrt(vv / ff) : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (p.inv_mass[i] == 0.0) continue;
      for (int d = 0; d < 3; ++d) p.v[d][i] = (1.0 - alpha_) * p.v[d][i] + mix * p.f[d][i];
    }
    if (++positive_ > par_.n_min) {
      dt_ = std::min(dt_ * par_.f_inc, dt_max_);
      alpha_ *= par_.f_alpha;
    }
  } else {
    for (int d = 0; d < 3; ++d)
      for (std::size_t i = 0; i < n; ++i) p.v[d][i] = p.w[d][i] = 0.0;
    dt_ *= par_.f_dec;
    alpha_ = par_.alpha_start;
    positive_ = 0;
    since_stop_ = 0;
    ++stops_;
  }
  return dt_;
}

}  // namespace granwave
