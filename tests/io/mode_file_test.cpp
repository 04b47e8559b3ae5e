// Mode realization files read back exactly; mode files have the documented layout; torn
// or foreign files are refused.
#include "granwave/io/mode_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "granwave/io/hdf5_io.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

using io_test::ScratchDirectoryTest;

std::vector<double> ramp(std::size_t n, double scale) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scale * (1.0 + i) / 7.0;
  return v;
}

ModeRealizationRecord small_realization() {
  ModeRealizationRecord r;
  r.input_toml = "[source]\ntype = 'standing_wave'\n";
  r.summary.index = 3;
  r.summary.seed = 4;
  r.summary.relax.method = "damped";
  r.summary.relax.coordination_number = 10.5;
  r.fields = {"v_z", "u_z"};
  r.layers = 8;
  r.bands = 4;
  r.dt = 2e-7;
  r.interval = 1e-6;
  r.layer_spacing = 1.4e-3;
  r.length = 8 * 1.4e-3;
  r.early_time = ramp(3, 2e-7);
  r.time = ramp(6, 1e-6);
  for (const std::vector<int>& inserted : {std::vector<int>{2}, std::vector<int>{1, 3}}) {
    ModeSetRun& run = r.sets.emplace_back();
    run.inserted = inserted;
    run.clapping = ramp(6, 1.0);
    for (int f = 0; f < 2; ++f) {
      ModeFieldSpectra& x = run.fields.emplace_back();
      x.early_amplitude = ramp(3 * 4, f + 1.0);
      x.amplitude = ramp(6 * 4, f + 2.0);
      x.image = ramp(4 * 4, f + 3.0);
      x.inserted_amplitude = ramp(6 * inserted.size(), -1.0);
      x.inserted_frequency = ramp(inserted.size(), 1e3);
    }
  }
  return r;
}

class ModeFile : public ScratchDirectoryTest {};

TEST_F(ModeFile, RealizationReadsBackExactly) {
  const ModeRealizationRecord r = small_realization();
  write_mode_realization_file(file("r.h5"), r);
  const ModeRealizationRecord back = read_mode_realization_file(file("r.h5"));
  EXPECT_EQ(back.input_toml, r.input_toml);
  EXPECT_EQ(back.fields, r.fields);
  EXPECT_EQ(back.summary.seed, 4);
  EXPECT_EQ(back.summary.relax.coordination_number, 10.5);
  EXPECT_EQ(back.layers, 8);
  EXPECT_EQ(back.bands, 4);
  EXPECT_EQ(back.dt, r.dt);
  EXPECT_EQ(back.length, r.length);
  EXPECT_EQ(back.early_time, r.early_time);
  EXPECT_EQ(back.time, r.time);
  ASSERT_EQ(back.sets.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(back.sets[s].inserted, r.sets[s].inserted);
    EXPECT_EQ(back.sets[s].clapping, r.sets[s].clapping);
    for (std::size_t f = 0; f < 2; ++f) {
      const ModeFieldSpectra &a = back.sets[s].fields[f], &b = r.sets[s].fields[f];
      EXPECT_EQ(a.early_amplitude, b.early_amplitude);
      EXPECT_EQ(a.amplitude, b.amplitude);
      EXPECT_EQ(a.image, b.image);
      EXPECT_EQ(a.inserted_amplitude, b.inserted_amplitude);
      EXPECT_EQ(a.inserted_frequency, b.inserted_frequency);
    }
  }
}

TEST_F(ModeFile, RefusesOtherFiles) {
  std::ofstream(file("torn.h5")) << "not hdf5";
  EXPECT_THROW(read_mode_realization_file(file("torn.h5")), std::runtime_error);
  RealizationRecord other;  // an ensemble's realization is not a mode realization
  other.samples = 2;
  other.layers = 1;
  other.time = {0, 1};
  other.layer_z = {0};
  other.signal = {0, 0};
  other.clapping = {0, 0};
  other.spectrum = {0, 0};
  other.dispersion = {0, 0};
  write_realization_file(file("other.h5"), other);
  EXPECT_THROW(read_mode_realization_file(file("other.h5")), std::runtime_error);
}

TEST_F(ModeFile, EnsembleLayout) {
  ModeEnsembleRecord m;
  m.granwave_version = "test";
  m.fields = {"v_z"};
  m.layers = 8;
  m.bands = 4;
  m.early_steps = 2;
  m.early_time = ramp(3, 1.0);
  m.time = ramp(6, 1.0);
  m.frequency = ramp(4, 1.0);
  m.lattice_frequency = ramp(4, 1e4);
  m.realizations.resize(2);
  ModeSetAverage& a = m.sets.emplace_back();
  a.inserted = {2};
  a.clapping_mean = a.clapping_stderr = ramp(6, 1.0);
  ModeFieldAverage& x = a.fields.emplace_back();
  x.early_amplitude_mean = x.early_amplitude_stderr = x.early_scaled = ramp(12, 1.0);
  x.amplitude_mean = x.amplitude_stderr = x.scaled = ramp(24, 1.0);
  x.image_mean = x.image_stderr = ramp(16, 1.0);
  x.inserted_amplitude_mean = x.inserted_amplitude_stderr = ramp(6, 1.0);
  x.inserted_frequency_mean = x.inserted_frequency_stderr = {5e3};
  a.has_rates = true;
  a.rates.decay = 1.5e9;
  a.rates.into = a.rates.into_stderr = ramp(4, 1e6);
  a.rates_per_realization.assign(2, a.rates);
  m.superposition = {ramp(16, 2.0)};
  m.has_linear_growth = true;
  m.linear_growth.inserted = {2};
  m.linear_growth.c_i = {7e4};
  m.linear_growth.c_i_stderr = {1e3};
  m.linear_growth.c_hat = 3.5e4;
  m.linear_growth.c_hat_per_realization = {3e4, 4e4};
  m.linear_growth.c_hat_stderr_per_realization = {1e3, 1e3};
  write_mode_ensemble_file(file("m.h5"), m);

  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(file("m.h5"), H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_string_attribute(f.get(), "kind"), "granwave_modes");
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "complete"), 1);
  const h5::Group g = h5::open_group(f.get(), "modes");
  EXPECT_EQ(h5::read_dataset<double>(g.get(), "wavelength"),
            (std::vector<double>{8, 4, 8. / 3, 2}));
  const h5::Group set = h5::open_group(g.get(), "set_00");
  EXPECT_EQ(h5::read_string_attribute(set.get(), "label"), "2");
  const h5::Group rates = h5::open_group(set.get(), "rates");
  EXPECT_EQ(h5::read_double_attribute(rates.get(), "decay"), 1.5e9);
  const h5::Group per = h5::open_group(rates.get(), "per_realization");
  std::vector<hsize_t> dims;
  h5::read_dataset<double>(per.get(), "into", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 4}));
  const h5::Group growth = h5::open_group(g.get(), "linear_growth");
  EXPECT_EQ(h5::read_double_attribute(growth.get(), "c_hat"), 3.5e4);
  const h5::Group sup = h5::open_group(g.get(), "superposition");
  const h5::Group vz = h5::open_group(sup.get(), "v_z");
  h5::read_dataset<double>(vz.get(), "image", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{4, 4}));
}

}  // namespace
}  // namespace granwave
