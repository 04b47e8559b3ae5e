// Continuing a run file with RunFileWriter::reopen, from its /checkpoint.
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "granwave/io/checkpoint.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

class ReopenTest : public io_test::ScratchDirectoryTest {};

// Sample t of a run: `generation` tells the first run's values from the continued run's.
void append_sample(RunFileWriter& writer, const SignalLayout& layout, std::size_t t,
                   int generation) {
  std::vector<double> layer_values;
  for (std::size_t f = 0; f < layout.layer_fields.size(); ++f) {
    for (std::size_t l = 0; l < layout.layer_z.size(); ++l) {
      layer_values.push_back(io_test::layer_value(t, f, l) + 1000.0 * generation);
    }
  }
  std::vector<double> global_values;
  for (std::size_t g = 0; g < layout.global_fields.size(); ++g) {
    global_values.push_back(io_test::global_value(t, g) + 1000.0 * generation);
  }
  writer.append_sample(2.0e-7 * t, layer_values, global_values);
}

SnapshotRecord snapshot(double time, std::size_t particles) {
  SnapshotRecord s;
  s.time = time;
  for (std::size_t i = 0; i < particles; ++i) {
    s.id.push_back(static_cast<std::int64_t>(i));
    s.radius.push_back(1e-3);
    for (int c = 0; c < 3; ++c) {
      s.position.push_back(time + i + c);
      s.velocity.push_back(-time);
      s.angular_velocity.push_back(0.5 * c);
      s.force.push_back(1e-3 * i);
    }
  }
  return s;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    ++count;
  }
  return count;
}

TEST_F(ReopenTest, ContinuesTheFileFromTheCheckpoint) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(3);
  CheckpointRecord checkpoint;  // the state after sample 5, before the second snapshot
  checkpoint.step = 600;
  checkpoint.time = 1.0e-6;
  checkpoint.samples_written = 6;
  checkpoint.snapshots_written = 1;
  checkpoint.id = {3};
  checkpoint.layer = {0};
  checkpoint.fixed = {0};
  checkpoint.radius = checkpoint.mass = checkpoint.inertia = {1.0};
  checkpoint.inv_mass = checkpoint.inv_inertia = {1.0};
  checkpoint.position = checkpoint.velocity = checkpoint.angular_velocity = {0.0, 0.0, 0.0};
  checkpoint.force = checkpoint.torque = checkpoint.position0 = checkpoint.rotation = {0, 0, 0};
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    for (std::size_t t = 0; t < 10; ++t) {
      append_sample(writer, layout, t, 0);
      if (t == 0) writer.write_snapshot(snapshot(0.0, 4));
      if (t == 5) write_checkpoint(writer, checkpoint);
      if (t == 8) writer.write_snapshot(snapshot(1.6e-6, 4));  // after the checkpoint
    }
    writer.write_perf({10, 4, 1.0, 40.0, "scalar", {}, {}});
    writer.finish();  // a complete file can be continued too
  }
  const CheckpointRecord state = read_checkpoint(path);
  {
    auto writer = RunFileWriter::reopen(path, state.samples_written, state.snapshots_written);
    EXPECT_FALSE(read_run_file(path).complete);
    for (std::size_t t = 6; t < 10; ++t) append_sample(*writer, layout, t, 1);
    writer->write_snapshot(snapshot(1.8e-6, 4));
    writer->finish();
  }
  const RunFileContents contents = read_run_file(path);
  EXPECT_TRUE(contents.complete);
  EXPECT_EQ(contents.input_toml, io_test::test_header().input_toml);
  EXPECT_EQ(contents.perf.steps, 0);  // the first run's /perf is gone
  ASSERT_EQ(contents.time.size(), 10u);
  ASSERT_EQ(contents.layer_fields, layout.layer_fields);
  ASSERT_EQ(contents.global_fields, layout.global_fields);
  const std::size_t layers = layout.layer_z.size();
  for (std::size_t t = 0; t < 10; ++t) {
    const int generation = t < 6 ? 0 : 1;
    EXPECT_EQ(contents.time[t], 2.0e-7 * t);
    for (std::size_t f = 0; f < layout.layer_fields.size(); ++f) {
      for (std::size_t l = 0; l < layers; ++l) {
        EXPECT_EQ(contents.layer_data[f][t * layers + l],
                  io_test::layer_value(t, f, l) + 1000.0 * generation);
      }
    }
    for (std::size_t g = 0; g < layout.global_fields.size(); ++g) {
      EXPECT_EQ(contents.global_data[g][t], io_test::global_value(t, g) + 1000.0 * generation);
    }
  }
  EXPECT_EQ(contents.n_snapshots, 2);
  EXPECT_EQ(read_checkpoint(path).step, checkpoint.step);  // kept for a second restart

  const h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  const h5::Group second = h5::open_group(file.get(), "snapshots/000001");
  EXPECT_EQ(h5::read_double_attribute(second.get(), "time"), 1.8e-6);  // the new one
  // Same particle count as the kept snapshot: connectivity is shared as in one run.
  auto offset_of = [&](const char* name) {
    const h5::Dataset dataset(H5Dopen2(file.get(), name, H5P_DEFAULT));
    EXPECT_TRUE(dataset) << name;
    return H5Dget_offset(dataset.get());
  };
  EXPECT_EQ(offset_of("/snapshots/000000/connectivity"),
            offset_of("/snapshots/000001/connectivity"));

  const std::string xdmf = read_text(path + ".xdmf");
  EXPECT_EQ(count_of(xdmf, "<Grid Name=\"snapshot_"), 2u);
  // The sidecar lists the kept snapshot and the new one, not the one cut off.
  std::vector<double> times;
  const std::regex time_value("<Time Value=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), time_value);
       it != std::sregex_iterator(); ++it) {
    times.push_back(std::stod((*it)[1].str()));
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 1.8e-6}));
}

TEST_F(ReopenTest, WithoutFinishLeavesAnIncompleteCutFile) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(2);
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    for (std::size_t t = 0; t < 5; ++t) append_sample(writer, layout, t, 0);
    writer.write_snapshot(snapshot(0.0, 2));
    writer.write_perf({5, 2, 1.0, 10.0, "scalar", {}, {}});
    writer.finish();
  }
  RunFileWriter::reopen(path, 2, 0).reset();
  const RunFileContents contents = read_run_file(path);
  EXPECT_FALSE(contents.complete);
  EXPECT_EQ(contents.time, (std::vector<double>{0.0, 2.0e-7}));
  EXPECT_EQ(contents.global_data[0].size(), 2u);
  EXPECT_EQ(contents.n_snapshots, 0);
  EXPECT_EQ(contents.perf.steps, 0);
  EXPECT_EQ(count_of(read_text(path + ".xdmf"), "<Grid Name=\"snapshot_"), 0u);
}

TEST_F(ReopenTest, RefusesToKeepMoreThanTheFileHas) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(2);
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    for (std::size_t t = 0; t < 3; ++t) append_sample(writer, layout, t, 0);
    writer.write_snapshot(snapshot(0.0, 2));
    writer.finish();
  }
  EXPECT_THROW(RunFileWriter::reopen(path, 4, 0), std::runtime_error);
  EXPECT_THROW(RunFileWriter::reopen(path, 1, 2), std::runtime_error);
  EXPECT_THROW(RunFileWriter::reopen(path, -1, 0), std::invalid_argument);
  EXPECT_THROW(RunFileWriter::reopen(file("missing.h5"), 0, 0), std::runtime_error);
  // A refused reopen leaves the file as it was.
  const RunFileContents contents = read_run_file(path);
  EXPECT_TRUE(contents.complete);
  EXPECT_EQ(contents.time.size(), 3u);
  EXPECT_EQ(contents.n_snapshots, 1);
}

}  // namespace
}  // namespace granwave
