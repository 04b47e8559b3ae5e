// [units]: an input in the thesis's reduced units (Table 4.1: mm, mg, 100 us) is read as
// the SI values of the table's last column; SI values typed into it are refused.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <fstream>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::load_error;
using test_support::TempDir;

// Relative closeness: the factors are products of powers of 1e-3, 1e-6 and 1e-4.
::testing::AssertionResult Near(double value, double expected) {
  if (std::abs(value - expected) <= 1e-12 * std::abs(expected))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << value << " is not " << expected;
}

// Thesis Table 4.1 in reduced units (k1 = 0.5 k2, kc = 0.2 k2, kt = 0.2 k2, gamma_t =
// 0.2 gamma, gamma_b = 4 gamma, gamma_br = gamma), its time step and a wall at p = 1.
constexpr const char* kTable41 = R"([units]
system = "reduced"

[particles]
density = 2

[packing]
type = "random_loose"
radius = 0.005
velocity_std = 0.01
periodic = []
[packing.polydispersity]
distribution = "gaussian"
std_dev = 0.0007213
min_radius = 0.003
max_radius = 0.0075

[contact]
normal = "luding"
k1 = 2.5
k2 = 5
kc = 1
phi_f = 0.05
kt = 1
mu_s = 1
mu_d = 1
gamma_n = 5e-5
gamma_t = 1e-5

[background]
gamma_b = 2e-4
gamma_br = 5e-5

[walls.x_lower]
kc = 100
[walls.x_upper]
control = "pressure"
pressure = 1
pressure_final = 1e-5
ramp_time = 12.5
mass = 0.01
[walls.z_lower]
[walls.z_upper]

[source]
type = "wall_cosine"
wall = "z_lower"
wall_amplitude = 1e-7
period = 3e-3
velocity = [0, 0, 1]

[run]
dt = 5e-6
duration = 1

[output]
interval = 1e-3

[eigen]
f_max = 2

[analysis]
window = 0.5
)";

TEST(ReducedUnits, Table41ConvertsToItsSIColumn) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kTable41));
  EXPECT_EQ(in.units.system, "reduced");
  EXPECT_TRUE(Near(in.packing.radius, 5e-6));
  EXPECT_TRUE(Near(in.particles.density, 2000.0));
  EXPECT_TRUE(Near(in.contact.parameters["k2"], 500.0));
  EXPECT_TRUE(Near(in.contact.parameters["k1"], 250.0));
  EXPECT_TRUE(Near(in.contact.parameters["kc"], 100.0));
  EXPECT_TRUE(Near(in.contact.parameters["kt"], 100.0));
  EXPECT_TRUE(Near(in.contact.parameters["gamma_n"], 5e-7));
  EXPECT_TRUE(Near(in.contact.parameters["gamma_t"], 1e-7));
  EXPECT_TRUE(Near(in.background.gamma_b, 2e-6));
  EXPECT_TRUE(Near(in.background.gamma_br, 5e-7));
  // Dimensionless keys stay as written.
  EXPECT_EQ(in.contact.parameters["phi_f"], 0.05);
  EXPECT_EQ(in.contact.parameters["mu_s"], 1.0);
  // Time 1 = 1e-4 s; stress 1 = 1e5 Pa; length 1 = 1e-3 m; velocity 1 = 10 m/s.
  EXPECT_TRUE(Near(in.run.duration, 1e-4));
  EXPECT_TRUE(Near(*in.run.dt, 5e-10));
  EXPECT_TRUE(Near(in.output.interval, 1e-7));
  EXPECT_TRUE(Near(in.source.period, 3e-7));
  EXPECT_TRUE(Near(in.analysis.window, 5e-5));
  EXPECT_TRUE(Near(in.eigen.f_max, 2e4));  // Hz: 1 / (100 us)
  const WallInput& pressure_wall = in.walls.wall[1];
  EXPECT_TRUE(Near(pressure_wall.pressure, 1e5));
  EXPECT_TRUE(Near(*pressure_wall.pressure_final, 1.0));
  EXPECT_TRUE(Near(pressure_wall.ramp_time, 1.25e-3));
  EXPECT_TRUE(Near(pressure_wall.mass, 1e-8));
  EXPECT_TRUE(Near(*in.walls.wall[0].kc, 1e4));  // k_c^wall / k2 = 20
  EXPECT_TRUE(Near(in.source.wall_amplitude, 1e-10));
  EXPECT_TRUE(Near(in.source.velocity[2], 10.0));
  EXPECT_EQ(in.source.velocity[0], 0.0);
  EXPECT_TRUE(Near(in.packing.velocity_std, 0.1));
  EXPECT_TRUE(Near(in.packing.polydispersity.std_dev, 7.213e-7));
  EXPECT_TRUE(Near(in.packing.polydispersity.min_radius, 3e-6));
  EXPECT_TRUE(Near(in.packing.polydispersity.max_radius, 7.5e-6));
}

TEST(ReducedUnits, KeysLeftOutKeepTheirSIDefaults) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", "[units]\nsystem = \"reduced\"\n[packing]\nradius = 0.5\n"));
  EXPECT_EQ(in.particles.density, ParticlesInput{}.density);
  EXPECT_EQ(in.packing.overlap, PackingInput{}.overlap);
  EXPECT_EQ(in.contact.parameters["kn"], LawParameters{}["kn"]);
  EXPECT_TRUE(Near(in.packing.radius, 5e-4));
}

TEST(ReducedUnits, OtherUnitSizes) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml",
                                        "[units]\nsystem = \"reduced\"\nlength = 1e-2\nmass = "
                                        "1e-3\ntime = 1e-3\n[contact]\nkn = 3\n[packing]\nradius "
                                        "= 0.1\n[source]\nangular_velocity = [0, 0, 2]\n"));
  EXPECT_TRUE(Near(in.contact.parameters["kn"], 3e3));  // 3 g / ms^2
  EXPECT_TRUE(Near(in.packing.radius, 1e-3));
  EXPECT_TRUE(Near(in.source.angular_velocity[2], 2e3));
  EXPECT_EQ(in.units.length, 1e-2);  // the unit sizes themselves are SI
}

TEST(ReducedUnits, OverridesAreInTheInputsUnits) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kTable41),
                              {"particles.density=3", "walls.x_upper.pressure=10"});
  EXPECT_TRUE(Near(in.particles.density, 3000.0));
  EXPECT_TRUE(Near(in.walls.wall[1].pressure, 1e6));
  const Input switched =
      load_input(dir.write("si.toml", "[packing]\nradius = 0.005\n"), {"units.system=reduced"});
  EXPECT_TRUE(Near(switched.packing.radius, 5e-6));
}

TEST(ReducedUnits, AnSIInputIsNotTouched) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", "[units]\nsystem = \"si\"\n[packing]\nradius = 0.005\n"));
  EXPECT_EQ(in.packing.radius, 0.005);
}

// The stored input is SI (the file contract), says in a comment how it was written, and
// reads back as the same input.
TEST(ReducedUnits, TheRecordIsSIAndReadsBackToTheSameInput) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kTable41));
  EXPECT_EQ(in.toml_text.rfind("# Written in reduced units (units.length = 0.001 m, "
                               "units.mass = 1e-06 kg, units.time = 0.0001 s)",
                               0),
            0u)
      << in.toml_text;
  const toml::table stored = toml::parse(in.toml_text);
  EXPECT_FALSE(stored["units"]);
  EXPECT_TRUE(Near(stored["particles"]["density"].value_or(0.0), 2000.0));
  EXPECT_TRUE(Near(stored["walls"]["x_upper"]["pressure"].value_or(0.0), 1e5));

  const Input again = load_input(dir.write("again.toml", in.toml_text));
  EXPECT_EQ(again.units.system, "si");
  EXPECT_EQ(again.packing.radius, in.packing.radius);
  EXPECT_EQ(again.contact.parameters["k2"], in.contact.parameters["k2"]);
  EXPECT_EQ(again.walls.wall[1].pressure, in.walls.wall[1].pressure);
  EXPECT_TRUE(trajectory_differences(in.toml_text, again.toml_text).empty());
}

TEST(ReducedUnits, AResumeWithTheSameInputComparesEqual) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", kTable41);
  EXPECT_EQ(load_input(file).toml_text, load_input(file).toml_text);
  const std::vector<std::string> d = trajectory_differences(
      load_input(file).toml_text, load_input(file, {"units.time=2e-4"}).toml_text);
  EXPECT_FALSE(d.empty());  // another time unit is another trajectory
}

TEST(ReducedUnits, RangeErrorsQuoteTheValueAsWrittenAndInSI) {
  const TempDir dir;
  const InputError error = load_error(dir.write(
      "in.toml", "[units]\nsystem = \"reduced\"\n[packing]\nradius = 0.005\noverlap = 0.01\n"));
  EXPECT_EQ(error.key(), "packing.overlap");
  EXPECT_EQ(error.line(), 5);
  EXPECT_TRUE(Contains(error.what(),
                       "must be < packing.radius (5e-06), got floating-point 0.01 in reduced "
                       "units, 1e-05 in SI"));
}

struct MixedCase {
  const char* name;
  const char* toml;  // after the [units] lines, so the bad key is on line 4
  const char* key;
  const char* message;
};
void PrintTo(const MixedCase& c, std::ostream* os) { *os << c.name; }
class MixedSystems : public ::testing::TestWithParam<MixedCase> {};

TEST_P(MixedSystems, AnSIValueInAReducedInputIsRefused) {
  const TempDir dir;
  const MixedCase& c = GetParam();
  const InputError error =
      load_error(dir.write("in.toml", std::string("[units]\nsystem = \"reduced\"\n") + c.toml));
  EXPECT_EQ(error.key(), c.key);
  EXPECT_EQ(error.line(), 4);
  EXPECT_TRUE(Contains(error.what(), c.message));
  EXPECT_TRUE(Contains(error.what(), "it looks like an SI value in an input in reduced units"));
}

INSTANTIATE_TEST_SUITE_P(
    Units, MixedSystems,
    ::testing::Values(
        MixedCase{"SI density", "[particles]\ndensity = 2000.0\n", "particles.density",
                  "is 2e+06 kg/m^3 in SI (2000 x 1000 kg/m^3 per reduced unit), outside [100, "
                  "30000] kg/m^3 (grain materials, from cork to osmium)"},
        MixedCase{"density too low", "[particles]\ndensity = 0.01\n", "particles.density",
                  "is 10 kg/m^3 in SI"},
        MixedCase{"SI radius", "[packing]\nradius = 5e-6\n", "packing.radius", "is 5e-09 m in SI"},
        MixedCase{"huge radius", "[packing]\nradius = 5000.0\n", "packing.radius", "is 5 m in SI"},
        MixedCase{"SI cut", "[packing.polydispersity]\nmin_radius = 1e-6\n",
                  "packing.polydispersity.min_radius", "is 1e-09 m in SI"},
        MixedCase{"SI wall pressure", "[walls.z_upper]\npressure = 1e6\n", "walls.z_upper.pressure",
                  "is 1e+11 Pa in SI"}));

TEST(Units, UnitSizesMustBePositive) {
  const TempDir dir;
  for (const char* key : {"length", "mass", "time"}) {
    const InputError error = load_error(
        dir.write("in.toml", std::string("[units]\nsystem = \"reduced\"\n") + key + " = 0.0\n"));
    EXPECT_EQ(error.key(), std::string("units.") + key);
    EXPECT_EQ(error.line(), 3);
    EXPECT_TRUE(Contains(error.what(), "must be > 0"));
  }
  const InputError negative =
      load_error(dir.write("n.toml", "[units]\nsystem = \"reduced\"\ntime = -1e-4\n"));
  EXPECT_EQ(negative.key(), "units.time");
}

TEST(Units, AnSIInputHasNoUnitSizes) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[units]\nlength = 1e-3\n"));
  EXPECT_EQ(error.key(), "units.length");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(Contains(error.what(), "is read only with units.system = \"reduced\""));
  const InputError set = load_error(dir.write("b.toml", ""), {"units.mass=1e-6"});
  EXPECT_EQ(set.key(), "units.mass");
  EXPECT_TRUE(Contains(set.what(), "(from --set units.mass=1e-6)"));
}

TEST(Units, UnknownSystemIsRefused) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[units]\nsystem = \"cgs\"\n"));
  EXPECT_EQ(error.key(), "units.system");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(Contains(error.what(), "must be one of \"si\", \"reduced\""));
}

// The TOML block after `marker` in docs/input-reference.md.
std::string documented_example(const std::string& marker) {
  std::ifstream doc(std::string(GRANWAVE_SOURCE_DIR) + "/docs/input-reference.md");
  std::string line, block;
  bool after_marker = false, inside = false;
  while (std::getline(doc, line)) {
    if (line.find(marker) != std::string::npos) after_marker = true;
    if (!after_marker) continue;
    if (line.rfind("```", 0) == 0) {
      if (inside) return block;
      inside = true;
      continue;
    }
    if (inside) block += line + "\n";
  }
  ADD_FAILURE() << "no TOML block after '" << marker << "' in docs/input-reference.md";
  return block;
}

TEST(ReducedUnits, TheDocumentedSinteringInputReadsAsTable41InSI) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", documented_example("<!-- reduced-units example")));
  EXPECT_TRUE(Near(in.particles.density, 2000.0));
  EXPECT_TRUE(Near(in.packing.radius, 5e-6));
  EXPECT_EQ(in.packing.nx * in.packing.ny * in.packing.layers, 1728);
  EXPECT_TRUE(Near(in.contact.parameters["k2"], 500.0));
  EXPECT_TRUE(Near(in.contact.parameters["gamma_n"], 5e-7));
  EXPECT_EQ(in.contact.parameters["kc"], 0.0);
  EXPECT_TRUE(Near(*in.walls.wall[0].kc, 20.0 * in.contact.parameters["k2"]));
  for (std::size_t upper : {1u, 3u, 5u}) {
    EXPECT_EQ(in.walls.wall[upper].control, "pressure");
    EXPECT_TRUE(Near(in.walls.wall[upper].pressure, 1e6));
  }
  for (std::size_t lower : {0u, 2u, 4u}) EXPECT_EQ(in.walls.wall[lower].control, "fixed");
  EXPECT_TRUE(Near(*in.run.dt, 5e-10));
  EXPECT_TRUE(Near(in.output.interval, 1e-6));
}

}  // namespace
}  // namespace granwave
