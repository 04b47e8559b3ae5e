// A run continued from its checkpoint gives bitwise the same signals as one that never
// stopped: after an interrupted run (a crash) and when extending a finished one.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "granwave/config/input.hpp"
#include "granwave/io/checkpoint.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

// A frictional S wave in a short bar: tangential springs and rotations make the state
// that must survive a restart as rich as it gets.
Input short_frictional_run(const fs::path& out, double duration) {
  return load_input(
      std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_s_wave_kt02.toml",
      {"packing.layers=40", "run.duration=" + std::to_string(duration), "output.checkpoint_every=7",
       "output.snapshot_every=5", "output.progress=false", "output.file=\"" + out.string() + "\""});
}

void run(const Input& in, bool resume) {
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.run(in.output.file, {}, resume);
}

void expect_same_signals(const fs::path& a, const fs::path& b) {
  const RunFileContents x = read_run_file(a.string()), y = read_run_file(b.string());
  EXPECT_TRUE(x.complete);
  EXPECT_TRUE(y.complete);
  ASSERT_EQ(x.time, y.time);
  ASSERT_EQ(x.layer_fields, y.layer_fields);
  for (std::size_t f = 0; f < x.layer_data.size(); ++f)
    EXPECT_EQ(x.layer_data[f], y.layer_data[f]) << "field " << x.layer_fields[f];
  for (std::size_t f = 0; f < x.global_data.size(); ++f)
    EXPECT_EQ(x.global_data[f], y.global_data[f]) << "global " << x.global_fields[f];
  EXPECT_EQ(x.n_snapshots, y.n_snapshots);
}

// The message of the InputError `work` throws ("" and a failure if none).
template <class Work>
std::string refusal_of(Work work) {
  try {
    work();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

class Restart : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("granwave_restart_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Restart, ExtendingAFinishedRunIsBitwiseIdentical) {
  run(short_frictional_run(dir_ / "whole.h5", 2e-4), false);
  run(short_frictional_run(dir_ / "pieces.h5", 1.1e-4), false);
  run(short_frictional_run(dir_ / "pieces.h5", 2e-4), true);
  expect_same_signals(dir_ / "whole.h5", dir_ / "pieces.h5");
  // The final states too, contact history included, to the bit.
  const CheckpointRecord a = read_checkpoint((dir_ / "whole.h5").string());
  const CheckpointRecord b = read_checkpoint((dir_ / "pieces.h5").string());
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.id, b.id);
  for (auto member :
       {&CheckpointRecord::position, &CheckpointRecord::velocity,
        &CheckpointRecord::angular_velocity, &CheckpointRecord::force, &CheckpointRecord::torque,
        &CheckpointRecord::rotation, &CheckpointRecord::shift, &CheckpointRecord::history}) {
    const auto &x = a.*member, &y = b.*member;
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double)));
  }
  EXPECT_EQ(a.partner_id, b.partner_id);
  EXPECT_EQ(a.touching, b.touching);
}

TEST_F(Restart, ResumingACrashedRunIsBitwiseIdentical) {
  run(short_frictional_run(dir_ / "whole.h5", 2e-4), false);
  const Input in = short_frictional_run(dir_ / "crashed.h5", 2e-4);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Dies without closing the file, a few samples after the checkpoint at sample 21.
    SerialCommunicator comm;
    Simulation sim(in, comm);
    sim.run(in.output.file, [](long step, long, double) {
      if (step >= 5 * 25) _exit(0);
    });
    _exit(1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_FALSE(read_run_file((dir_ / "crashed.h5").string()).complete);
  run(in, true);
  expect_same_signals(dir_ / "whole.h5", dir_ / "crashed.h5");
}

TEST_F(Restart, RefusesAnotherTrajectory) {
  run(short_frictional_run(dir_ / "a.h5", 1e-4), false);
  Input other = short_frictional_run(dir_ / "a.h5", 2e-4);
  other.toml_text = load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_s_wave_kt02.toml",
                               {"packing.layers=40", "contact.kt=1e4"})
                        .toml_text;
  SerialCommunicator comm;
  Simulation sim(other, comm);
  // The refusal names the key that differs, with the stored value and the new one.
  const std::string refusal = refusal_of([&] { sim.run(other.output.file, {}, true); });
  EXPECT_NE(refusal.find("the input differs from the run being resumed"), std::string::npos)
      << refusal;
  EXPECT_NE(refusal.find("contact.kt = "), std::string::npos) << refusal;
  EXPECT_NE(refusal.find(" in the file, 10000 now"), std::string::npos) << refusal;
  EXPECT_EQ(refusal.find("packing.layers"), std::string::npos) << refusal;
  // The sampling interval fixes the default time step: it may not change either.
  Input resampled = short_frictional_run(dir_ / "a.h5", 2e-4);
  resampled.toml_text =
      load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_s_wave_kt02.toml",
                 {"packing.layers=40", "output.interval=2e-6"})
          .toml_text;
  Simulation again(resampled, comm);
  const std::string resampling = refusal_of([&] { again.run(resampled.output.file, {}, true); });
  EXPECT_NE(resampling.find("output.interval = 1e-06 in the file, 2e-06 now"), std::string::npos)
      << resampling;
  // A longer duration and other [output] keys are fine (the extension test runs one).
}

}  // namespace
}  // namespace granwave
