#pragma once
// One wave run: build the packing, relax if asked, excite, integrate and record.
#include <functional>
#include <memory>
#include <string>

#include "granwave/config/input.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/integrator.hpp"
#include "granwave/io/checkpoint.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/packing/fcc_bar.hpp"
#include "granwave/probes/layer_probe.hpp"
#include "granwave/run/setup.hpp"

namespace granwave {

struct RelaxOutcome {
  bool converged = true;
  double time = 0.0;
  double ratio = 0.0;  // E_kin / E_pot at the end
};

class Simulation {
 public:
  Simulation(const Input& input, Communicator& communicator);

  const Input& input() const { return input_; }
  const Packing& packing() const { return packing_; }
  ParticleStore& particles() { return packing_.particles; }
  const ContactList& contacts() const { return contacts_; }
  const TimeStepChoice& time_step() const { return time_step_; }
  // Owned particles over all ranks (collective).
  std::int64_t particle_count();
  // Interaction range 2 a_max + skin: the halo a slab needs from its neighbours.
  double halo_width() const { return halo_width_; }
  Integrator& integrator() { return integrator_; }
  double time() const { return integrator_.steps() * integrator_.dt(); }

  // Relaxation with temporary damping (if enabled), then the source, the reference state
  // and the forces at t = 0.
  RelaxOutcome prepare();
  // Signals at the current time (after prepare() or a recording step).
  Sample sample();
  // Advances one step; `record` makes the step's force pass keep probe quantities.
  void step(bool record);

  // Full run with output. `progress` (may be empty) is called after every sample. With
  // `resume`, continues the run file at out_path from its checkpoint instead (same
  // trajectory input required; run.duration may have grown) with bitwise the same
  // results as an uninterrupted run.
  using ProgressFn = std::function<void(long step, long steps, double wall_seconds)>;
  void run(const std::string& out_path, const ProgressFn& progress, bool resume = false);

  // The restart state after the current step, and its inverse.
  // Collective; complete on rank 0 only.
  CheckpointRecord checkpoint_record(std::int64_t samples_written, std::int64_t snapshots_written);
  void restore(const CheckpointRecord& record);

  double last_wall_seconds() const { return wall_seconds_; }
  // Particle-steps per second of the last run() (steps integrated there, all ranks).
  double last_speed() const { return speed_; }

  // Collective; complete on rank 0 only (ordered by ids), empty elsewhere.
  PackingRecord packing_record();
  ContactNetworkRecord contact_network();
  SnapshotRecord snapshot();
  std::vector<double> measured_layer_z() const;   // mean z of each layer now
  std::vector<double> reference_layer_z() const;  // ... in the reference state

 private:
  void excite();
  std::vector<double> layer_mean_z(const ParticleStore::Column& z) const;
  CheckpointRecord resume_checkpoint(const std::string& path) const;

  Input input_;
  Communicator& communicator_;
  Packing packing_;
  ContactList contacts_;
  ContactRecord record_;
  TimeStepChoice time_step_;
  Integrator integrator_;
  LayerProbe probe_;
  std::vector<double> layer_z_;
  double wall_seconds_ = 0.0;
  double speed_ = 0.0;
  double halo_width_ = 0.0;
};

}  // namespace granwave
