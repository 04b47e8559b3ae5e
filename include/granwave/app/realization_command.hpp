#pragma once
// The command line of the subcommands that spread seeded realizations over groups of
// ranks (ensemble, modes): INPUT.toml, --realizations R, --ranks-per-realization g,
// the required --out, --set, --json and the verbosity flags, read the same way by both.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/app/progress.hpp"
#include "granwave/app/run_log.hpp"

namespace granwave {

struct RealizationArguments {
  CommonOptions common;
  std::string realizations;                 // required
  std::string ranks_per_realization = "1";  // must divide the job's ranks
};

// `what` names one realization in the help ("realizations (seeds)", "packings (seeds)").
void add_realization_arguments(CLI::App& app, RealizationArguments& a, const char* what,
                               const char* out_description);

// What the workflows take, checked: the input, the overrides (progress lines off: the
// groups would interleave them), the output and the counts.
struct RealizationPlan {
  std::string input_file;
  std::vector<std::string> overrides;
  std::string out;
  int realizations = 0;
  int ranks_per_realization = 1;
  std::string toml_text;     // the effective input (of realization 0's seed)
  std::string packing_file;  // the packing it loads (packing.type = "file"), else ""
  std::function<void(const std::string& line)> report;  // into the log; set by open_log

  template <class WorkflowOptions>
  void fill(WorkflowOptions& w) const {
    w.input_file = input_file;
    w.overrides = overrides;
    w.out = out;
    w.realizations = realizations;
    w.ranks_per_realization = ranks_per_realization;
    w.report = report;
  }
};

// UsageError for a missing input or a bad count; reads the input (an input error then
// shows before any realization starts) and with --verbose prints it on rank 0.
RealizationPlan realization_plan(const RealizationArguments& a, const Communicator& world,
                                 const char* name);

// The plan's output checked against its inputs and claimed (guard_outputs; collective):
// the file, its staging name, the log and the FILE.h5.parts folder.
OutputClaim guard_realization_outputs(const RealizationArguments& a, const RealizationPlan& plan,
                                      Communicator& world);

// The job's log (--log, by default beside --out) with its head, and the plan's
// realization lines routed into it (collective, as RunLog).
std::unique_ptr<RunLog> open_log(const RealizationArguments& a, RealizationPlan& plan,
                                 const Invocation& in);

// Where the workflow's per-realization lines go (see StdoutDiversion).
StdoutDiversion::To realization_lines(const CommonOptions& o);

}  // namespace granwave
