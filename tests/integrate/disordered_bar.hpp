#pragma once
// Da = 2 delta without relaxation: overlaps spread, some pairs open, and the number of
// pairs with a higher-id partner varies from particle to particle. Random velocities and
// spins make every part of a law (dashpots, springs, sliding) do something.
#include <random>

#include "granwave/contact/laws.hpp"
#include "granwave/neighbor/neighbor_list.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

struct DisorderedBar {
  static constexpr double kSkin = 2e-5;
  Packing bar;
  ContactList contacts{LinearFrictional::history_size};
  explicit DisorderedBar(std::uint64_t seed, int history_size = LinearFrictional::history_size)
      : contacts(history_size) {
    FccBarSpec spec;
    spec.layers = 12;
    spec.periodic = {true, true, true};
    spec.fixed_layers = {};
    spec.radius_half_width = 2.0e-6;
    spec.seed = seed;
    bar = build_fcc_bar(spec);
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleStore& p = bar.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int d = 0; d < 3; ++d) p.v[d][i] = 0.01 * u(random), p.w[d][i] = 20.0 * u(random);
    NeighborList(kSkin).build(p, bar.box, contacts);
  }
};

}  // namespace granwave
