#pragma once
// Helpers for tests that drive the real granwave binary from outside, as a user would:
// a private temporary directory per test (also the working directory of the run), the
// reference input with single lines changed, running the binary with stdout/stderr
// captured, and checks on the run files it leaves behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "granwave/io/run_file.hpp"

namespace granwave::cli_test {

namespace fs = std::filesystem;

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh directory per test, removed afterwards, so tests can run in parallel.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "granwave-cli-";
    if (info != nullptr) name += std::string(info->name()) + "-";
    for (char& c : name)
      if (c == '/') c = '_';
    name += std::to_string(::getpid()) + "-" + std::to_string(seed()) + std::to_string(seed());
    path_ = fs::temp_directory_path() / name;
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& root() const { return path_; }
  std::string path(const std::string& name) const { return (path_ / name).string(); }
  // Writes `content` to `name` inside the directory and returns the full path.
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path file = path_ / name;
    std::ofstream(file) << content;
    return file.string();
  }

 private:
  fs::path path_;
};

// The reference P-wave input (interfaces.md; inputs/fcc_p_wave.toml), written out here so
// that the line numbers the tests expect do not move when someone edits inputs/.
inline std::string reference_input() {
  return "# reference P-wave run, 4x4x200 FCC bar\n"
         "[particles]\n"
         "density = 2000.0\n"
         "\n"
         "[packing]\n"
         "type = \"fcc\"\n"
         "radius = 1.0e-3\n"
         "nx = 4\n"
         "ny = 4\n"
         "layers = 200\n"
         "overlap = 1.0e-6\n"
         "periodic = [\"x\", \"y\"]\n"
         "fixed_layers = [0, -1]\n"
         "\n"
         "[contact]\n"
         "normal = \"linear\"\n"
         "kn = 1.0e5\n"
         "gamma_n = 0.0\n"
         "kt = 0.0\n"
         "\n"
         "[source]\n"
         "type = \"velocity_pulse\"\n"
         "layer = 1\n"
         "velocity = [0.0, 0.0, 0.01]\n"
         "\n"
         "[run]\n"
         "dt = 2.0e-7\n"
         "duration = 2.0e-5\n"
         "\n"
         "[output]\n"
         "file = \"results/out.h5\"\n"
         "interval = 1.0e-6\n"
         "progress = false\n";
}

// `text` with the one line equal to `line` replaced by `replacement` (which may hold several
// lines). A test failure if the line is not there exactly once.
inline std::string with_line(const std::string& text, const std::string& line,
                             const std::string& replacement) {
  std::istringstream in(text);
  std::string out, current;
  int found = 0;
  while (std::getline(in, current)) {
    if (current == line) {
      ++found;
      out += replacement + "\n";
    } else {
      out += current + "\n";
    }
  }
  EXPECT_EQ(found, 1) << "line '" << line << "' not found exactly once in the test input";
  return out;
}

// The 1-based number of the one line of `text` equal to `line` (0 and a failure if none).
inline int line_number(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  std::string current;
  for (int n = 1; std::getline(in, current); ++n)
    if (current == line) return n;
  ADD_FAILURE() << "line '" << line << "' not in the test input";
  return 0;
}

inline std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

struct Outcome {
  bool exited = false;  // ended by exit(), not by a signal
  int status = -1;      // exit status when exited
  std::string out, err;
};

inline std::ostream& operator<<(std::ostream& os, const Outcome& o) {
  return os << "exit status " << o.status << (o.exited ? "" : " (did not exit normally)")
            << "\n--- stdout ---\n"
            << o.out << "--- stderr ---\n"
            << o.err;
}

// Runs `LAUNCHER granwave ARGS...` with `dir` as the working directory; `launcher` is shell
// words put before the binary ("timeout 60 mpiexec -n 3"), or empty.
inline Outcome run_launched(const TempDir& dir, const std::string& launcher,
                            const std::vector<std::string>& args) {
  const std::string out = dir.path(".stdout"), err = dir.path(".stderr");
  // Built by appending: `"literal" + std::string` trips GCC 12's -Wrestrict false positive.
  std::string command = "cd ";
  command += shell_quote(dir.root().string());
  command += " && exec ";
  command += launcher;
  if (!launcher.empty()) command += ' ';
  command += shell_quote(GRANWAVE_BINARY);
  for (const std::string& a : args) {
    command += ' ';
    command += shell_quote(a);
  }
  command += " >";
  command += shell_quote(out);
  command += " 2>";
  command += shell_quote(err);
  command += " </dev/null";
  const int raw = std::system(command.c_str());
  Outcome o;
  o.exited = raw != -1 && WIFEXITED(raw);
  o.status = o.exited ? WEXITSTATUS(raw) : -1;
  o.out = read_text(out);
  o.err = read_text(err);
  std::error_code ignored;
  fs::remove(out, ignored);
  fs::remove(err, ignored);
  return o;
}

// Runs `granwave ARGS...` with `dir` as the working directory.
inline Outcome run_granwave(const TempDir& dir, const std::vector<std::string>& args) {
  return run_launched(dir, "", args);
}

inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// Whether the run file at `path` claims to be complete (false for an unreadable file).
inline bool claims_complete(const fs::path& path) {
  try {
    return read_run_file(path.string()).complete;
  } catch (const std::exception&) {
    return false;  // not a readable run file: it claims nothing
  }
}

// The guide rule for bad input: no output file that claims to be complete, neither at
// `out` nor anywhere else the run might have written one (output.file is relative to the
// working directory, which is `dir`). Files listed in `inputs` were put there by the test.
inline void expect_no_complete_output(const TempDir& dir, const std::string& out,
                                      const std::vector<std::string>& inputs = {}) {
  if (fs::exists(out)) {
    EXPECT_FALSE(claims_complete(out)) << out << " was left behind and claims complete = 1";
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir.root())) {
    if (!entry.is_regular_file() || entry.path().extension() != ".h5") continue;
    bool given = false;
    for (const std::string& in : inputs) given = given || fs::equivalent(entry.path(), in);
    if (given) continue;
    EXPECT_FALSE(claims_complete(entry.path()))
        << entry.path() << " was left behind and claims complete = 1";
  }
}

// The message for a problem with `key` at `line` of `file` (line 0: no line, as for
// a value that came from --set).
inline std::string located(const std::string& file, int line, const std::string& key) {
  std::string where = "granwave: input error: ";
  where += file;
  if (line > 0) {
    where += ':';
    where += std::to_string(line);
  }
  where += ": key '";
  where += key;
  where += "': ";
  return where;
}

// The shipped weakly polydisperse P-wave input (Da = 2 delta), by its path in the source tree.
inline std::string poly_input() {
  return std::string(GRANWAVE_SOURCE_DIR) + "/inputs/poly_p_wave_da2.toml";
}

// The reference input as a 4x4x4 bar periodic along all three axes, no fixed layers, with
// `eigen_table` as its [eigen] table: 192 DOFs, solved in about a second.
inline std::string periodic_eigen_bar(const std::string& eigen_table) {
  std::string text = with_line(reference_input(), "layers = 200", "layers = 4");
  text = with_line(text, "periodic = [\"x\", \"y\"]", "periodic = [\"x\", \"y\", \"z\"]");
  text = with_line(text, "fixed_layers = [0, -1]", "fixed_layers = []");
  return text + "\n[eigen]\n" + eigen_table;
}

// Asserts the common contract of a bad-input run: exit status 2, a message that starts with
// `granwave: input error: FILE[:LINE]: key 'KEY': `, and no complete output file.
#define EXPECT_INPUT_ERROR(outcome, dir, out, file, line, key)          \
  do {                                                                  \
    const ::granwave::cli_test::Outcome& o_ = (outcome);                \
    EXPECT_TRUE(o_.exited) << o_;                                       \
    EXPECT_EQ(o_.status, 2) << o_;                                      \
    EXPECT_TRUE(::granwave::cli_test::Contains(                         \
        o_.err, ::granwave::cli_test::located((file), (line), (key)))); \
    ::granwave::cli_test::expect_no_complete_output((dir), (out));      \
  } while (false)

// A value from the stored input text (root attribute `input`): the text after "key = " in
// the [table] section, without TOML string quotes; empty when absent.
inline std::string stored_value(const std::string& toml, const std::string& table,
                                const std::string& key) {
  std::istringstream in(toml);
  std::string line, current_table;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    line = line.substr(first);
    if (line.front() == '[') {
      current_table = line.substr(1, line.find(']') - 1);
      continue;
    }
    if (current_table != table || line.rfind(key, 0) != 0) continue;
    std::string rest = line.substr(key.size());
    const auto eq = rest.find_first_not_of(" \t");
    if (eq == std::string::npos || rest[eq] != '=') continue;
    rest = rest.substr(eq + 1);
    rest = rest.substr(std::min(rest.size(), rest.find_first_not_of(" \t")));
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\r')) rest.pop_back();
    if (rest.size() >= 2 && (rest.front() == '\'' || rest.front() == '"')) {
      rest = rest.substr(1, rest.size() - 2);
    }
    return rest;
  }
  return {};
}

}  // namespace granwave::cli_test
