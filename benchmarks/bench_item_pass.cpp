// Experiment: where the frictional item pass spends its time.
#include <benchmark/benchmark.h>

#include <memory>

#include "../src/integrate/evaluate_items.hpp"
#include "../src/integrate/gather_forces.hpp"
#include "granwave/config/input.hpp"
#include "granwave/run/simulation.hpp"

namespace {
using namespace granwave;

struct Prepared {
  explicit Prepared(const char* name) {
    input = load_input(std::string(GRANWAVE_SOURCE_DIR "/inputs/") + name, {"output.progress=false"});
    sim = std::make_unique<Simulation>(input, comm);
    sim->prepare();
    for (int s = 0; s < 50; ++s) sim->step(false);
    contacts = sim->contacts();
    sim->integrator().sync_history(contacts);
    plan = plan_pairs(sim->particles(), contacts);
    start_results(plan, contacts, results);
    for (auto* v : {&results.fx, &results.fy, &results.fz}) v->resize(plan.items());
    for (auto& t : results.torque) t.resize(2 * plan.items());
  }
  Input input;
  SerialCommunicator comm;
  std::unique_ptr<Simulation> sim;
  ContactList contacts;
  PairPlan plan;
  PairResults results;
};

Prepared& frictional() {
  static Prepared p("fcc_p_wave_kt02.toml");
  return p;
}

void BM_ItemPass(benchmark::State& state) {
  Prepared& p = frictional();
  const auto& law = std::get<LinearFrictional>(p.sim->integrator().law());
  for (auto _ : state) {
    detail::evaluate_items<LinearFrictional, false>(law, p.sim->integrator().dt(), p.sim->particles(), p.plan, p.results);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * p.plan.items());
}

void BM_GatherPass(benchmark::State& state) {
  Prepared& p = frictional();
  ParticleStore particles = p.sim->particles();
  for (auto _ : state) {
    detail::gather_forces<LinearFrictional, false>(particles, p.contacts, p.plan, p.results, nullptr);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * particles.n_local());
}

// Inputs copied per item beforehand: the kernel without gathers.
struct Staged {
  std::vector<double> c[18];
};
Staged stage(const ParticleStore& ps, const PairPlan& plan) {
  Staged s;
  for (auto& v : s.c) v.resize(plan.items());
  for (std::size_t w = 0; w < plan.items(); ++w) {
    const std::size_t a = plan.lo[w], b = plan.hi[w];
    for (int d = 0; d < 3; ++d) {
      s.c[d][w] = ps.r[d][a];
      s.c[3 + d][w] = ps.r[d][b];
      s.c[6 + d][w] = ps.v[d][a];
      s.c[9 + d][w] = ps.v[d][b];
      s.c[12 + d][w] = ps.w[d][a];
      s.c[15 + d][w] = ps.w[d][b];
    }
  }
  return s;
}

void BM_StagedKernel(benchmark::State& state) {
  Prepared& p = frictional();
  const std::size_t limit = state.range(0) ? state.range(0) : p.plan.items();
  const auto& law = std::get<LinearFrictional>(p.sim->integrator().law());
  Staged s = stage(p.sim->particles(), p.plan);
  const double dt = p.sim->integrator().dt();
  for (auto _ : state) {
    const std::size_t items = p.plan.items();
    const std::size_t count = limit;
    const double* __restrict c0 = s.c[0].data(); const double* __restrict c1 = s.c[1].data(); const double* __restrict c2 = s.c[2].data();
    const double* __restrict c3 = s.c[3].data(); const double* __restrict c4 = s.c[4].data(); const double* __restrict c5 = s.c[5].data();
    const double* __restrict c6 = s.c[6].data(); const double* __restrict c7 = s.c[7].data(); const double* __restrict c8 = s.c[8].data();
    const double* __restrict c9 = s.c[9].data(); const double* __restrict c10 = s.c[10].data(); const double* __restrict c11 = s.c[11].data();
    const double* __restrict c12 = s.c[12].data(); const double* __restrict c13 = s.c[13].data(); const double* __restrict c14 = s.c[14].data();
    const double* __restrict c15 = s.c[15].data(); const double* __restrict c16 = s.c[16].data(); const double* __restrict c17 = s.c[17].data();
    const double* __restrict sx = p.plan.sx.data(), * __restrict sy = p.plan.sy.data(), * __restrict sz = p.plan.sz.data();
    const double* __restrict ra = p.plan.radius_lo.data(), * __restrict rb = p.plan.radius_hi.data();
    double* __restrict history = p.results.history.data();
    std::uint64_t* __restrict touching = p.results.touching.data();
    double* __restrict fx = p.results.fx.data(), * __restrict fy = p.results.fy.data(), * __restrict fz = p.results.fz.data();
    double* __restrict tx = p.results.torque[0].data(), * __restrict ty = p.results.torque[1].data(), * __restrict tz = p.results.torque[2].data();
#pragma omp simd simdlen(8)
    for (std::size_t w = 0; w < count; ++w) {
      const PairInput in{{(c0[w] - c3[w]) + sx[w], (c1[w] - c4[w]) + sy[w], (c2[w] - c5[w]) + sz[w]},
                         ra[w], rb[w], {c6[w], c7[w], c8[w]}, {c9[w], c10[w], c11[w]},
                         {c12[w], c13[w], c14[w]}, {c15[w], c16[w], c17[w]}};
      const PairOutput c = evaluate_pair(law, in, History{history + w, items}, dt);
      touching[w] = c.touching ? 1 : 0;
      fx[w] = c.force[0]; fy[w] = c.force[1]; fz[w] = c.force[2];
      const double n0 = c.normal[0], n1 = c.normal[1], n2 = c.normal[2];
      const double t0 = c.tangential[0], t1 = c.tangential[1], t2 = c.tangential[2];
      const double cross[3] = {n1 * t2 - n2 * t1, n2 * t0 - n0 * t2, n0 * t1 - n1 * t0};
      tx[w] = cross[0]; ty[w] = cross[1]; tz[w] = cross[2];
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * limit);
}

void BM_StageCopy(benchmark::State& state) {
  Prepared& p = frictional();
  for (auto _ : state) {
    Staged s = stage(p.sim->particles(), p.plan);
    benchmark::DoNotOptimize(s.c[0].data());
  }
  state.SetItemsProcessed(state.iterations() * p.plan.items());
}

BENCHMARK(BM_ItemPass)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_StagedKernel)->Arg(0)->Arg(1024)->Arg(4096)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_GatherPass)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_StageCopy)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
}  // namespace
BENCHMARK_MAIN();
