#include "granwave/app/realization_command.hpp"

#include <CLI/CLI.hpp>

#include "granwave/config/input.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/io/staged_file.hpp"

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
  add_log(app, a.common);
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
                     " does not divide the job's " + count_text(world.size(), "rank")};
  const Input input = load_input(plan.input_file, plan.overrides);
  plan.toml_text = input.toml_text;
  plan.packing_file = packing_input(input);
  if (a.common.verbose_on(world.rank())) print_effective_input(plan.toml_text);
  return plan;
}

OutputClaim guard_realization_outputs(const RealizationArguments& a, const RealizationPlan& plan,
                                      Communicator& world) {
  return guard_outputs(world,
                       {plan.out,
                        {staging_path(plan.out), log_path(a.common, plan.out), plan.out + ".parts"},
                        {plan.input_file, plan.packing_file}});
}

std::unique_ptr<RunLog> open_log(const RealizationArguments& a, RealizationPlan& plan,
                                 const Invocation& in) {
  auto log = std::make_unique<RunLog>(log_path(a.common, plan.out), in.communicator);
  log->write_header(in, plan.toml_text);
  if (log->on()) plan.report = [sink = log.get()](const std::string& line) { sink->write(line); };
  return log;
}

// Where the workflow's per-realization lines go (see StdoutDiversion).
StdoutDiversion::To realization_lines(const CommonOptions& o) {
  if (o.verbosity == Verbosity::quiet) return StdoutDiversion::To::null_device;
  return o.json ? StdoutDiversion::To::stderr_stream : StdoutDiversion::To::nowhere_else;
}

}  // namespace granwave
