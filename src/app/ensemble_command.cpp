// `granwave ensemble INPUT.toml --realizations R [--ranks-per-realization g] --out FILE.h5`
#include <cstdio>
#include <stdexcept>

#include "granwave/app/cli.hpp"
#include "granwave/workflows/ensemble.hpp"

namespace granwave {

namespace {

const char* kEnsembleHelp =
    "usage: granwave ensemble INPUT.toml --realizations R [--ranks-per-realization g]\n"
    "                         --out FILE.h5 [--field v_z] [--set key=value]...\n"
    "\n"
    "Runs R realizations of a weakly polydisperse wave run (INPUT.toml needs a\n"
    "[packing.polydispersity] table; realization r uses seed + r): each relaxes its\n"
    "packing, excites, records, and transforms the chosen layer signal. The job's ranks\n"
    "form groups of g, each running its share of the realizations. FILE.h5 gets the\n"
    "per-realization summaries (coordination number, relaxation, first-lobe speed,\n"
    "clapping contacts) and the mean and standard error over the realizations of the\n"
    "signals, of |F(f, z)| (frequency-space diagram) and of |F(f, k)| (dispersion image).\n"
    "Realization files go to FILE.h5.parts/; rerunning the same command after a kill\n"
    "skips the realizations already there and gives the same FILE.h5.\n"
    "\n"
    "  --realizations R             number of realizations (seeds), >= 1 (required)\n"
    "  --ranks-per-realization g    ranks per realization, dividing the job's ranks (1)\n"
    "  --out FILE.h5                the ensemble file (required)\n"
    "  --field NAME                 layer signal to analyse (default v_z; e.g. sigma_zz)\n"
    "  --set key=value              override any input key by its dotted path; repeatable\n"
    "  --help                       this text\n";

constexpr const char* kValued[] = {"--realizations", "--ranks-per-realization", "--field"};

}  // namespace

int ensemble_subcommand(int argc, char** argv, Communicator& communicator) {
  const CommonArguments args = parse_common_arguments(argc, argv, {}, kValued);
  if (args.help) {
    if (communicator.rank() == 0) std::fputs(kEnsembleHelp, stdout);
    return kExitOk;
  }
  if (args.json) throw UsageError{"unknown option '--json'"};
  if (args.file.empty()) throw UsageError{"ensemble needs an INPUT.toml"};
  if (args.out.empty()) throw UsageError{"ensemble needs --out FILE.h5"};
  EnsembleOptions options;
  options.input_file = args.file;
  options.overrides = args.overrides;
  options.out = args.out;
  options.overrides.push_back("output.progress=false");
  const RealizationArguments grouped =
      parse_realization_arguments(args, communicator.size(), "ensemble");
  options.realizations = grouped.realizations;
  options.ranks_per_realization = grouped.ranks_per_realization;
  for (const auto& [option, value] : args.valued)
    if (option == "--field") options.field = value;
  const EnsembleOutcome outcome = run_ensemble(options, communicator);
  if (communicator.rank() == 0)
    std::printf("granwave: wrote %s (%d realizations; this group ran %d, skipped %d)\n",
                options.out.c_str(), options.realizations, outcome.ran, outcome.skipped);
  return kExitOk;
}

}  // namespace granwave
