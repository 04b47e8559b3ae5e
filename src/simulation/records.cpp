// What a Simulation hands to the run file: packing, contact network, snapshots. Each is
// collective: each rank keeps its rows for a file all ranks write together, or rank 0
// receives the whole bar ordered by ids (arrange_rows).
#include <cmath>
#include <numbers>

#include "granwave/contact/pair_kernel.hpp"
#include "granwave/contact/registry.hpp"
#include "granwave/core/exact_sum.hpp"
#include "granwave/simulation/record_columns.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

PackingRecord Simulation::packing_record(bool shared) {
  const ParticleStore& p = packing_.particles;
  const ContactList& contacts = integrator_.contacts();
  PackingRecord out;
  const std::size_t n = p.n_local();
  out.id.assign(p.id.begin(), p.id.begin() + n);
  out.layer.assign(p.layer.begin(), p.layer.begin() + n);
  out.fixed.assign(p.fixed.begin(), p.fixed.begin() + n);
  out.radius.assign(p.radius.begin(), p.radius.begin() + n);
  out.position0 = interleaved(p.r0, n);
  out.rows = arrange_rows(
      communicator_,
      {{{&out.id}, {&out.layer}, {&out.fixed}}, {{&out.radius, 1}, {&out.position0, 3}}}, shared);
  std::int64_t counts[3] = {0, 0, 0};  // touching entries, mobile particles, their entries
  for (std::size_t i = 0; i < n; ++i) {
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
  ContactNetworkRecord out;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (std::size_t k = contacts.begin(i); k < contacts.end(i); ++k)
      rows += contacts.touching[k] && !(contacts.partner_id[k] < p.id[i]);
  out.pairs.reserve(2 * rows);
  for (auto* column : {&out.normal, &out.branch}) column->reserve(3 * rows);
  for (auto* column : {&out.overlap, &out.kn, &out.kt}) column->reserve(rows);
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
            out.pairs.insert(out.pairs.end(), {p.id[i], p.id[j]});
            out.normal.insert(out.normal.end(), c.normal, c.normal + 3);
            out.branch.insert(out.branch.end(), in.d, in.d + 3);
            out.overlap.push_back(c.overlap);
            out.kn.push_back(c.stiffness);
            out.kt.push_back(kt);
          }
      },
      integrator_.law());
  out.rows = arrange_rows(
      communicator_,
      {{{&out.pairs, 2}},
       {{&out.normal, 3}, {&out.branch, 3}, {&out.overlap, 1}, {&out.kn, 1}, {&out.kt, 1}}},
      shared);
  return out;
}

SnapshotRecord Simulation::snapshot(bool shared) {
  const ParticleStore& p = packing_.particles;
  const std::size_t n = p.n_local();
  SnapshotRecord out;
  out.time = time();
  out.id.assign(p.id.begin(), p.id.begin() + n);
  out.position = interleaved(p.r, n);
  out.velocity = interleaved(p.v, n);
  out.angular_velocity = interleaved(p.w, n);
  out.force = interleaved(p.f, n);
  out.radius.assign(p.radius.begin(), p.radius.begin() + n);
  out.rows = arrange_rows(communicator_,
                          {{{&out.id}},
                           {{&out.position, 3},
                            {&out.velocity, 3},
                            {&out.angular_velocity, 3},
                            {&out.force, 3},
                            {&out.radius, 1}}},
                          shared);
  return out;
}

}  // namespace granwave
