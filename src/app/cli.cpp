#include "granwave/app/cli.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "granwave/app/cli_parse.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/git_revision.hpp"
#include "granwave/integrate/simd_target.hpp"
#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/simulation/run_monitor.hpp"

namespace granwave {

namespace {

// Each subcommand with its required arguments, from the same definitions as its help.
std::string main_help(std::span<const Subcommand> subcommands) {
  std::string help = "usage: granwave SUBCOMMAND [options]\n\nsubcommands:\n";
  for (const Subcommand& s : subcommands) {
    const DefinedSubcommand d = define_subcommand(s);
    help += "  " + std::string(s.name) + required_arguments(*d.app) + "\n";
    help += "      " + std::string(s.summary) + "\n";
  }
  help +=
      "\n`granwave SUBCOMMAND --help` or `granwave help SUBCOMMAND` describes each;\n"
      "`granwave --version` names the build. Exit status: 0 success, 2 bad input or usage,\n"
      "1 runtime failure.\n";
  return help;
}

}  // namespace

std::string version_text() {
  namespace b = build_info;
  const auto words = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& name : names) out += (out.empty() ? "" : " ") + name;
    return out;
  };
  return std::string("granwave ") + b::kVersion + " (git " + b::kGitRevision + ")\n" +
         "build: " + b::kBuildType + ", other loops compiled for " + b::simd_level() + "\n" +
         "SIMD: force pass on " + active_simd_target() + "; this CPU runs " +
         words(supported_simd_targets()) + "; compiled " + words(compiled_simd_targets()) + " (" +
         kSimdTargetVariable + "=NAME limits it)\n" + "libraries: HDF5 " + b::kHdf5Version +
         ", PETSc " + b::kPetscVersion + ", SLEPc " + b::kSlepcVersion + ", FFTW " +
         b::kFftwVersion + ", " + b::kMpiVersion + "\n";
}

namespace {

const Subcommand* find_subcommand(std::span<const Subcommand> subcommands,
                                  const std::string& name) {
  for (const Subcommand& s : subcommands)
    if (name == s.name) return &s;
  std::vector<std::string> names;
  for (const Subcommand& s : subcommands) names.emplace_back(s.name);
  const std::string suggestion = closest_name(name, names);
  throw UsageError{"unknown subcommand '" + name + "'" +
                   (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?")};
}

// The words of argv, each quoted for a POSIX shell where it would not read back alike.
std::string command_line(int argc, char** argv) {
  std::string line;
  for (int k = 0; k < argc; ++k) {
    const std::string word = k == 0 ? "granwave" : argv[k];
    const bool plain = !word.empty() && word.find_first_not_of(
                                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=.,/:@%") == std::string::npos;
    if (k > 0) line += ' ';
    if (plain) {
      line += word;
      continue;
    }
    line += '\'';
    for (char c : word) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

// How long a rank that met a bad input waits for the others to end too: they read the
// same input at about the same time, so a rank that is not there by then never comes.
constexpr double kFailureAgreementSeconds = 10.0;

// Ends every rank of the job with `status` after this rank's message (with its rank, as
// the others may have said nothing); returns only on a single process.
void end_job(Communicator& communicator, int status, const char* what, const char* message) {
  std::fprintf(stderr, "granwave: %s (rank %d): %s\n", what, communicator.rank(), message);
  std::fflush(stderr);
  communicator.abort(status);
}

// A variable of the environment that granwave reads holds a value it cannot use.
struct EnvironmentError {
  std::string message;
};

// Parses and runs; `usage` gets the usage text that goes with a usage error.
int dispatch(int argc, char** argv, Communicator& communicator,
             std::span<const Subcommand> subcommands, std::string& usage) {
  const bool talk = communicator.rank() == 0;
  usage = main_help(subcommands);
  if (argc < 2) throw UsageError{"missing SUBCOMMAND"};
  std::string name = argv[1];
  std::vector<std::string> words(argv + 2, argv + argc);
  // Before anything runs, so that --version shows the limit too.
  try {
    limit_simd_target_from_environment();
  } catch (const std::invalid_argument& e) {
    throw EnvironmentError{e.what()};
  }
  if (name == "--version" || name == "-V") {
    if (talk) std::fputs(version_text().c_str(), stdout);
    return kExitOk;
  }
  if (name == "--help" || name == "-h" || name == "help") {
    if (words.empty()) {
      if (talk) std::fputs(usage.c_str(), stdout);
      return kExitOk;
    }
    name = words.front();
    words = {"--help"};
  }
  const Subcommand& s = *find_subcommand(subcommands, name);
  DefinedSubcommand d = define_subcommand(s);
  usage = subcommand_usage(*d.app, s.petsc_options) + "`granwave " + name +
          " --help` describes every option.\n";
  Invocation invocation{communicator, {}, command_line(argc, argv)};
  if (s.petsc_options) invocation.petsc_options = take_petsc_options(words);
  if (!parse_subcommand(*d.app, name, words)) {
    if (talk) std::fputs(subcommand_help(*d.app).c_str(), stdout);
    return kExitOk;
  }
  return d.run(invocation);
}

}  // namespace

int cli_main(int argc, char** argv, Communicator& communicator,
             std::span<const Subcommand> subcommands) {
  const bool talk = communicator.rank() == 0;
  int status = kExitOk;
  std::string what, message;  // of a usage or input error
  std::string usage;          // of the subcommand met, else the main help
  try {
    status = dispatch(argc, argv, communicator, subcommands, usage);
  } catch (const UsageError& e) {
    status = kExitBadInput;
    what = "usage error";
    message = e.message;
  } catch (const EnvironmentError& e) {
    status = kExitBadInput;
    what = "environment error";
    message = e.message;
  } catch (const InputError& e) {
    status = kExitBadInput;
    what = "input error";
    message = e.what();
  } catch (const OutputRefused& e) {
    status = kExitBadInput;
    what = "output refused";
    message = e.message;
  } catch (const FileError& e) {
    // A file that opens but holds what no writer produces is bad input too.
    status = kExitBadInput;
    what = "file error";
    message = e.what();
  } catch (const FileKindError& e) {  // a file of another kind given where one is read
    status = kExitBadInput;
    what = "input error";
    message = e.what();
  } catch (const RunStopped& e) {
    // The monitor's decision was reduced over the ranks, so every rank of the run stops
    // here alike and rank 0 speaks for all (an ensemble member stops its group only: the
    // agreement below then ends the job).
    status = kExitRuntimeFailure;
    what = e.headline();
    message = e.detail();
  } catch (const std::exception& e) {
    // The other ranks may be waiting in a collective for this one: end them all.
    end_job(communicator, kExitRuntimeFailure, "runtime failure", e.what());
    return kExitRuntimeFailure;
  }
  // Usage and input are read alike on every rank, so a bad one normally stops every rank
  // here and rank 0 speaks for all. Some work (analyze) is rank 0's alone, so it may meet
  // one that the others never see: each such rank speaks for itself. A rank that does not
  // come (it waits in a collective for one that failed) would hang the job: abort it.
  const bool failed = !what.empty();
  const int count =
      communicator.count_failed_ranks(failed, failed ? kFailureAgreementSeconds : -1.0);
  if (count < 0) end_job(communicator, status, what.c_str(), message.c_str());
  if (failed && count < communicator.size())
    std::fprintf(stderr, "granwave: %s (rank %d): %s\n", what.c_str(), communicator.rank(),
                 message.c_str());
  else if (failed && talk)
    std::fprintf(stderr, "granwave: %s: %s\n", what.c_str(), message.c_str());
  if (failed && talk && what == "usage error") std::fprintf(stderr, "\n%s", usage.c_str());
  return status;
}

}  // namespace granwave
