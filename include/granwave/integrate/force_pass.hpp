#pragma once
// The force pass: contact forces and torques on every owned particle, summed over its
// partners in increasing global id (the fixed, decomposition-independent order), then
// background damping. One std::visit per pass selects the law's instantiation.
#include <array>
#include <cstdint>
#include <vector>

#include "granwave/contact/laws.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"

namespace granwave {

struct BackgroundDamping {
  double gamma_b = 0.0;   // F -= gamma_b v
  double gamma_br = 0.0;  // T -= gamma_br a^2 w
};

// Per-particle quantities that only probes need; filled on recording passes.
struct ContactRecord {
  std::vector<double> energy;                 // half of each contact's elastic energy
  std::array<std::vector<double>, 6> moment;  // sum_c (x_c - r_i)_a f_b: xx yy zz xz yz xy
  std::vector<std::int32_t> contacts;         // touching partners
  void resize(std::size_t n);
};

struct ForcePassStats {
  std::int64_t state_changes = 0;  // entries that opened or closed in this pass
};

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts,
                              ContactRecord* record = nullptr);

}  // namespace granwave
