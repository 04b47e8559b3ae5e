// `granwave master-equation` through the command-line dispatcher, in process: a good run
// writes the documented file with the solver's numbers, bad arguments exit 2 with a clear
// message and leave no file behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "granwave/analysis/master_equation.hpp"
#include "granwave/app/cli.hpp"
#include "granwave/io/master_equation_file.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

constexpr Subcommand kTable[] = {{"master-equation", "test table", define_master_equation}};

struct Result {
  int status = -1;
  std::string out, err;
};

Result run(std::vector<std::string> args) {
  args.insert(args.begin(), {"granwave", "master-equation"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  SerialCommunicator serial;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Result r;
  r.status = cli_main(static_cast<int>(argv.size()), argv.data(), serial, kTable);
  r.out = ::testing::internal::GetCapturedStdout();
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

class MasterEquationCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granwave_master_equation_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(MasterEquationCommand, WritesTheSolutionForTheListedModes) {
  const std::string out = path("sub/me.h5");
  const Result r = run({"--bands", "100", "--c-hat", "3.4e4", "--modes", "8,10", "--t-max", "5e-3",
                        "--samples", "500", "--out", out});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  const MasterEquationRecord f = read_master_equation_file(out);
  EXPECT_EQ(f.bands, 100);
  EXPECT_EQ(f.c_hat, 3.4e4);
  EXPECT_EQ(f.modes, (std::vector<std::int64_t>{8, 10}));
  EXPECT_EQ(f.method, "symmetric_eigen");
  EXPECT_EQ(f.rates, "linear_growth");
  ASSERT_EQ(f.time.size(), 500u);
  EXPECT_EQ(f.time.front(), 0.0);
  EXPECT_EQ(f.time.back(), 5e-3);
  EXPECT_NEAR(f.time[1], 5e-3 / 499, 1e-18);
  for (std::size_t n = 0; n < f.time.size(); ++n) EXPECT_EQ(f.tau[n], f.time[n] * f.time[n]);
  EXPECT_EQ(f.q[7], 0.5);
  EXPECT_EQ(f.q[9], 0.5);
  // The same numbers as the library call.
  std::vector<double> q0(100, 0.0);
  q0[7] = q0[9] = 1.0;
  const std::vector<double> q =
      analysis::solve_master_equation(analysis::linear_growth_rates(100, 3.4e4), q0, f.tau);
  EXPECT_EQ(f.q, q);
  for (std::size_t i = 0; i < 100; ++i) EXPECT_NEAR(f.q[499 * 100 + i], 0.01, 1e-15);
}

TEST_F(MasterEquationCommand, JsonSummarisesTheRun) {
  const Result r = run({"--modes", "2", "--bands", "10", "--samples", "3", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  for (const char* part : {"\"bands\": 10", "\"modes\": [2]", "\"samples\": 3", "\"out\": null",
                           "\"method\": \"symmetric_eigen\"", "\"inserted_share\": [1.0, "})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " not in " << r.out;
}

TEST_F(MasterEquationCommand, UniformizationCanBeAskedFor) {
  const std::string a = path("a.h5"), b = path("b.h5");
  ASSERT_EQ(run({"--modes", "3,5", "--bands", "20", "--out", a}).status, kExitOk);
  ASSERT_EQ(
      run({"--modes", "3,5", "--bands", "20", "--method", "uniformization", "--out", b}).status,
      kExitOk);
  const MasterEquationRecord fa = read_master_equation_file(a), fb = read_master_equation_file(b);
  EXPECT_EQ(fb.method, "uniformization");
  ASSERT_EQ(fa.q.size(), fb.q.size());
  for (std::size_t k = 0; k < fa.q.size(); ++k) EXPECT_NEAR(fa.q[k], fb.q[k], 1e-12);
}

TEST_F(MasterEquationCommand, SetNamesTheOptionsAndTheOptionsWin) {
  const std::string a = path("a.h5"), b = path("b.h5");
  ASSERT_EQ(run({"--set", "modes=[3,5]", "--set", "bands=20", "--set", "method=\"uniformization\"",
                 "--out", a})
                .status,
            kExitOk);
  const MasterEquationRecord fa = read_master_equation_file(a);
  EXPECT_EQ(fa.modes, (std::vector<std::int64_t>{3, 5}));
  EXPECT_EQ(fa.bands, 20);
  EXPECT_EQ(fa.method, "uniformization");
  ASSERT_EQ(run({"--set", "bands=20", "--bands", "10", "--modes", "2", "--out", b}).status,
            kExitOk);
  EXPECT_EQ(read_master_equation_file(b).bands, 10);
}

TEST_F(MasterEquationCommand, BadArgumentsExitTwoWithAReasonAndNoFile) {
  const std::string out = path("bad.h5");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "needs --modes"},
      {{"--modes"}, "--modes needs a value"},
      {{"--modes", ""}, "--modes needs an integer"},
      {{"--modes", "0"}, "--modes needs an integer from 1"},
      {{"--modes", "8,x"}, "got 'x'"},
      {{"--modes", "8,"}, "got ''"},
      {{"--modes", "8,8"}, "lists mode 8 twice"},
      {{"--modes", "101"}, "mode 101 is above --bands 100"},
      {{"--modes", "3", "--bands", "2"}, "mode 3 is above --bands 2"},
      {{"--modes", "1", "--bands", "0"}, "--bands needs an integer from 1 to 2000, got '0'"},
      {{"--modes", "1", "--bands", "1.5"}, "got '1.5'"},
      {{"--modes", "1", "--samples", "1"}, "--samples needs an integer from 2"},
      {{"--modes", "1", "--t-max", "0"}, "--t-max needs a finite number > 0, got '0'"},
      {{"--modes", "1", "--t-max", "inf"}, "--t-max needs a finite number"},
      {{"--modes", "1", "--c-hat", "-1"}, "--c-hat needs a finite number >= 0, got '-1'"},
      {{"--modes", "1", "--c-hat", "nan"}, "--c-hat needs a finite number"},
      {{"--modes", "1", "--c-hat", "3e4s"}, "got '3e4s'"},
      {{"--modes", "1", "--method", "euler"}, "--method is automatic, symmetric_eigen or"},
      {{"--modes", "1", "--bands", "2000", "--samples", "1000000"}, "values of q is more than"},
      {{"--modes", "1", "--frobnicate"}, "unknown option '--frobnicate'"},
      {{"--modes", "1", "input.toml"}, "takes no input file, got 'input.toml'"},
      {{"--modes", "1", "--set", "a=1"}, "master-equation has no key 'a'"},
      {{"--set", "modes=[1]", "--set", "bands=0"}, "--bands needs an integer from 1 to 2000"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> full = args;
    full.insert(full.begin(), {"--out", out});
    const Result r = run(full);
    EXPECT_EQ(r.status, kExitBadInput) << message;
    EXPECT_NE(r.err.find("granwave: usage error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "'" << message << "' not in " << r.err;
    EXPECT_FALSE(fs::exists(out)) << message;
    EXPECT_FALSE(fs::exists(out + ".partial")) << message;
  }
}

TEST_F(MasterEquationCommand, AnUnwritableOutputIsARuntimeFailureWithoutAFile) {
  // The output path is a directory: the staged file is written, then cannot be moved there.
  const std::string out = path("occupied");
  fs::create_directories(out);
  const Result r = run({"--modes", "2", "--bands", "5", "--out", out});
  EXPECT_EQ(r.status, kExitRuntimeFailure);
  EXPECT_NE(r.err.find("runtime failure"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST_F(MasterEquationCommand, HelpDescribesEveryOption) {
  const Result r = run({"--help"});
  ASSERT_EQ(r.status, kExitOk);
  for (const char* option :
       {"--modes", "--bands", "--c-hat", "--t-max", "--samples", "--method", "--out", "--json"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace granwave
