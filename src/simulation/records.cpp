// What a Simulation hands to the run file: packing, contact network, snapshots. Each is
// collective: each rank keeps its rows for a file all ranks write together, or rank 0
// receives the whole bar ordered by ids (arrange_rows).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "granwave/contact/pair_kernel.hpp"
#include "granwave/contact/registry.hpp"
#include "granwave/core/exact_sum.hpp"
#include "granwave/io/packing_groups.hpp"
#include "granwave/simulation/record_columns.hpp"
#include "granwave/simulation/run_output.hpp"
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

void Simulation::for_each_contact(const ContactVisit& visit) const {
  const ParticleStore& p = packing_.particles;
  const ContactList& contacts = integrator_.contacts();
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
            for (int d = 0; d < 3; ++d) in.d[d] = (p.r[d][i] - p.r[d][j]) + contacts.shift(k)[d];
            in.radius_self = p.radius[i];
            in.radius_other = p.radius[j];
            // Evaluate on a copy of the history: recording must not change the run.
            const double* h = contacts.history.data() + k * Law::history_size;
            std::copy(h, h + Law::history_size, history.begin());
            visit(p.id[i], p.id[j], in, evaluate_pair(law, in, history.data(), 0.0));
          }
      },
      integrator_.law());
}

void Simulation::fill_contact_array(std::string_view name, std::size_t rows,
                                    ContactNetworkRecord& out) const {
  const LawParameters& values = input_.contact.parameters;
  const double kt = tangential_law_for(values).tangent_stiffness(values);
  const auto fill = [&](std::vector<double>& column, int width, auto&& value) {
    column.reserve(width * rows);
    for_each_contact([&](GlobalId, GlobalId, const PairInput& in, const PairOutput& c) {
      value(column, in, c);
    });
  };
  if (name == "pairs") {
    out.pairs.reserve(2 * rows);
    for_each_contact([&](GlobalId i, GlobalId j, const PairInput&, const PairOutput&) {
      out.pairs.insert(out.pairs.end(), {i, j});
    });
  } else if (name == "normal") {
    fill(out.normal, 3, [](auto& v, const PairInput&, const PairOutput& c) {
      v.insert(v.end(), c.normal, c.normal + 3);
    });
  } else if (name == "branch") {
    fill(out.branch, 3, [](auto& v, const PairInput& in, const PairOutput&) {
      v.insert(v.end(), in.d, in.d + 3);
    });
  } else if (name == "overlap") {
    fill(out.overlap, 1,
         [](auto& v, const PairInput&, const PairOutput& c) { v.push_back(c.overlap); });
  } else if (name == "kn") {
    fill(out.kn, 1,
         [](auto& v, const PairInput&, const PairOutput& c) { v.push_back(c.stiffness); });
  } else if (name == "kt") {
    out.kt.assign(rows, kt);
  }
}

ContactNetworkRecord Simulation::contact_network(bool shared) {
  ContactNetworkRecord out;
  std::size_t rows = 0;
  for_each_contact([&](GlobalId, GlobalId, const PairInput&, const PairOutput&) { ++rows; });
  for (const char* name : {"pairs", "normal", "branch", "overlap", "kn", "kt"})
    fill_contact_array(name, rows, out);
  out.rows = arrange_rows(
      communicator_,
      {{{&out.pairs, 2}},
       {{&out.normal, 3}, {&out.branch, 3}, {&out.overlap, 1}, {&out.kn, 1}, {&out.kt, 1}}},
      shared);
  return out;
}

void Simulation::write_contact_network(RunOutput& output) {
  std::size_t rows = 0;
  std::int64_t first = 0, last = 0;
  for_each_contact([&](GlobalId i, GlobalId, const PairInput&, const PairOutput&) {
    if (rows++ == 0) first = i;
    last = i;
  });
  // The rows follow the list: by owner, then by partner id; in key order where the owners are.
  const ContactList& list = integrator_.contacts();
  const bool in_order = std::is_sorted(list.owner_id.begin(), list.owner_id.end());
  const std::optional<RowWindow> window =
      streaming_window(communicator_, output.shared(), rows, first, last, in_order);
  if (!window) {
    const ContactNetworkRecord network = contact_network(output.shared());
    output.write_together([&](std::int64_t file, std::int64_t transfer) {
      write_contacts_group(file, transfer, network);
    });
    return;
  }
  ContactNetworkRecord record;
  record.rows = *window;
  output.write_together([&](std::int64_t file, std::int64_t transfer) {
    write_contacts_group_arrays(
        file, transfer, record, rows,
        [&](std::string_view name, ContactNetworkRecord& r) { fill_contact_array(name, rows, r); });
  });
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
