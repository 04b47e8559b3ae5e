#include "granwave/app/realization_command.hpp"

#include <CLI/CLI.hpp>

#include "granwave/config/input.hpp"

namespace granwave {

void add_realization_arguments(CLI::App& app, RealizationArguments& a, const char* what,
                               const char* out_description) {
  add_file(app, a.common, "INPUT.toml", "the input file (docs/input-reference.md)");
  app.add_option("--realizations", a.realizations,
                 std::string("number of ") + what + ", >= 1 (required)")
      ->type_name("R")
      ->required();
  app.add_option("--ranks-per-realization", a.ranks_per_realization,
                 "ranks per realization, dividing the job's ranks (default 1)")
      ->type_name("g");
  add_out(app, a.common, "FILE.h5", out_description);
  add_set(app, a.common, "override any input key by its dotted path; repeatable");
}

RealizationPlan realization_plan(const RealizationArguments& a, const Communicator& world,
                                 const char* name) {
  require_file(a.common, name, "an INPUT.toml");
  RealizationPlan plan;
  plan.input_file = a.common.file;
  plan.overrides = a.common.overrides;
  plan.overrides.push_back("output.progress=false");
  plan.out = a.common.out;
  plan.realizations = parse_positive_int("--realizations", a.realizations);
  plan.ranks_per_realization =
      parse_positive_int("--ranks-per-realization", a.ranks_per_realization);
  if (world.size() % plan.ranks_per_realization != 0)
    throw UsageError{"--ranks-per-realization " + std::to_string(plan.ranks_per_realization) +
                     " does not divide the " + std::to_string(world.size()) + " ranks of the job"};
  if (a.common.verbosity == Verbosity::verbose) {
    const Input input = load_input(plan.input_file, plan.overrides);
    if (world.rank() == 0) print_effective_input(input.toml_text);
  }
  return plan;
}

// Where the workflow's per-realization lines go (see StdoutDiversion).
StdoutDiversion::To realization_lines(const CommonOptions& o) {
  if (o.verbosity == Verbosity::quiet) return StdoutDiversion::To::null_device;
  return o.json ? StdoutDiversion::To::stderr_stream : StdoutDiversion::To::nowhere_else;
}

}  // namespace granwave
