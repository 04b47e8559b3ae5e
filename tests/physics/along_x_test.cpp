// Waves along the crystal's x axis (packing.orientation = "x", validation.md "Waves along
// x"): first-lobe speeds of the turned bar against the stiffness tensor of its own contact
// network (V_px, V_sx) and the Bloch slopes of the turned lattice. The suite runs the
// frictionless P wave; the table of validation.md is the disabled test
// (scripts/along_x_speed_table.sh runs it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "granwave/lattice/dispersion.hpp"
#include "granwave/reports/lattice_model.hpp"
#include "wave_run.hpp"

namespace granwave {
namespace {

constexpr const char* kInput = "fcc_p_wave_along_x.toml";

// Polarisation of the pulse in the bar's frame: 0, 1 (across: the crystal's y, z) or 2.
struct AlongXRow {
  double dem = 0.0, tensor = 0.0, bloch = 0.0, drift = 0.0;
};

AlongXRow along_x(int polarisation, double kt_over_kn, int last_layer) {
  const std::string kt = "contact.kt=" + std::to_string(kt_over_kn * 1e5);
  const test::ContinuumSpeeds continuum = test::continuum_speeds(kInput, {kt});
  const double rho = continuum.c(2, 2, 2, 2) / (continuum.p * continuum.p);
  const Input in = load_input(test::input_path(kInput), {kt});
  const LongWaveSpeeds slopes =
      long_wave_speeds(lattice_of(in).star, lattice_parameters(in), {0, 0, 1});
  AlongXRow row;
  // Across x the slower shear wave is polarised along the crystal's y (the bar's x).
  row.bloch = polarisation == 2 ? slopes.p : slopes.s[polarisation];
  const int d = polarisation;
  row.tensor = std::sqrt(continuum.c(2, d, 2, d) / rho);
  std::vector<double> v(3, 0.0);
  v[d] = 0.01;
  const std::string pulse = "source.velocity=[" + std::to_string(v[0]) + "," +
                            std::to_string(v[1]) + "," + std::to_string(v[2]) + "]";
  const double distance = (last_layer + 5) * 0.5 * lattice_contact_distance(in);  // s/2 apart
  const std::string duration = "run.duration=" + std::to_string(1.2 * distance / row.bloch);
  const test::WaveRecord run = test::run_wave(kInput, kVx + d, {kt, pulse, duration});
  row.dem = run.first_lobe_speed(10, last_layer);
  row.drift = test::wave_energy_drift(run);
  return row;
}

TEST(AlongX, PSpeedIsTheTensorSpeedAlongX) {
  const AlongXRow p = along_x(2, 0.0, 150);
  // Along x the tensor is C_xxxx of the reference crystal: 1.25 C_zzzz (validation.md).
  const test::ContinuumSpeeds along_z = test::continuum_speeds("fcc_p_wave.toml");
  std::printf("P along x: first lobe %.2f m/s, tensor %.2f m/s, Bloch %.2f m/s, drift %.2e\n",
              p.dem, p.tensor, p.bloch, p.drift);
  EXPECT_NEAR(p.tensor * p.tensor / (along_z.p * along_z.p), 1.25, 1e-6);
  EXPECT_NEAR(p.bloch, p.tensor, 1e-3 * p.tensor);
  EXPECT_NEAR(p.dem, p.tensor, 0.02 * p.tensor);
  EXPECT_LT(p.drift, 1e-3);
}

TEST(AlongX, DISABLED_TableAlongX) {
  std::printf("along-x: ktkn wave dem tensor bloch drift\n");
  const char* names[3] = {"S_x", "S_y", "P"};
  for (double ratio : {0.0, 0.2})
    for (int d : {2, 1, 0}) {
      const AlongXRow r = along_x(d, ratio, 150);
      std::printf("along-x: %.1f %s %.2f %.2f %.2f %.2e\n", ratio, names[d], r.dem, r.tensor,
                  r.bloch, r.drift);
      std::fflush(stdout);
      EXPECT_NEAR(r.dem, r.bloch, 0.02 * r.bloch) << names[d] << " " << ratio;
    }
}

}  // namespace
}  // namespace granwave
