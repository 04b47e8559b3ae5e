#pragma once
// One wave run: build the packing, relax if asked, excite, integrate and record.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "granwave/config/input.hpp"
#include "granwave/contact/pair_kernel.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/integrator.hpp"
#include "granwave/io/checkpoint.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/packing/fcc_bar.hpp"
#include "granwave/probes/layer_probe.hpp"
#include "granwave/simulation/run_monitor.hpp"
#include "granwave/simulation/setup.hpp"
#include "granwave/simulation/slab_reading.hpp"

namespace granwave {

class RunOutput;

class Simulation {
 public:
  Simulation(const Input& input, Communicator& communicator);

  const Input& input() const { return input_; }
  const Packing& packing() const { return packing_; }
  ParticleStore& particles() { return packing_.particles; }
  const ContactList& contacts() const { return integrator_.contacts(); }
  const TimeStepChoice& time_step() const { return time_step_; }
  // Owned particles over all ranks (collective).
  std::int64_t particle_count();
  // Interaction range 2 a_max + skin: the halo a slab needs from its neighbours.
  double halo_width() const { return halo_width_; }
  Integrator& integrator() { return integrator_; }
  const WallSet& integrator_walls() const { return integrator_.walls(); }
  double time() const { return integrator_.steps() * integrator_.dt(); }

  // Relaxation (if [relax] is enabled), then the source from rest, the reference state and
  // the forces at t = 0. Returns how the packing came to rest (that of the packing file for
  // packing.type = "file" without a new relaxation).
  const RelaxRecord& prepare();
  // Only the relaxation of prepare(), for saving the relaxed state (packing_file_record)
  // before anything else happens; a no-op (method "none") unless [relax] is enabled.
  const RelaxRecord& relax();
  const RelaxRecord& relax_record() const { return relax_; }
  // What a relaxation says at each of its checks of E_kin/E_pot (every few dozen steps).
  struct RelaxProgress {
    long step = 0;
    double time = 0.0, max_time = 0.0;             // simulated, and relax.max_time [s]
    double ratio = 0.0, target = 0.0;              // E_kin/E_pot and relax.ekin_epot_ratio
    double wall_seconds = 0.0;                     // since the relaxation started, on this rank
    const RelaxRecord* outcome = nullptr;          // once more at the end, with the outcome
    double residual = 0.0, residual_target = 0.0;  // force residual; target 0: not a criterion
  };
  // Called on every rank at every check (after the check's collectives) and at the end;
  // it must not start collectives of its own, as it may print on rank 0 only.
  using RelaxProgressFn = std::function<void(const RelaxProgress&)>;
  void set_relax_progress(RelaxProgressFn report) { relax_progress_ = std::move(report); }
  // The current state as a packing file (collective; complete on rank 0 only).
  PackingFileRecord packing_file_record();
  // Signals at the current time (after prepare() or a recording step): this rank's home
  // layers and the global fields (collective; valid until the next sample). `also_sum` is
  // summed over ranks in the sample's reduction (LayerProbe::sample).
  const Sample& sample(std::span<std::int64_t> also_sum = {});
  // The last sample() (no collective): its globals are valid on every rank.
  const Sample& last_sample() const { return probe_.last(); }
  // The names of the samples' global values: global_field_names() and the walls' signals.
  std::vector<std::string> global_fields() const;
  // The same with every layer on rank 0 (none elsewhere), for drivers that keep whole
  // signals in memory; the gather costs what the bar's size costs, so run() does not use it.
  const Sample& sample_on_root();
  // Advances one step; `record` makes the step's force pass keep probe quantities.
  void step(bool record);
  // The self-monitor: sample() checks the energy, advance() the particles and overlaps
  // every RunMonitor::kCheckEvery steps and after a step that moved a particle far; a
  // breach throws RunStopped on every rank alike.
  const RunMonitor& monitor() const { return monitor_; }
  // The step loop of run, relax, ensemble and modes (src/simulation/step_loop.cpp).
  struct StepHooks {
    // Before step s: whether its force pass keeps the probe quantities (a sample follows).
    std::function<bool(long s)> records;
    // After step s: false ends the loop. May be empty.
    std::function<bool(long s, bool recorded)> after;
  };
  // Steps first, first + 1, ... up to `last` (no limit if last < 0: then `after` ends the
  // loop). Returns the last step taken (first - 1 if none).
  long advance(long first, long last, const StepHooks& hooks);
  // advance() over the whole run (steps 1 .. run.duration / dt), recording every
  // output.interval and calling `on_sample` after each recording step.
  void advance_sampled(const std::function<void()>& on_sample);

  // Full run with output. `progress` (may be empty) is called after every sample. With
  // `resume`, continues the run file at out_path from its checkpoint instead (same
  // trajectory input required; run.duration may have grown) with bitwise the same
  // results as an uninterrupted run.
  using ProgressFn = std::function<void(long step, long steps, double wall_seconds)>;
  void run(const std::string& out_path, const ProgressFn& progress, bool resume = false);

  // The restart state after the current step, and its inverse. Collective; complete on
  // rank 0 only, or with `shared` each rank's rows for a file all ranks write together
  // (arrange_rows; the scalars are the whole state's on every rank).
  CheckpointRecord checkpoint_record(std::int64_t samples_written, std::int64_t snapshots_written,
                                     bool shared = false);
  // `record` whole on every rank (each keeps its slab), or with the whole state's particles
  // per layer each rank's share of it as read_slab reads it.
  // The record is taken over: its arrays are freed once the store and list hold them.
  void restore(CheckpointRecord share, const std::vector<std::int64_t>& particles_per_layer);
  // Collective: the restart state after the current step into the run file's /checkpoint,
  // one array at a time where each rank's rows can go to the file as they are.
  void write_checkpoint(RunOutput& output, std::int64_t samples_written,
                        std::int64_t snapshots_written);

  double last_wall_seconds() const { return wall_seconds_; }
  // Particle-steps per second of the last run() (steps integrated there, all ranks).
  double last_speed() const { return speed_; }
  // The timing breakdown of the last run() over the ranks (/perf/timing), on rank 0.
  const std::vector<PhaseTiming>& last_timing() const { return timing_; }

  // Collective; complete on rank 0 only (ordered by ids), empty elsewhere; with `shared`
  // each rank's rows as checkpoint_record's.
  PackingRecord packing_record(bool shared = false);
  ContactNetworkRecord contact_network(bool shared = false);
  SnapshotRecord snapshot(bool shared = false);
  std::vector<double> measured_layer_z() const;   // mean z of each layer now
  std::vector<double> reference_layer_z() const;  // ... in the reference state

 private:
  void excite();
  // Collective: the monitor's state checks, RunStopped on a breach.
  void check_state(long step);
  void adopt_packing_file();
  void relax_damped(RelaxRecord& outcome);
  void relax_fire(RelaxRecord& outcome);
  // Takes a relaxation check sample into `outcome`; true once E_kin/E_pot is below the
  // threshold.
  bool check_relaxed(RelaxRecord& outcome, long step, double time);
  std::vector<double> layer_mean_z(const ParticleStore::Column& z) const;
  // This rank's share of the checkpoint to resume from, its scalars filled (collective).
  StateShare resume_checkpoint(const std::string& path) const;
  // run()'s file: created after prepare(), and marked complete with /perf at the end.
  // Every touching contact once, from its lower-id side, in list order: the two ids, the
  // pair as the law sees it, and its evaluation (on a copy of the history).
  using ContactVisit = std::function<void(GlobalId lower, GlobalId upper, const PairInput& pair,
                                          const PairOutput& evaluated)>;
  void for_each_contact(const ContactVisit& visit) const;
  // One array of /packing/contacts by dataset name, this rank's `rows` rows.
  void fill_contact_array(std::string_view name, std::size_t rows,
                          ContactNetworkRecord& record) const;
  // Collective: /packing/contacts into the run file, one array at a time where each rank's
  // rows can go to the file as they are.
  void write_contact_network(RunOutput& output);
  // The checkpoint's scalars (collective: the state changes summed), and one of its arrays
  // by dataset name: rows [first_row, first_row + rows) of this rank's (particles or entries).
  CheckpointRecord checkpoint_scalars(std::int64_t samples_written, std::int64_t snapshots_written);
  void fill_checkpoint_array(std::string_view name, CheckpointRecord& record, std::size_t first_row,
                             std::size_t rows) const;
  void create_run_file(RunOutput& output, const std::string& out_path, const RunFileHeader& header);
  void finish_run_file(RunOutput& output, long steps_run, std::int64_t samples,
                       std::int64_t snapshots);

  Input input_;
  Communicator& communicator_;
  // This rank's share of a packing file, until the constructor has adopted it.
  std::optional<PackingFileShare> loaded_;
  Packing packing_;  // this rank's share
  // Of the whole packing, the same on every rank.
  struct Extremes {
    double smallest_mass = 1.0, smallest_radius = 0.0, largest_radius = 0.0;
  };
  static Extremes extremes_of(const ParticleStore& particles, Communicator& communicator);
  Extremes extremes_;
  ContactRecord record_;
  TimeStepChoice time_step_;
  Integrator integrator_;
  LayerProbe probe_;
  RunMonitor monitor_;
  std::vector<double> layer_z_;
  double wall_seconds_ = 0.0;
  double speed_ = 0.0;
  std::vector<PhaseTiming> timing_;
  ExchangeCounts loop_start_exchanges_;  // the communicator's counts when run()'s loop began
  double halo_width_ = 0.0;
  RelaxRecord relax_;
  RelaxProgressFn relax_progress_;
  std::chrono::steady_clock::time_point relax_start_;
  bool relaxed_ = false;    // relax() ran (it runs once)
  bool from_rest_ = false;  // drop residual velocities before the source
};

}  // namespace granwave
