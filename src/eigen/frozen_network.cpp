#include "granwave/eigen/frozen_network.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "granwave/domain/slab_decomposition.hpp"
#include "granwave/neighbor/neighbor_list.hpp"

namespace granwave {

namespace {

// Separation vector d = r_i - r_j + shift of contact entry k of owner i.
Vec3 separation(const FrozenNetwork& net, std::size_t i, std::size_t k) {
  const ParticleStore& p = net.particles;
  const std::size_t j = net.contacts.partner[k];
  const Vec3& shift = net.contacts.shift(k);
  return {p.r[0][i] - p.r[0][j] + shift.x, p.r[1][i] - p.r[1][j] + shift.y,
          p.r[2][i] - p.r[2][j] + shift.z};
}

}  // namespace

FrozenNetwork freeze_network(const Packing& packing, const SpringModel& model) {
  FrozenNetwork net;
  net.model = model;
  net.box = packing.box;
  net.particles = packing.particles;
  ParticleStore& p = net.particles;
  if (p.n_ghost() != 0) throw std::invalid_argument("freeze_network: the store has ghosts");
  // Every pair with overlapping surfaces; the others are not springs of the network.
  ContactList candidates;
  NeighborList(0.0).build(p, net.box, candidates);
  net.contacts.reset(candidates.owner_id);
  for (std::size_t i = 0; i < candidates.n_owners(); ++i) {
    for (std::size_t k = candidates.begin(i); k < candidates.end(i); ++k) {
      const std::size_t j = candidates.partner[k];
      const Vec3& shift = candidates.shift(k);
      const Vec3 d = p.position(i) - p.position(j) + shift;
      if (norm(d) < p.radius[i] + p.radius[j]) {
        net.contacts.add_partner(static_cast<std::uint32_t>(j), candidates.partner_id[k], shift);
        if (p.id[i] < p.id[j]) ++net.n_contacts;
      }
    }
    net.contacts.close_owner();
  }

  std::vector<std::size_t> order(p.n_local());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p.layer[a] != p.layer[b] ? p.layer[a] < p.layer[b] : p.id[a] < p.id[b];
  });
  net.particle_block.assign(p.n_local(), -1);
  for (std::size_t i : order) {
    if (p.fixed[i]) continue;
    net.particle_block[i] = net.n_blocks();
    net.block_particle.push_back(i);
    net.block_layer.push_back(p.layer[i]);
    net.block_mass.push_back(p.mass[i]);
    net.block_inertia.push_back(p.inertia[i]);
    net.block_position.push_back(p.position(i));
  }
  return net;
}

ContactBlocks contact_blocks(const SpringModel& model, const Vec3& n, double arm_i, double arm_j) {
  // Contact displacement Delta = u_i - u_j + arm_i n x theta_i + arm_j n x theta_j and
  // energy Delta.D.Delta/2 with D = kt I + (kn - kt) n n. With N theta = n x theta one has
  // D N = kt N and N^T D N = kt (I - n n), which gives the blocks below.
  const int bs = model.block_size();
  ContactBlocks out;
  out.self.assign(bs * bs, 0.0);
  out.partner.assign(bs * bs, 0.0);
  const double kn = model.kn, kt = model.kt;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double d = (a == b ? kt : 0.0) + (kn - kt) * n[a] * n[b];
      out.self[a * bs + b] = d;
      out.partner[a * bs + b] = -d;
    }
  if (!model.rotations) return out;
  const std::array<std::array<double, 3>, 3> cross_n{
      {{0.0, -n.z, n.y}, {n.z, 0.0, -n.x}, {-n.y, n.x, 0.0}}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double tangential = (a == b ? 1.0 : 0.0) - n[a] * n[b];
      const double skew = kt * cross_n[a][b];
      out.self[a * bs + 3 + b] = skew * arm_i;
      out.self[(3 + a) * bs + b] = -skew * arm_i;
      out.self[(3 + a) * bs + 3 + b] = kt * arm_i * arm_i * tangential;
      out.partner[a * bs + 3 + b] = skew * arm_j;
      out.partner[(3 + a) * bs + b] = skew * arm_i;
      out.partner[(3 + a) * bs + 3 + b] = kt * arm_i * arm_j * tangential;
    }
  return out;
}

BlockRows stiffness_rows(const FrozenNetwork& net, std::int64_t first_block,
                         std::int64_t end_block) {
  const int bs = net.model.block_size();
  const std::size_t block_entries = static_cast<std::size_t>(bs * bs);
  BlockRows rows;
  rows.block_size = bs;
  rows.first_block = first_block;
  const ParticleStore& p = net.particles;
  for (std::int64_t b = first_block; b < end_block; ++b) {
    const std::size_t i = net.block_particle[b];
    // Column -> accumulated block; std::map keeps the columns increasing.
    std::map<std::int64_t, std::vector<double>> row;
    row[b].assign(block_entries, 0.0);
    for (std::size_t k = net.contacts.begin(i); k < net.contacts.end(i); ++k) {
      const std::size_t j = net.contacts.partner[k];
      const Vec3 d = separation(net, i, k);
      const double distance = norm(d);
      const double overlap = p.radius[i] + p.radius[j] - distance;
      const double arm_cut = lever_overlap_share(net.model.lever_arm) * overlap;
      const ContactBlocks c = contact_blocks(net.model, (1.0 / distance) * d, p.radius[i] - arm_cut,
                                             p.radius[j] - arm_cut);
      std::vector<double>& self = row[b];
      for (std::size_t e = 0; e < block_entries; ++e) self[e] += c.self[e];
      const std::int64_t column = net.particle_block[j];
      if (column < 0) continue;  // a fixed partner only stiffens the free particle
      std::vector<double>& coupling = row[column];
      if (coupling.empty()) coupling.assign(block_entries, 0.0);
      for (std::size_t e = 0; e < block_entries; ++e) coupling[e] += c.partner[e];
    }
    for (const auto& [column, block] : row) {
      rows.column.push_back(column);
      rows.values.insert(rows.values.end(), block.begin(), block.end());
    }
    rows.offset.push_back(static_cast<std::int64_t>(rows.column.size()));
  }
  return rows;
}

BlockRange slab_block_range(const FrozenNetwork& net, const Packing& packing, int rank, int ranks) {
  std::vector<std::int64_t> free_per_layer(packing.n_layers, 0);
  for (std::int32_t layer : net.block_layer) ++free_per_layer.at(layer);
  // Layers without free particles (fixed ends) must not leave a rank with no rows.
  const SlabDecomposition slabs(free_per_layer, packing.layer_z, packing.box.lo.z, packing.box.hi.z,
                                ranks);
  const Slab& own = slabs.slab(rank);
  auto first_of_layer = [&](int layer) {
    return static_cast<std::int64_t>(
        std::lower_bound(net.block_layer.begin(), net.block_layer.end(), layer) -
        net.block_layer.begin());
  };
  return {first_of_layer(own.first_layer), first_of_layer(own.end_layer)};
}

std::vector<double> dense_stiffness(const FrozenNetwork& net) {
  const std::int64_t n = net.n_dofs();
  const int bs = net.model.block_size();
  std::vector<double> k(static_cast<std::size_t>(n * n), 0.0);
  const BlockRows rows = stiffness_rows(net, 0, net.n_blocks());
  for (std::int64_t r = 0; r < rows.rows(); ++r)
    for (std::int64_t e = rows.offset[r]; e < rows.offset[r + 1]; ++e)
      for (int a = 0; a < bs; ++a)
        for (int b = 0; b < bs; ++b)
          k[(r * bs + a) * n + rows.column[e] * bs + b] = rows.values[(e * bs + a) * bs + b];
  return k;
}

std::vector<double> mass_diagonal(const FrozenNetwork& net) {
  const int bs = net.model.block_size();
  std::vector<double> m;
  m.reserve(static_cast<std::size_t>(net.n_dofs()));
  for (std::int64_t b = 0; b < net.n_blocks(); ++b)
    for (int a = 0; a < bs; ++a) m.push_back(a < 3 ? net.block_mass[b] : net.block_inertia[b]);
  return m;
}

}  // namespace granwave
