// SignalSeriesWriter in one process (sec2 driver): batches appended to a run file that
// RunFileWriter made read back as if RunFileWriter had appended them row by row.
#include "granwave/io/signal_series.hpp"

#include <string>
#include <vector>

#include "granwave/io/run_file.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

using io_test::global_value;
using io_test::layer_value;

class SignalSeriesTest : public io_test::ScratchDirectoryTest {};

// Samples [first, first + count) of layers [lo, hi) in SignalSeriesWriter's batch layout.
struct Batch {
  std::vector<double> time, layers, globals;
  Batch(const SignalLayout& layout, std::size_t first, std::size_t count, std::size_t lo,
        std::size_t hi) {
    for (std::size_t t = first; t < first + count; ++t) {
      time.push_back(2.0e-7 * t);
      for (std::size_t f = 0; f < layout.layer_fields.size(); ++f)
        for (std::size_t l = lo; l < hi; ++l) layers.push_back(layer_value(t, f, l));
      for (std::size_t g = 0; g < layout.global_fields.size(); ++g)
        globals.push_back(global_value(t, g));
    }
  }
};

void write_rows(RunFileWriter& writer, const SignalLayout& layout, std::size_t first,
                std::size_t count) {
  const std::size_t layers = layout.layer_z.size();
  for (std::size_t t = first; t < first + count; ++t) {
    const Batch one(layout, t, 1, 0, layers);
    writer.append_sample(one.time[0], one.layers, one.globals);
  }
}

TEST_F(SignalSeriesTest, BatchesContinueTheSeriesOfARunFile) {
  const SignalLayout layout = io_test::spec_layout(5);
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, {"test", "x = 1", 1}, layout);
    write_rows(writer, layout, 0, 3);
  }  // closed without finish(): complete stays 0
  {
    SignalSeriesWriter series(path, 3, 0, 5, nullptr);
    EXPECT_EQ(series.layer_fields(), 17);
    EXPECT_EQ(series.global_fields(), 5);
    const Batch a(layout, 3, 70, 0, 5);  // more than one 64-row chunk
    series.append(70, a.time, a.layers, a.globals);
    series.flush();
    const Batch b(layout, 73, 2, 0, 5);
    series.append(2, b.time, b.layers, b.globals);
    EXPECT_EQ(series.samples(), 75);
    series.close();
  }
  // The root-only writer takes over again and finishes the file.
  RunFileWriter::reopen(path, 75, 0)->finish();

  const RunFileContents contents = read_run_file(path);
  EXPECT_TRUE(contents.complete);
  ASSERT_EQ(contents.time.size(), 75u);
  const std::size_t layers = 5;
  for (std::size_t t = 0; t < 75; ++t) {
    EXPECT_EQ(contents.time[t], 2.0e-7 * t);
    for (std::size_t f = 0; f < 17; ++f)
      for (std::size_t l = 0; l < layers; ++l)
        ASSERT_EQ(contents.layer_data[f][t * layers + l], layer_value(t, f, l))
            << "t " << t << " field " << f << " layer " << l;
    for (std::size_t g = 0; g < 5; ++g) ASSERT_EQ(contents.global_data[g][t], global_value(t, g));
  }
}

TEST_F(SignalSeriesTest, RefusesAFileWithOtherSamplesOrLayers) {
  const SignalLayout layout = io_test::spec_layout(4);
  const std::string path = file("run.h5");
  {
    RunFileWriter writer(path, {"test", "x = 1", 1}, layout);
    write_rows(writer, layout, 0, 2);
  }
  EXPECT_THROW(SignalSeriesWriter(path, 3, 0, 4, nullptr), std::runtime_error);
  EXPECT_THROW(SignalSeriesWriter(path, 2, 2, 3, nullptr), std::invalid_argument);
  SignalSeriesWriter series(path, 2, 0, 4, nullptr);
  const Batch wrong(layout, 2, 1, 0, 3);  // three layers' worth, four expected
  EXPECT_THROW(series.append(1, wrong.time, wrong.layers, wrong.globals), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
