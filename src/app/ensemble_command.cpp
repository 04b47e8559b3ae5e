// `granwave ensemble INPUT.toml --realizations R [--ranks-per-realization g] --out FILE.h5`
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "granwave/app/realization_command.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/workflows/ensemble.hpp"

namespace granwave {

namespace {

int ensemble(const RealizationArguments& a, const Invocation& in) {
  Communicator& communicator = in.communicator;
  EnsembleOptions options;
  RealizationPlan plan = realization_plan(a, communicator, "ensemble");
  const OutputClaim claim = guard_realization_outputs(a, plan, communicator);
  const std::unique_ptr<RunLog> log = open_log(a, plan, in);
  plan.fill(options);
  options.field = a.common.field;
  const EnsembleOutcome outcome = [&] {
    const StdoutDiversion diversion(realization_lines(a.common));
    return run_ensemble(options, communicator);
  }();
  if (communicator.rank() == 0 && a.common.json)
    print_json(JsonObject{{"file", options.out},
                          {"field", options.field},
                          {"realizations", options.realizations},
                          {"ran", outcome.ran},
                          {"skipped", outcome.skipped}});
  const std::string wrote = "wrote " + options.out + " (" +
                            count_text(options.realizations, "realization") + "; this group ran " +
                            std::to_string(outcome.ran) + ", skipped " +
                            std::to_string(outcome.skipped) + ")";
  if (communicator.rank() == 0) log->write(wrote);
  if (a.common.summary_on(communicator.rank())) std::printf("granwave: %s\n", wrote.c_str());
  return kExitOk;
}

}  // namespace

SubcommandRun define_ensemble(CLI::App& app) {
  app.description(
      "Runs R realizations of a weakly polydisperse wave run (INPUT.toml needs a\n"
      "[packing.polydispersity] table; realization r uses seed + r): each relaxes its\n"
      "packing, excites, records, and transforms the chosen layer signal. The job's ranks\n"
      "form groups of g, each running its share of the realizations. FILE.h5 gets the\n"
      "per-realization summaries (coordination number, relaxation, first-lobe speed,\n"
      "clapping contacts) and the mean and standard error over the realizations of the\n"
      "signals, of |F(f, z)| (frequency-space diagram) and of |F(f, k)| (dispersion image).\n"
      "Realization files go to FILE.h5.parts/; rerunning the same command after a kill\n"
      "skips the realizations already there and gives the same FILE.h5.");
  auto a = std::make_shared<RealizationArguments>();
  add_realization_arguments(app, *a, "realizations (seeds)", "the ensemble file to write");
  add_json(app, a->common,
           "print file, field, realizations, ran and skipped as one JSON object\n"
           "instead of the summary");
  add_field(app, a->common, "v_z", "layer signal to analyse, e.g. sigma_zz");
  add_verbosity(app, a->common, "also print the effective input first");
  return [a](const Invocation& in) { return ensemble(*a, in); };
}

}  // namespace granwave
