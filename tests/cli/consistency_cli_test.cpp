// One command line (issue 19, acceptance point 3): every subcommand accepts exactly the
// common flags its row of the table in docs/user-guide.md lists, a mistyped flag gets that
// subcommand's usage with a suggestion and exit status 2, and every --json output parses
// as JSON, also for file names with a tab, a quote, a backslash or non-ASCII bytes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

std::string source_input(const char* name) {
  return std::string(GRANWAVE_SOURCE_DIR) + "/inputs/" + name;
}

// The table of docs/user-guide.md "Flags of every subcommand".
struct Row {
  std::string name;
  std::vector<std::string> own;  // required arguments of its own, before the common flags
  bool out, set, json, field, log;
};

const std::vector<Row> kTable = {
    {"run", {"missing.toml"}, true, true, true, false, true},
    {"analyze", {"missing.h5"}, true, true, true, true, false},
    {"lattice", {"missing.toml"}, true, true, true, false, false},
    {"relax", {"missing.toml"}, true, true, true, false, true},
    {"ensemble", {"missing.toml", "--realizations", "1"}, true, true, true, true, true},
    {"eigen", {"missing.toml"}, true, true, true, false, true},
    {"modes", {"missing.toml", "--realizations", "1"}, true, true, true, false, true},
    {"master-equation",
     {"--modes", "1", "--bands", "3", "--samples", "2"},
     true,
     true,
     true,
     false,
     false},
};

std::vector<std::string> with_flags(const Row& row, const std::string& verbosity) {
  std::vector<std::string> args{row.name};
  args.insert(args.end(), row.own.begin(), row.own.end());
  if (row.out) args.insert(args.end(), {"--out", "out.h5"});
  if (row.set)
    args.insert(args.end(), {"--set", row.name == "master-equation" ? "c_hat=1e4"
                                      : row.name == "analyze"       ? "analysis.phi=1"
                                                                    : "run.duration=1e-5"});
  if (row.json) args.push_back("--json");
  if (row.field) args.insert(args.end(), {"--field", "v_z"});
  if (row.log) args.insert(args.end(), {"--log", "out.log"});
  args.push_back(verbosity);
  return args;
}

TEST(CliConsistency, EverySubcommandAcceptsTheFlagsOfItsRow) {
  const TempDir dir;
  for (const Row& row : kTable)
    for (const char* verbosity : {"--quiet", "-q", "--verbose", "-v"}) {
      const Outcome o = run_granwave(dir, with_flags(row, verbosity));
      // Parsed: what stops it is the missing file, never the command line.
      EXPECT_FALSE(Contains(o.err, "usage error")) << row.name << " " << verbosity << "\n" << o;
      if (row.name == "master-equation") {
        EXPECT_EQ(o.status, 0) << o;
      } else {
        EXPECT_EQ(o.status, 2) << o;
        EXPECT_TRUE(Contains(o.err, "granwave: input error: missing.")) << o;
      }
    }
}

TEST(CliConsistency, FlagsOutsideTheRowAreRefused) {
  const TempDir dir;
  for (const Row& row : kTable) {
    std::vector<std::vector<std::string>> refused;
    if (!row.out) refused.push_back({"--out", "x.h5"});
    if (!row.field) refused.push_back({"--field", "v_z"});
    if (!row.log) refused.push_back({"--log", "x.log"});
    for (const auto& flag : refused) {
      std::vector<std::string> args{row.name};
      args.insert(args.end(), row.own.begin(), row.own.end());
      args.insert(args.end(), flag.begin(), flag.end());
      const Outcome o = run_granwave(dir, args);
      EXPECT_EQ(o.status, 2) << o;
      EXPECT_TRUE(Contains(o.err, "unknown option '" + flag.front() + "'")) << o;
    }
  }
}

TEST(CliConsistency, ATypoGetsTheSubcommandsUsageAndASuggestion) {
  const TempDir dir;
  for (const Row& row : kTable) {
    std::vector<std::string> args{row.name};
    args.insert(args.end(), row.own.begin(), row.own.end());
    args.push_back("--jsno");
    const Outcome o = run_granwave(dir, args);
    EXPECT_EQ(o.status, 2) << o;
    EXPECT_TRUE(Contains(o.err,
                         "granwave: usage error: unknown option '--jsno'; did you mean "
                         "'--json'?"));
    EXPECT_TRUE(Contains(o.err, "usage: granwave " + row.name + " ")) << o;
    EXPECT_FALSE(Contains(o.err, "usage: granwave SUBCOMMAND")) << o;
    if (!row.out) continue;
    args.back() = "--otu=x.h5";
    const Outcome out = run_granwave(dir, args);
    EXPECT_EQ(out.status, 2) << out;
    EXPECT_TRUE(Contains(out.err, "did you mean '--out'?")) << out;
  }
}

TEST(CliConsistency, HelpComesFromTheSameDefinitions) {
  const TempDir dir;
  const Outcome main = run_granwave(dir, {"--help"});
  ASSERT_EQ(main.status, 0) << main;
  EXPECT_TRUE(Contains(main.out, "  eigen INPUT.toml --out FILE.h5\n"));
  EXPECT_TRUE(Contains(main.out, "  ensemble INPUT.toml --realizations R --out FILE.h5\n"));
  for (const Row& row : kTable) {
    const Outcome help = run_granwave(dir, {"help", row.name});
    const Outcome flag = run_granwave(dir, {row.name, "--help"});
    EXPECT_EQ(help.status, 0) << help;
    EXPECT_EQ(help.out, flag.out);
    EXPECT_TRUE(Contains(help.out, "usage: granwave " + row.name)) << help;
    for (const char* option : {"--out", "--set", "--json", "--field", "--log"}) {
      const bool listed = std::string(option) == "--out"     ? row.out
                          : std::string(option) == "--set"   ? row.set
                          : std::string(option) == "--json"  ? row.json
                          : std::string(option) == "--field" ? row.field
                                                             : row.log;
      EXPECT_EQ(Contains(help.out, option), listed) << row.name << " " << option;
    }
  }
  const Outcome unknown = run_granwave(dir, {"help", "rnu"});
  EXPECT_EQ(unknown.status, 2) << unknown;
  EXPECT_TRUE(Contains(unknown.err, "did you mean 'run'?")) << unknown;
}

TEST(CliConsistency, VersionNamesTheBuild) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"--version"});
  ASSERT_EQ(o.status, 0) << o;
  for (const char* part : {"granwave 0.", "(git ", "build: ", "SIMD: force pass on ", "HDF5 1.",
                           "PETSc 3.", "SLEPc 3.", "FFTW 3.", "Open MPI "})
    EXPECT_TRUE(Contains(o.out, part)) << o;
}

// ---------------------------------------------------------------------------------------
// JSON that parses, whatever the file names.

const std::vector<std::string> kOddNames = {"tab\there", "quote\"here", "back\\slash",
                                            "unicode-\xc3\xa9\xe2\x86\x92", "latin1-\xe9"};

bool valid_utf8(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

// Exactly one JSON object on stdout, whose "file" (if any) names `file` when that is UTF-8.
nlohmann::json parsed(const Outcome& o, const std::string& file = "") {
  EXPECT_EQ(o.status, 0) << o;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(o.out);
  } catch (const nlohmann::json::parse_error& e) {
    ADD_FAILURE() << e.what() << "\n" << o;
    return j;
  }
  EXPECT_TRUE(j.is_object()) << o;
  if (!file.empty() && valid_utf8(file)) {
    EXPECT_EQ(j.value("file", ""), file) << o;
  }
  return j;
}

TEST(CliJson, RunAnalyzeLatticeAndMasterEquationWithOddFileNames) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string utf8_run = dir.path("run.h5");
  parsed(run_granwave(dir, {"run", input, "--out", utf8_run, "--json", "--set", "packing.layers=40",
                            "--set", "run.duration=2.5e-4"}),
         utf8_run);
  for (const std::string& odd : kOddNames) {
    const std::string run = dir.path(odd + ".h5");
    if (valid_utf8(run)) {
      parsed(run_granwave(dir, {"run", input, "--out", run, "--json", "--set", "packing.layers=40",
                                "--set", "run.duration=2.5e-4"}),
             run);
    } else {
      // TOML (the stored input) is UTF-8: refused before anything runs; analyze still reads
      // such a file under another name.
      const Outcome refused = run_granwave(dir, {"run", input, "--out", run});
      EXPECT_EQ(refused.status, 2) << refused;
      EXPECT_TRUE(Contains(refused.err, "must be UTF-8")) << refused;
      fs::copy_file(utf8_run, run);
    }
    parsed(run_granwave(dir, {"analyze", run, "--json", "--set", "analysis.fit_layers=[5,30]"}),
           run);
    const std::string lattice = dir.path("lattice-" + odd + ".h5");
    const nlohmann::json l =
        parsed(run_granwave(dir, {"lattice", input, "--points", "3", "--out", lattice, "--json"}));
    EXPECT_EQ(l["k"].size(), 3u);
    const std::string me = dir.path("me-" + odd + ".h5");
    const nlohmann::json m =
        parsed(run_granwave(dir, {"master-equation", "--modes", "2", "--bands", "4", "--samples",
                                  "3", "--out", me, "--json"}));
    if (valid_utf8(me)) {
      EXPECT_EQ(m["out"], me);
    }
  }
}

TEST(CliJson, RelaxEigenEnsembleAndModesWithAnOddFileName) {
  const TempDir dir;
  const std::string odd = "odd \t\"\\ \xc3\xa9";
  const std::string packing = dir.path("packing " + odd + ".h5");
  parsed(run_granwave(dir, {"relax", source_input("poly_p_wave_da2.toml"), "--out", packing,
                            "--json", "--set", "packing.layers=12"}),
         packing);
  std::string bar = with_line(reference_input(), "layers = 200", "layers = 4");
  bar = with_line(bar, "periodic = [\"x\", \"y\"]", "periodic = [\"x\", \"y\", \"z\"]");
  bar = with_line(bar, "fixed_layers = [0, -1]", "fixed_layers = []");
  const std::string eigen_input = dir.write("eigen " + odd + ".toml", bar);
  const std::string eigen = dir.path("eigen " + odd + ".h5");
  // PETSc options both ways: by their prefix and after `--`.
  parsed(run_granwave(dir, {"eigen", eigen_input, "--out", eigen, "--json", "-eps_tol", "1e-10",
                            "--", "-eps_max_it", "1000"}),
         eigen);
  const std::string ensemble = dir.path("ensemble " + odd + ".h5");
  const nlohmann::json e =
      parsed(run_granwave(dir, {"ensemble", source_input("poly_p_wave_da2.toml"), "--realizations",
                                "1", "--out", ensemble, "--json", "--set", "packing.layers=12",
                                "--set", "run.duration=5e-5"}),
             ensemble);
  EXPECT_EQ(e["ran"], 1);
  const std::string modes = dir.path("modes " + odd + ".h5");
  parsed(run_granwave(dir, {"modes", source_input("standing_waves_poly.toml"), "--realizations",
                            "1", "--out", modes, "--json", "--set", "packing.layers=20", "--set",
                            "run.duration=4e-5", "--set", "output.interval=1e-6", "--set",
                            "modes.sets=[[2], [5]]"}),
         modes);
}

}  // namespace
}  // namespace granwave::cli_test
