// Damaged checkpoints and packing files read under mpirun on 2, 3 and 4 ranks, every rank
// reading only its slab's rows: refused on every rank count with exit status 2 naming the
// file and the dataset, whether the damage lies in one rank's rows (the last particle, or
// the last contact entry, of the top slab) or in the whole state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "cli/damage_support.hpp"

namespace granwave::cli_test {
namespace {

constexpr int kTimeoutSeconds = 120;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

Outcome run_on_ranks(const TempDir& dir, int ranks, const std::vector<std::string>& args) {
  const std::string launcher = "timeout " + std::to_string(kTimeoutSeconds) +
                               " env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                               shell_quote(GRANWAVE_MPIEXEC) + " -n " + std::to_string(ranks) +
                               " --oversubscribe";
  return run_launched(dir, launcher, args);
}

struct Damage {
  std::string object;
  Edit edit;
};

class DamagedOnRanks : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    input_ = dir_->write("in.toml", reference_input());
    run_ = dir_->path("run.h5");
    packing_ = dir_->path("packing.h5");
    Outcome o = run_granwave(*dir_, {"run", input_, "--out", run_, "--set", "packing.layers=20",
                                     "--set", "output.checkpoint_every=5", "--set",
                                     "output.progress=false", "--set", "run.duration=1e-4"});
    ASSERT_EQ(o.status, 0) << o;
    o = run_granwave(*dir_, {"relax", input_, "--out", packing_, "--set", "packing.layers=12",
                             "--set", "output.progress=false"});
    ASSERT_EQ(o.status, 0) << o;
  }
  static void TearDownTestSuite() { delete dir_; }

  Outcome resume_damaged(const Edit& edit) const {
    const std::string copy = copy_of(*dir_, run_, "damaged_run.h5");
    damage(copy, edit);
    return run_on_ranks(*dir_, GetParam(),
                        {"run", input_, "--out", copy, "--resume", "--set", "packing.layers=20",
                         "--set", "output.checkpoint_every=5", "--set", "output.progress=false",
                         "--set", "run.duration=2e-4"});
  }
  Outcome run_from_damaged(const Edit& edit) const {
    const std::string copy = copy_of(*dir_, packing_, "damaged_packing.h5");
    damage(copy, edit);
    const std::string out = dir_->path("from_packing.h5");
    fs::remove(out);
    return run_on_ranks(*dir_, GetParam(),
                        {"run", input_, "--out", out, "--set", "packing.type=file", "--set",
                         "packing.path=" + copy, "--set", "relax.enabled=false", "--set",
                         "run.duration=2e-5", "--set", "output.progress=false"});
  }

  static TempDir* dir_;
  static std::string input_, run_, packing_;
};
TempDir* DamagedOnRanks::dir_ = nullptr;
std::string DamagedOnRanks::input_, DamagedOnRanks::run_, DamagedOnRanks::packing_;

template <class T>
Edit change_last(const std::string& group, const std::string& name, T value, int width = 1) {
  return change_dataset<T>(group, name, [=](auto& v) { v[v.size() - width] = value; });
}

TEST_P(DamagedOnRanks, UndamagedFilesAreRead) {
  EXPECT_EQ(resume_damaged([](hid_t) {}).status, 0);
  EXPECT_EQ(run_from_damaged([](hid_t) {}).status, 0);
}

TEST_P(DamagedOnRanks, DamagedCheckpointIsRefusedNamingTheDataset) {
  const std::vector<Damage> cases = {
      {"/checkpoint/id",
       change_dataset<std::int64_t>("checkpoint", "id",
                                    [](auto& v) { std::fill(v.begin(), v.end(), 0); })},
      {"/checkpoint/velocity", change_last<double>("checkpoint", "velocity", kNaN)},
      {"/checkpoint/layer",
       change_dataset<std::int32_t>("checkpoint", "layer", [](auto& v) { v[0] += 1000; })},
      {"/checkpoint/partner_id", change_last<std::int64_t>("checkpoint", "partner_id", 99999999)},
      {"/checkpoint/layer",
       change_dataset<std::int32_t>("checkpoint", "layer",
                                    [](auto& v) { std::fill(v.begin(), v.end(), 0); })},
  };
  for (const Damage& c : cases) {
    SCOPED_TRACE(c.object);
    expect_file_error(resume_damaged(c.edit), dir_->path("damaged_run.h5"), c.object);
  }
}

TEST_P(DamagedOnRanks, DamagedPackingFileIsRefusedNamingTheDataset) {
  const std::vector<Damage> cases = {
      {"/packing/state/radius", change_last<double>("packing/state", "radius", kNaN)},
      {"/packing/state/partner_id", change_dataset<std::int64_t>("packing/state", "partner_id",
                                                                 [](auto& v) { v[0] = 99999999; })},
      {"/packing/state/position", change_last<double>("packing/state", "position", -1e300, 3)},
      {"/packing/state/owner_id", change_last<std::int64_t>("packing/state", "owner_id", 0)},
  };
  for (const Damage& c : cases) {
    SCOPED_TRACE(c.object);
    expect_file_error(run_from_damaged(c.edit), dir_->path("damaged_packing.h5"), c.object);
  }
}

INSTANTIATE_TEST_SUITE_P(Ranks, DamagedOnRanks, ::testing::Values(2, 3, 4),
                         [](const auto& info) { return std::to_string(info.param) + "_ranks"; });

}  // namespace
}  // namespace granwave::cli_test
