#pragma once
// Per-layer and global signals (physics.md section 7), in the order of interfaces.md.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "granwave/core/particles.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/domain/layer_reducer.hpp"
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

// One sample. A rank holds the layers it sums (home_layers of layer_reducer.hpp) unless the
// sample was gathered (LayerProbe::gather_to_root); the global fields are everywhere.
struct Sample {
  int n_layers = 0;             // L, the layers of the bar
  LayerRange held;              // the layers whose values are in `layers`
  std::vector<double> layers;   // [fields * held.count()], field-major
  std::vector<double> globals;  // [global fields]
  double layer(int field, int l) const {
    return layers[static_cast<std::size_t>(field) * held.count() + (l - held.first)];
  }
  double global(int field) const { return globals[field]; }
};

enum LayerField : int { kUx = 0, kVx = 3, kWx = 6, kEkin = 9, kEpot = 10, kSigmaXX = 11 };
enum GlobalField : int { kGlobalEkin = 0, kGlobalEpot, kCoordination, kContacts, kClapping };

class LayerProbe {
 public:
  // layer_volume: box cross-section times layer spacing (V_l of physics.md 7).
  LayerProbe(int n_layers, double layer_volume) : n_layers_(n_layers), volume_(layer_volume) {}

  // Uses the per-particle quantities of the force pass that ended at this time.
  // entry_state_changes: the integrator's count (owned entries) since t = 0. Collective:
  // the layer values are this rank's home layers only, each the same bits on any number of
  // ranks; the global energies are exact sums over all particles, rounded once, so they
  // too are independent of the decomposition. `also_sum` (the caller's counters) is summed
  // over all ranks in place in the sample's one integer reduction. The result stays valid
  // until the next call; its buffers are reused, so sampling allocates nothing.
  const Sample& sample(const ParticleStore& particles, const ContactRecord& record,
                       std::int64_t entry_state_changes, Communicator& communicator,
                       std::span<std::int64_t> also_sum = {});
  // Appends values to the last sample's globals (quantities other objects measured at the
  // same time: the walls'); returns the sample.
  const Sample& add_globals(std::span<const double> values) {
    sample_.globals.insert(sample_.globals.end(), values.begin(), values.end());
    return sample_;
  }
  const Sample& last() const { return sample_; }
  // The last sample with every layer, on rank 0 (no layers elsewhere). Collective; only
  // drivers that keep whole signals in memory need it.
  const Sample& gather_to_root(Communicator& communicator);

 private:
  int n_layers_;
  double volume_;
  // Buffers of the last sample; every element is overwritten.
  std::vector<double> rows_;  // per particle
  std::vector<double> sums_;  // per home layer
  std::vector<std::int64_t> reduction_;
  LayerReducer reducer_;
  Sample sample_, gathered_;
};

}  // namespace granwave
