// Relaxation of weakly polydisperse bars (physics.md 5) and packing files: the relaxed
// state is static, a saved packing loads back to the bit, and a run from the file is the
// run that relaxed it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "granwave/config/input.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

// A 4x4x20 bar with Da = 2 delta: big enough for a coordination number well below 12.
// Damped to E_kin/E_pot < 1e-7 alone, as the thesis (the shipped input goes deeper, with FIRE).
Input poly_input(std::vector<std::string> overrides) {
  std::vector<std::string> all{"packing.layers=20", "output.progress=false",
                               "run.duration=1e-4", "relax.method=\"damped\"",
                               "relax.gamma_b=0.1", "relax.force_residual=0"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/poly_p_wave_da2.toml", all);
}

class RelaxedPacking : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granwave_relaxed_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

void expect_relaxed(const RelaxRecord& r, const char* method) {
  EXPECT_EQ(r.method, method);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.ratio, 1e-7);
  EXPECT_GT(r.steps, 0);
  EXPECT_GT(r.epot, 0.0);
  // Da = 2 delta opens about a sixth of the contacts (thesis: C = 9.97 for 200 layers).
  EXPECT_GT(r.coordination_number, 9.0);
  EXPECT_LT(r.coordination_number, 11.0);
}

// After relaxing to `ratio`, the packing at rest with no source and no damping must stay
// put: no particle drifts by more than `max_drift` over many contact durations, and E_kin
// stays at the level the threshold allows. (At the default 1e-7, the residual forces set
// the packing oscillating at E_kin/E_pot ~ 1e-6 once the velocities are dropped; a deeper
// threshold is what "static" means here.)
void expect_static(std::vector<std::string> overrides, double ratio, double max_drift) {
  char text[64];
  std::snprintf(text, sizeof text, "relax.ekin_epot_ratio=%.3g", ratio);
  overrides.push_back(text);
  const Input in = poly_input(overrides);
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.relax();
  ParticleStore& p = sim.particles();
  for (int d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < p.n_local(); ++i) p.v[d][i] = p.w[d][i] = 0.0;
  const std::vector<std::array<double, 3>> start = [&] {
    std::vector<std::array<double, 3>> r(p.n_local());
    for (std::size_t i = 0; i < p.n_local(); ++i) r[i] = {p.r[0][i], p.r[1][i], p.r[2][i]};
    return r;
  }();
  sim.integrator().set_damping({0.0, 0.0});
  sim.integrator().initialize(p, nullptr);
  const long steps = 20000;  // 4 ms, about 200 contact durations
  for (long s = 1; s <= steps; ++s) sim.step(s == steps);
  double drift = 0.0;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (int d = 0; d < 3; ++d) drift = std::max(drift, std::abs(p.r[d][i] - start[i][d]));
  const Sample end = sim.sample();
  // The wave's displacements are ~5e-8 m: the packing must move far less.
  EXPECT_LT(drift, max_drift) << "largest displacement over 4 ms";
  EXPECT_LT(end.global(kGlobalEkin) / end.global(kGlobalEpot), 100 * ratio);
}

TEST_F(RelaxedPacking, DampedRelaxationReachesTheThresholdAndStaysStatic) {
  SerialCommunicator comm;
  Simulation sim(poly_input({}), comm);
  expect_relaxed(sim.relax(), "damped");
  expect_static({}, 1e-10, 1e-9);
}

TEST_F(RelaxedPacking, FireReachesTheSameStaticStateInFewerSteps) {
  SerialCommunicator comm;
  Simulation damped(poly_input({}), comm);
  Simulation fire(poly_input({"relax.method=\"fire\""}), comm);
  const RelaxRecord a = damped.relax(), b = fire.relax();
  expect_relaxed(b, "fire");
  EXPECT_LT(b.steps * 4, a.steps);
  // The same local minimum of the same packing: energies and contacts agree closely.
  EXPECT_NEAR(b.epot, a.epot, 1e-4 * a.epot);
  EXPECT_NEAR(b.coordination_number, a.coordination_number, 0.05);
  expect_static({"relax.method=\"fire\""}, 1e-14, 1e-11);
}

TEST_F(RelaxedPacking, FrictionalAndHertzRelaxationsConverge) {
  SerialCommunicator comm;
  Simulation frictional(poly_input({"contact.kt=2e4"}), comm);
  expect_relaxed(frictional.relax(), "damped");
  Simulation hertz(poly_input({"contact.normal=\"hertz\"", "contact.kh=4.5e7"}), comm);
  expect_relaxed(hertz.relax(), "damped");
}

TEST_F(RelaxedPacking, FireRefusesFriction) {
  EXPECT_THROW(poly_input({"relax.method=\"fire\"", "contact.kt=2e4"}), InputError);
}

std::string setting(const char* key, double value) {
  char text[96];
  std::snprintf(text, sizeof text, "%s=%.17g", key, value);
  return text;
}

// The force residual as a second criterion: the relaxation goes on until it holds as well,
// records what it reached, and at max_time says it did not converge.
TEST_F(RelaxedPacking, ForceResidualCriterionHoldsWhenTheRelaxationEnds) {
  SerialCommunicator comm;
  const std::vector<std::string> energy_only{"relax.ekin_epot_ratio=1e-7"};
  Simulation first(poly_input(energy_only), comm);
  const RelaxRecord a = first.relax();
  ASSERT_TRUE(a.converged);
  EXPECT_GT(a.force_residual, 0.0);
  EXPECT_GE(a.force_residual, a.torque_residual);
  EXPECT_EQ(a.force_residual_target, 0.0);
  EXPECT_EQ(a.ekin_epot_target, 1e-7);
  // Mean normal force of the relaxed packing: of the order of k_n delta = 0.1 N.
  EXPECT_GT(a.mean_contact_force, 0.03);
  EXPECT_LT(a.mean_contact_force, 0.3);

  const double target = a.force_residual / 100;
  std::vector<std::string> deeper = energy_only;
  deeper.push_back(setting("relax.force_residual", target));
  Simulation second(poly_input(deeper), comm);
  const RelaxRecord b = second.relax();
  EXPECT_TRUE(b.converged);
  EXPECT_LT(b.force_residual, target);
  EXPECT_GT(b.steps, a.steps);
  EXPECT_EQ(b.force_residual_target, target);
  EXPECT_LT(b.ratio, 1e-7);

  deeper.push_back(setting("relax.max_time", a.time));
  Simulation cut(poly_input(deeper), comm);
  const RelaxRecord c = cut.relax();
  EXPECT_FALSE(c.converged);
  EXPECT_GE(c.force_residual, target);
}

void expect_same_state(const CheckpointRecord& a, const CheckpointRecord& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.layer, b.layer);
  EXPECT_EQ(a.fixed, b.fixed);
  for (auto member :
       {&CheckpointRecord::radius, &CheckpointRecord::mass, &CheckpointRecord::position,
        &CheckpointRecord::velocity, &CheckpointRecord::angular_velocity, &CheckpointRecord::force,
        &CheckpointRecord::rotation, &CheckpointRecord::shift, &CheckpointRecord::history}) {
    const auto &x = a.*member, &y = b.*member;
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double)));
  }
  EXPECT_EQ(a.owner_id, b.owner_id);
  EXPECT_EQ(a.partner_id, b.partner_id);
  EXPECT_EQ(a.touching, b.touching);
}

// Frictional, so that the saved contact history (tangential springs) matters.
TEST_F(RelaxedPacking, LoadedPackingReproducesTheSavedStateExactly) {
  SerialCommunicator comm;
  Simulation relaxed(poly_input({"contact.kt=2e4"}), comm);
  relaxed.relax();
  const PackingFileRecord saved = relaxed.packing_file_record();
  EXPECT_GT(saved.state.history_size, 0);
  write_packing_file(path("packing.h5"), saved);
  EXPECT_FALSE(fs::exists(path("packing.h5.partial")));

  const PackingFileRecord read = read_packing_file(path("packing.h5"));
  expect_same_state(saved.state, read.state);
  EXPECT_EQ(read.layer_z, saved.layer_z);
  EXPECT_EQ(read.relax.steps, saved.relax.steps);
  EXPECT_EQ(read.relax.coordination_number, saved.relax.coordination_number);
  EXPECT_EQ(read.relax.force_residual, saved.relax.force_residual);
  EXPECT_EQ(read.relax.torque_residual, saved.relax.torque_residual);
  EXPECT_GT(read.relax.torque_residual, 0.0);  // frictional: the springs exert torques
  EXPECT_EQ(read.relax.mean_contact_force, saved.relax.mean_contact_force);

  Simulation loaded(
      poly_input({"contact.kt=2e4", "packing.type=\"file\"",
                  "packing.path=\"" + path("packing.h5") + "\"", "relax.enabled=false"}),
      comm);
  expect_same_state(saved.state, loaded.packing_file_record().state);
  EXPECT_EQ(loaded.relax_record().steps, saved.relax.steps);
}

TEST_F(RelaxedPacking, RunFromASavedPackingEqualsTheRunThatRelaxedIt) {
  const std::vector<std::string> frictional = {"contact.kt=2e4"};
  SerialCommunicator comm;
  {
    Simulation relaxed(poly_input(frictional), comm);
    relaxed.relax();
    write_packing_file(path("packing.h5"), relaxed.packing_file_record());
  }
  const Input direct = poly_input({"contact.kt=2e4", "output.file=\"" + path("direct.h5") + "\""});
  Simulation(direct, comm).run(direct.output.file, {});
  const Input from_file = poly_input(
      {"contact.kt=2e4", "packing.type=\"file\"", "packing.path=\"" + path("packing.h5") + "\"",
       "relax.enabled=false", "output.file=\"" + path("from_file.h5") + "\""});
  Simulation(from_file, comm).run(from_file.output.file, {});
  const RunFileContents x = read_run_file(path("direct.h5")),
                        y = read_run_file(path("from_file.h5"));
  ASSERT_EQ(x.time, y.time);
  for (std::size_t f = 0; f < x.layer_data.size(); ++f)
    EXPECT_EQ(x.layer_data[f], y.layer_data[f]) << "field " << x.layer_fields[f];
  for (std::size_t f = 0; f < x.global_data.size(); ++f)
    EXPECT_EQ(x.global_data[f], y.global_data[f]) << "global " << x.global_fields[f];
  RelaxRecord rx, ry;
  ASSERT_TRUE(read_relax_record(path("direct.h5"), rx));
  ASSERT_TRUE(read_relax_record(path("from_file.h5"), ry));
  EXPECT_EQ(rx.steps, ry.steps);
  EXPECT_EQ(rx.coordination_number, ry.coordination_number);
  EXPECT_EQ(rx.method, "damped");
}

TEST_F(RelaxedPacking, NotAPackingFileIsAnInputError) {
  const Input direct = poly_input({"output.file=\"" + path("run.h5") + "\""});
  SerialCommunicator comm;
  Simulation(direct, comm).run(direct.output.file, {});
  const Input wrong =
      poly_input({"packing.type=\"file\"", "packing.path=\"" + path("run.h5") + "\""});
  EXPECT_THROW(Simulation(wrong, comm), InputError);
}

}  // namespace
}  // namespace granwave
