// What analyze derives from the bar's length, the settings tag, and the analysis file:
// analyses of other fields and settings kept, the same settings replaced, `latest`
// following the newest, a file of another kind refused, another run's analyses replaced.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/reports/analysis_report.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

TEST(AnalysisLayers, TheLongBarKeepsTheValidationRanges) {
  const DerivedLayers d = derived_analysis_layers(200, 1, "run.h5");
  EXPECT_EQ(d.fit, (std::array<int, 2>{10, 150}));
  EXPECT_EQ(d.srt, (std::array<int, 2>{10, 30}));
}

TEST(AnalysisLayers, ShorterBarsScale) {
  DerivedLayers d = derived_analysis_layers(60, 1, "run.h5");
  EXPECT_EQ(d.fit, (std::array<int, 2>{3, 45}));
  EXPECT_EQ(d.srt, (std::array<int, 2>{3, 9}));
  d = derived_analysis_layers(40, 1, "run.h5");
  EXPECT_EQ(d.fit, (std::array<int, 2>{2, 30}));
  EXPECT_EQ(d.srt, (std::array<int, 2>{2, 6}));
  // Never at or before the source, and at least 3 layers per range.
  d = derived_analysis_layers(8, 1, "run.h5");
  EXPECT_EQ(d.fit, (std::array<int, 2>{2, 6}));
  EXPECT_EQ(d.srt, (std::array<int, 2>{2, 4}));
  d = derived_analysis_layers(200, 20, "run.h5");
  EXPECT_EQ(d.fit[0], 21);
}

TEST(AnalysisLayers, TooShortABarIsRefusedNamingTheKeyAndTheLength) {
  try {
    derived_analysis_layers(6, 1, "short.h5");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "analysis.fit_layers");
    EXPECT_EQ(e.file(), "short.h5");
    EXPECT_NE(std::string(e.what()).find("the bar has 6 layers"), std::string::npos) << e.what();
  }
  // Long enough, but the source sits too near the far end to leave room.
  EXPECT_THROW(derived_analysis_layers(10, 8, "run.h5"), InputError);
}

TEST(AnalysisTag, SameSettingsSameTagOthersDiffer) {
  AnalysisInput a;
  a.fit_layers = {10, 150};
  a.srt_layers = {10, 30};
  AnalysisInput b = a;
  b.field = "v_x";  // the field is a level of its own, not part of the tag
  EXPECT_EQ(analysis_tag(a), analysis_tag(b));
  EXPECT_EQ(analysis_tag(a).size(), 8u);
  b.phi = 2.0;
  EXPECT_NE(analysis_tag(a), analysis_tag(b));
  b = a;
  b.srt_layers = {15, 30};
  EXPECT_NE(analysis_tag(a), analysis_tag(b));
}

class AnalysisFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device seed;
    dir_ = fs::temp_directory_path() /
           ("granwave-analysis-file-" + std::to_string(::getpid()) + "-" + std::to_string(seed()));
    fs::create_directories(dir_);
    path_ = (dir_ / "run.analysis.h5").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static AnalysisReport report(const std::string& field, double phi) {
    AnalysisReport r;
    r.field = field;
    r.window_samples = 1;
    r.settings.phi = phi;
    r.settings.fit_layers = {10, 150};
    r.settings.srt_layers = {10, 30};
    r.dispersion.omega0 = phi;  // to tell the analyses apart
    return r;
  }
  std::string write(const AnalysisReport& r, const std::string& input = "[run]\n",
                    bool* replaced = nullptr) const {
    return write_analysis_file(path_, {"test", "run.h5", input}, r, replaced);
  }
  // omega0 of /analysis/<field>/<tag>.
  double omega0(const std::string& group) const {
    const h5::ScopedErrorSilence silence;
    const h5::File f = h5::open_file(path_, H5F_ACC_RDONLY);
    const h5::Group g = h5::open_group(f.get(), group.substr(1) + "/dispersion");
    return h5::read_double_attribute(g.get(), "omega0");
  }
  std::vector<std::string> tags(const std::string& field) const {
    const h5::ScopedErrorSilence silence;
    const h5::File f = h5::open_file(path_, H5F_ACC_RDONLY);
    const h5::Group g = h5::open_group(f.get(), "analysis/" + field);
    return h5::link_names(g.get());
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(AnalysisFile, RootAttributesSayWhatItIs) {
  const std::string group = write(report("v_z", 4.0));
  EXPECT_EQ(group, "/analysis/v_z/" + analysis_tag(report("v_z", 4.0).settings));
  EXPECT_EQ(file_kind_of(path_), file_kind::analysis);
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(path_, H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "format_version"), kFileFormatVersion);
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "complete"), 1);
  EXPECT_EQ(h5::read_string_attribute(f.get(), "run_file"), "run.h5");
  EXPECT_EQ(h5::read_string_attribute(f.get(), "input"), "[run]\n");
  const h5::Group g = h5::open_group(f.get(), group.substr(1));
  EXPECT_NE(h5::read_string_attribute(g.get(), "settings").find("phi = 4"), std::string::npos);
  EXPECT_FALSE(fs::exists(path_ + ".partial"));
}

TEST_F(AnalysisFile, OtherFieldsAndSettingsAreKeptTheSameReplaced) {
  const std::string z4 = write(report("v_z", 4.0));
  const std::string x4 = write(report("v_x", 4.0));
  const std::string z2 = write(report("v_z", 2.0));
  EXPECT_NE(z4, z2);
  EXPECT_EQ(omega0(z4), 4.0);
  EXPECT_EQ(omega0(x4), 4.0);
  EXPECT_EQ(omega0(z2), 2.0);
  EXPECT_EQ(tags("v_z").size(), 3u);  // two tags and latest
  EXPECT_EQ(omega0("/analysis/v_z/latest"), 2.0);
  EXPECT_EQ(omega0("/analysis/v_x/latest"), 4.0);
  // The same field and settings again: replaced in place, latest back to it.
  AnalysisReport again = report("v_z", 4.0);
  again.srt_vp_low = 1.0;
  EXPECT_EQ(write(again), z4);
  EXPECT_EQ(tags("v_z").size(), 3u);
  EXPECT_EQ(omega0("/analysis/v_z/latest"), 4.0);
  EXPECT_EQ(omega0(z2), 2.0);
  EXPECT_EQ(omega0("/analysis/v_x/latest"), 4.0);
}

TEST_F(AnalysisFile, AnotherRunsAnalysesAreReplaced) {
  write(report("v_x", 4.0));
  bool replaced = true;
  write(report("v_z", 4.0), "[run]\n", &replaced);
  EXPECT_FALSE(replaced);
  write(report("v_z", 4.0), "[run]\nduration = 1\n", &replaced);
  EXPECT_TRUE(replaced);
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(path_, H5F_ACC_RDONLY);
  const h5::Group g = h5::open_group(f.get(), "analysis");
  EXPECT_EQ(h5::link_names(g.get()), (std::vector<std::string>{"v_z"}));
}

TEST_F(AnalysisFile, AFileOfAnotherKindIsNotReplaced) {
  {
    const h5::ScopedErrorSilence silence;
    h5::File f(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    write_file_kind(f.get(), file_kind::lattice);
  }
  const auto before = fs::file_size(path_);
  try {
    write(report("v_z", 4.0));
    FAIL() << "no error";
  } catch (const FileKindError& e) {
    EXPECT_NE(std::string(e.what()).find("is a lattice file (kind granwave_lattice)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(fs::file_size(path_), before);
  EXPECT_EQ(file_kind_of(path_), file_kind::lattice);
}

}  // namespace
}  // namespace granwave
