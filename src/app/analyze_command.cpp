// `granwave analyze FILE.h5 [--out A.h5]`: the analysis products of a run file, written to
// a separate analysis file. The run file is only read.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "granwave/analysis/noise_floor.hpp"
#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/reports/analysis_report.hpp"
#include "granwave/reports/wall_pulse_report.hpp"

namespace granwave {

namespace {

// RUN.h5 -> RUN.analysis.h5, beside the run file.
std::string default_analysis_file(const std::string& run_file) {
  const std::string_view suffix = ".h5";
  if (run_file.size() > suffix.size() && run_file.ends_with(suffix))
    return run_file.substr(0, run_file.size() - suffix.size()) + ".analysis.h5";
  return run_file + ".analysis.h5";
}

void warn(const std::string& message) {
  std::fprintf(stderr, "granwave analyze: warning: %s\n", message.c_str());
}

// The pre-pulse motion against the signal at the receivers of analysis.fit_layers at least
// 10 layers from the source (nearer, a discrete bar's precursor ahead of distance / (2 V_p)
// is not negligible): nothing in the bar outruns twice the stiffness tensor's V_p
// (docs/analysis.md, "Noise floor").
void check_noise_floor(const RunFileContents& run, AnalysisReport& r) {
  const auto field = std::find(run.layer_fields.begin(), run.layer_fields.end(), r.field);
  if (field == run.layer_fields.end()) return;
  std::vector<int> receivers;
  std::vector<double> distance;
  for (std::size_t k = 0; k < r.tof.layer.size(); ++k)
    if (r.tof.layer[k] >= r.fit_layers[0] && r.tof.layer[k] <= r.fit_layers[1] &&
        r.tof.z[k] >= 10 * r.layer_spacing)
      receivers.push_back(r.tof.layer[k]), distance.push_back(r.tof.z[k]);
  const NoiseFloor noise =
      noise_floor(run.layer_data[static_cast<std::size_t>(field - run.layer_fields.begin())],
                  run.layer_z.size(), r.window_samples, r.sample_interval, receivers, distance,
                  2.0 * r.stiffness.speed.vp_z);
  if (noise.worst_ratio() <= kNoiseFloorFraction) return;
  const ReceiverNoise& worst = noise.receivers[static_cast<std::size_t>(noise.worst)];
  char text[400];
  std::snprintf(text, sizeof text,
                "noise floor: before the pulse can reach it, layer %d moves %.3g (%.2g %% of its "
                "peak %.3g in %s), above %.3g %%: the packing was not at rest (see "
                "relax.force_residual)",
                worst.layer, worst.noise, 100.0 * worst.ratio, worst.peak, r.field.c_str(),
                100.0 * kNoiseFloorFraction);
  r.warnings.emplace_back(text);
}

int analyze(const CommonOptions& o, Communicator& communicator) {
  require_file(o, "analyze", "a run file FILE.h5");
  std::vector<std::string> overrides = o.overrides;
  if (!o.field.empty())
    overrides.push_back(
        override_with_origin("analysis.field=" + toml_string(o.field), "--field " + o.field));
  // The analysis is serial and small: rank 0 does it all. The other ranks have nothing to
  // wait for (and must not block, so that an error on rank 0 cannot hang them).
  if (communicator.rank() != 0) return kExitOk;
  std::error_code error;
  const auto status = std::filesystem::status(o.file, error);
  if (!std::filesystem::exists(status))
    throw InputError(o.file, 0, "", "cannot open run file: no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(o.file, 0, "", "cannot open run file: not a regular file");
  const std::string out = o.out.empty() ? default_analysis_file(o.file) : o.out;
  if (same_file(o.file, out))
    throw InputError(o.file, 0, "",
                     "--out " + out + " is the run file itself; analyze never writes into the " +
                         "run file: choose another --out");
  // Two analyses of one run share the analysis file (and its staging name): one at a time.
  const OutputClaim claim =
      guard_outputs(communicator, {out, {staging_path(out)}, {o.file}}, false);
  require_file_kind(o.file, file_kind::run, "`granwave analyze`");
  const RunFileContents run = read_run_file(o.file);
  const AnalysisInput settings = load_analysis_settings(run.input_toml, o.file, overrides);
  if (o.verbose_on(0)) print_effective_input(run.input_toml);
  const RunFacts facts = run_facts(run.input_toml, o.file);
  if (facts.source_type == "wall_cosine") {
    // A tablet's sound test: the walls' stresses, not the layers, carry the signal.
    const WallPulseReport pulse = wall_pulse_report(run, facts.source_wall, o.file);
    if (!run.complete) warn(o.file + " is incomplete (complete = 0)");
    write_wall_pulse_file(out, GRANWAVE_VERSION, o.file, run.input_toml, pulse);
    if (o.json) print_json(wall_pulse_json(pulse, out));
    if (o.summary_on(0)) {
      std::fputs(wall_pulse_summary(pulse).c_str(), stdout);
      std::printf("  written to %s, group /analysis/wall_pulse\n", out.c_str());
    }
    return kExitOk;
  }
  AnalysisReport report = analyze_run(run, o.file, facts, settings);
  check_noise_floor(run, report);
  if (!run.complete) warn(o.file + " is incomplete (complete = 0)");
  for (const std::string& w : report.warnings) warn(w);
  bool replaced_other_run = false;
  const std::string group = write_analysis_file(out, {GRANWAVE_VERSION, o.file, run.input_toml},
                                                report, &replaced_other_run);
  if (replaced_other_run)
    warn(out + " held the analyses of another run (a different input); started it afresh");
  if (o.json) std::fputs(analysis_json(report, out, group).c_str(), stdout);
  if (o.summary_on(0)) {
    std::fputs(analysis_summary(report).c_str(), stdout);
    std::printf("  written to %s, group %s\n", out.c_str(), group.c_str());
  }
  return kExitOk;
}

}  // namespace

SubcommandRun define_analyze(CLI::App& app) {
  app.description(
      "Time of flight, dispersion relation, frequency-space diagram, spectral ratio,\n"
      "stiffness tensor and damping ratio of a run file (docs/analysis.md). Reads FILE.h5\n"
      "only; writes the products to the analysis file under /analysis/<field>/<settings>\n"
      "(keeping the analyses of other fields and settings) and prints a summary.\n"
      "Settings come from the [analysis] table of the run's stored input, then --field\n"
      "and --set; unset layer ranges are derived from the bar's length.");
  auto o = std::make_shared<CommonOptions>();
  add_file(app, *o, "FILE.h5", "the run file (only read)");
  add_out(app, *o, "A.h5", "the analysis file to add the products to", "FILE.analysis.h5");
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
