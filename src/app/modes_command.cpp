// `granwave modes INPUT.toml --realizations R [--ranks-per-realization g] --out FILE.h5`
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "granwave/app/cli.hpp"
#include "granwave/workflows/modes.hpp"

namespace granwave {

namespace {

const char* kModesHelp =
    "usage: granwave modes INPUT.toml --realizations R [--ranks-per-realization g]\n"
    "                      --out FILE.h5 [--set key=value]...\n"
    "\n"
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
    "same command after a kill skips what is there and gives the same FILE.h5.\n"
    "\n"
    "  --realizations R             number of packings (seeds), >= 1 (required)\n"
    "  --ranks-per-realization g    ranks per packing, dividing the job's ranks (1)\n"
    "  --out FILE.h5                the mode file (required)\n"
    "  --set key=value              override any input key by its dotted path; repeatable\n"
    "  --help                       this text\n";

constexpr const char* kValued[] = {"--realizations", "--ranks-per-realization"};

void print_summary(const ModeEnsembleRecord& m) {
  std::printf(
      "granwave: %zu sets, %zu packings; early-time fits over samples %d..%d "
      "(t = %.3g .. %.3g s)\n",
      m.sets.size(), m.realizations.size(), m.fit_first, m.fit_last, m.early_time.at(m.fit_first),
      m.early_time.at(m.fit_last));
  std::printf("  kappa   b^i [s^-2]   sum_j b^i_j   c^i [s^-2]    b^i unscaled\n");
  for (const ModeSetAverage& a : m.sets)
    if (a.has_rates)
      std::printf("  %5d   %.4e   %.4e    %.4e    %.4e\n", a.inserted.front(), a.rates.decay,
                  a.rates.sum_into, a.rates.c_i, a.rates.decay_unscaled);
  if (!m.has_linear_growth) return;
  const LinearGrowthRecord& lg = m.linear_growth;
  const std::vector<double>& per = lg.c_hat_per_realization;
  double mean = 0.0, spread = 0.0;
  for (double c : per) mean += c / per.size();
  for (double c : per) spread += (c - mean) * (c - mean);
  spread = per.size() > 1 ? std::sqrt(spread / (per.size() - 1)) : 0.0;
  std::printf("granwave: c_hat = %.4e +- %.2e s^-2 (averaged spectra, fit standard error)\n",
              lg.c_hat, lg.c_hat_stderr);
  std::printf("granwave: c_hat per packing: mean %.4e, standard deviation %.2e s^-2 over %zu\n",
              mean, spread, per.size());
}

}  // namespace

int modes_subcommand(int argc, char** argv, Communicator& communicator) {
  const CommonArguments args = parse_common_arguments(argc, argv, {}, kValued);
  if (args.help) {
    if (communicator.rank() == 0) std::fputs(kModesHelp, stdout);
    return kExitOk;
  }
  if (args.json) throw UsageError{"unknown option '--json'"};
  if (args.file.empty()) throw UsageError{"modes needs an INPUT.toml"};
  if (args.out.empty()) throw UsageError{"modes needs --out FILE.h5"};
  ModesOptions options;
  options.input_file = args.file;
  options.overrides = args.overrides;
  options.out = args.out;
  options.overrides.push_back("output.progress=false");
  const RealizationArguments grouped =
      parse_realization_arguments(args, communicator.size(), "modes");
  options.realizations = grouped.realizations;
  options.ranks_per_realization = grouped.ranks_per_realization;
  const ModesOutcome outcome = run_modes(options, communicator);
  if (communicator.rank() == 0) {
    print_summary(outcome.record);
    std::printf("granwave: wrote %s (%d packings; this group ran %d, skipped %d)\n",
                options.out.c_str(), options.realizations, outcome.realizations.ran,
                outcome.realizations.skipped);
  }
  return kExitOk;
}

}  // namespace granwave
