#pragma once
// One wave run: build the packing, relax if asked, excite, integrate and record.
#include <functional>
#include <memory>
#include <string>

#include "granwave/config/input.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/integrator.hpp"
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
  Integrator& integrator() { return integrator_; }
  double time() const { return integrator_.steps() * integrator_.dt(); }

  // Relaxation with temporary damping (if enabled), then the source, the reference state
  // and the forces at t = 0.
  RelaxOutcome prepare();
  // Signals at the current time (after prepare() or a recording step).
  Sample sample();
  // Advances one step; `record` makes the step's force pass keep probe quantities.
  void step(bool record);

  // Full run with output. `progress` (may be empty) is called after every sample.
  using ProgressFn = std::function<void(long step, long steps, double wall_seconds)>;
  void run(const std::string& out_path, const ProgressFn& progress);

  double last_wall_seconds() const { return wall_seconds_; }

  PackingRecord packing_record() const;
  ContactNetworkRecord contact_network() const;
  SnapshotRecord snapshot() const;
  std::vector<double> measured_layer_z() const;

 private:
  void excite();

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
};

}  // namespace granwave
