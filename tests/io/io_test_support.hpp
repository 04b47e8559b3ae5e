#pragma once
// Shared fixtures of the io tests: a private scratch directory and a known signal layout.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "granwave/io/run_file.hpp"

namespace granwave::io_test {

// A fresh directory per test, removed afterwards, so tests cannot see each other's files.
class ScratchDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = std::filesystem::temp_directory_path() /
                 ("granwave_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() +
                  "_" + info->name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string file(const std::string& name) const { return (directory_ / name).string(); }

  std::filesystem::path directory_;
};

// The spec's field set with a few layers.
inline SignalLayout spec_layout(std::size_t layers) {
  SignalLayout layout;
  layout.layer_fields = {"u_x",      "u_y",      "u_z",      "v_x",      "v_y",     "v_z",
                         "w_x",      "w_y",      "w_z",      "ekin",     "epot",    "sigma_xx",
                         "sigma_yy", "sigma_zz", "sigma_xz", "sigma_yz", "sigma_xy"};
  layout.global_fields = {"ekin", "epot", "coordination_number", "n_contacts", "clapping"};
  for (std::size_t l = 0; l < layers; ++l) layout.layer_z.push_back(1.0e-3 * (2.0 * l + 1.0));
  return layout;
}

inline RunFileHeader test_header() {
  RunFileHeader header;
  header.granwave_version = "0.1.0-test";
  header.input_toml = "[run]\ndt = 2.0e-7\nduration = 1.5e-3\n";
  header.mpi_ranks = 3;
  return header;
}

// Distinct, non-round values (exact comparison still applies: nothing is recomputed).
inline double layer_value(std::size_t t, std::size_t f, std::size_t l) {
  return (1.0 + t) / 3.0 + 17.0 * f - 0.1 * l;
}
inline double global_value(std::size_t t, std::size_t g) { return (t + 1) * 1.0e-7 + g / 7.0; }

}  // namespace granwave::io_test
