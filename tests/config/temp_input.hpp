#pragma once
// Test helpers: input files in a private temporary directory, and catching InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"

namespace granwave::test_support {

// A fresh directory per test, removed afterwards, so tests can run in parallel.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    const std::string name = "granwave-config-" + std::to_string(seed()) + std::to_string(seed());
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `content` to `name` inside the directory and returns the full path.
  std::string write(const std::string& name, const std::string& content) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file) << content;
    return file.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Message checks with readable failure output (GoogleTest without GoogleMock).
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}
inline ::testing::AssertionResult StartsWith(const std::string& text, const std::string& start) {
  if (text.rfind(start, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\" does not start with \"" << start << "\"";
}

// The InputError load_input throws; a test failure (and a placeholder) when it does not.
inline InputError load_error(const std::string& file,
                             const std::vector<std::string>& overrides = {}) {
  try {
    load_input(file, overrides);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "load_input(" << file << ") did not throw InputError";
  return InputError(file, -1, "<no error>", "<no error>");
}

}  // namespace granwave::test_support
