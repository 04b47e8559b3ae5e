// Where the time of a step goes under MPI: compute, halo update, reductions, per-sample
// layer sums, migration. Runs Simulation::step() exactly as Simulation::run() does
// (recording every output interval, sample() after each recording step) but without a
// run file, on a communicator wrapped in a timing decorator, so nothing in src/ changes.
//
//   mpirun -n 2 build/bin/bench_mpi_phases inputs/fcc_p_wave.toml [--set key=value]...
//       [--steps N] [--warmup N] [--loops K] [--repeat R] [--sync] [--force-mpi] [--out FILE]
//
// Part 1 (the step loop): wall time of N steps and, per rank, the seconds spent inside
// each Communicator call; compute = wall - communicator time. With --sync every timed
// call is preceded by a timed MPI_Barrier, which separates load-imbalance waiting
// ("wait") from the call itself (the barriers add their own cost to the wall time).
// Part 2 (isolated loops, ranks in lock-step after a barrier): K calls of update_halo,
// max_all, sample() (the layer reducer's exchanges with the sample's one reduction), sample()
// with the SampleBuffer and its Gatherv to rank 0 (run()'s per-sample path without the
// file, per sample), with --out FILE the same written to a run file as run() does
// (RunOutput: parallel HDF5 on several ranks), migrate_and_rebuild_halo on a copy
// of the store (nothing actually moves) and NeighborList::build on the slab; R loops, the
// median of the per-call time, each loop's time the maximum over ranks.
// Rank 0 prints one JSON object. One rank uses SerialCommunicator like the granwave
// driver, unless --force-mpi.
//
//   mpirun -n 2 build/bin/bench_mpi_phases --collectives 200,800,20000 [--loops K] [--repeat R]
//
// instead times the raw MPI operations the communicator is made of, for the cost model of
// docs/performance.md: MPI_Allreduce of one double (max_all), a halo-sized exchange with
// the neighbouring ranks (Isend/Irecv of 16 particles x 9 doubles each way, as
// update_halo), MPI_Alltoall of one int (the counts of every all_to_all), MPI_Allreduce
// of 148 int64 (the sample's one reduction in home_layer_sums), and
// MPI_Allgatherv of L x 18 doubles split evenly over the ranks (the per-sample layer sums
// of an L-layer bar), for each L given.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/neighbor/neighbor_list.hpp"
#include "granwave/parallel/message_tags.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/simulation/run_output.hpp"
#include "granwave/simulation/sample_buffer.hpp"
#include "granwave/simulation/simulation.hpp"

namespace {

using namespace granwave;

enum Phase : int { kHalo, kMaxAll, kMigrate, kLayerSums, kSumAll, kGather, kWait, kPhases };
const char* const kPhaseNames[kPhases] = {"update_halo", "max_all", "migrate_rebuild",
                                          "layer_sums",  "sum_all", "gather_to_root",
                                          "barrier_wait"};

// Forwards every call to `inner` and adds its wall time to seconds[phase].
class TimingCommunicator final : public Communicator {
 public:
  TimingCommunicator(Communicator& inner, bool sync) : inner_(inner), sync_(sync) {}

  std::array<double, kPhases> seconds{};
  std::array<long, kPhases> calls{};
  bool enabled = false;

  int rank() const override { return inner_.rank(); }
  int size() const override { return inner_.size(); }
  void abort(int s) override { inner_.abort(s); }
  int count_failed_ranks(bool f, double w) override { return inner_.count_failed_ranks(f, w); }
  void distribute(ParticleStore& p, ContactList* c, const Box& b, const std::vector<double>& z,
                  const std::vector<std::int64_t>& per_layer, double h) override {
    inner_.distribute(p, c, b, z, per_layer, h);
  }
  void migrate_and_rebuild_halo(ParticleStore& p, ContactList& c) override {
    timed(kMigrate, [&] { inner_.migrate_and_rebuild_halo(p, c); });
  }
  void update_halo(ParticleStore& p) override {
    timed(kHalo, [&] { inner_.update_halo(p); });
  }
  const HaloBinning& binning() const override { return inner_.binning(); }
  double max_all(double v) override {
    double out = 0.0;
    timed(kMaxAll, [&] { out = inner_.max_all(v); });
    return out;
  }
  void sum_all(std::span<std::int64_t> v) override {
    timed(kSumAll, [&] { inner_.sum_all(v); });
  }
  const SlabDecomposition* decomposition() const override { return inner_.decomposition(); }
  const ExchangeCounts& exchange_counts() const override { return inner_.exchange_counts(); }
  void count_layer_reduction(bool general) override { inner_.count_layer_reduction(general); }
  // The layer reducer's exchanges (its sorting and summing is compute).
  void exchange_with_neighbours(std::span<const double> to_up, std::span<const double> to_down,
                                std::vector<double>& from_down,
                                std::vector<double>& from_up) override {
    timed(kLayerSums, [&] { inner_.exchange_with_neighbours(to_up, to_down, from_down, from_up); });
  }
  std::vector<double> all_to_all(const std::vector<std::vector<double>>& blocks) override {
    std::vector<double> out;
    timed(kLayerSums, [&] { out = inner_.all_to_all(blocks); });
    return out;
  }
  void all_gather(std::span<const double> v, std::span<const int> counts,
                  std::vector<double>& all) override {
    timed(kLayerSums, [&] { inner_.all_gather(v, counts, all); });
  }
  void gather_to_root(std::span<const double> v, std::span<const int> counts,
                      std::vector<double>& all) override {
    timed(kGather, [&] { inner_.gather_to_root(v, counts, all); });
  }
  std::vector<double> gather_to_root(std::span<const double> v) override {
    std::vector<double> out;
    timed(kGather, [&] { out = inner_.gather_to_root(v); });
    return out;
  }
  std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> v) override {
    std::vector<std::int64_t> out;
    timed(kGather, [&] { out = inner_.gather_to_root(v); });
    return out;
  }
  void reset() {
    seconds.fill(0.0);
    calls.fill(0);
  }

 private:
  template <class F>
  void timed(Phase phase, F&& f) {
    if (!enabled) {
      f();
      return;
    }
    if (sync_ && inner_.size() > 1) {
      const double t0 = MPI_Wtime();
      MPI_Barrier(MPI_COMM_WORLD);
      seconds[kWait] += MPI_Wtime() - t0;
      ++calls[kWait];
    }
    const double t0 = MPI_Wtime();
    f();
    seconds[phase] += MPI_Wtime() - t0;
    ++calls[phase];
  }

  Communicator& inner_;
  bool sync_;
};

struct Args {
  std::string input;
  std::vector<std::string> overrides{"output.progress=false"};
  long steps = 2000, warmup = 200;
  int loops = 1000, repeat = 5;
  bool sync = false, force_mpi = false;
  std::string out;                // --out: also time run()'s per-sample path with its run file
  std::vector<long> collectives;  // layer counts for --collectives
};

[[noreturn]] void usage(int rank) {
  if (rank == 0)
    std::fprintf(stderr,
                 "usage: bench_mpi_phases INPUT [--set key=value]... [--steps N] [--warmup N] "
                 "[--loops K] [--repeat R] [--sync] [--force-mpi] [--out FILE]\n"
                 "       bench_mpi_phases --collectives L1,L2,... [--loops K] [--repeat R]\n");
  MPI_Finalize();
  std::exit(2);
}

Args parse(int argc, char** argv, int rank) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(rank);
      return argv[++i];
    };
    if (s == "--set")
      a.overrides.push_back(next());
    else if (s == "--steps")
      a.steps = std::atol(next().c_str());
    else if (s == "--warmup")
      a.warmup = std::atol(next().c_str());
    else if (s == "--loops")
      a.loops = std::atoi(next().c_str());
    else if (s == "--repeat")
      a.repeat = std::atoi(next().c_str());
    else if (s == "--sync")
      a.sync = true;
    else if (s == "--force-mpi")
      a.force_mpi = true;
    else if (s == "--out")
      a.out = next();
    else if (s == "--collectives") {
      const std::string list = next();
      std::size_t pos = 0;
      while (pos < list.size()) {
        const std::size_t comma = list.find(',', pos);
        const std::string item = list.substr(pos, comma == std::string::npos ? comma : comma - pos);
        if (!item.empty()) a.collectives.push_back(std::atol(item.c_str()));
        if (comma == std::string::npos) break;
        pos = comma + 1;
      }
      if (a.collectives.empty()) usage(rank);
    } else if (!s.empty() && s[0] == '-')
      usage(rank);
    else if (a.input.empty())
      a.input = s;
    else
      usage(rank);
  }
  if ((a.input.empty() && a.collectives.empty()) || a.steps < 1 || a.loops < 1 || a.repeat < 1)
    usage(rank);
  return a;
}

double max_over_ranks(double v) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}
double min_over_ranks(double v) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return out;
}
double sum_over_ranks(double v) {
  double out = v;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median over `repeat` loops of (max over ranks of the per-call seconds of `loops` calls).
template <class F>
double per_call(const Args& a, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < a.repeat; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    for (int k = 0; k < a.loops; ++k) f();
    t.push_back(max_over_ranks((MPI_Wtime() - t0) / a.loops));
  }
  return median(t);
}

// --collectives: the raw MPI operations behind the communicator, per call.
void collectives(const Args& a, int rank, int ranks) {
  double one = 1.0, out = 0.0;
  const double t_allreduce =
      per_call(a, [&] { MPI_Allreduce(&one, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD); });
  // Halo-sized exchange with both z neighbours (non-periodic chain of ranks).
  constexpr int kHaloDoubles = 16 * 9;
  std::vector<double> send(2 * kHaloDoubles, 1.0), recv(2 * kHaloDoubles, 0.0);
  const double t_halo = per_call(a, [&] {
    MPI_Request req[4];
    int n = 0;
    for (int side = 0; side < 2; ++side) {
      const int q = rank + (side ? 1 : -1);
      if (q < 0 || q >= ranks) continue;
      MPI_Irecv(recv.data() + side * kHaloDoubles, kHaloDoubles, MPI_DOUBLE, q,
                tag(MessageTag::halo_update), MPI_COMM_WORLD, &req[n++]);
      MPI_Isend(send.data() + side * kHaloDoubles, kHaloDoubles, MPI_DOUBLE, q,
                tag(MessageTag::halo_update), MPI_COMM_WORLD, &req[n++]);
    }
    MPI_Waitall(n, req, MPI_STATUSES_IGNORE);
  });
  // The sample's one integer reduction (home_layer_sums): 4 counters, 2 ExactSum
  // accumulators of 71 words, the far-stray count and rank 0's flush flag.
  constexpr int kSampleReduction = 148;
  std::vector<std::int64_t> words(kSampleReduction, 1), summed(kSampleReduction, 0);
  const double t_sample_reduction = per_call(a, [&] {
    MPI_Allreduce(words.data(), summed.data(), kSampleReduction, MPI_INT64_T, MPI_SUM,
                  MPI_COMM_WORLD);
  });
  std::vector<int> cs(ranks, 1), cr(ranks, 0);
  const double t_alltoall = per_call(
      a, [&] { MPI_Alltoall(cs.data(), 1, MPI_INT, cr.data(), 1, MPI_INT, MPI_COMM_WORLD); });
  if (rank == 0)
    std::printf(
        "{\"mode\": \"collectives\", \"ranks\": %d, \"allreduce_1_double_s\": %.9g, "
        "\"halo_exchange_16x9_doubles_s\": %.9g, \"alltoall_1_int_s\": %.9g, "
        "\"allreduce_148_int64_s\": %.9g, \"allgatherv_layer_sums_s\": {",
        ranks, t_allreduce, t_halo, t_alltoall, t_sample_reduction);
  for (std::size_t k = 0; k < a.collectives.size(); ++k) {
    const long L = a.collectives[k];
    const long total = L * 18;
    std::vector<int> counts(ranks), displs(ranks);
    for (int q = 0; q < ranks; ++q) {
      const long lo = total * q / ranks, hi = total * (q + 1) / ranks;
      counts[q] = static_cast<int>(hi - lo);
      displs[q] = static_cast<int>(lo);
    }
    std::vector<double> mine(counts[rank], 1.0), all(total);
    Args few = a;
    few.loops = std::max(1L, a.loops * 200L / std::max(200L, L));
    const double t = per_call(few, [&] {
      MPI_Allgatherv(mine.data(), counts[rank], MPI_DOUBLE, all.data(), counts.data(),
                     displs.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    });
    if (rank == 0) std::printf("%s\"%ld\": %.9g", k ? ", " : "", L, t);
  }
  if (rank == 0) std::printf("}}\n");
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const Args a = parse(argc, argv, rank);
  int status = 0;
  if (!a.collectives.empty()) {
    collectives(a, rank, ranks);
    MPI_Finalize();
    return 0;
  }
  try {
    std::unique_ptr<Communicator> inner;
    if (ranks > 1 || a.force_mpi)
      inner = std::make_unique<MpiCommunicator>(MPI_COMM_WORLD);
    else
      inner = std::make_unique<SerialCommunicator>();
    TimingCommunicator comm(*inner, a.sync);
    const Input input = load_input(a.input, a.overrides);
    Simulation sim(input, comm);
    sim.prepare();
    const long per_sample = sim.time_step().steps_per_sample;
    const std::int64_t particles = sim.particle_count();
    long s = 0;
    auto advance = [&](long n) {
      for (long k = 0; k < n; ++k) {
        ++s;
        const bool record = s % per_sample == 0;
        sim.step(record);
        if (record) (void)sim.sample();
      }
    };

    // Part 1: the step loop.
    advance(a.warmup);
    MPI_Barrier(MPI_COMM_WORLD);
    comm.reset();
    comm.enabled = true;
    const double t0 = MPI_Wtime();
    advance(a.steps);
    const double local_wall = MPI_Wtime() - t0;
    comm.enabled = false;
    const double wall = max_over_ranks(local_wall);
    double local_comm = 0.0;
    for (int ph = 0; ph < kPhases; ++ph) local_comm += comm.seconds[ph];
    const double local_compute = local_wall - local_comm;
    const double compute_max = max_over_ranks(local_compute);
    const double compute_min = min_over_ranks(local_compute);
    std::array<double, kPhases> phase_max{}, phase_mean{};
    std::array<long, kPhases> phase_calls{};
    for (int ph = 0; ph < kPhases; ++ph) {
      phase_max[ph] = max_over_ranks(comm.seconds[ph]);
      phase_mean[ph] = sum_over_ranks(comm.seconds[ph]) / ranks;
      phase_calls[ph] = comm.calls[ph];
    }
    const double owned = static_cast<double>(sim.particles().n_local());
    const double ghosts = static_cast<double>(sim.particles().n_ghost());
    const double owned_max = max_over_ranks(owned), ghosts_max = max_over_ranks(ghosts);
    const double neighbor_builds =
        max_over_ranks(static_cast<double>(sim.integrator().neighbor_builds()));

    // Part 2: isolated loops (after the step loop: migrate on copies comes last).
    ParticleStore& p = sim.particles();
    const double t_halo = per_call(a, [&] { inner->update_halo(p); });
    const double t_max = per_call(a, [&] { (void)inner->max_all(1.0); });
    comm.reset();
    comm.enabled = true;
    const double t_sample = per_call(a, [&] { (void)sim.sample(); });
    comm.enabled = false;
    const double calls_sample = static_cast<double>(a.loops) * a.repeat;
    // The layer reducer's exchanges and the sample's one reduction (its only sum_all): what
    // home_layer_sums spends between ranks. Its sorting and summing of rows is not in it
    // (before issue 16 it was, when the sums were one call of the communicator).
    const double t_sample_layer_sums =
        max_over_ranks(comm.seconds[kLayerSums] + comm.seconds[kSumAll]) / calls_sample;
    const double t_sample_sum_all = max_over_ranks(comm.seconds[kSumAll]) / calls_sample;
    // The whole per-sample path of run() without the file: sample, keep it in the buffer,
    // and move a full buffer to rank 0 (Gatherv), per sample.
    const int layer_fields = static_cast<int>(layer_field_names().size());
    const int buffer_capacity =
        SampleBuffer::shared_capacity(*inner, sim.packing().n_layers, layer_fields);
    SampleBuffer buffer(buffer_capacity, layer_fields,
                        static_cast<int>(global_field_names().size()));
    const double t_sample_buffered = per_call(a, [&] {
      buffer.add(sim.time(), sim.sample());
      if (buffer.full()) buffer.flush(*inner, nullptr);
    });
    buffer.flush(*inner, nullptr);
    // With --out, the per-sample path of run() itself: sample, buffer, and every full
    // buffer written to the run file (collectively on several ranks), per sample.
    double t_sample_written = 0.0;
    if (!a.out.empty()) {
      RunOutput output(a.out, *inner, sim.packing().n_layers);
      output.create({"bench", input.toml_text, ranks},
                    {layer_field_names(), global_field_names(), sim.reference_layer_z()},
                    [](RunFileWriter&) {});
      t_sample_written = per_call(a, [&] {
        buffer.add(sim.time(), sim.sample());
        if (buffer.full()) output.write_samples(buffer, false);
      });
      output.write_samples(buffer, true);
      output.finish([](RunFileWriter&) {});
    }
    const double skin = input.neighbor.skin.value_or(0.1 * input.packing.radius);
    NeighborList list(skin);
    ContactList nl_contacts = sim.contacts();
    Args few = a;
    few.loops = std::max(1, a.loops / 20);
    const double t_nbuild =
        per_call(few, [&] { list.build(p, sim.packing().box, nl_contacts, &inner->binning()); });
    // migrate_and_rebuild_halo on a copy of the store; only the call is timed.
    std::vector<double> mig;
    for (int r = 0; r < a.repeat; ++r) {
      double local = 0.0;
      for (int k = 0; k < few.loops; ++k) {
        ParticleStore pc = p;
        ContactList cc = sim.contacts();
        MPI_Barrier(MPI_COMM_WORLD);
        const double m0 = MPI_Wtime();
        inner->migrate_and_rebuild_halo(pc, cc);
        local += MPI_Wtime() - m0;
      }
      mig.push_back(max_over_ranks(local / few.loops));
    }
    const double t_migrate_call = median(mig);

    if (rank == 0) {
      std::printf("{\"input\": \"%s\", \"ranks\": %d, \"particles\": %lld, ", a.input.c_str(),
                  ranks, static_cast<long long>(particles));
      std::printf("\"layers\": %d, \"steps\": %ld, \"steps_per_sample\": %ld, \"sync\": %s, ",
                  sim.packing().n_layers, a.steps, per_sample, a.sync ? "true" : "false");
      std::printf("\"owned_max\": %.0f, \"ghosts_max\": %.0f, \"neighbor_builds\": %.0f, ",
                  owned_max, ghosts_max, neighbor_builds);
      std::printf("\"wall_s\": %.9g, \"seconds_per_step\": %.9g, ", wall, wall / a.steps);
      std::printf("\"particle_steps_per_second\": %.9g, ",
                  static_cast<double>(particles) * a.steps / wall);
      std::printf("\"compute_per_step_max_s\": %.9g, \"compute_per_step_min_s\": %.9g, ",
                  compute_max / a.steps, compute_min / a.steps);
      std::printf("\"phases_per_step_max_s\": {");
      for (int ph = 0; ph < kPhases; ++ph)
        std::printf("%s\"%s\": %.9g", ph ? ", " : "", kPhaseNames[ph], phase_max[ph] / a.steps);
      std::printf("}, \"phases_per_step_mean_s\": {");
      for (int ph = 0; ph < kPhases; ++ph)
        std::printf("%s\"%s\": %.9g", ph ? ", " : "", kPhaseNames[ph], phase_mean[ph] / a.steps);
      std::printf("}, \"phase_calls_rank0\": {");
      for (int ph = 0; ph < kPhases; ++ph)
        std::printf("%s\"%s\": %ld", ph ? ", " : "", kPhaseNames[ph], phase_calls[ph]);
      std::printf("}, \"isolated_per_call_s\": {\"update_halo\": %.9g, \"max_all\": %.9g, ", t_halo,
                  t_max);
      std::printf("\"sample\": %.9g, \"sample_layer_sums\": %.9g, \"sample_sum_all\": %.9g, ",
                  t_sample, t_sample_layer_sums, t_sample_sum_all);
      std::printf("\"sample_buffered_and_gathered\": %.9g, \"samples_per_gather\": %d, ",
                  t_sample_buffered, buffer_capacity);
      if (!a.out.empty()) std::printf("\"sample_buffered_and_written\": %.9g, ", t_sample_written);
      std::printf("\"neighbor_build\": %.9g, ", t_nbuild);
      std::printf("\"migrate_rebuild\": %.9g}}\n", t_migrate_call);
    }
  } catch (const InputError& e) {
    if (rank == 0) std::fprintf(stderr, "bench_mpi_phases: %s\n", e.what());
    status = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mpi_phases (rank %d): %s\n", rank, e.what());
    status = 1;
  }
  MPI_Finalize();
  return status;
}
