// Snapshots in the run file and the XDMF sidecar that points ParaView at them.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

class SnapshotTest : public io_test::ScratchDirectoryTest {};

SnapshotRecord sample_snapshot(double time, std::size_t particles) {
  SnapshotRecord snapshot;
  snapshot.time = time;
  for (std::size_t i = 0; i < particles; ++i) {
    snapshot.id.push_back(static_cast<std::int64_t>(10 + i));
    snapshot.radius.push_back(1e-3 + 1e-6 * i);
    for (int k = 0; k < 3; ++k) {
      snapshot.position.push_back(time + i + 0.25 * k);
      snapshot.velocity.push_back(-1.0 * i - k);
      snapshot.angular_velocity.push_back(0.5 * i * k);
      snapshot.force.push_back(1e-3 * (i + k));
    }
  }
  return snapshot;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> found;
  const std::regex expression(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), expression);
       it != std::sregex_iterator(); ++it) {
    found.push_back((*it)[1].str());
  }
  return found;
}

TEST_F(SnapshotTest, SnapshotsAreStoredInCallOrder) {
  const std::string path = file("run.h5");
  const SnapshotRecord first = sample_snapshot(0.0, 3);
  const SnapshotRecord second = sample_snapshot(1.5e-4, 2);
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(2));
    writer.write_snapshot(first);
    writer.write_snapshot(second);
    writer.finish();
  }
  EXPECT_EQ(read_run_file(path).n_snapshots, 2);

  const h5::ScopedErrorSilence silence;
  h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  h5::Group group = h5::open_group(h5::open_group(file.get(), "snapshots").get(), "000001");
  EXPECT_EQ(h5::read_double_attribute(group.get(), "time"), second.time);
  std::vector<hsize_t> dims;
  EXPECT_EQ(h5::read_dataset<double>(group.get(), "position", &dims), second.position);
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(h5::read_dataset<double>(group.get(), "velocity"), second.velocity);
  EXPECT_EQ(h5::read_dataset<double>(group.get(), "angular_velocity"), second.angular_velocity);
  EXPECT_EQ(h5::read_dataset<double>(group.get(), "force"), second.force);
  EXPECT_EQ(h5::read_dataset<double>(group.get(), "radius"), second.radius);
  EXPECT_EQ(h5::read_dataset<std::int64_t>(group.get(), "id"), second.id);
  EXPECT_EQ(h5::read_dataset<std::int64_t>(group.get(), "connectivity"),
            (std::vector<std::int64_t>{0, 1}));
}

TEST_F(SnapshotTest, ConnectivityIsSharedWhileTheParticleCountStays) {
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
    writer.write_snapshot(sample_snapshot(0.0, 3));
    writer.write_snapshot(sample_snapshot(1e-4, 3));
    writer.write_snapshot(sample_snapshot(2e-4, 5));
    writer.finish();
  }
  const h5::ScopedErrorSilence silence;
  h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  // Hard links to one dataset share its raw data, so they report the same file offset.
  auto object_of = [&](const char* name) {
    h5::Dataset dataset(H5Dopen2(file.get(), name, H5P_DEFAULT));
    EXPECT_TRUE(dataset) << name;
    return H5Dget_offset(dataset.get());
  };
  EXPECT_EQ(object_of("/snapshots/000000/connectivity"),
            object_of("/snapshots/000001/connectivity"));
  EXPECT_NE(object_of("/snapshots/000001/connectivity"),
            object_of("/snapshots/000002/connectivity"));
  h5::Group third = h5::open_group(h5::open_group(file.get(), "snapshots").get(), "000002");
  EXPECT_EQ(h5::read_dataset<std::int64_t>(third.get(), "connectivity"),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4}));
}

TEST_F(SnapshotTest, XdmfSidecarReferencesTheSnapshotDatasets) {
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(2));
    writer.write_snapshot(sample_snapshot(0.0, 4));
    writer.write_snapshot(sample_snapshot(2.5e-4, 4));
  }
  const std::string xdmf_path = path + ".xdmf";
  ASSERT_TRUE(std::filesystem::exists(xdmf_path));
  EXPECT_FALSE(std::filesystem::exists(xdmf_path + ".tmp"));
  const std::string xdmf = read_text(xdmf_path);

  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(matches(xdmf, "TopologyType=\"(Polyvertex)\"").size(), 2u);
  EXPECT_NE(xdmf.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_EQ(matches(xdmf, "NumberOfElements=\"([0-9]+)\""), (std::vector<std::string>{"4", "4"}));
  EXPECT_EQ(matches(xdmf, "<Time Value=\"([^\"]+)\""),
            (std::vector<std::string>{"0", "0.00025000000000000001"}));
  EXPECT_EQ(matches(xdmf, "Attribute Name=\"(\\w+)\" AttributeType=\"Vector\"").size(), 6u);
  EXPECT_EQ(matches(xdmf, "Attribute Name=\"(\\w+)\" AttributeType=\"Scalar\"").size(), 4u);

  // Every heavy-data reference names the HDF5 file relative to the sidecar and an
  // existing dataset in it.
  const std::vector<std::string> references = matches(xdmf, ">\\s*([^<>]+?)\\s*</DataItem>");
  ASSERT_EQ(references.size(), 14u);
  EXPECT_EQ(references.front(), "run.h5:/snapshots/000000/connectivity");
  EXPECT_EQ(references[1], "run.h5:/snapshots/000000/position");
  EXPECT_EQ(references.back(), "run.h5:/snapshots/000001/id");
  const h5::ScopedErrorSilence silence;
  h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  for (const std::string& reference : references) {
    const std::size_t colon = reference.find(':');
    ASSERT_NE(colon, std::string::npos) << reference;
    EXPECT_EQ(reference.substr(0, colon), "run.h5");
    const std::string dataset = reference.substr(colon + 1);
    EXPECT_GT(H5Lexists(file.get(), dataset.c_str(), H5P_DEFAULT), 0) << dataset;
  }
}

TEST_F(SnapshotTest, EmptySnapshotStaysOutOfTheSidecar) {
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
    writer.write_snapshot(sample_snapshot(0.0, 0));
    writer.write_snapshot(sample_snapshot(1e-4, 2));
    writer.finish();
  }
  EXPECT_EQ(read_run_file(path).n_snapshots, 2);
  const std::string xdmf = read_text(path + ".xdmf");
  EXPECT_EQ(xdmf.find("/snapshots/000000/"), std::string::npos);
  EXPECT_NE(xdmf.find("run.h5:/snapshots/000001/position"), std::string::npos);
}

}  // namespace
}  // namespace granwave
