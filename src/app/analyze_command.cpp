// `granwave analyze FILE.h5`: the analysis products of a run file, written to /analysis.
#include <cstdio>
#include <filesystem>

#include "granwave/app/cli.hpp"
#include "granwave/config/input.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/reports/analysis_report.hpp"

namespace granwave {

namespace {

const char* kAnalyzeHelp =
    "usage: granwave analyze FILE.h5 [--json] [--set analysis.key=value]...\n"
    "\n"
    "Time of flight, dispersion relation, frequency-space diagram, spectral ratio,\n"
    "stiffness tensor and damping ratio of a run file (docs/analysis.md). Writes them\n"
    "under /analysis in FILE.h5 (replacing an earlier analysis) and prints a summary.\n"
    "Settings come from the [analysis] table of the run's stored input, then --set.\n"
    "\n"
    "  --json             print one JSON object (docs/analysis.md) instead of the summary\n"
    "  --set key=value    override an analysis.* key, e.g. --set analysis.srt_layers=[15,30]\n"
    "  --help             this text\n";

}  // namespace

int analyze_subcommand(int argc, char** argv, Communicator& communicator) {
  CommonArguments args = parse_common_arguments(argc, argv);
  if (args.help) {
    if (communicator.rank() == 0) std::fputs(kAnalyzeHelp, stdout);
    return kExitOk;
  }
  if (!args.out.empty()) throw UsageError{"unknown option '--out' (analyze writes into FILE.h5)"};
  if (args.file.empty()) throw UsageError{"analyze needs a run file FILE.h5"};
  // The analysis is serial and small: rank 0 does it all. The other ranks have nothing to
  // wait for (and must not block, so that an error on rank 0 cannot hang them).
  if (communicator.rank() == 0) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(args.file, error))
      throw InputError(args.file, 0, "", "cannot open run file: no such file");
    const RunFileContents run = read_run_file(args.file);
    const AnalysisInput settings =
        load_analysis_settings(run.input_toml, args.file, args.overrides);
    const AnalysisReport report =
        analyze_run(run, args.file, run_facts(run.input_toml, args.file), settings);
    if (!run.complete)
      std::fprintf(stderr, "granwave analyze: warning: %s is incomplete (complete = 0)\n",
                   args.file.c_str());
    write_analysis(args.file, report);
    std::fputs(args.json ? analysis_json(report).c_str() : analysis_summary(report).c_str(),
               stdout);
  }
  return kExitOk;
}

}  // namespace granwave
