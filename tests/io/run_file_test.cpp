// Round trips of the run file through RunFileWriter and read_run_file.
#include "granwave/io/run_file.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "io/io_test_support.hpp"

namespace granwave {
namespace {

using io_test::global_value;
using io_test::layer_value;

class RunFileTest : public io_test::ScratchDirectoryTest {
 protected:
  // Appends samples [first, first + count) with the known values.
  static void append_samples(RunFileWriter& writer, const SignalLayout& layout, std::size_t first,
                             std::size_t count) {
    const std::size_t layers = layout.layer_z.size();
    for (std::size_t t = first; t < first + count; ++t) {
      std::vector<double> layer_values;
      for (std::size_t f = 0; f < layout.layer_fields.size(); ++f) {
        for (std::size_t l = 0; l < layers; ++l) layer_values.push_back(layer_value(t, f, l));
      }
      std::vector<double> global_values;
      for (std::size_t g = 0; g < layout.global_fields.size(); ++g) {
        global_values.push_back(global_value(t, g));
      }
      writer.append_sample(2.0e-7 * t, layer_values, global_values);
    }
  }

  static void expect_samples(const RunFileContents& contents, const SignalLayout& layout,
                             std::size_t samples) {
    ASSERT_EQ(contents.time.size(), samples);
    for (std::size_t t = 0; t < samples; ++t) EXPECT_EQ(contents.time[t], 2.0e-7 * t);
    EXPECT_EQ(contents.layer_z, layout.layer_z);
    ASSERT_EQ(contents.layer_fields, layout.layer_fields);  // the layout's order, not by name
    ASSERT_EQ(contents.layer_data.size(), layout.layer_fields.size());
    const std::size_t layers = layout.layer_z.size();
    for (std::size_t f = 0; f < layout.layer_fields.size(); ++f) {
      ASSERT_EQ(contents.layer_data[f].size(), samples * layers);
      for (std::size_t t = 0; t < samples; ++t) {
        for (std::size_t l = 0; l < layers; ++l) {
          EXPECT_EQ(contents.layer_data[f][t * layers + l], layer_value(t, f, l));
        }
      }
    }
    ASSERT_EQ(contents.global_fields, layout.global_fields);
    ASSERT_EQ(contents.global_data.size(), layout.global_fields.size());
    for (std::size_t g = 0; g < layout.global_fields.size(); ++g) {
      ASSERT_EQ(contents.global_data[g].size(), samples);
      for (std::size_t t = 0; t < samples; ++t) {
        EXPECT_EQ(contents.global_data[g][t], global_value(t, g));
      }
    }
  }
};

PackingRecord sample_packing() {
  PackingRecord packing;
  packing.id = {0, 1, 2, 7};
  packing.radius = {1.0e-3, 1.001e-3, 0.999e-3, 1.0e-3 / 3.0};
  for (int i = 0; i < 12; ++i) packing.position0.push_back(1.0e-4 * i - 3.3e-4);
  packing.layer = {0, 0, 1, 2};
  packing.fixed = {1, 0, 0, 1};
  packing.coordination_number = 11.75;
  packing.n_contacts = 47;
  packing.volume_fraction = 0.7404804896930609;
  packing.box_lo[0] = -1.0e-3;
  packing.box_lo[1] = -2.0e-3;
  packing.box_lo[2] = 0.0;
  packing.box_hi[0] = 7.0e-3;
  packing.box_hi[1] = 6.9282e-3;
  packing.box_hi[2] = 0.32659863237109044;
  packing.layer_spacing = 1.632993161855452e-3;
  return packing;
}

ContactNetworkRecord sample_contacts() {
  ContactNetworkRecord contacts;
  contacts.pairs = {0, 1, 0, 2, 1, 7};
  contacts.normal = {1, 0, 0, 0, 0.6, 0.8, -0.6, 0, 0.8};
  contacts.branch = {2e-3, 0, 0, 0, 1.2e-3, 1.6e-3, -1.2e-3, 0, 1.6e-3};
  contacts.overlap = {1e-6, 2e-6, 1.5e-6};
  contacts.kn = {1e5, 1.1e5, 0.9e5};
  contacts.kt = {0, 2e4, 3e4};
  return contacts;
}

TEST_F(RunFileTest, RoundTripsEverything) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(4);
  const PackingRecord packing = sample_packing();
  const ContactNetworkRecord contacts = sample_contacts();
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    writer.write_packing(packing);
    writer.write_contacts(contacts);
    append_samples(writer, layout, 0, 70);  // more than one 64-row chunk
    writer.write_perf({1234, 16, 2.5, 7896.5, "avx2", {}, {}});
    writer.finish();
  }
  const RunFileContents contents = read_run_file(path);
  EXPECT_TRUE(contents.complete);
  EXPECT_EQ(contents.granwave_version, "0.1.0-test");
  EXPECT_EQ(contents.input_toml, io_test::test_header().input_toml);
  EXPECT_EQ(contents.mpi_ranks, 3);

  EXPECT_EQ(contents.packing.id, packing.id);
  EXPECT_EQ(contents.packing.radius, packing.radius);
  EXPECT_EQ(contents.packing.position0, packing.position0);
  EXPECT_EQ(contents.packing.layer, packing.layer);
  EXPECT_EQ(contents.packing.fixed, packing.fixed);
  EXPECT_EQ(contents.packing.coordination_number, packing.coordination_number);
  EXPECT_EQ(contents.packing.n_contacts, packing.n_contacts);
  EXPECT_EQ(contents.packing.volume_fraction, packing.volume_fraction);
  EXPECT_EQ(contents.packing.layer_spacing, packing.layer_spacing);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(contents.packing.box_lo[k], packing.box_lo[k]);
    EXPECT_EQ(contents.packing.box_hi[k], packing.box_hi[k]);
  }

  EXPECT_EQ(contents.contacts.pairs, contacts.pairs);
  EXPECT_EQ(contents.contacts.normal, contacts.normal);
  EXPECT_EQ(contents.contacts.branch, contacts.branch);
  EXPECT_EQ(contents.contacts.overlap, contacts.overlap);
  EXPECT_EQ(contents.contacts.kn, contacts.kn);
  EXPECT_EQ(contents.contacts.kt, contacts.kt);

  expect_samples(contents, layout, 70);
  EXPECT_EQ(contents.perf.steps, 1234);
  EXPECT_EQ(contents.perf.particles, 16);
  EXPECT_EQ(contents.perf.wall_seconds, 2.5);
  EXPECT_EQ(contents.perf.particle_steps_per_second, 7896.5);
  EXPECT_EQ(contents.perf.simd_target, "avx2");
  EXPECT_EQ(contents.n_snapshots, 0);
}

TEST_F(RunFileTest, CompleteIsZeroUntilFinish) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(2);
  RunFileWriter writer(path, io_test::test_header(), layout);
  append_samples(writer, layout, 0, 3);
  // Reading in the same process while the writer is open shares HDF5's open file.
  const RunFileContents before = read_run_file(path);
  EXPECT_FALSE(before.complete);
  expect_samples(before, layout, 3);
  writer.finish();
  writer.finish();  // a second finish is harmless
  EXPECT_TRUE(read_run_file(path).complete);
  EXPECT_THROW(append_samples(writer, layout, 3, 1), std::logic_error);
}

TEST_F(RunFileTest, DestroyedWithoutFinishLeavesIncompleteReadableFile) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(3);
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    writer.write_packing(sample_packing());
    append_samples(writer, layout, 0, 5);
  }
  const RunFileContents contents = read_run_file(path);
  EXPECT_FALSE(contents.complete);
  EXPECT_EQ(contents.packing.id, sample_packing().id);
  expect_samples(contents, layout, 5);
  EXPECT_TRUE(contents.contacts.pairs.empty());  // optional groups absent -> empty
  EXPECT_EQ(contents.perf.steps, 0);
}

TEST_F(RunFileTest, ProcessKilledMidRunLeavesReadableSamples) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(3);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child never closes the file: _exit skips destructors and HDF5's atexit hook,
    // which is what a crash or a SIGKILL does.
    RunFileWriter writer(path, io_test::test_header(), layout);
    append_samples(writer, layout, 0, 9);
    writer.flush();
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const RunFileContents contents = read_run_file(path);
  EXPECT_FALSE(contents.complete);
  expect_samples(contents, layout, 9);
}

TEST_F(RunFileTest, EmptyContactNetworkAndNoSamples) {
  const std::string path = file("run.h5");
  const SignalLayout layout = io_test::spec_layout(5);
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    writer.write_contacts(ContactNetworkRecord{});
    writer.finish();
  }
  const RunFileContents contents = read_run_file(path);
  EXPECT_TRUE(contents.complete);
  EXPECT_TRUE(contents.contacts.pairs.empty());
  EXPECT_TRUE(contents.contacts.kt.empty());
  expect_samples(contents, layout, 0);
}

TEST_F(RunFileTest, LongInputTextSurvives) {
  const std::string path = file("run.h5");
  RunFileHeader header = io_test::test_header();
  header.input_toml.clear();
  for (int i = 0; header.input_toml.size() < 200 * 1024; ++i) {
    header.input_toml +=
        "key_" + std::to_string(i) + " = \"value with ünïcode " + std::to_string(i * 7) + "\"\n";
  }
  {
    RunFileWriter writer(path, header, io_test::spec_layout(1));
    writer.finish();
  }
  EXPECT_EQ(read_run_file(path).input_toml, header.input_toml);
}

TEST_F(RunFileTest, RewritingPackingReplacesIt) {
  const std::string path = file("run.h5");
  PackingRecord second = sample_packing();
  second.id = {5};
  second.radius = {2e-3};
  second.position0 = {1, 2, 3};
  second.layer = {0};
  second.fixed = {0};
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
    writer.write_packing(sample_packing());
    writer.write_packing(second);
    writer.finish();
  }
  const RunFileContents contents = read_run_file(path);
  EXPECT_EQ(contents.packing.id, second.id);
  EXPECT_EQ(contents.packing.position0, second.position0);
}

// Batches of samples (SampleBuffer's path) land in the same rows as single appends,
// across chunk boundaries, mixed with single appends.
TEST_F(RunFileTest, BatchesOfSamplesEqualSingleAppends) {
  const std::string path = file("batches.h5");
  const SignalLayout layout = io_test::spec_layout(3);
  const std::size_t layers = layout.layer_z.size(), fields = layout.layer_fields.size();
  const std::size_t globals = layout.global_fields.size();
  const auto append_batch = [&](RunFileWriter& writer, std::size_t first, std::size_t count) {
    std::vector<double> times, layer_values, global_values;
    for (std::size_t t = first; t < first + count; ++t) {
      times.push_back(2.0e-7 * t);
      for (std::size_t f = 0; f < fields; ++f)
        for (std::size_t l = 0; l < layers; ++l) layer_values.push_back(layer_value(t, f, l));
      for (std::size_t g = 0; g < globals; ++g) global_values.push_back(global_value(t, g));
    }
    writer.append_samples(times, layer_values, global_values);
  };
  {
    RunFileWriter writer(path, io_test::test_header(), layout);
    append_batch(writer, 0, 5);
    append_samples(writer, layout, 5, 2);
    append_batch(writer, 7, 0);   // nothing
    append_batch(writer, 7, 90);  // across the 64-row chunks
    append_batch(writer, 97, 1);
    writer.finish();
  }
  expect_samples(read_run_file(path), layout, 98);
  RunFileWriter writer(file("wrong.h5"), io_test::test_header(), layout);
  const std::vector<double> times{0.0, 1.0};
  const std::vector<double> one_sample(fields * layers, 0.0), two_globals(2 * globals, 0.0);
  EXPECT_THROW(writer.append_samples(times, one_sample, two_globals), std::invalid_argument);
}

TEST_F(RunFileTest, RejectsMismatchedSampleSizes) {
  const SignalLayout layout = io_test::spec_layout(2);
  RunFileWriter writer(file("run.h5"), io_test::test_header(), layout);
  const std::vector<double> too_short(3, 0.0);
  const std::vector<double> globals(layout.global_fields.size(), 0.0);
  EXPECT_THROW(writer.append_sample(0.0, too_short, globals), std::invalid_argument);
}

TEST_F(RunFileTest, RejectsFieldNamesThatCollideWithTheLayout) {
  SignalLayout layout = io_test::spec_layout(2);
  layout.layer_fields.push_back("time");
  EXPECT_THROW(RunFileWriter(file("run.h5"), io_test::test_header(), layout),
               std::invalid_argument);
  layout = io_test::spec_layout(2);
  layout.global_fields.push_back("ekin");  // twice
  EXPECT_THROW(RunFileWriter(file("run.h5"), io_test::test_header(), layout),
               std::invalid_argument);
}

}  // namespace
}  // namespace granwave
