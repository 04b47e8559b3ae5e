// Simulation::run: a whole wave run with its run file, from the first sample (or the
// checkpoint of a resumed run) to the file marked complete.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <utility>

#include "granwave/build_info.hpp"
#include "granwave/integrate/simd_target.hpp"
#include "granwave/io/packing_groups.hpp"
#include "granwave/io/stop_record.hpp"
#include "granwave/simulation/communication_record.hpp"
#include "granwave/simulation/debug_failure.hpp"
#include "granwave/simulation/run_output.hpp"
#include "granwave/simulation/sample_buffer.hpp"
#include "granwave/simulation/simulation.hpp"
#include "granwave/simulation/timing_breakdown.hpp"

namespace granwave {
namespace {

// Samples on their way to the run file, with the snapshots and checkpoints due at them.
// Samples reach the file in batches, written collectively, so every rank must write at
// the same sample: the buffer holds the same number of samples on every rank, and rank
// 0's clock says when a batch is due earlier (at least once a second, so that a crash
// loses little) through the sample's reduction.
class SampleRecorder {
 public:
  SampleRecorder(Simulation& sim, RunOutput& output, Communicator& comm, int n_layers,
                 std::int64_t samples, std::int64_t snapshots)
      : sim_(sim),
        output_(output),
        writes_(comm.rank() == 0),
        buffer_(SampleBuffer::shared_capacity(comm, n_layers, int(layer_field_names().size())),
                int(layer_field_names().size()), int(sim.global_fields().size())),
        samples_(samples),
        snapshots_(snapshots) {}

  void record(long sample_index) {
    const Input& input = sim_.input();
    std::int64_t due = writes_ && std::chrono::steady_clock::now() - last_flush_ >= kFlushEvery;
    const Sample& s = sim_.sample(std::span<std::int64_t>(&due, 1));
    buffer_.add(sim_.time(), s);
    ++samples_;
    const int checkpoint_every = input.output.checkpoint_every;
    const int snapshot_every = input.output.snapshot_every;
    const bool checkpoint = checkpoint_every > 0 && sample_index % checkpoint_every == 0;
    if (due > 0 || buffer_.full() || checkpoint) write(due > 0 || checkpoint);
    if (snapshot_every > 0 && sample_index % snapshot_every == 0) {
      const SnapshotRecord snap = sim_.snapshot(output_.shared());
      output_.write_snapshot(snap);
      ++snapshots_;
    }
    if (checkpoint) {
      sim_.write_checkpoint(output_, samples_, snapshots_);
    }
  }

  void write(bool to_disk) {
    output_.write_samples(buffer_, to_disk);
    if (to_disk) last_flush_ = std::chrono::steady_clock::now();
  }

  std::int64_t samples() const { return samples_; }
  std::int64_t snapshots() const { return snapshots_; }

 private:
  static constexpr std::chrono::seconds kFlushEvery{1};
  Simulation& sim_;
  RunOutput& output_;
  bool writes_;
  SampleBuffer buffer_;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
  std::int64_t samples_, snapshots_;
};

// The force pass's SIMD target of the rank with the lowest one (a job may span nodes of
// different CPUs; every target gives the same bits, so only the speed differs).
std::string agreed_simd_target(Communicator& communicator) {
  const std::vector<std::string> compiled = compiled_simd_targets();  // best first
  const auto own = std::find(compiled.begin(), compiled.end(), active_simd_target());
  const double worst = communicator.max_all(double(own - compiled.begin()));
  return compiled.at(static_cast<std::size_t>(worst));
}

}  // namespace

void Simulation::create_run_file(RunOutput& output, const std::string& out_path,
                                 const RunFileHeader& header) {
  prepare();
  if (communicator_.rank() == 0) {
    const auto parent = std::filesystem::path(out_path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
  }
  output.create(header, SignalLayout{layer_field_names(), global_fields(), layer_z_},
                [&](RunFileWriter& writer) { write_relax_record(writer, relax_); });
  // One record at a time, so that a write holds one copy of one kind of row.
  {
    const PackingRecord packing = packing_record(output.shared());
    output.write_together([&](std::int64_t file, std::int64_t transfer) {
      write_packing_group(file, transfer, packing);
    });
  }
  write_contact_network(output);
}

void Simulation::run(const std::string& out_path, const ProgressFn& progress, bool resume) {
  RunOutput output(out_path, communicator_, packing_.n_layers);
  long first_step = 1;
  std::int64_t samples = 0, snapshots = 0;
  const RunFileHeader header{GRANWAVE_VERSION, input_.toml_text, communicator_.size()};
  std::optional<double> energy_reference;  // of the run being resumed
  if (resume) {
    StateShare share = resume_checkpoint(out_path);
    energy_reference = share.state.energy_reference;
    first_step = static_cast<long>(share.state.step) + 1;
    samples = share.state.samples_written;
    snapshots = share.state.snapshots_written;
    restore(std::move(share.state), share.particles_per_layer);
    output.reopen(samples, snapshots, header);
  } else {
    create_run_file(output, out_path, header);
  }
  SampleRecorder recorder(*this, output, communicator_, packing_.n_layers, samples, snapshots);
  const long steps = time_step_.steps, per_sample = time_step_.steps_per_sample;
  PhaseTimer& timer = integrator_.timer();
  timer.reset();
  loop_start_exchanges_ = communicator_.exchange_counts();
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const DebugFailure injected(communicator_.rank());
  try {
    if (resume) {
      // The bound of the first run; a checkpoint of an older version has none, and then
      // the first sample after the resume becomes the reference.
      monitor_.resume("run", energy_reference);
    } else {
      check_state(0);  // a source that breaks the bar (a layer shift into its neighbours)
      recorder.record(0);
    }
    advance(first_step, steps,
            {[&](long s) {
               injected.at_step(s, input_);
               return s % per_sample == 0;
             },
             [&](long s, bool recorded) {
               if (!recorded) return true;
               const auto t = PhaseTimer::now();
               recorder.record(s / per_sample);
               // Counted from the start of this segment, so that rate and ETA hold after a
               // resume.
               if (progress) progress(s - first_step + 1, steps - first_step + 1, elapsed());
               timer.charge(LoopPhase::output, t);
               return true;
             }});
  } catch (const RunStopped& stopped) {
    // Every rank stops here alike: the samples so far reach the file, which says why it
    // stopped and stays complete = 0.
    recorder.write(true);
    output.abandon([&](RunFileWriter& writer) { write_stop_reason(writer, stopped.what()); });
    throw;
  }
  const auto last_write = PhaseTimer::now();
  recorder.write(true);
  timer.charge(LoopPhase::output, last_write);
  wall_seconds_ = elapsed();
  finish_run_file(output, std::max(0L, steps - first_step + 1), recorder.samples(),
                  recorder.snapshots());
}

void Simulation::finish_run_file(RunOutput& output, long steps_run, std::int64_t samples,
                                 std::int64_t snapshots) {
  const std::int64_t particles = particle_count();
  speed_ = wall_seconds_ > 0.0 ? double(particles) * double(steps_run) / wall_seconds_ : 0.0;
  if (input_.output.checkpoint_every > 0) {
    write_checkpoint(output, samples, snapshots);
  }
  PerfRecord perf;
  perf.steps = steps_run;
  perf.particles = particles;
  perf.wall_seconds = wall_seconds_;
  perf.particle_steps_per_second = speed_;
  perf.simd_target = agreed_simd_target(communicator_);
  // Every rank relaxed here or none did (relaxed_ follows the input alike everywhere).
  perf.timing = timing_breakdown(communicator_, integrator_.timer().seconds(), wall_seconds_,
                                 relaxed_ ? std::optional(relax_.wall_seconds) : std::nullopt);
  timing_ = perf.timing;
  perf.communication = communication_record(communicator_, loop_start_exchanges_);
  output.finish([&](RunFileWriter& writer) { writer.write_perf(perf); });
}

}  // namespace granwave
