// `granwave modes INPUT.toml --realizations R [--ranks-per-realization g] --out FILE.h5`
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>

#include "granwave/app/realization_command.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/workflows/modes.hpp"

namespace granwave {

namespace {

// Mean and standard deviation of c_hat over the packings.
std::pair<double, double> c_hat_spread(const std::vector<double>& per) {
  double mean = 0.0, spread = 0.0;
  for (double c : per) mean += c / per.size();
  for (double c : per) spread += (c - mean) * (c - mean);
  spread = per.size() > 1 ? std::sqrt(spread / (per.size() - 1)) : 0.0;
  return {mean, spread};
}

// The thesis's reading as the headline, the other readings and windows beside it.
void print_c_hat_estimates(const std::vector<CHatEstimate>& estimates, double dt) {
  if (estimates.empty()) return;
  const CHatEstimate& h = estimates.front();
  std::printf(
      "granwave: c_hat at the thesis's reading (b^i_j = A~/t^2 at t = %zu steps, %.3g s;"
      " its Fig. 5.14) = %.4e s^-2; per packing %.4e +- %.2e (std)\n",
      h.first, static_cast<double>(h.first) * dt, h.c_hat, h.per_packing_mean, h.per_packing_std);
  std::printf("  c_hat against the window:            averaged [s^-2]   per packing [s^-2]\n");
  for (const CHatEstimate& e : estimates)
    std::printf("  %-32s   %.4e        %.4e +- %.2e\n", c_hat_estimate_label(e).c_str(), e.c_hat,
                e.per_packing_mean, e.per_packing_std);
}

void print_summary(const ModeEnsembleRecord& m) {
  std::printf("granwave: %s, %s; early-time fits over samples %d..%d (t = %.3g .. %.3g s)\n",
              count_text(static_cast<long long>(m.sets.size()), "set").c_str(),
              count_text(static_cast<long long>(m.realizations.size()), "packing").c_str(),
              m.fit_first, m.fit_last, m.early_time.at(m.fit_first), m.early_time.at(m.fit_last));
  std::printf("  kappa   b^i [s^-2]   sum_j b^i_j   c^i [s^-2]    b^i unscaled\n");
  for (const ModeSetAverage& a : m.sets)
    if (a.has_rates)
      std::printf("  %5d   %.4e   %.4e    %.4e    %.4e\n", a.inserted.front(), a.rates.decay,
                  a.rates.sum_into, a.rates.c_i, a.rates.decay_unscaled);
  if (!m.has_linear_growth) return;
  const LinearGrowthRecord& lg = m.linear_growth;
  const auto [mean, spread] = c_hat_spread(lg.c_hat_per_realization);
  std::printf("granwave: c_hat = %.4e +- %.2e s^-2 (averaged spectra, fit standard error)\n",
              lg.c_hat, lg.c_hat_stderr);
  std::printf(
      "granwave: c_hat per packing: mean %.4e, standard deviation %.2e s^-2 over %s\n", mean,
      spread,
      count_text(static_cast<long long>(lg.c_hat_per_realization.size()), "packing").c_str());
}

void print_modes_json(const ModesOptions& options, const ModesOutcome& outcome) {
  const ModeEnsembleRecord& m = outcome.record;
  JsonObject rates = JsonObject::array();
  for (const ModeSetAverage& a : m.sets)
    if (a.has_rates)
      rates.push_back(JsonObject{{"kappa", a.inserted.front()},
                                 {"decay", a.rates.decay},
                                 {"sum_into", a.rates.sum_into},
                                 {"c_i", a.rates.c_i},
                                 {"decay_unscaled", a.rates.decay_unscaled}});
  JsonObject json{{"file", options.out},
                  {"realizations", options.realizations},
                  {"ran", outcome.realizations.ran},
                  {"skipped", outcome.realizations.skipped},
                  {"sets", m.sets.size()},
                  {"rates", rates}};
  if (m.has_linear_growth) {
    json["c_hat"] = m.linear_growth.c_hat;
    json["c_hat_stderr"] = m.linear_growth.c_hat_stderr;
    json["c_hat_per_realization"] = m.linear_growth.c_hat_per_realization;
  }
  JsonObject estimates = JsonObject::array();
  for (const CHatEstimate& e : outcome.c_hat_estimates)
    estimates.push_back(JsonObject{{"method", c_hat_estimate_label(e)},
                                   {"c_hat", e.c_hat},
                                   {"per_packing_mean", e.per_packing_mean},
                                   {"per_packing_std", e.per_packing_std}});
  // The first is the thesis's reading, the headline.
  if (!estimates.empty()) json["c_hat_thesis_reading"] = estimates.front()["c_hat"];
  json["c_hat_windows"] = estimates;
  print_json(json);
}

int modes(const RealizationArguments& a, const Invocation& in) {
  Communicator& communicator = in.communicator;
  ModesOptions options;
  RealizationPlan plan = realization_plan(a, communicator, "modes");
  const OutputClaim claim = guard_realization_outputs(a, plan, communicator);
  const std::unique_ptr<RunLog> log = open_log(a, plan, in);
  plan.fill(options);
  const ModesOutcome outcome = [&] {
    const StdoutDiversion diversion(realization_lines(a.common));
    return run_modes(options, communicator);
  }();
  if (communicator.rank() == 0 && a.common.json) print_modes_json(options, outcome);
  const std::string wrote = "wrote " + options.out + " (" +
                            count_text(options.realizations, "packing") + "; this group ran " +
                            std::to_string(outcome.realizations.ran) + ", skipped " +
                            std::to_string(outcome.realizations.skipped) + ")";
  if (communicator.rank() == 0) log->write(wrote);
  if (a.common.summary_on(communicator.rank())) {
    print_summary(outcome.record);
    print_c_hat_estimates(outcome.c_hat_estimates, outcome.record.dt);
    std::printf("granwave: %s\n", wrote.c_str());
  }
  return kExitOk;
}

}  // namespace

SubcommandRun define_modes(CLI::App& app) {
  app.description(
      "Standing waves and mode conversion (thesis 5.2): for each of R packings (realization\n"
      "r uses packing.polydispersity.seed + r; without polydispersity R = 1), relaxes the\n"
      "packing once and inserts every mode set of [modes] sets (default: source.modes) as a\n"
      "standing wave of source.amplitude, recording the mode-number spectra A(kappa, t) of\n"
      "the [modes] fields at every step for modes.early_steps steps and at every\n"
      "output.interval up to run.duration. FILE.h5 gets, per set, the spectra averaged over\n"
      "the packings (mean of |F|), the scaled amplitudes of eq. 5.4, the frequency-mode\n"
      "image, and for mono-chromatic sets the early-time rates b^i, b^i_j, c^i fitted over\n"
      "samples modes.fit_first .. modes.fit_last; then c_hat of b^i_j = c_hat kappa_i\n"
      "kappa_j with its spread over the packings. The job's ranks form groups of g, each\n"
      "running its share of the packings; files go to FILE.h5.parts/, and rerunning the\n"
      "same command after a kill skips what is there and gives the same FILE.h5.");
  auto a = std::make_shared<RealizationArguments>();
  add_realization_arguments(app, *a, "packings (seeds)", "the mode file to write");
  add_json(app, a->common,
           "print file, counts, the rates of the mono-chromatic sets and c_hat as one\n"
           "JSON object instead of the summary");
  add_verbosity(app, a->common, "also print the effective input first");
  return [a](const Invocation& in) { return modes(*a, in); };
}

}  // namespace granwave
