#pragma once
// Per-layer and global signals (physics.md section 7), in the order of interfaces.md.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "granwave/core/particles.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/force_pass.hpp"

namespace granwave {

inline const std::vector<std::string>& layer_field_names() {
  static const std::vector<std::string> names{
      "u_x",  "u_y",  "u_z",      "v_x",      "v_y",      "v_z",      "w_x",      "w_y",     "w_z",
      "ekin", "epot", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xz", "sigma_yz", "sigma_xy"};
  return names;
}

inline const std::vector<std::string>& global_field_names() {
  static const std::vector<std::string> names{"ekin", "epot", "coordination_number", "n_contacts",
                                              "clapping"};
  return names;
}

struct Sample {
  std::vector<double> layers;   // [fields * L], field-major
  std::vector<double> globals;  // [global fields]
  double layer(int field, int l) const { return layers[field * n_layers + l]; }
  double global(int field) const { return globals[field]; }
  int n_layers = 0;
};

enum LayerField : int { kUx = 0, kVx = 3, kWx = 6, kEkin = 9, kEpot = 10, kSigmaXX = 11 };
enum GlobalField : int { kGlobalEkin = 0, kGlobalEpot, kCoordination, kContacts, kClapping };

class LayerProbe {
 public:
  // layer_volume: box cross-section times layer spacing (V_l of physics.md 7).
  LayerProbe(int n_layers, double layer_volume) : n_layers_(n_layers), volume_(layer_volume) {}

  // Uses the per-particle quantities of the force pass that ended at this time.
  // entry_state_changes: the integrator's count (owned entries) since t = 0.
  Sample sample(const ParticleStore& particles, const ContactRecord& record,
                std::int64_t entry_state_changes, Communicator& communicator) const;

 private:
  int n_layers_;
  double volume_;
  // Per-particle rows of the last sample, kept so that sampling allocates (and faults in)
  // nothing; every element is overwritten.
  mutable std::vector<double> rows_;
};

}  // namespace granwave
