// `granwave relax INPUT.toml --out PACKING.h5`: build the packing, relax it, save it.
#include <cstdio>

#include "granwave/app/cli.hpp"
#include "granwave/config/input.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

const char* kRelaxHelp =
    "usage: granwave relax INPUT.toml --out PACKING.h5 [--set key=value]...\n"
    "\n"
    "Builds the packing of INPUT.toml (e.g. a weakly polydisperse FCC bar), relaxes it\n"
    "as [relax] says (relax.enabled is implied; relax.method = \"damped\" or \"fire\") and\n"
    "saves the relaxed state (positions, velocities, radii, contact history) to a packing\n"
    "file that runs load with packing.type = \"file\", packing.path = \"PACKING.h5\".\n"
    "Prints the relaxation outcome: steps, E_kin/E_pot, coordination number.\n"
    "\n"
    "  --out PACKING.h5   the packing file to write (required)\n"
    "  --set key=value    override any input key by its dotted path; repeatable\n"
    "  --help             this text\n";

}  // namespace

int relax_subcommand(int argc, char** argv, Communicator& communicator) {
  CommonArguments args = parse_common_arguments(argc, argv);
  if (args.help) {
    if (communicator.rank() == 0) std::fputs(kRelaxHelp, stdout);
    return kExitOk;
  }
  if (args.json) throw UsageError{"unknown option '--json'"};
  if (args.file.empty()) throw UsageError{"relax needs an INPUT.toml"};
  if (args.out.empty()) throw UsageError{"relax needs --out PACKING.h5"};
  args.overrides.insert(args.overrides.begin(), "relax.enabled=true");
  const Input input = load_input(args.file, args.overrides);
  Simulation simulation(input, communicator);
  const RelaxRecord& outcome = simulation.relax();
  const PackingFileRecord record = simulation.packing_file_record();
  if (communicator.rank() == 0) {
    write_packing_file(args.out, record);
    std::printf(
        "granwave: relaxed (%s) %s after %lld steps (%.6g s simulated, %.3g s wall): "
        "E_kin/E_pot = %.3g\n",
        outcome.method.c_str(), outcome.converged ? "converged" : "NOT converged",
        static_cast<long long>(outcome.steps), outcome.time, outcome.wall_seconds, outcome.ratio);
    std::printf("granwave: coordination number %.6f (%lld contacts), E_pot = %.6g J\n",
                outcome.coordination_number, static_cast<long long>(outcome.n_contacts),
                outcome.epot);
    std::printf("granwave: wrote %s\n", args.out.c_str());
  }
  return outcome.converged ? kExitOk : kExitRuntimeFailure;
}

}  // namespace granwave
