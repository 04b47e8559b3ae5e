// A short P pulse in a small FCC bar through granwave's C++ API, in one process: the
// pulse must reach the far layers in order, at about the long-wave speed 2a sqrt(kn/m)
// (docs/validation.md), with the wave energy conserved. Exit status 1 if not.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "granwave/analysis/time_of_flight.hpp"
#include "granwave/config/input.hpp"
#include "granwave/simulation/simulation.hpp"

namespace {

// A frictionless 4x4x40 bar with fixed ends; layer 1 starts at v_z = 0.01 m/s.
constexpr const char* kInput = R"(
[particles]
density = 2000.0
[packing]
type = "fcc"
radius = 1.0e-3
nx = 4
ny = 4
layers = 40
overlap = 1.0e-6
periodic = ["x", "y"]
fixed_layers = [0, -1]
[contact]
normal = "linear"
kn = 1.0e5
gamma_n = 0.0
kt = 0.0
[source]
type = "velocity_pulse"
layer = 1
velocity = [0.0, 0.0, 0.01]
[run]
dt = 2.0e-7
duration = 1.6e-4
[output]
interval = 1.0e-6
progress = false
)";

std::string write_input() {
  const auto path = std::filesystem::temp_directory_path() / "granwave_consumer_pulse.toml";
  std::ofstream(path) << kInput;
  return path.string();
}

}  // namespace

int main() {
  const granwave::Input input = granwave::load_input(write_input());
  granwave::SerialCommunicator communicator;
  granwave::Simulation simulation(input, communicator);
  simulation.prepare();

  const int layers = simulation.packing().n_layers;
  std::vector<std::vector<double>> v_z(layers);
  std::vector<double> wave_energy;
  double epot0 = 0.0;
  auto keep = [&] {
    const granwave::Sample& s = simulation.sample_on_root();
    for (int l = 0; l < layers; ++l) v_z[l].push_back(s.layer(granwave::kVx + 2, l));
    const double epot = s.global(granwave::kGlobalEpot);
    if (wave_energy.empty()) epot0 = epot;
    wave_energy.push_back(s.global(granwave::kGlobalEkin) + epot - epot0);
  };
  keep();
  const auto& ts = simulation.time_step();
  for (long step = 1; step <= ts.steps; ++step) {
    const bool record = step % ts.steps_per_sample == 0;
    simulation.step(record);
    if (record) keep();
  }

  // First-lobe arrivals at layers 5..25 and the speed of the line z(t) through them.
  const std::vector<double> z = simulation.measured_layer_z();
  std::vector<double> times, positions;
  for (int l = 5; l <= 25; ++l) {
    const auto t = granwave::first_lobe_time(v_z[l], input.output.interval);
    if (!t) break;
    if (!times.empty() && *t <= times.back()) break;  // arrivals must come in order
    times.push_back(*t);
    positions.push_back(z[l]);
  }
  const double a = input.packing.radius;
  const double mass = input.particles.density * 4.0 / 3.0 * std::numbers::pi * a * a * a;
  const double expected = 2.0 * a * std::sqrt(input.contact.parameters["kn"] / mass);
  const double speed = times.size() == 21 ? granwave::fit_line(times, positions).slope : NAN;
  double lo = wave_energy.front(), hi = lo;
  for (double e : wave_energy) lo = std::fmin(lo, e), hi = std::fmax(hi, e);
  const double drift = (hi - lo) / wave_energy.front();

  std::printf("%d layers, %ld steps of %.3g s, %zu samples\n", layers, ts.steps, ts.dt,
              wave_energy.size());
  std::printf("pulse arrived in order at %zu of layers 5..25\n", times.size());
  std::printf("first-lobe speed %.2f m/s (2a sqrt(kn/m) = %.2f m/s)\n", speed, expected);
  std::printf("wave energy drift %.2e of E_kin(0)\n", drift);
  const bool ok = std::isfinite(speed) && std::fabs(speed / expected - 1.0) < 0.02 &&
                  std::isfinite(drift) && drift < 1e-3;
  std::printf("%s\n", ok ? "OK" : "FAILED");
  return ok ? 0 : 1;
}
