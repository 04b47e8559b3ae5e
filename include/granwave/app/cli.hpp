#pragma once
// The granwave command line (interfaces.md "Command line"). Exit status: 0 success,
// 2 bad input or usage, 1 runtime failure.
#include <span>
#include <string>
#include <vector>

#include "granwave/domain/communicator.hpp"

namespace granwave {

inline constexpr int kExitOk = 0, kExitRuntimeFailure = 1, kExitBadInput = 2;

// Thrown for a malformed command line; cli_main prints it with the main help, exit 2.
struct UsageError {
  std::string message;
};

// One subcommand: `main` gets the whole argv (argv[1] is the subcommand's name) and
// runs on every rank; only rank 0 should print.
struct Subcommand {
  const char* name;
  const char* summary;  // "ARGS   what it does", printed after the name in the main help
  int (*main)(int argc, char** argv, Communicator& communicator);
};

// Dispatches argv[1] to the matching subcommand; turns UsageError and InputError into
// exit status 2 and any other exception into 1 (aborting all ranks).
int cli_main(int argc, char** argv, Communicator& communicator,
             std::span<const Subcommand> subcommands);

// The arguments most subcommands share: one positional file, `--set key=value`
// (repeatable), `--out FILE`, `--json`, `--help`, plus flags and valued options of the
// subcommand's own. Unknown options are a UsageError.
struct CommonArguments {
  std::string file;
  std::vector<std::string> overrides;
  std::string out;
  bool json = false;
  bool help = false;
  std::vector<std::string> flags;                           // given flags, as named
  std::vector<std::pair<std::string, std::string>> valued;  // (option, value)
};

CommonArguments parse_common_arguments(int argc, char** argv,
                                       std::span<const char* const> extra_flags = {},
                                       std::span<const char* const> extra_valued = {});

bool has_flag(const CommonArguments& args, const std::string& flag);

// The value of a count option such as --realizations: an integer in [1, 1000000], else a
// UsageError naming the option.
int parse_positive_int(const std::string& option, const std::string& text);

// `--realizations R` (required) and `--ranks-per-realization g` (default 1, dividing the
// job's ranks) of the grouped subcommands (ensemble, modes); `name` is the subcommand's,
// for the messages.
struct RealizationArguments {
  int realizations = 0;
  int ranks_per_realization = 1;
};
RealizationArguments parse_realization_arguments(const CommonArguments& args, int job_ranks,
                                                 const std::string& name);

// The `run` subcommand (src/app/run_command.cpp).
int run_subcommand(int argc, char** argv, Communicator& communicator);
// The `eigen` subcommand (src/app/eigen_command.cpp).
int eigen_subcommand(int argc, char** argv, Communicator& communicator);
// The `relax` subcommand (src/app/relax_command.cpp).
int relax_subcommand(int argc, char** argv, Communicator& communicator);
// The `ensemble` subcommand (src/app/ensemble_command.cpp).
int ensemble_subcommand(int argc, char** argv, Communicator& communicator);
// The `analyze` subcommand (src/app/analyze_command.cpp).
int analyze_subcommand(int argc, char** argv, Communicator& communicator);

// The `modes` subcommand (src/app/modes_command.cpp).
int modes_subcommand(int argc, char** argv, Communicator& communicator);

// The `lattice` subcommand (src/app/lattice_command.cpp).
int lattice_subcommand(int argc, char** argv, Communicator& communicator);
// The `master-equation` subcommand (src/app/master_equation_command.cpp).
int master_equation_subcommand(int argc, char** argv, Communicator& communicator);

}  // namespace granwave
