#pragma once
// The parsing side of the command line (src/app/cli_parse.cpp): one CLI11 app per
// subcommand, built from the subcommand's definitions, its help and usage text in
// granwave's layout, and CLI11's parse errors in granwave's words.
#include <memory>
#include <string>
#include <vector>

#include "granwave/app/cli.hpp"

namespace granwave {

// A subcommand's CLI11 app and the work its definitions return.
struct DefinedSubcommand {
  std::unique_ptr<CLI::App> app;
  SubcommandRun run;
};

DefinedSubcommand define_subcommand(const Subcommand& s);

// "usage: granwave NAME ARGS..." generated from the definitions, wrapped.
std::string subcommand_usage(const CLI::App& app, bool petsc_options);
// The positional and the required options only, as the main help lists them.
std::string required_arguments(const CLI::App& app);
// The whole --help text of the subcommand.
std::string subcommand_help(const CLI::App& app);

// Takes the PETSc options out of `words` (the arguments after the subcommand's name):
// every word after `--`, and every -eps_* -st_* -ksp_* -pc_* -mat_* -bv_* -ds_* -rg_* -fn_*
// -log_* -options_* word with the value that follows it (a word not starting with '-',
// or a number).
std::vector<std::string> take_petsc_options(std::vector<std::string>& words);

// Parses `words` with the app; a UsageError in granwave's words for anything CLI11
// refuses (unknown options with a suggestion, missing values, missing required options).
// Returns false if --help was asked for (the help is printed on rank 0 by the caller).
bool parse_subcommand(CLI::App& app, const std::string& name, std::vector<std::string> words);

// The closest of `candidates` to `word` if it is close enough to be a typo, else "".
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace granwave
