// /checkpoint round trips and continuing a run file with RunFileWriter::reopen.
#include "granwave/io/checkpoint.hpp"

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "io/io_test_support.hpp"

namespace granwave {
namespace {

using Limits = std::numeric_limits<double>;

class CheckpointTest : public io_test::ScratchDirectoryTest {};

// Bitwise, not ==: -0.0 == 0.0 and NaN != NaN would hide exactly the differences that
// break a bitwise identical restart.
template <class T>
::testing::AssertionResult same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  }
  if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
    return ::testing::AssertionFailure() << "contents differ";
  }
  return ::testing::AssertionSuccess();
}

void expect_same(const CheckpointRecord& a, const CheckpointRecord& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(std::vector<double>{a.time}, std::vector<double>{b.time}));
  EXPECT_EQ(a.samples_written, b.samples_written);
  EXPECT_EQ(a.snapshots_written, b.snapshots_written);
  EXPECT_EQ(a.entry_state_changes, b.entry_state_changes);
  ASSERT_EQ(a.energy_reference.has_value(), b.energy_reference.has_value());
  if (a.energy_reference)
    EXPECT_TRUE(same_bits(std::vector<double>{*a.energy_reference},
                          std::vector<double>{*b.energy_reference}));
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.layer, b.layer));
  EXPECT_TRUE(same_bits(a.fixed, b.fixed));
  for (auto member :
       {&CheckpointRecord::radius, &CheckpointRecord::mass, &CheckpointRecord::inertia,
        &CheckpointRecord::inv_mass, &CheckpointRecord::inv_inertia, &CheckpointRecord::position,
        &CheckpointRecord::velocity, &CheckpointRecord::angular_velocity, &CheckpointRecord::force,
        &CheckpointRecord::torque, &CheckpointRecord::position0, &CheckpointRecord::rotation,
        &CheckpointRecord::shift, &CheckpointRecord::history}) {
    EXPECT_TRUE(same_bits(a.*member, b.*member));
  }
  EXPECT_EQ(a.history_size, b.history_size);
  EXPECT_TRUE(same_bits(a.owner_id, b.owner_id));
  EXPECT_TRUE(same_bits(a.partner_id, b.partner_id));
  EXPECT_TRUE(same_bits(a.touching, b.touching));
}

// Values that a careless conversion (float, text, flush-to-zero) would alter.
const std::vector<double> kAwkward = {-0.0,
                                      Limits::denorm_min(),
                                      -Limits::denorm_min(),
                                      2.5e-310,
                                      1e-300,
                                      -1e300,
                                      Limits::max(),
                                      Limits::lowest(),
                                      Limits::min(),
                                      1.0 / 3.0,
                                      Limits::infinity(),
                                      0.1 + 0.2,
                                      Limits::epsilon()};

double awkward(std::size_t i) { return kAwkward[i % kAwkward.size()] * (i < 13 ? 1.0 : -1.0); }

CheckpointRecord sample_record(std::size_t particles, std::size_t entries, int history_size) {
  CheckpointRecord r;
  r.step = std::numeric_limits<std::int64_t>::max() - 7;
  r.time = Limits::denorm_min();
  r.samples_written = 6;
  r.snapshots_written = 1;
  r.entry_state_changes = (std::int64_t{1} << 40) + 3;
  r.energy_reference = -3.14589e-08 - Limits::denorm_min();  // a cohesive packing's E_0
  r.history_size = history_size;
  std::size_t k = 0;
  for (std::size_t i = 0; i < particles; ++i) {
    r.id.push_back(i == 0 ? std::numeric_limits<std::int64_t>::min()
                          : (std::int64_t{1} << 62) + static_cast<std::int64_t>(i));
    r.layer.push_back(i == 1 ? std::numeric_limits<std::int32_t>::max() : -static_cast<int>(i));
    r.fixed.push_back(static_cast<std::uint8_t>(i % 2 == 0 ? 1 : 255));
    for (auto member :
         {&CheckpointRecord::radius, &CheckpointRecord::mass, &CheckpointRecord::inertia,
          &CheckpointRecord::inv_mass, &CheckpointRecord::inv_inertia}) {
      (r.*member).push_back(awkward(k++));
    }
    for (auto member :
         {&CheckpointRecord::position, &CheckpointRecord::velocity,
          &CheckpointRecord::angular_velocity, &CheckpointRecord::force, &CheckpointRecord::torque,
          &CheckpointRecord::position0, &CheckpointRecord::rotation}) {
      for (int c = 0; c < 3; ++c) (r.*member).push_back(awkward(k++));
    }
  }
  for (std::size_t e = 0; e < entries; ++e) {
    r.owner_id.push_back(r.id[e % particles]);
    r.partner_id.push_back(std::numeric_limits<std::int64_t>::max() - static_cast<int>(e));
    for (int c = 0; c < 3; ++c) r.shift.push_back(awkward(k++));
    r.touching.push_back(static_cast<std::uint8_t>(e % 2));
    for (int h = 0; h < history_size; ++h) r.history.push_back(awkward(k++));
  }
  return r;
}

TEST_F(CheckpointTest, RoundTripIsBitwiseExact) {
  const std::string path = file("run.h5");
  const CheckpointRecord record = sample_record(5, 7, 4);
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(2));
    EXPECT_FALSE(has_checkpoint(path));  // readable while the writer holds the file open
    write_checkpoint(writer, record);
    EXPECT_TRUE(has_checkpoint(path));
    writer.finish();
  }
  expect_same(read_checkpoint(path), record);
}

TEST_F(CheckpointTest, NoContactEntriesAndNoHistory) {
  const std::string path = file("run.h5");
  const CheckpointRecord no_entries = sample_record(3, 0, 3);
  const CheckpointRecord no_history = sample_record(3, 2, 0);
  CheckpointRecord nothing = sample_record(0, 0, 0);
  nothing.energy_reference.reset();  // a checkpoint before the monitor took its reference
  RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
  for (const CheckpointRecord* record :
       {&no_entries, &no_history, static_cast<const CheckpointRecord*>(&nothing)}) {
    write_checkpoint(writer, *record);
    expect_same(read_checkpoint(path), *record);
  }
}

TEST_F(CheckpointTest, ReplacingKeepsOnlyTheNewest) {
  const std::string path = file("run.h5");
  CheckpointRecord newer = sample_record(2, 1, 1);
  newer.step = 42;
  {
    RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
    write_checkpoint(writer, sample_record(6, 9, 2));
    // A staging group left by a crash in the middle of a write must not get in the way.
    {
      const h5::Group leftover(
          H5Gcreate2(writer.file_id(), "checkpoint_new", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
      ASSERT_TRUE(leftover);
    }
    write_checkpoint(writer, newer);
    writer.finish();
    EXPECT_THROW(write_checkpoint(writer, newer), std::logic_error);
  }
  expect_same(read_checkpoint(path), newer);
  const h5::File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file);
  EXPECT_EQ(h5::link_names(file.get()),
            (std::vector<std::string>{"checkpoint", "signals"}));  // no checkpoint_new
}

TEST_F(CheckpointTest, InconsistentRecordIsRejectedAndLeavesThePreviousOne) {
  const std::string path = file("run.h5");
  const CheckpointRecord good = sample_record(2, 2, 1);
  CheckpointRecord bad = good;
  bad.torque.pop_back();
  RunFileWriter writer(path, io_test::test_header(), io_test::spec_layout(1));
  write_checkpoint(writer, good);
  EXPECT_THROW(write_checkpoint(writer, bad), std::invalid_argument);
  bad = good;
  bad.history_size = -1;
  EXPECT_THROW(write_checkpoint(writer, bad), std::invalid_argument);
  expect_same(read_checkpoint(path), good);
}

TEST_F(CheckpointTest, FileWithoutCheckpoint) {
  const std::string path = file("run.h5");
  RunFileWriter(path, io_test::test_header(), io_test::spec_layout(1)).finish();
  EXPECT_FALSE(has_checkpoint(path));
  try {
    read_checkpoint(path);
    FAIL() << "read_checkpoint did not throw";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
  EXPECT_THROW(has_checkpoint(file("missing.h5")), std::runtime_error);
}

}  // namespace
}  // namespace granwave
