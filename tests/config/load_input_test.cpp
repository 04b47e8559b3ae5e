// Reading valid inputs: the documented example, defaults, extension keys and --set.
#include <gtest/gtest.h>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::TempDir;

// The example of interfaces.md, "Input file (TOML)", verbatim (comments included).
constexpr const char* kInterfaceExample = R"(
[particles]
density = 2000.0                 # kg/m^3

[packing]
type = "fcc"                     # "fcc" | "file" (path = "...h5") | "random_loose"
radius = 1.0e-3                  # mean radius a0 [m]
nx = 4                           # particles per layer along x
ny = 4
layers = 200
overlap = 1.0e-6                 # uniform contact overlap delta of the lattice [m]
periodic = ["x", "y"]            # add "z" for standing waves
fixed_layers = [0, -1]           # layer indices held fixed (-1 = last); [] for none
[packing.polydispersity]         # optional
distribution = "uniform"         # radius in [a0 - half_width, a0 + half_width]
half_width = 2.0e-6              # Da [m]
seed = 1

[contact]
normal = "linear"                # "linear" | "hertz" | "luding"
kn = 1.0e5                       # N/m (linear);  kh = 4.5e7 for hertz [N/m^1.5]
gamma_n = 0.0                    # kg/s
kt = 0.0                         # tangential stiffness; 0 = frictionless
gamma_t = 0.0
mu_s = 0.5
mu_d = 0.5
# luding: k1, k2, kc, phi_f

[background]
gamma_b = 0.0
gamma_br = 0.0

[relax]                          # optional: relax before exciting
enabled = false
ekin_epot_ratio = 1.0e-7
max_time = 0.05                  # s
gamma_b = 0.5                    # temporary damping used only while relaxing

[source]
type = "velocity_pulse"          # | "layer_shift" | "standing_wave" | "wall_cosine"
layer = 1
velocity = [0.0, 0.0, 0.01]      # m/s
angular_velocity = [0.0, 0.0, 0.0]
# layer_shift: displacement = [0,0,2e-7]
# standing_wave: modes = [10] (mode numbers kappa = L/lambda), amplitude = 0.01

[run]
dt = 2.0e-7                      # s; omit for t_c/50
duration = 1.5e-3                # s

[output]
file = "results/fcc_p_wave.h5"
interval = 1.0e-6                # s between samples
)";

TEST(LoadInput, InterfaceExampleParsesToDocumentedValues) {
  const TempDir dir;
  const std::string file = dir.write("example.toml", kInterfaceExample);
  const Input in = load_input(file);

  EXPECT_EQ(in.source_file, file);
  EXPECT_DOUBLE_EQ(in.particles.density, 2000.0);
  EXPECT_EQ(in.packing.type, "fcc");
  EXPECT_DOUBLE_EQ(in.packing.radius, 1.0e-3);
  EXPECT_EQ(in.packing.nx, 4);
  EXPECT_EQ(in.packing.ny, 4);
  EXPECT_EQ(in.packing.layers, 200);
  EXPECT_DOUBLE_EQ(in.packing.overlap, 1.0e-6);
  EXPECT_EQ(in.packing.periodic, (std::array<bool, 3>{true, true, false}));
  EXPECT_EQ(in.packing.fixed_layers, (std::vector<int>{0, -1}));
  EXPECT_TRUE(in.packing.polydispersity.enabled);
  EXPECT_EQ(in.packing.polydispersity.distribution, "uniform");
  EXPECT_DOUBLE_EQ(in.packing.polydispersity.half_width, 2.0e-6);
  EXPECT_EQ(in.packing.polydispersity.seed, 1u);
  EXPECT_EQ(in.contact.normal, "linear");
  EXPECT_DOUBLE_EQ(in.contact.parameters["kn"], 1.0e5);
  EXPECT_DOUBLE_EQ(in.contact.parameters["gamma_n"], 0.0);
  EXPECT_DOUBLE_EQ(in.contact.parameters["kt"], 0.0);
  EXPECT_DOUBLE_EQ(in.contact.parameters["gamma_t"], 0.0);
  EXPECT_DOUBLE_EQ(in.contact.parameters["mu_s"], 0.5);
  EXPECT_DOUBLE_EQ(in.contact.parameters["mu_d"], 0.5);
  EXPECT_DOUBLE_EQ(in.background.gamma_b, 0.0);
  EXPECT_DOUBLE_EQ(in.background.gamma_br, 0.0);
  EXPECT_FALSE(in.relax.enabled);
  EXPECT_DOUBLE_EQ(in.relax.ekin_epot_ratio, 1.0e-7);
  EXPECT_DOUBLE_EQ(in.relax.max_time, 0.05);
  EXPECT_DOUBLE_EQ(in.relax.gamma_b, 0.5);
  EXPECT_EQ(in.source.type, "velocity_pulse");
  EXPECT_EQ(in.source.layer, 1);
  EXPECT_EQ(in.source.velocity, (std::array<double, 3>{0.0, 0.0, 0.01}));
  EXPECT_EQ(in.source.angular_velocity, (std::array<double, 3>{0.0, 0.0, 0.0}));
  ASSERT_TRUE(in.run.dt.has_value());
  EXPECT_DOUBLE_EQ(*in.run.dt, 2.0e-7);
  EXPECT_DOUBLE_EQ(in.run.duration, 1.5e-3);
  EXPECT_EQ(in.output.file, "results/fcc_p_wave.h5");
  EXPECT_DOUBLE_EQ(in.output.interval, 1.0e-6);
}

TEST(LoadInput, EmptyFileGivesTheHeaderDefaults) {
  const TempDir dir;
  const Input in = load_input(dir.write("empty.toml", ""));
  const Input defaults;
  EXPECT_EQ(in.packing.type, defaults.packing.type);
  EXPECT_EQ(in.packing.layers, defaults.packing.layers);
  EXPECT_EQ(in.packing.periodic, defaults.packing.periodic);
  EXPECT_EQ(in.packing.fixed_layers, defaults.packing.fixed_layers);
  EXPECT_FALSE(in.packing.polydispersity.enabled);
  EXPECT_DOUBLE_EQ(in.contact.parameters["kn"], defaults.contact.parameters["kn"]);
  EXPECT_DOUBLE_EQ(in.contact.parameters["kh"], defaults.contact.parameters["kh"]);
  EXPECT_FALSE(in.source.layer.has_value());
  EXPECT_FALSE(in.run.dt.has_value());
  EXPECT_FALSE(in.neighbor.skin.has_value());
  EXPECT_EQ(in.output.file, defaults.output.file);
  EXPECT_TRUE(in.output.progress);
  // Derived from the bar's length by analyze: the stored input must not fix them.
  EXPECT_FALSE(in.analysis.fit_layers.has_value());
  EXPECT_FALSE(in.analysis.srt_layers.has_value());
  EXPECT_EQ(in.toml_text.find("fit_layers"), std::string::npos) << in.toml_text;
  EXPECT_EQ(in.toml_text.find("srt_layers"), std::string::npos) << in.toml_text;
  EXPECT_NE(in.toml_text.find("dispersion_layers"), std::string::npos) << in.toml_text;
}

TEST(LoadInput, ExplicitAnalysisLayersAreStored) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", "[analysis]\nfit_layers = [4, 30]\nsrt_layers = [4, 9]\n"));
  ASSERT_TRUE(in.analysis.fit_layers.has_value());
  EXPECT_EQ(*in.analysis.fit_layers, (std::vector<int>{4, 30}));
  EXPECT_EQ(*in.analysis.srt_layers, (std::vector<int>{4, 9}));
  EXPECT_NE(in.toml_text.find("fit_layers = [ 4, 30 ]"), std::string::npos) << in.toml_text;
}

TEST(LoadInput, OrientationIsRecordedOnlyWhenTheCrystalIsTurned) {
  // The default "z" stays out of the effective input, so older run files read the same.
  const TempDir dir;
  const Input plain = load_input(dir.write("plain.toml", "[packing]\nnx = 4\n"));
  EXPECT_EQ(plain.packing.orientation, "z");
  EXPECT_EQ(plain.toml_text.find("orientation"), std::string::npos) << plain.toml_text;
  const Input turned = load_input(dir.write("turned.toml", "[packing]\norientation = \"x\"\n"));
  EXPECT_EQ(turned.packing.orientation, "x");
  EXPECT_NE(turned.toml_text.find("orientation = 'x'"), std::string::npos) << turned.toml_text;
  EXPECT_EQ(load_input(dir.write("again.toml", turned.toml_text)).packing.orientation, "x");
}

TEST(LoadInput, IntegerIsAcceptedWhereAFloatIsExpected) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", "[particles]\ndensity = 2500\n"));
  EXPECT_DOUBLE_EQ(in.particles.density, 2500.0);
}

TEST(LoadInput, ReadsTheExtensionKeys) {
  const TempDir dir;
  const std::string file = dir.write("ext.toml", R"(
[packing]
periodic = ["z", "x", "y"]
fixed_layers = []
[contact]
normal = "luding"
kh = 3.0e7
k1 = 1.0e5
k2 = 5.0e5
kc = 1.0e4
phi_f = 0.05
[source]
type = "layer_shift"
layer = 0
displacement = [0, 0, 2e-7]
amplitude = -0.02
period = 3e-4
[run]
allow_large_dt = true
[neighbor]
skin = 1e-4
[output]
snapshot_every = 10
progress = false
)");
  const Input in = load_input(file);
  EXPECT_EQ(in.packing.periodic, (std::array<bool, 3>{true, true, true}));
  EXPECT_TRUE(in.packing.fixed_layers.empty());
  EXPECT_EQ(in.contact.normal, "luding");
  EXPECT_DOUBLE_EQ(in.contact.parameters["kh"], 3.0e7);
  EXPECT_DOUBLE_EQ(in.contact.parameters["k1"], 1.0e5);
  EXPECT_DOUBLE_EQ(in.contact.parameters["k2"], 5.0e5);
  EXPECT_DOUBLE_EQ(in.contact.parameters["kc"], 1.0e4);
  EXPECT_DOUBLE_EQ(in.contact.parameters["phi_f"], 0.05);
  EXPECT_EQ(in.source.type, "layer_shift");
  EXPECT_EQ(in.source.layer, 0);
  EXPECT_EQ(in.source.displacement, (std::array<double, 3>{0.0, 0.0, 2e-7}));
  EXPECT_DOUBLE_EQ(in.source.amplitude, -0.02);
  EXPECT_DOUBLE_EQ(in.source.period, 3e-4);
  EXPECT_TRUE(in.run.allow_large_dt);
  ASSERT_TRUE(in.neighbor.skin.has_value());
  EXPECT_DOUBLE_EQ(*in.neighbor.skin, 1e-4);
  EXPECT_EQ(in.output.snapshot_every, 10);
  EXPECT_FALSE(in.output.progress);
}

TEST(LoadInput, PackingFileThatExistsIsAccepted) {
  const TempDir dir;
  const std::string packing = dir.write("packing.h5", "not really HDF5");
  const Input in =
      load_input(dir.write("in.toml", "[packing]\ntype = \"file\"\npath = \"" + packing + "\"\n"));
  EXPECT_EQ(in.packing.type, "file");
  EXPECT_EQ(in.packing.path, packing);
}

TEST(Overrides, NestedNumber) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", kInterfaceExample), {"contact.kn=2e5", "packing.nx = 8"});
  EXPECT_DOUBLE_EQ(in.contact.parameters["kn"], 2e5);
  EXPECT_EQ(in.packing.nx, 8);
}

TEST(Overrides, BareWordIsAStringAndArraysWork) {
  const TempDir dir;
  const Input in = load_input(
      dir.write("in.toml", kInterfaceExample),
      {"source.type=standing_wave", "source.modes=[8,10]", "packing.periodic=[\"x\",\"y\",\"z\"]"});
  EXPECT_EQ(in.source.type, "standing_wave");
  EXPECT_EQ(in.source.modes, (std::vector<int>{8, 10}));
  EXPECT_EQ(in.packing.periodic, (std::array<bool, 3>{true, true, true}));
}

TEST(Overrides, QuotedAndBareStringsAgree) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "");
  EXPECT_EQ(load_input(file, {"output.file=\"a/b.h5\""}).output.file, "a/b.h5");
  EXPECT_EQ(load_input(file, {"output.file=a/b.h5"}).output.file, "a/b.h5");
}

TEST(Overrides, BooleansAndLaterOverridesWin) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kInterfaceExample),
                              {"relax.enabled=true", "contact.kn=3e5", "contact.kn=4e5"});
  EXPECT_TRUE(in.relax.enabled);
  EXPECT_DOUBLE_EQ(in.contact.parameters["kn"], 4e5);
}

TEST(Overrides, CreateMissingTables) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", "[particles]\ndensity = 2000.0\n"),
                              {"packing.polydispersity.half_width=1e-6", "neighbor.skin=2e-4"});
  EXPECT_TRUE(in.packing.polydispersity.enabled);
  EXPECT_DOUBLE_EQ(in.packing.polydispersity.half_width, 1e-6);
  ASSERT_TRUE(in.neighbor.skin.has_value());
  EXPECT_DOUBLE_EQ(*in.neighbor.skin, 2e-4);
}

TEST(Overrides, CanSwitchOffPolydispersityOfTheFile) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", kInterfaceExample), {"packing.polydispersity.enabled=false"});
  EXPECT_FALSE(in.packing.polydispersity.enabled);
}

TEST(Overrides, ReplaceAWholeTable) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", kInterfaceExample), {"packing={nx = 2, layers = 10}"});
  EXPECT_EQ(in.packing.nx, 2);
  EXPECT_EQ(in.packing.layers, 10);
  EXPECT_EQ(in.packing.ny, PackingInput{}.ny);  // the file's [packing] is gone
}

TEST(TomlText, HoldsTheOverridesAndReadsBackToTheSameInput) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kInterfaceExample),
                              {"contact.kn=2e5", "source.type=standing_wave", "source.modes=[8]"});
  EXPECT_NE(in.toml_text.find("standing_wave"), std::string::npos);

  const Input again = load_input(dir.write("again.toml", in.toml_text));
  EXPECT_EQ(again.contact.parameters["kn"], in.contact.parameters["kn"]);
  EXPECT_EQ(again.source.type, "standing_wave");
  EXPECT_EQ(again.source.modes, in.source.modes);
  EXPECT_EQ(again.run.dt, in.run.dt);
  EXPECT_EQ(again.packing.overlap, in.packing.overlap);  // bit-exact round trip
  EXPECT_EQ(again.packing.polydispersity.half_width, in.packing.polydispersity.half_width);
  EXPECT_EQ(again.toml_text, in.toml_text);
}

}  // namespace
}  // namespace granwave
