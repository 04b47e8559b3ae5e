#include "granwave/core/particles.hpp"

#include <numbers>
#include <stdexcept>

namespace granwave {

namespace {

template <class F>
void for_each_column(ParticleStore& s, F&& fn) {
  fn(s.radius);
  fn(s.mass);
  fn(s.inertia);
  fn(s.inv_mass);
  fn(s.inv_inertia);
  for (auto* group : {&s.r, &s.v, &s.w, &s.f, &s.t, &s.r0, &s.phi})
    for (auto& c : *group) fn(c);
}

}  // namespace

void ParticleStore::add_local(const ParticleSpec& p) {
  if (n_ghost() != 0) throw std::logic_error("ParticleStore::add_local with ghosts present");
  const double m = p.density * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
  const double inertia_value = 0.4 * m * p.radius * p.radius;
  id.push_back(p.id);
  layer.push_back(p.layer);
  fixed.push_back(p.fixed ? 1 : 0);
  radius.push_back(p.radius);
  mass.push_back(m);
  inertia.push_back(inertia_value);
  inv_mass.push_back(p.fixed ? 0.0 : 1.0 / m);
  inv_inertia.push_back(p.fixed ? 0.0 : 1.0 / inertia_value);
  for (int d = 0; d < 3; ++d) {
    r[d].push_back(p.position[d]);
    v[d].push_back(p.velocity[d]);
    w[d].push_back(p.angular_velocity[d]);
    f[d].push_back(0.0);
    t[d].push_back(0.0);
    r0[d].push_back(p.position[d]);
    phi[d].push_back(0.0);
  }
  ++n_local_;
}

void ParticleStore::clear_ghosts() {
  const std::size_t n = n_local_;
  id.resize(n);
  layer.resize(n);
  fixed.resize(n);
  for_each_column(*this, [n](Column& c) { c.resize(n); });
}

void ParticleStore::add_ghost_from(const ParticleStore& from, std::size_t s) {
  id.push_back(from.id[s]);
  layer.push_back(from.layer[s]);
  fixed.push_back(from.fixed[s]);
  radius.push_back(from.radius[s]);
  mass.push_back(from.mass[s]);
  inertia.push_back(from.inertia[s]);
  inv_mass.push_back(from.inv_mass[s]);
  inv_inertia.push_back(from.inv_inertia[s]);
  for (int d = 0; d < 3; ++d) {
    r[d].push_back(from.r[d][s]);
    v[d].push_back(from.v[d][s]);
    w[d].push_back(from.w[d][s]);
    f[d].push_back(0.0);
    t[d].push_back(0.0);
    r0[d].push_back(from.r0[d][s]);
    phi[d].push_back(from.phi[d][s]);
  }
}

void ParticleStore::clear_forces() {
  for (int d = 0; d < 3; ++d) {
    std::fill(f[d].begin(), f[d].begin() + n_local_, 0.0);
    std::fill(t[d].begin(), t[d].begin() + n_local_, 0.0);
  }
}

void ParticleStore::set_reference_state() {
  for (int d = 0; d < 3; ++d) {
    r0[d] = r[d];
    std::fill(phi[d].begin(), phi[d].end(), 0.0);
  }
}

}  // namespace granwave
