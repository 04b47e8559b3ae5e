// `granwave analyze FILE.h5`: the analysis products of a run file, written to /analysis.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "granwave/app/cli.hpp"
#include "granwave/config/input.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/reports/analysis_report.hpp"

namespace granwave {

namespace {

int analyze(const CommonOptions& o, Communicator& communicator) {
  require_file(o, "analyze", "a run file FILE.h5");
  std::vector<std::string> overrides = o.overrides;
  if (!o.field.empty()) overrides.push_back("analysis.field=" + toml_string(o.field));
  // The analysis is serial and small: rank 0 does it all. The other ranks have nothing to
  // wait for (and must not block, so that an error on rank 0 cannot hang them).
  if (communicator.rank() != 0) return kExitOk;
  std::error_code error;
  if (!std::filesystem::is_regular_file(o.file, error))
    throw InputError(o.file, 0, "", "cannot open run file: no such file");
  const RunFileContents run = read_run_file(o.file);
  const AnalysisInput settings = load_analysis_settings(run.input_toml, o.file, overrides);
  if (o.verbose_on(0)) print_effective_input(run.input_toml);
  const AnalysisReport report =
      analyze_run(run, o.file, run_facts(run.input_toml, o.file), settings);
  if (!run.complete)
    std::fprintf(stderr, "granwave analyze: warning: %s is incomplete (complete = 0)\n",
                 o.file.c_str());
  write_analysis(o.file, report);
  if (o.json) std::fputs(analysis_json(report).c_str(), stdout);
  if (o.summary_on(0)) std::fputs(analysis_summary(report).c_str(), stdout);
  return kExitOk;
}

}  // namespace

SubcommandRun define_analyze(CLI::App& app) {
  app.description(
      "Time of flight, dispersion relation, frequency-space diagram, spectral ratio,\n"
      "stiffness tensor and damping ratio of a run file (docs/analysis.md). Writes them\n"
      "under /analysis in FILE.h5 (replacing an earlier analysis) and prints a summary.\n"
      "Settings come from the [analysis] table of the run's stored input, then --field\n"
      "and --set.");
  auto o = std::make_shared<CommonOptions>();
  add_file(app, *o, "FILE.h5", "the run file");
  add_set(app, *o, "override an analysis.* key, e.g. --set analysis.srt_layers=[15,30]");
  add_json(app, *o, "print one JSON object (docs/analysis.md) instead of the summary");
  // No default of its own: without --field, analysis.field (or the run's source) decides.
  app.add_option("--field", o->field,
                 "the layer signal to analyse, as --set analysis.field=NAME\n"
                 "(default: analysis.field, else chosen from the run's source)")
      ->type_name("NAME");
  add_verbosity(app, *o, "also print the run's stored input first");
  return [o](const Invocation& in) { return analyze(*o, in.communicator); };
}

}  // namespace granwave
