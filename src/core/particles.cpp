#include "granwave/core/particles.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace granwave {

std::array<ParticleStore::Column*, ParticleStore::kDoubleColumns> ParticleStore::double_columns() {
  std::array<Column*, kDoubleColumns> out{&radius, &mass, &inertia, &inv_mass, &inv_inertia};
  int k = 5;
  for (auto* group : {&r, &v, &w, &f, &t, &r0, &phi})
    for (auto& c : *group) out[k++] = &c;
  return out;
}

std::array<const ParticleStore::Column*, ParticleStore::kDoubleColumns>
ParticleStore::double_columns() const {
  const auto columns = const_cast<ParticleStore*>(this)->double_columns();
  std::array<const Column*, kDoubleColumns> out;
  for (int k = 0; k < kDoubleColumns; ++k) out[k] = columns[k];
  return out;
}

void ParticleStore::add_local(const ParticleSpec& p) {
  if (n_ghost() != 0) throw std::logic_error("ParticleStore::add_local with ghosts present");
  const double m = sphere_mass(p.density, p.radius);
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
  for (Column& c : attached) c.push_back(0.0);
  ++n_local_;
}

void ParticleStore::set_attached_columns(std::size_t count) {
  attached.assign(count, Column(size(), 0.0));
}

void ParticleStore::reserve(std::size_t capacity) {
  id.reserve(capacity);
  layer.reserve(capacity);
  fixed.reserve(capacity);
  for (Column* c : double_columns()) c->reserve(capacity);
  for (Column& c : attached) c.reserve(capacity);
}

void ParticleStore::shrink_to_fit() {
  id.shrink_to_fit();
  layer.shrink_to_fit();
  fixed.shrink_to_fit();
  for (Column* c : double_columns()) c->shrink_to_fit();
  for (Column& c : attached) c.shrink_to_fit();
}

void ParticleStore::clear_ghosts() {
  const std::size_t n = n_local_;
  id.resize(n);
  layer.resize(n);
  fixed.resize(n);
  for (Column* c : double_columns()) c->resize(n);
  for (Column& c : attached) c.resize(n);
}

void ParticleStore::add_ghost_from(const ParticleStore& from, std::size_t s) {
  id.push_back(from.id[s]);
  layer.push_back(from.layer[s]);
  fixed.push_back(from.fixed[s]);
  const auto source = from.double_columns();
  const auto target = double_columns();
  for (int k = 0; k < kDoubleColumns; ++k) target[k]->push_back((*source[k])[s]);
  if (attached.size() != from.attached.size())
    throw std::logic_error("ParticleStore: stores with different attached columns");
  for (std::size_t k = 0; k < attached.size(); ++k) attached[k].push_back(from.attached[k][s]);
}

void ParticleStore::add_local_from(const ParticleStore& from, std::size_t s) {
  if (n_ghost() != 0) throw std::logic_error("ParticleStore::add_local_from with ghosts present");
  add_ghost_from(from, s);
  ++n_local_;
}

void ParticleStore::keep_locals(const std::vector<std::uint8_t>& keep) {
  if (n_ghost() != 0) throw std::logic_error("ParticleStore::keep_locals with ghosts present");
  std::size_t out = 0;
  const auto columns = double_columns();
  for (std::size_t i = 0; i < n_local_; ++i) {
    if (!keep[i]) continue;
    id[out] = id[i];
    layer[out] = layer[i];
    fixed[out] = fixed[i];
    for (Column* c : columns) (*c)[out] = (*c)[i];
    for (Column& c : attached) c[out] = c[i];
    ++out;
  }
  n_local_ = out;
  clear_ghosts();
}

void ParticleStore::sort_locals_by_id() {
  if (n_ghost() != 0) throw std::logic_error("ParticleStore::sort_locals_by_id with ghosts");
  if (std::is_sorted(id.begin(), id.end())) return;
  std::vector<std::size_t> order(n_local_);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  auto permute = [&](auto& column) {
    auto copy = column;
    for (std::size_t k = 0; k < order.size(); ++k) column[k] = copy[order[k]];
  };
  permute(id);
  permute(layer);
  permute(fixed);
  for (Column* c : double_columns()) permute(*c);
  for (Column& c : attached) permute(c);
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
