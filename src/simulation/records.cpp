// What a Simulation hands to the run file: packing, contact network, snapshots. Each is
// collective: rank 0 receives the whole bar, ordered by ids, or each rank keeps its rows
// for a file all ranks write together (share_sorted).
#include <cmath>
#include <numbers>

#include "granwave/contact/pair_kernel.hpp"
#include "granwave/contact/registry.hpp"
#include "granwave/core/exact_sum.hpp"
#include "granwave/simulation/gathered_table.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

PackingRecord Simulation::packing_record(bool shared) {
  const ParticleStore& p = packing_.particles;
  const ContactList& contacts = integrator_.contacts();
  Table local{3, 4, {}, {}};
  std::int64_t counts[3] = {0, 0, 0};  // touching entries, mobile particles, their entries
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    local.add_row({p.id[i], p.layer[i], p.fixed[i]},
                  {p.radius[i], p.r0[0][i], p.r0[1][i], p.r0[2][i]});
    std::int64_t c = 0;
    for (std::size_t k = contacts.begin(i); k < contacts.end(i); ++k) c += contacts.touching[k];
    counts[0] += c;
    if (!p.fixed[i]) {
      counts[1] += 1;
      counts[2] += c;
    }
  }
  communicator_.sum_all(counts);
  // Exact, so that the volume fraction does not depend on who summed what.
  ExactSum solid;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    solid.add(4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3));
  solid.normalize();
  std::vector<std::int64_t> words(solid.words().begin(), solid.words().end());
  communicator_.sum_all(words);
  std::copy(words.begin(), words.end(), solid.words().begin());
  const double total_solid = solid.round();

  PackingRecord out;
  const Table all =
      shared ? share_sorted(communicator_, local, out.rows) : gather_sorted(communicator_, local);
  for (std::size_t r = 0; r < all.rows(); ++r) {
    out.id.push_back(all.ints[3 * r]);
    out.layer.push_back(static_cast<std::int32_t>(all.ints[3 * r + 1]));
    out.fixed.push_back(static_cast<std::uint8_t>(all.ints[3 * r + 2]));
    const double* d = all.doubles.data() + 4 * r;
    out.radius.push_back(d[0]);
    out.position0.insert(out.position0.end(), d + 1, d + 4);
  }
  const Box& box = packing_.box;
  const double volume = box.length(0) * box.length(1) * box.length(2);
  out.coordination_number = counts[1] ? double(counts[2]) / double(counts[1]) : 0.0;
  out.n_contacts = counts[0] / 2;
  out.volume_fraction = total_solid / volume;
  for (int d = 0; d < 3; ++d) {
    out.box_lo[d] = box.lo[d];
    out.box_hi[d] = box.hi[d];
  }
  out.layer_spacing = packing_.layer_spacing;
  return out;
}

ContactNetworkRecord Simulation::contact_network(bool shared) {
  const ParticleStore& p = packing_.particles;
  const ContactList& contacts = integrator_.contacts();
  Table local{2, 9, {}, {}};
  const LawParameters& values = input_.contact.parameters;
  const double kt = tangential_law_for(values).tangent_stiffness(values);
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        std::vector<double> history(Law::history_size);
        for (std::size_t i = 0; i < p.n_local(); ++i)
          for (std::size_t k = contacts.begin(i); k < contacts.end(i); ++k) {
            // Once per contact, from its lower-id side (pairs are stored i < j by id).
            if (!contacts.touching[k] || contacts.partner_id[k] < p.id[i]) continue;
            const std::size_t j = contacts.partner[k];
            PairInput in{};
            for (int d = 0; d < 3; ++d) in.d[d] = (p.r[d][i] - p.r[d][j]) + contacts.shift[d][k];
            in.radius_self = p.radius[i];
            in.radius_other = p.radius[j];
            // Evaluate on a copy of the history: recording must not change the run.
            const double* h = contacts.history.data() + k * Law::history_size;
            std::copy(h, h + Law::history_size, history.begin());
            const PairOutput c = evaluate_pair(law, in, history.data(), 0.0);
            local.add_row({p.id[i], p.id[j]}, {c.normal[0], c.normal[1], c.normal[2], in.d[0],
                                               in.d[1], in.d[2], c.overlap, c.stiffness, kt});
          }
      },
      integrator_.law());
  ContactNetworkRecord out;
  const Table all =
      shared ? share_sorted(communicator_, local, out.rows) : gather_sorted(communicator_, local);
  out.pairs = all.ints;
  for (std::size_t r = 0; r < all.rows(); ++r) {
    const double* d = all.doubles.data() + 9 * r;
    out.normal.insert(out.normal.end(), d, d + 3);
    out.branch.insert(out.branch.end(), d + 3, d + 6);
    out.overlap.push_back(d[6]);
    out.kn.push_back(d[7]);
    out.kt.push_back(d[8]);
  }
  return out;
}

SnapshotRecord Simulation::snapshot(bool shared) {
  const ParticleStore& p = packing_.particles;
  Table local{1, 13, {}, {}};
  for (std::size_t i = 0; i < p.n_local(); ++i)
    local.add_row({p.id[i]},
                  {p.r[0][i], p.r[1][i], p.r[2][i], p.v[0][i], p.v[1][i], p.v[2][i], p.w[0][i],
                   p.w[1][i], p.w[2][i], p.f[0][i], p.f[1][i], p.f[2][i], p.radius[i]});
  SnapshotRecord out;
  const Table all =
      shared ? share_sorted(communicator_, local, out.rows) : gather_sorted(communicator_, local);
  out.time = time();
  out.id = all.ints;
  for (std::size_t r = 0; r < all.rows(); ++r) {
    const double* d = all.doubles.data() + 13 * r;
    out.position.insert(out.position.end(), d, d + 3);
    out.velocity.insert(out.velocity.end(), d + 3, d + 6);
    out.angular_velocity.insert(out.angular_velocity.end(), d + 6, d + 9);
    out.force.insert(out.force.end(), d + 9, d + 12);
    out.radius.push_back(d[12]);
  }
  return out;
}

}  // namespace granwave
