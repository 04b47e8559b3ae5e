// Files that open but hold what no granwave writer produces: every reader refuses them with
// exit 2, naming the file and the dataset, and never crashes or writes a complete output.
// The damage is done with the HDF5 C API to copies of real files (issue 15, cases 3 and 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "cli/damage_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- analyze on a damaged run file -----------------------------------------------------

class DamagedRunFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const std::string input = dir_->write("in.toml", reference_input());
    run_ = dir_->path("run.h5");
    const Outcome o =
        run_granwave(*dir_, {"run", input, "--out", run_, "--set", "packing.layers=40", "--set",
                             "run.duration=2.5e-4", "--set", "output.progress=false"});
    ASSERT_EQ(o.status, 0) << o;
  }
  static void TearDownTestSuite() { delete dir_; }

  Outcome analyze_damaged(const Edit& edit) {
    const std::string copy = copy_of(*dir_, run_, "damaged.h5");
    damage(copy, edit);
    return run_granwave(*dir_, {"analyze", copy, "--set", "analysis.fit_layers=[5,30]"});
  }
  std::string damaged() const { return dir_->path("damaged.h5"); }

  static TempDir* dir_;
  static std::string run_;
};
TempDir* DamagedRunFile::dir_ = nullptr;
std::string DamagedRunFile::run_;

TEST_F(DamagedRunFile, UndamagedCopyIsAnalysed) {
  EXPECT_EQ(analyze_damaged([](hid_t) {}).status, 0);
}

// Raw corruption (issue 15, case 3: "random byte flips"): 16 flipped bits anywhere in the
// file. The reader either refuses the file (exit 2, it names it) or, where the flips hit
// bytes it does not read, analyses it; it never crashes or calls it a runtime failure.
TEST_F(DamagedRunFile, RandomByteFlipsAreRefusedOrMissed) {
  std::ifstream in(run_, std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  int refused = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::mt19937 random(seed);
    std::string bytes = original;
    for (int k = 0; k < 16; ++k)
      bytes[random() % bytes.size()] ^= static_cast<char>(1u << (random() % 8));
    const std::string copy = dir_->write("flipped.h5", bytes);
    const Outcome o = run_granwave(*dir_, {"analyze", copy, "--out", dir_->path("flipped.a.h5")});
    EXPECT_TRUE(o.exited) << "seed " << seed << ": " << o;
    EXPECT_TRUE(o.status == 0 || o.status == 2) << "seed " << seed << ": " << o;
    if (o.status == 2) {
      ++refused;
      EXPECT_TRUE(Contains(o.err, copy)) << o;
    }
  }
  EXPECT_GT(refused, 0);  // the flips do reach metadata the reader checks
}

TEST_F(DamagedRunFile, ContactNamingAnUnknownParticle) {
  const Outcome o = analyze_damaged(
      change_dataset<std::int64_t>("packing/contacts", "pairs", [](auto& v) { v[7] = 1000000; }));
  expect_file_error(o, damaged(), "/packing/contacts/pairs");
  EXPECT_TRUE(Contains(o.err, "1000000")) << o;
}

TEST_F(DamagedRunFile, FieldOfTheWrongWidth) {
  const Outcome o = analyze_damaged([](hid_t file) {
    h5::Group s = h5::open_group(file, "signals");
    std::vector<hsize_t> dims;
    std::vector<double> v = h5::read_dataset<double>(s.get(), "v_z", &dims);
    v.resize(dims[0] * (dims[1] - 1));
    h5::write_dataset<double>(s.get(), "v_z", std::span<const double>(v), {dims[0], dims[1] - 1});
  });
  expect_file_error(o, damaged(), "/signals/v_z");
}

TEST_F(DamagedRunFile, IntegerTime) {
  const Outcome o = analyze_damaged([](hid_t file) {
    h5::Group s = h5::open_group(file, "signals");
    std::vector<hsize_t> dims;
    const std::vector<double> t = h5::read_dataset<double>(s.get(), "time", &dims);
    const std::vector<std::int64_t> whole(t.size(), 1);
    h5::write_dataset<std::int64_t>(s.get(), "time", std::span<const std::int64_t>(whole), dims);
  });
  expect_file_error(o, damaged(), "/signals/time");
}

TEST_F(DamagedRunFile, TimeRunningBackwards) {
  const Outcome o = analyze_damaged(
      change_dataset<double>("signals", "time", [](auto& v) { std::swap(v[3], v[4]); }));
  expect_file_error(o, damaged(), "/signals/time");
  EXPECT_TRUE(Contains(o.err, "not increasing")) << o;
}

TEST_F(DamagedRunFile, NotANumberInTheAnalysedField) {
  const Outcome o =
      analyze_damaged(change_dataset<double>("signals", "v_z", [](auto& v) { v[200] = kNaN; }));
  expect_file_error(o, damaged(), "/signals/v_z");
}

TEST_F(DamagedRunFile, LayerBeyondTheBar) {
  const Outcome o = analyze_damaged(
      change_dataset<std::int32_t>("packing", "layer", [](auto& v) { v[0] += 1000; }));
  expect_file_error(o, damaged(), "/packing/layer");
}

TEST_F(DamagedRunFile, LayerPositionsNotIncreasing) {
  // Was a runtime failure deep in the spectral ratio ("dx must be > 0").
  const Outcome o =
      analyze_damaged(change_dataset<double>("signals", "layer_z", [](auto& v) { v[3] = v[2]; }));
  expect_file_error(o, damaged(), "/signals/layer_z");
}

// ---- --resume from a damaged checkpoint --------------------------------------------------

class DamagedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    input_ = dir_.write("in.toml", reference_input());
    out_ = dir_.path("run.h5");
    const Outcome o = run_granwave(
        dir_, with_common({"run", input_, "--out", out_, "--set", "run.duration=1e-4"}));
    ASSERT_EQ(o.status, 0) << o;
  }
  std::vector<std::string> with_common(std::vector<std::string> args) const {
    for (const char* s :
         {"packing.layers=20", "output.checkpoint_every=5", "output.progress=false"}) {
      args.push_back("--set");
      args.push_back(s);
    }
    return args;
  }
  Outcome resume_damaged(const Edit& edit) {
    damage(out_, edit);
    return run_granwave(dir_, with_common({"run", input_, "--out", out_, "--set",
                                           "run.duration=2e-4", "--resume"}));
  }

  TempDir dir_;
  std::string input_, out_;
};

TEST_F(DamagedCheckpoint, UndamagedResumes) {
  EXPECT_EQ(resume_damaged([](hid_t) {}).status, 0);
}

TEST_F(DamagedCheckpoint, AllIdsZero) {
  const Outcome o = resume_damaged(change_dataset<std::int64_t>(
      "checkpoint", "id", [](auto& v) { std::fill(v.begin(), v.end(), 0); }));
  expect_file_error(o, out_, "/checkpoint/id");
  // The refused resume leaves the first run's result as it was.
  EXPECT_TRUE(claims_complete(out_));
}

TEST_F(DamagedCheckpoint, LayersShifted) {
  const Outcome o = resume_damaged(change_dataset<std::int32_t>("checkpoint", "layer", [](auto& v) {
    for (auto& l : v) l += 1000;
  }));
  expect_file_error(o, out_, "/checkpoint/layer");
}

TEST_F(DamagedCheckpoint, NegativeStep) {
  const Outcome o = resume_damaged([](hid_t file) {
    h5::Group g = h5::open_group(file, "checkpoint");
    h5::write_int64_attribute(g.get(), "step", -10);
  });
  expect_file_error(o, out_, "/checkpoint");
  EXPECT_TRUE(Contains(o.err, "step")) << o;
}

TEST_F(DamagedCheckpoint, EveryLayerLabelZero) {
  const Outcome o = resume_damaged(change_dataset<std::int32_t>(
      "checkpoint", "layer", [](auto& v) { std::fill(v.begin(), v.end(), 0); }));
  expect_file_error(o, out_, "/checkpoint/layer");
}

TEST_F(DamagedCheckpoint, ParticleFarOutsideTheBox) {
  const Outcome o = resume_damaged(
      change_dataset<double>("checkpoint", "position", [](auto& v) { v[0] = -1e300; }));
  expect_file_error(o, out_, "/checkpoint/position");
}

TEST_F(DamagedCheckpoint, MissingDatasetIsAFileErrorNotARuntimeFailure) {
  const Outcome o = resume_damaged(delete_dataset("checkpoint", "history"));
  expect_file_error(o, out_, "/checkpoint");
  EXPECT_TRUE(Contains(o.err, "history")) << o;
}

TEST_F(DamagedCheckpoint, SignalThatCannotGrowIsAFileError) {
  // Rewritten in contiguous storage (as another tool might): was a runtime failure when the
  // resume cut the series back.
  const Outcome o = resume_damaged(change_dataset<double>("signals", "v_z", [](auto&) {}));
  expect_file_error(o, out_, "/signals/v_z");
  EXPECT_TRUE(Contains(o.err, "unlimited length")) << o;
}

TEST_F(DamagedCheckpoint, NotANumberVelocity) {
  const Outcome o = resume_damaged(
      change_dataset<double>("checkpoint", "velocity", [](auto& v) { v[5] = kNaN; }));
  expect_file_error(o, out_, "/checkpoint/velocity");
}

// ---- a run from a damaged packing file ---------------------------------------------------

class DamagedPacking : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    input_ = dir_->write("in.toml", reference_input());
    packing_ = dir_->path("packing.h5");
    const Outcome o = run_granwave(*dir_, {"relax", input_, "--out", packing_, "--set",
                                           "packing.layers=12", "--set", "output.progress=false"});
    ASSERT_EQ(o.status, 0) << o;
  }
  static void TearDownTestSuite() { delete dir_; }

  Outcome run_from_damaged(const Edit& edit) {
    const std::string copy = copy_of(*dir_, packing_, "damaged.h5");
    damage(copy, edit);
    const std::string out = dir_->path("run.h5");
    fs::remove(out);
    const Outcome o =
        run_granwave(*dir_, {"run", input_, "--out", out, "--set", "packing.type=file", "--set",
                             "packing.path=" + copy, "--set", "relax.enabled=false", "--set",
                             "run.duration=2e-5", "--set", "output.progress=false"});
    EXPECT_FALSE(claims_complete(out));
    return o;
  }
  std::string damaged() const { return dir_->path("damaged.h5"); }
  static Edit state(const std::string& name, std::function<void(std::vector<double>&)> change) {
    return change_dataset<double>("packing/state", name, std::move(change));
  }

  static TempDir* dir_;
  static std::string input_, packing_;
};
TempDir* DamagedPacking::dir_ = nullptr;
std::string DamagedPacking::input_, DamagedPacking::packing_;

TEST_F(DamagedPacking, UndamagedRuns) {
  const std::string out = dir_->path("run.h5");
  const Outcome o =
      run_granwave(*dir_, {"run", input_, "--out", out, "--set", "packing.type=file", "--set",
                           "packing.path=" + packing_, "--set", "relax.enabled=false", "--set",
                           "run.duration=2e-5", "--set", "output.progress=false"});
  EXPECT_EQ(o.status, 0) << o;
}

TEST_F(DamagedPacking, EachDamageIsRefusedNamingTheDataset) {
  struct Case {
    std::string object;
    Edit edit;
  };
  const std::vector<Case> cases = {
      {"/packing/state/radius", state("radius", [](auto& v) { v[3] = kNaN; })},
      {"/packing/state/radius", state("radius", [](auto& v) { v[3] = -v[3]; })},
      {"/packing/state/position", state("position", [](auto& v) { v[4] = kNaN; })},
      {"/packing/state/inv_mass", state("inv_mass",
                                        [](auto& v) {
                                          for (auto& x : v)
                                            if (x > 0) x = std::numeric_limits<double>::infinity();
                                        })},
      {"/packing/state/id",
       change_dataset<std::int64_t>("packing/state", "id",
                                    [](auto& v) { std::fill(v.begin(), v.end(), 0); })},
      {"/packing/state/layer",
       change_dataset<std::int32_t>("packing/state", "layer", [](auto& v) { v[1] += 1000; })},
      {"/packing/state/partner_id", change_dataset<std::int64_t>("packing/state", "partner_id",
                                                                 [](auto& v) { v[0] = 99999999; })},
      {"/packing/state/position", state("position", [](auto& v) { v[0] = -1e300; })},
      {"/packing/state/layer",
       change_dataset<std::int32_t>("packing/state", "layer",
                                    [](auto& v) { std::fill(v.begin(), v.end(), 0); })},
      {"/packing/state", delete_dataset("packing/state", "velocity")},
      {"/packing",
       [](hid_t file) {
         h5::Group g = h5::open_group(file, "packing");
         const std::vector<double> box{kNaN, 0.0, 0.0};
         h5::write_double_array_attribute(g.get(), "box_lo", box);
       }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.object);
    expect_file_error(run_from_damaged(c.edit), damaged(), c.object);
  }
}

TEST_F(DamagedPacking, NoParticles) {
  const Outcome o = run_from_damaged([](hid_t file) {
    h5::Group g = h5::open_group(file, "packing");
    h5::Group s = h5::open_group(g.get(), "state");
    for (const std::string& name : h5::link_names(s.get())) {
      std::vector<hsize_t> dims;
      h5::read_dataset<double>(s.get(), name, &dims);
      dims[0] = 0;
      if (name == "id" || name == "owner_id" || name == "partner_id")
        h5::write_dataset<std::int64_t>(s.get(), name, {}, dims);
      else if (name == "layer")
        h5::write_dataset<std::int32_t>(s.get(), name, {}, dims);
      else if (name == "fixed" || name == "touching")
        h5::write_dataset<std::uint8_t>(s.get(), name, {}, dims);
      else
        h5::write_dataset<double>(s.get(), name, {}, dims);
    }
  });
  expect_file_error(o, damaged(), "/packing/state/id");
}

}  // namespace
}  // namespace granwave::cli_test
