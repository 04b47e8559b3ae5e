// Layout details of the run file (units, field order, types) and error reporting.
#include "granwave/io/hdf5_io.hpp"

#include <gtest/gtest.h>
#include <hdf5_hl.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "granwave/io/run_file.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

class Hdf5LayoutTest : public io_test::ScratchDirectoryTest {};

std::string units_of(hid_t parent, const std::string& name) {
  h5::Dataset dataset(H5Dopen2(parent, name.c_str(), H5P_DEFAULT));
  EXPECT_TRUE(dataset) << name;
  return h5::read_string_attribute(dataset.get(), "units");
}

TEST_F(Hdf5LayoutTest, SignalsCarryUnitsAndFieldOrder) {
  const std::string path = file("run.h5");
  { RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(3)); }
  const h5::ScopedErrorSilence silence;
  h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  h5::Group signals = h5::open_group(file.get(), "signals");
  EXPECT_EQ(units_of(signals.get(), "time"), "s");
  EXPECT_EQ(units_of(signals.get(), "layer_z"), "m");
  EXPECT_EQ(units_of(signals.get(), "u_x"), "m");
  EXPECT_EQ(units_of(signals.get(), "v_z"), "m/s");
  EXPECT_EQ(units_of(signals.get(), "w_y"), "rad/s");
  EXPECT_EQ(units_of(signals.get(), "ekin"), "J");
  EXPECT_EQ(units_of(signals.get(), "sigma_xz"), "Pa");
  h5::Group global = h5::open_group(signals.get(), "global");
  EXPECT_EQ(units_of(global.get(), "epot"), "J");
  EXPECT_EQ(units_of(global.get(), "n_contacts"), "1");
  EXPECT_EQ(units_of(global.get(), "clapping"), "1");
  EXPECT_EQ(h5::read_string_attribute(signals.get(), "global_fields"),
            "ekin,epot,coordination_number,n_contacts,clapping");

  // The per-layer fields grow along time: [0, L] now, unlimited first axis.
  h5::Dataset u_x(H5Dopen2(signals.get(), "u_x", H5P_DEFAULT));
  EXPECT_EQ(h5::dataset_dims(u_x.get()), (std::vector<hsize_t>{0, 3}));
  h5::Dataspace space(H5Dget_space(u_x.get()));
  hsize_t maximum[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), nullptr, maximum);
  EXPECT_EQ(maximum[0], H5S_UNLIMITED);
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "complete"), 0);
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "mpi_ranks"), 3);
}

// /signals/time and /signals/layer are dimension scales attached to every series (so that
// netCDF readers name the axes), and stay attached when a reopened file grows.
TEST_F(Hdf5LayoutTest, SignalsHaveDimensionScales) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(3);
  { RunFileWriter writer(path, io_test::test_header(), layout); }
  {
    auto writer = RunFileWriter::reopen(path, 0, 0);
    const std::size_t values = layout.layer_fields.size() * 3;
    writer->append_sample(0.5, std::vector<double>(values, 1.0),
                          std::vector<double>(layout.global_fields.size(), 2.0));
    writer->finish();
  }
  const h5::ScopedErrorSilence silence;
  h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  h5::Group signals = h5::open_group(file.get(), "signals");
  const auto open = [](hid_t parent, const char* name) {
    return h5::Dataset(H5Dopen2(parent, name, H5P_DEFAULT));
  };
  h5::Dataset time = open(signals.get(), "time"), layer = open(signals.get(), "layer");
  EXPECT_GT(H5DSis_scale(time.get()), 0);
  EXPECT_GT(H5DSis_scale(layer.get()), 0);
  EXPECT_EQ(h5::read_dataset<std::int32_t>(signals.get(), "layer"),
            (std::vector<std::int32_t>{0, 1, 2}));
  for (const std::string& name : layout.layer_fields) {
    h5::Dataset field = open(signals.get(), name.c_str());
    EXPECT_GT(H5DSis_attached(field.get(), time.get(), 0), 0) << name;
    EXPECT_GT(H5DSis_attached(field.get(), layer.get(), 1), 0) << name;
    EXPECT_EQ(h5::read_string_attribute(field.get(), "coordinates"), "layer_z");
    EXPECT_EQ(h5::dataset_dims(field.get()), (std::vector<hsize_t>{1, 3}));
  }
  h5::Dataset layer_z = open(signals.get(), "layer_z");
  EXPECT_GT(H5DSis_attached(layer_z.get(), layer.get(), 0), 0);
  h5::Group global = h5::open_group(signals.get(), "global");
  for (const std::string& name : layout.global_fields) {
    h5::Dataset series = open(global.get(), name.c_str());
    EXPECT_GT(H5DSis_attached(series.get(), time.get(), 0), 0) << name;
  }
}

TEST_F(Hdf5LayoutTest, ReaderDiscoversFieldsWithoutOrderAttribute) {
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(2));
    writer.finish();
  }
  {  // as a file from another writer would be: no order lists
    h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(file);
    h5::Group signals = h5::open_group(file.get(), "signals");
    ASSERT_GE(H5Adelete(signals.get(), "layer_fields"), 0);
    ASSERT_GE(H5Adelete(signals.get(), "global_fields"), 0);
  }
  const RunFileContents contents = read_run_file(path);
  std::vector<std::string> expected = io_test::spec_layout(2).layer_fields;
  std::sort(expected.begin(), expected.end());  // discovered in name order
  EXPECT_EQ(contents.layer_fields, expected);
  EXPECT_EQ(contents.global_fields.size(), 5u);
  EXPECT_EQ(contents.layer_data.size(), expected.size());
}

TEST_F(Hdf5LayoutTest, ReadsFixedLengthStringAttributes) {
  const std::string path = file("strings.h5");
  h5::File file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  ASSERT_TRUE(file);
  h5::Datatype type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), 8);
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  h5::Dataspace scalar(H5Screate(H5S_SCALAR));
  h5::Attribute attribute(
      H5Acreate2(file.get(), "fixed", type.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT));
  const char value[8] = {'a', 'b', 'c', '\0', '\0', '\0', '\0', '\0'};
  ASSERT_GE(H5Awrite(attribute.get(), type.get(), value), 0);
  attribute.reset();  // HDF5 would keep serving an attribute that is still open
  EXPECT_EQ(h5::read_string_attribute(file.get(), "fixed"), "abc");
  h5::write_string_attribute(file.get(), "fixed", "replaced");  // rewriting is allowed
  EXPECT_EQ(h5::read_string_attribute(file.get(), "fixed"), "replaced");
}

TEST_F(Hdf5LayoutTest, ErrorsNameTheFileQuietly) {
  const std::string missing = file("does_not_exist.h5");
  ::testing::internal::CaptureStderr();
  try {
    (void)read_run_file(missing);
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(missing), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("open"), std::string::npos) << error.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // no HDF5 error stack dump

  // A parent "directory" that is a regular file cannot hold the run file.
  const std::string blocker = file("plain_file");
  std::ofstream(blocker) << "x";
  EXPECT_THROW(RunFileWriter(blocker + "/run.h5", io_test::test_header(), io_test::spec_layout(1)),
               std::runtime_error);
}

TEST_F(Hdf5LayoutTest, CreatesTheOutputDirectory) {
  const std::string path = file("results/nested/run.h5");
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
    writer.finish();
  }
  EXPECT_TRUE(read_run_file(path).complete);
}

}  // namespace
}  // namespace granwave
