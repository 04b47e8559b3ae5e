// Every file says what it is (root kind and format_version); readers recognise files of
// older builds by their structure and refuse other kinds with a plain sentence.
#include "granwave/io/file_kind.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "granwave/io/ensemble_file.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

using io_test::ScratchDirectoryTest;

class FileKind : public ScratchDirectoryTest {
 protected:
  // An HDF5 file with only what `fill` puts in its root.
  std::string make(const std::string& name, void (*fill)(hid_t root)) const {
    const std::string path = file(name);
    const h5::ScopedErrorSilence silence;
    h5::File f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    fill(f.get());
    return path;
  }
  static std::string refusal(const std::string& path, std::string_view expected) {
    try {
      require_file_kind(path, expected, "`granwave analyze`");
    } catch (const FileKindError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(FileKind, RunFilesCarryKindAndVersion) {
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(2));
    writer.finish();
  }
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(path, H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_string_attribute(f.get(), "kind"), file_kind::run);
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "format_version"), 1);
  EXPECT_NO_THROW(require_file_kind(path, file_kind::run, "test"));
  EXPECT_NO_THROW(read_run_file(path));
}

TEST_F(FileKind, RealizationFilesCarryKindAndVersion) {
  RealizationRecord r;
  r.samples = 2;
  r.layers = 1;
  r.time = {0, 1};
  r.layer_z = {0};
  r.signal = r.clapping = r.spectrum = r.dispersion = {0, 0};
  write_realization_file(file("r.h5"), r);
  EXPECT_EQ(file_kind_of(file("r.h5")), file_kind::realization);
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(file("r.h5"), H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "format_version"), kFileFormatVersion);
}

TEST_F(FileKind, OlderFilesAreRecognisedByTheirStructure) {
  const std::string run =
      make("old_run.h5", [](hid_t root) { h5::open_or_create_group(root, "signals"); });
  EXPECT_EQ(file_kind_of(run), file_kind::run);
  EXPECT_NO_THROW(require_file_kind(run, file_kind::run, "test"));
  const std::string eigen =
      make("old_eigen.h5", [](hid_t root) { h5::open_or_create_group(root, "eigen"); });
  EXPECT_EQ(file_kind_of(eigen), file_kind::eigen);
  const std::string lattice = make(
      "old_lattice.h5", [](hid_t root) { h5::write_string_attribute(root, "kind", "lattice"); });
  EXPECT_EQ(file_kind_of(lattice), file_kind::lattice);
  EXPECT_EQ(file_kind_of(make("empty.h5", [](hid_t) {})), "");
}

TEST_F(FileKind, OtherKindsAreRefusedPlainly) {
  const std::string lattice =
      make("lattice.h5", [](hid_t root) { write_file_kind(root, file_kind::lattice); });
  EXPECT_EQ(refusal(lattice, file_kind::run),
            lattice +
                " is a lattice file (kind granwave_lattice); `granwave analyze` reads run files "
                "(granwave_run)");
  // The run-file reader says the same instead of failing on a missing attribute.
  try {
    read_run_file(lattice);
    FAIL() << "no error";
  } catch (const FileKindError& e) {
    EXPECT_NE(std::string(e.what()).find("is a lattice file"), std::string::npos) << e.what();
  }
  const std::string eigen =
      make("eigen.h5", [](hid_t root) { write_file_kind(root, file_kind::eigen); });
  EXPECT_NE(refusal(eigen, file_kind::run).find("is an eigen file (kind granwave_eigen)"),
            std::string::npos);
  const std::string none = make("none.h5", [](hid_t) {});
  EXPECT_NE(refusal(none, file_kind::run).find("is an HDF5 file of no granwave kind"),
            std::string::npos);
  std::ofstream(file("text.h5")) << "not hdf5";
  EXPECT_NE(refusal(file("text.h5"), file_kind::run).find("is not an HDF5 file"),
            std::string::npos);
}

TEST_F(FileKind, NewerFormatVersionsAreRefused) {
  const std::string path = make("newer.h5", [](hid_t root) {
    h5::write_string_attribute(root, "kind", file_kind::run);
    h5::write_int_attribute(root, "format_version", kFileFormatVersion + 1);
  });
  EXPECT_NE(refusal(path, file_kind::run).find("newer than this build reads"), std::string::npos);
}

}  // namespace
}  // namespace granwave
