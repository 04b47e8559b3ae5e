// The range rules: one bad value per case, each reported against its own key and line.
#include <gtest/gtest.h>

#include <ostream>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::load_error;
using test_support::StartsWith;
using test_support::TempDir;

// One bad value per case; each must be reported against its own key and line.
struct RangeCase {
  const char* toml;  // the bad key is on line 2
  const char* key;
  const char* message;
};

// Names the case in test listings by its table and bad line, quotes dropped (the default
// prints its bytes, addresses included, which change from build to build).
void PrintTo(const RangeCase& c, std::ostream* os) {
  for (const char* ch = c.toml; *ch; ++ch)
    if (*ch != '"') *os << (*ch == '\n' ? ' ' : *ch);
}

class RangeRules : public ::testing::TestWithParam<RangeCase> {};

TEST_P(RangeRules, AreReportedAgainstTheKey) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", GetParam().toml));
  EXPECT_EQ(error.key(), GetParam().key);
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(Contains(error.what(), GetParam().message));
  EXPECT_TRUE(StartsWith(error.what(), error.file() + ":2: key '" + GetParam().key + "': "));
}

INSTANTIATE_TEST_SUITE_P(
    Input, RangeRules,
    ::testing::Values(
        RangeCase{"[packing]\nradius = 0.0\n", "packing.radius", "must be > 0"},
        RangeCase{"[packing]\nnx = 0\n", "packing.nx", "must be >= 1"},
        RangeCase{"[packing]\nny = -3\n", "packing.ny", "must be >= 1"},
        RangeCase{"[packing]\nlayers = 1\n", "packing.layers", "must be >= 2"},
        RangeCase{"[packing]\noverlap = 1e-3\n", "packing.overlap", "must be < packing.radius"},
        RangeCase{"[packing]\noverlap = -1e-9\n", "packing.overlap", "must be >= 0"},
        RangeCase{"[packing]\nperiodic = [\"x\", \"x\"]\n", "packing.periodic", "listed twice"},
        RangeCase{"[packing]\nperiodic = [\"w\"]\n", "packing.periodic", "\"x\", \"y\" or \"z\""},
        RangeCase{"[packing]\nfixed_layers = [0, 200]\nlayers = 200\n", "packing.fixed_layers",
                  "entry 200 is outside [-200, 199] for packing.layers = 200"},
        RangeCase{"[packing]\nfixed_layers = [-201]\n", "packing.fixed_layers", "[-200, 199]"},
        RangeCase{"[packing]\norientation = \"y\"\n", "packing.orientation",
                  "must be one of \"z\", \"x\""},
        RangeCase{"[packing]\norientation = \"x\"\ntype = \"random_loose\"\n",
                  "packing.orientation", "must be \"z\" unless packing.type = \"fcc\""},
        RangeCase{"[packing.polydispersity]\nhalf_width = 1e-3\n",
                  "packing.polydispersity.half_width", "must be < packing.radius"},
        RangeCase{"[packing.polydispersity]\nseed = -1\n", "packing.polydispersity.seed",
                  "must be >= 0"},
        RangeCase{"[packing.polydispersity]\ndistribution = \"gauss\"\n",
                  "packing.polydispersity.distribution", "must be one of \"uniform\""},
        RangeCase{"[contact]\nkn = 0\n", "contact.kn", "must be > 0"},
        RangeCase{"[contact]\nkh = -1.0\n", "contact.kh", "must be > 0"},
        RangeCase{"[contact]\ngamma_n = -0.1\n", "contact.gamma_n", "must be >= 0"},
        RangeCase{"[contact]\nkt = -1\n", "contact.kt", "must be >= 0"},
        RangeCase{"[contact]\nmu_s = 0.3\nmu_d = 0.4\n", "contact.mu_s", "must be >= contact.mu_d"},
        RangeCase{"[contact]\nmu_d = -0.1\nmu_s = 0.0\n", "contact.mu_d", "must be >= 0"},
        RangeCase{"[contact]\nk2 = 1.0\nk1 = 2.0\nnormal = \"luding\"\nphi_f = 0.1\n", "contact.k2",
                  "must be > contact.k1"},
        RangeCase{"[contact]\nphi_f = 1.0\nnormal = \"luding\"\nk1 = 1.0\nk2 = 2.0\n",
                  "contact.phi_f", "must lie in (0, 1)"},
        RangeCase{"[contact]\nlever_arm = \"centre\"\n", "contact.lever_arm",
                  "must be one of \"contact_point\", \"radius\""},
        RangeCase{"[background]\ngamma_br = -1\n", "background.gamma_br", "must be >= 0"},
        RangeCase{"[relax]\nekin_epot_ratio = 0\n", "relax.ekin_epot_ratio", "must be > 0"},
        RangeCase{"[relax]\nforce_residual = -1e-6\n", "relax.force_residual",
                  "must lie in [0, 1)"},
        RangeCase{"[relax]\nforce_residual = 1.0\n", "relax.force_residual", "must lie in [0, 1)"},
        RangeCase{"[source]\nlayer = 200\n", "source.layer", "must lie in [0, 199]"},
        RangeCase{"[source]\nmodes = [0]\ntype = \"standing_wave\"\n", "source.modes", "[1, 100]"},
        RangeCase{"[source]\nmodes = [101]\ntype = \"standing_wave\"\n", "source.modes",
                  "[1, 100]"},
        RangeCase{"[source]\nperiod = 0.0\ntype = \"wall_cosine\"\n", "source.period",
                  "must be > 0"},
        RangeCase{"[run]\ndt = 0.0\n", "run.dt", "must be > 0"},
        RangeCase{"[run]\nduration = -1.0\n", "run.duration", "must be > 0"},
        RangeCase{"[output]\ninterval = 1e-8\n[run]\ndt = 2e-7\n", "output.interval",
                  "must be >= run.dt"},
        RangeCase{"[output]\nsnapshot_every = -1\n", "output.snapshot_every", "must be >= 0"},
        RangeCase{"[neighbor]\nskin = -1e-4\n", "neighbor.skin", "must be >= 0"},
        RangeCase{"[run]\ndt = inf\n", "run.dt", "must be a finite number"},
        RangeCase{"[eigen]\nmethod = \"lanczos\"\n", "eigen.method", "must be one of"},
        RangeCase{"[eigen]\nkpm_moments = 1\n", "eigen.kpm_moments", "must be >= 2"},
        RangeCase{"[eigen]\nf_max = 10.0\nf_min = 20.0\nmethod = \"interval\"\n", "eigen.f_max",
                  "must be > eigen.f_min"},
        RangeCase{"[eigen]\ndos_estimator = \"lanczos\"\n", "eigen.dos_estimator",
                  "must be one of"}));

}  // namespace
}  // namespace granwave
