#pragma once
// The granwave command line (interfaces.md "Command line", docs/user-guide.md "Flags of
// every subcommand"), parsed with CLI11. Exit status: 0 success, 2 bad input or usage,
// 1 runtime failure.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "granwave/domain/communicator.hpp"

namespace CLI {
class App;
}

namespace granwave {

inline constexpr int kExitOk = 0, kExitRuntimeFailure = 1, kExitBadInput = 2;

// Thrown for a malformed command line; cli_main prints it with the usage of the
// subcommand that was being parsed or run (the main help before one is known), exit 2.
struct UsageError {
  std::string message;
};

// Thrown when an output may not be written (it is one of the inputs, or another command
// holds its claim), before anything is written: exit 2 (granwave/app/output_guard.hpp).
struct OutputRefused {
  std::string message;
};

// What a subcommand's work gets once its command line is parsed.
struct Invocation {
  Communicator& communicator;
  std::vector<std::string> petsc_options;  // passed through untouched (eigen only)
  std::string command_line;                // as typed (words quoted where needed), for logs
};

using SubcommandRun = std::function<int(const Invocation&)>;

// One subcommand: `define` declares its positional argument and options on `app` (help,
// usage and parsing all come from these definitions) and returns the work to run once
// they are parsed, on every rank; only rank 0 should print.
struct Subcommand {
  const char* name;
  const char* summary;  // one line for the main help and the top of the subcommand's help
  SubcommandRun (*define)(CLI::App& app);
  bool petsc_options = false;  // -eps_* ... and everything after `--` go to PETSc
};

// Parses argv[1] as the subcommand and the rest with its definitions, then runs it;
// turns UsageError and InputError into exit status 2 and any other exception into 1
// (aborting all ranks). `granwave help SUBCOMMAND` is `granwave SUBCOMMAND --help`.
int cli_main(int argc, char** argv, Communicator& communicator,
             std::span<const Subcommand> subcommands);

// The common flags. Each subcommand binds the ones its row of the flag table lists, with
// the adders below, so that a flag means the same and reads the same everywhere.
enum class Verbosity { quiet, normal, verbose };

struct CommonOptions {
  std::string file;                    // the positional INPUT.toml or FILE.h5
  std::string out;                     // --out FILE
  std::vector<std::string> overrides;  // --set key=value, in order
  bool json = false;                   // --json: one JSON object on stdout, nothing else
  std::string field;                   // --field NAME
  Verbosity verbosity = Verbosity::normal;
  std::string log;         // --log FILE ("none" or "": no log)
  bool log_given = false;  // else the default beside the output (log_path)

  // Whether rank `rank` prints the human summary (not with --quiet or --json).
  bool summary_on(int rank) const { return rank == 0 && !json && verbosity != Verbosity::quiet; }
  bool verbose_on(int rank) const { return rank == 0 && verbosity == Verbosity::verbose; }
};

// The positional file (`name` = "INPUT.toml" or "FILE.h5"); required, checked before
// the work with require_file so that the message can say what the file is.
void add_file(CLI::App& app, CommonOptions& o, const char* name, const char* description);
void require_file(const CommonOptions& o, const char* subcommand, const char* what);
// `-o, --out NAME`: required, or optional with the default `optional_default` describes.
void add_out(CLI::App& app, CommonOptions& o, const char* name, const std::string& description,
             const char* optional_default = nullptr);
void add_set(CLI::App& app, CommonOptions& o, const std::string& description);
void add_json(CLI::App& app, CommonOptions& o, const std::string& description);
void add_field(CLI::App& app, CommonOptions& o, const char* default_field,
               const std::string& description);
// `-q, --quiet` and `-v, --verbose` (exclusive); `verbose` says what -v adds.
void add_verbosity(CLI::App& app, CommonOptions& o, const std::string& verbose);
// `--log FILE`: the log of the work (granwave/app/run_log.hpp), by default beside --out.
void add_log(CLI::App& app, CommonOptions& o);

// The value of a count option such as --realizations: an integer in [1, 1000000], else a
// UsageError naming the option.
int parse_positive_int(const std::string& option, const std::string& text);

// Whether `text` is valid UTF-8 (a file name that can go into TOML or JSON unchanged).
bool is_utf8(const std::string& text);

// What `granwave --version` prints: version, git revision, build type, SIMD, libraries.
std::string version_text();

// Prints the effective input (after --set) on stderr for --verbose.
void print_effective_input(const std::string& toml_text);

// The subcommands (src/app/*_command.cpp), in the order of the main help.
SubcommandRun define_run(CLI::App& app);
SubcommandRun define_analyze(CLI::App& app);
SubcommandRun define_lattice(CLI::App& app);
SubcommandRun define_relax(CLI::App& app);
SubcommandRun define_ensemble(CLI::App& app);
SubcommandRun define_eigen(CLI::App& app);
SubcommandRun define_modes(CLI::App& app);
SubcommandRun define_master_equation(CLI::App& app);

}  // namespace granwave
