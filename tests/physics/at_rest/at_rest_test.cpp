// Issue 18, acceptance 1: a shipped polydisperse input relaxes to rest. Its packing, relaxed
// once, is run twice from the saved file: with the input's pulse, and with the source
// velocity 0. At layer 100 the run without a pulse must move less than 1 % of the pulse's
// largest layer-mean |v_z| there. Run by ctest once per input (tests/CMakeLists.txt), as
// `test_at_rest --gtest_filter=AtRest.Input/<n>`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "granwave/io/packing_file.hpp"
#include "wave_run.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

constexpr int kReceiver = 100;
constexpr double kNoiseFraction = 0.01;

double largest_speed(const test::WaveRecord& r, int layer) {
  double top = 0.0;
  for (double v : r.field[static_cast<std::size_t>(layer)]) top = std::max(top, std::abs(v));
  return top;
}

class AtRest : public ::testing::TestWithParam<const char*> {};

TEST_P(AtRest, Input) {
  const std::string input = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("granwave_at_rest_" + std::to_string(getpid()) + "_" + input);
  fs::create_directories(dir);
  const std::string packing = (dir / "packing.h5").string();
  {
    const Input in = load_input(test::input_path(input), {"output.progress=false"});
    SerialCommunicator comm;
    Simulation sim(in, comm);
    const RelaxRecord& relaxed = sim.relax();
    EXPECT_TRUE(relaxed.converged) << input;
    std::printf("%s: relaxed in %lld steps, %.3g s wall, E_kin/E_pot %.3g, force residual %.3g\n",
                input.c_str(), static_cast<long long>(relaxed.steps), relaxed.wall_seconds,
                relaxed.ratio, relaxed.force_residual);
    write_packing_file(packing, sim.packing_file_record());
  }
  const std::vector<std::string> from_file{"packing.type=\"file\"",
                                           "packing.path=\"" + packing + "\"",
                                           "relax.enabled=false", "run.duration=1.5e-3"};
  std::vector<std::string> quiet = from_file;
  quiet.push_back("source.velocity=[0.0, 0.0, 0.0]");
  const test::WaveRecord pulse = test::run_wave(input, kVx + 2, from_file);
  const test::WaveRecord still = test::run_wave(input, kVx + 2, quiet);
  fs::remove_all(dir);
  const double signal = largest_speed(pulse, kReceiver), noise = largest_speed(still, kReceiver);
  std::printf("%s: layer %d max |v_z| without pulse %.3g m/s, with pulse %.3g m/s, ratio %.3g\n",
              input.c_str(), kReceiver, noise, signal, noise / signal);
  EXPECT_GT(signal, 1e-4) << "the pulse must reach layer " << kReceiver;
  EXPECT_LT(noise, kNoiseFraction * signal) << input;
}

INSTANTIATE_TEST_SUITE_P(PolydisperseInputs, AtRest,
                         ::testing::Values("poly_p_wave_da05.toml", "poly_p_wave_da1.toml",
                                           "poly_p_wave_da2.toml", "poly_p_wave_da2_hertz.toml",
                                           "poly_p_wave_da2_kt02.toml"));

}  // namespace
}  // namespace granwave
