// What a Simulation hands to the run file: packing, contact network, snapshots.
#include <cmath>
#include <numbers>

#include "granwave/contact/pair_kernel.hpp"
#include "granwave/run/simulation.hpp"

namespace granwave {

PackingRecord Simulation::packing_record() const {
  const ParticleStore& p = packing_.particles;
  PackingRecord out;
  const std::size_t n = p.n_local();
  out.id.assign(p.id.begin(), p.id.begin() + n);
  out.radius.assign(p.radius.begin(), p.radius.begin() + n);
  out.layer.assign(p.layer.begin(), p.layer.begin() + n);
  out.fixed.assign(p.fixed.begin(), p.fixed.begin() + n);
  out.position0.resize(3 * n);
  double solid = 0.0;
  std::size_t mobile = 0, mobile_contacts = 0, touching = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) out.position0[3 * i + d] = p.r0[d][i];
    solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    std::size_t c = 0;
    for (std::size_t k = contacts_.begin(i); k < contacts_.end(i); ++k) c += contacts_.touching[k];
    touching += c;
    if (!p.fixed[i]) {
      ++mobile;
      mobile_contacts += c;
    }
  }
  const Box& box = packing_.box;
  const double volume = box.length(0) * box.length(1) * box.length(2);
  out.coordination_number = mobile ? double(mobile_contacts) / double(mobile) : 0.0;
  out.n_contacts = static_cast<std::int64_t>(touching / 2);
  out.volume_fraction = solid / volume;
  for (int d = 0; d < 3; ++d) {
    out.box_lo[d] = box.lo[d];
    out.box_hi[d] = box.hi[d];
  }
  out.layer_spacing = packing_.layer_spacing;
  return out;
}

ContactNetworkRecord Simulation::contact_network() const {
  const ParticleStore& p = packing_.particles;
  ContactNetworkRecord out;
  const AnyContactLaw& law = integrator_.law();
  const double kt = input_.contact.kt;
  std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        std::vector<double> history(Law::history_size);
        for (std::size_t i = 0; i < p.n_local(); ++i)
          for (std::size_t k = contacts_.begin(i); k < contacts_.end(i); ++k) {
            // Once per contact: from its lower-id side, which is then the canonical "lo".
            if (!contacts_.touching[k] || contacts_.partner_id[k] < p.id[i]) continue;
            const std::size_t j = contacts_.partner[k];
            PairInput in{};
            for (int d = 0; d < 3; ++d) in.d[d] = (p.r[d][i] - p.r[d][j]) + contacts_.shift[d][k];
            in.radius_lo = p.radius[i];
            in.radius_hi = p.radius[j];
            // Evaluate on a copy of the history: recording must not change the run.
            const double* h = contacts_.history.data() + k * Law::history_size;
            std::copy(h, h + Law::history_size, history.begin());
            const PairOutput c = evaluate_pair(l, in, history.data(), 0.0);
            out.pairs.insert(out.pairs.end(), {p.id[i], p.id[j]});
            out.normal.insert(out.normal.end(), c.normal, c.normal + 3);
            out.branch.insert(out.branch.end(), in.d, in.d + 3);
            out.overlap.push_back(c.overlap);
            out.kn.push_back(c.stiffness);
            out.kt.push_back(kt);
          }
      },
      law);
  return out;
}

SnapshotRecord Simulation::snapshot() const {
  const ParticleStore& p = packing_.particles;
  SnapshotRecord out;
  out.time = time();
  const std::size_t n = p.n_local();
  out.id.assign(p.id.begin(), p.id.begin() + n);
  out.radius.assign(p.radius.begin(), p.radius.begin() + n);
  for (auto* v : {&out.position, &out.velocity, &out.angular_velocity, &out.force})
    v->resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      out.position[3 * i + d] = p.r[d][i];
      out.velocity[3 * i + d] = p.v[d][i];
      out.angular_velocity[3 * i + d] = p.w[d][i];
      out.force[3 * i + d] = p.f[d][i];
    }
  return out;
}

}  // namespace granwave
