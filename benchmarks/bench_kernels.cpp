// Kernel benchmarks on one core: what one time step of the shipped P-wave bars costs.
//
// Each case builds a Simulation from an input of inputs/ (with output.progress=false and
// the case's overrides) on a SerialCommunicator, calls prepare() (source, reference
// state, forces at t = 0) and then times, per iteration,
//   Step        sim.step(false)                   a step without recording
//   StepRecord  sim.step(true)                    a step whose force pass keeps the probe
//                                                  quantities (every 5th step of a run)
//   StepSample  sim.step(true) + sim.sample()     ... plus the per-layer reduction that the
//                                                  run file stores (no file writing)
//   RunMix      4 x step(false) + step(true) + sample()   one sample interval of the
//                                                  shipped inputs (interval = 5 steps)
// items_per_second is particle-steps per second (all particles, fixed ones included,
// as granwave's own "particle-steps per second"). NeighborBuild times one rebuild of
// the contact list of the prepared bar (NeighborList::build, keeping history).
// MonitorCheck times the self-monitor's state check of the prepared bar (non-finite
// values, one-step displacement, overlaps of every pair; no agreement on one rank),
// MonitorParticles the same without the overlaps (the check at most samples).
// AppendSample/L/F times RunFileWriter::append_sample of one sample of an L-layer bar (17
// layer fields, 5 globals) into a file under $TMPDIR (default /tmp) that is removed
// afterwards: what rank 0 adds per sample. F = 0: the run's default flush interval of 1 s
// (a short benchmark may see no flush at all: a lower bound); F = 1: a flush after every
// sample (an upper bound).
// ProbeSample/L times LayerProbe::sample for the 1600 particles of one rank's slab of
// 100 layers (a 4x4x100 FCC bar) in a bar of L layers, serially: the per-rank local part
// of a sample at P = L / 100 ranks (rows, sums, and the O(L) per-layer means that every
// rank computed for all L layers before the home-rank sums), without the communication.
// ProbeSampleHomeLayers/L: the same slab with the communicator's home layers being its own
// 100 (what an MpiCommunicator rank does now): independent of L.
//
// The simulation keeps running across iterations (the pulse travels and reflects); the
// contact set of these bars does not change, so the cost per step does not depend on
// how far the run got. Inputs are read from $GRANWAVE_INPUTS if set, else from the
// source tree's inputs/.
//
//   build/bin/bench_kernels --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "granwave/integrate/simd_target.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/neighbor/neighbor_list.hpp"
#include "granwave/packing/fcc_bar.hpp"
#include "granwave/probes/layer_probe.hpp"
#include "granwave/simulation/simulation.hpp"

#ifndef GRANWAVE_SOURCE_DIR
#define GRANWAVE_SOURCE_DIR "."
#endif

namespace {

using granwave::Input;
using granwave::SerialCommunicator;
using granwave::Simulation;

std::string input_path(const std::string& name) {
  const char* dir = std::getenv("GRANWAVE_INPUTS");
  return std::string(dir && *dir ? dir : GRANWAVE_SOURCE_DIR "/inputs") + "/" + name;
}

struct Case {
  const char* input;
  std::vector<std::string> overrides;
};

const Case kFrictionless200{"fcc_p_wave.toml", {}};
const Case kFrictional200{"fcc_p_wave_kt02.toml", {}};
const Case kFrictionless800{"fcc_p_wave.toml", {"packing.layers=800"}};

// A prepared simulation; the communicator outlives the Simulation that refers to it.
struct Prepared {
  explicit Prepared(const Case& c) {
    std::vector<std::string> overrides{"output.progress=false"};
    overrides.insert(overrides.end(), c.overrides.begin(), c.overrides.end());
    input = granwave::load_input(input_path(c.input), overrides);
    sim = std::make_unique<Simulation>(input, comm);
    sim->prepare();
    particles = static_cast<double>(sim->particles().n_local());
  }
  Input input;
  SerialCommunicator comm;
  std::unique_ptr<Simulation> sim;
  double particles = 0.0;
};

void set_counters(benchmark::State& state, const Prepared& p, int steps_per_iteration) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(p.particles) * steps_per_iteration);
  state.counters["particles"] = p.particles;
  state.counters["contacts_per_particle"] =
      static_cast<double>(p.sim->contacts().n_entries()) / p.particles;
}

void BM_Step(benchmark::State& state, const Case* c) {
  Prepared p(*c);
  for (auto _ : state) p.sim->step(false);
  set_counters(state, p, 1);
}

void BM_StepRecord(benchmark::State& state, const Case* c) {
  Prepared p(*c);
  for (auto _ : state) p.sim->step(true);
  set_counters(state, p, 1);
}

void BM_StepSample(benchmark::State& state, const Case* c) {
  Prepared p(*c);
  for (auto _ : state) {
    p.sim->step(true);
    const granwave::Sample& s = p.sim->sample();
    benchmark::DoNotOptimize(s.layers.data());
  }
  set_counters(state, p, 1);
}

void BM_RunMix(benchmark::State& state, const Case* c) {
  Prepared p(*c);
  for (auto _ : state) {
    for (int k = 0; k < 4; ++k) p.sim->step(false);
    p.sim->step(true);
    const granwave::Sample& s = p.sim->sample();
    benchmark::DoNotOptimize(s.layers.data());
  }
  set_counters(state, p, 5);
}

// The self-monitor's state check (simulation/run_monitor.hpp) of the prepared bar, on one
// rank without the agreement: with `pairs`, what advance() adds every
// RunMonitor::kCheckEvery steps, without, at every other sample (compare with Step).
void monitor_check(benchmark::State& state, const Case* c, bool pairs) {
  Prepared p(*c);
  p.sim->step(false);
  granwave::Integrator& integrator = p.sim->integrator();
  for (auto _ : state) {
    const granwave::MonitorBreach b =
        granwave::check_particles(p.sim->particles(), pairs ? &integrator.pair_plan() : nullptr,
                                  integrator.dt(), p.sim->monitor().limits());
    benchmark::DoNotOptimize(b);
  }
  set_counters(state, p, 1);
}
void BM_MonitorCheck(benchmark::State& state, const Case* c) { monitor_check(state, c, true); }
void BM_MonitorParticles(benchmark::State& state, const Case* c) { monitor_check(state, c, false); }

void BM_NeighborBuild(benchmark::State& state, const Case* c) {
  Prepared p(*c);
  const double skin = p.input.neighbor.skin.value_or(0.1 * p.input.packing.radius);
  granwave::NeighborList list(skin);
  granwave::ContactList contacts = p.sim->contacts();  // same pairs, same history size
  const granwave::ParticleStore& particles = p.sim->particles();
  for (auto _ : state) {
    list.build(particles, p.sim->packing().box, contacts);
    benchmark::DoNotOptimize(contacts.partner.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(p.particles));
  state.counters["particles"] = p.particles;
  state.counters["contacts_per_particle"] = static_cast<double>(contacts.n_entries()) / p.particles;
}

void BM_AppendSample(benchmark::State& state) {
  const int L = static_cast<int>(state.range(0));
  const bool flush_each = state.range(1) != 0;
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/bench_append_" +
                           std::to_string(getpid()) + "_" + std::to_string(L) + ".h5";
  std::vector<double> layer_z(L);
  for (int l = 0; l < L; ++l) layer_z[l] = 1.0e-3 * l;
  const auto& fields = granwave::layer_field_names();
  const auto& globals = granwave::global_field_names();
  std::vector<double> layers(fields.size() * L, 1.0), global(globals.size(), 1.0);
  {
    granwave::RunFileWriter writer(path, {"bench", "", 1},
                                   granwave::SignalLayout{fields, globals, layer_z});
    double t = 0.0;
    for (auto _ : state) {
      writer.append_sample(t, layers, global);
      if (flush_each) writer.flush();
      t += 1.0e-6;
    }
    writer.finish();
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(layers.size() * sizeof(double)));
  state.counters["layers"] = L;
}
BENCHMARK(BM_AppendSample)
    ->ArgsProduct({{200, 800}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.2);
// 2.7 MB a sample: a fixed count keeps the file at about 270 MB.
BENCHMARK(BM_AppendSample)
    ->ArgsProduct({{20000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(100);

// Times LayerProbe::sample of a 4x4x100 slab in an L-layer bar (L = the benchmark's
// argument), with `comm` deciding which layers this process sums.
void time_probe_sample(benchmark::State& state, granwave::Communicator& comm) {
  const int L = static_cast<int>(state.range(0));
  granwave::FccBarSpec spec;
  spec.layers = 100;
  granwave::Packing slab = granwave::build_fcc_bar(spec);
  granwave::ContactRecord record;
  record.resize(slab.particles.n_local());
  granwave::LayerProbe probe(L, slab.box.length(0) * slab.box.length(1) * slab.layer_spacing);
  for (auto _ : state) {
    const granwave::Sample& s = probe.sample(slab.particles, record, 0, comm);
    benchmark::DoNotOptimize(s.layers.data());
  }
  state.counters["layers"] = L;
  state.counters["particles"] = static_cast<double>(slab.particles.n_local());
}

void BM_ProbeSample(benchmark::State& state) {
  SerialCommunicator comm;
  time_probe_sample(state, comm);
}
BENCHMARK(BM_ProbeSample)
    ->Arg(100)
    ->Arg(200)
    ->Arg(20000)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.2);

// One rank's view of a bar of many layers: it owns (and sums) the first `slab` of them
// (slabs of `slab` layers each), with nothing to exchange, as an MpiCommunicator rank
// without strays.
class OneSlabCommunicator final : public granwave::Communicator {
 public:
  OneSlabCommunicator(int slab, int layers)
      : slabs_(std::vector<std::int64_t>(layers, 1), layer_heights(layers), 0.0, layers,
               layers / slab) {}
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void abort(int) override {}
  int count_failed_ranks(bool failed, double) override { return failed ? 1 : 0; }
  void distribute(granwave::ParticleStore&, granwave::ContactList*, const granwave::Box&,
                  const std::vector<double>&, const std::vector<std::int64_t>&, double) override {}
  const granwave::SlabDecomposition* decomposition() const override { return &slabs_; }
  void migrate_and_rebuild_halo(granwave::ParticleStore&, granwave::ContactList&) override {}
  void update_halo(granwave::ParticleStore&) override {}
  const granwave::HaloBinning& binning() const override { return binning_; }
  double max_all(double v) override { return v; }
  void sum_all(std::span<std::int64_t>) override {}
  std::vector<double> gather_to_root(std::span<const double> v) override {
    return {v.begin(), v.end()};
  }
  std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> v) override {
    return {v.begin(), v.end()};
  }
  void gather_to_root(std::span<const double> v, std::span<const int>,
                      std::vector<double>& all) override {
    all.assign(v.begin(), v.end());
  }
  void all_gather(std::span<const double> v, std::span<const int>,
                  std::vector<double>& all) override {
    all.assign(v.begin(), v.end());
  }
  std::vector<double> all_to_all(const std::vector<std::vector<double>>&) override { return {}; }
  void exchange_with_neighbours(std::span<const double>, std::span<const double>,
                                std::vector<double>& from_down,
                                std::vector<double>& from_up) override {
    from_down.clear();
    from_up.clear();
  }

 private:
  static std::vector<double> layer_heights(int layers) {
    std::vector<double> z(layers);
    for (int l = 0; l < layers; ++l) z[l] = l + 0.5;
    return z;
  }
  granwave::SlabDecomposition slabs_;
  granwave::HaloBinning binning_;
};

// ProbeSample's slab with home-rank layer sums: the local part of a sample for one rank of
// an L-layer bar now that each rank sums and averages only its own 100 layers.
void BM_ProbeSampleHomeLayers(benchmark::State& state) {
  OneSlabCommunicator comm(100, static_cast<int>(state.range(0)));  // the slab's own 100 layers
  time_probe_sample(state, comm);
}
BENCHMARK(BM_ProbeSampleHomeLayers)
    ->Arg(200)
    ->Arg(20000)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.2);

// Each case runs for about half a second per repetition (MinTime), well under 5 s.
#define GW_CASE(fn, label, c) \
  BENCHMARK_CAPTURE(fn, label, &c)->Unit(benchmark::kMicrosecond)->MinTime(0.5)

GW_CASE(BM_Step, frictionless_4x4x200, kFrictionless200);
GW_CASE(BM_StepRecord, frictionless_4x4x200, kFrictionless200);
GW_CASE(BM_StepSample, frictionless_4x4x200, kFrictionless200);
GW_CASE(BM_RunMix, frictionless_4x4x200, kFrictionless200);

GW_CASE(BM_Step, frictional_kt02_4x4x200, kFrictional200);
GW_CASE(BM_StepRecord, frictional_kt02_4x4x200, kFrictional200);
GW_CASE(BM_StepSample, frictional_kt02_4x4x200, kFrictional200);
GW_CASE(BM_RunMix, frictional_kt02_4x4x200, kFrictional200);

GW_CASE(BM_Step, frictionless_4x4x800, kFrictionless800);
GW_CASE(BM_StepRecord, frictionless_4x4x800, kFrictionless800);
GW_CASE(BM_StepSample, frictionless_4x4x800, kFrictionless800);
GW_CASE(BM_RunMix, frictionless_4x4x800, kFrictionless800);

GW_CASE(BM_MonitorCheck, frictionless_4x4x200, kFrictionless200);
GW_CASE(BM_MonitorCheck, frictional_kt02_4x4x200, kFrictional200);
GW_CASE(BM_MonitorCheck, frictionless_4x4x800, kFrictionless800);
GW_CASE(BM_MonitorParticles, frictionless_4x4x200, kFrictionless200);

GW_CASE(BM_NeighborBuild, frictionless_4x4x200, kFrictionless200);
GW_CASE(BM_NeighborBuild, frictional_kt02_4x4x200, kFrictional200);
GW_CASE(BM_NeighborBuild, frictionless_4x4x800, kFrictionless800);

}  // namespace

// GRANWAVE_SIMD=avx2 (etc.) measures a lower SIMD target, as in the granwave binary.
int main(int argc, char** argv) {
  granwave::limit_simd_target_from_environment();
  std::printf("force pass SIMD target: %s\n", granwave::active_simd_target().c_str());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
