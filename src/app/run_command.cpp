// `granwave run INPUT.toml`: build, excite, integrate and record one wave run.
#include <cstdio>

#include "granwave/app/cli.hpp"
#include "granwave/app/progress.hpp"
#include "granwave/config/input.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

const char* kRunHelp =
    "usage: granwave run INPUT.toml [--out FILE.h5] [--set key=value]... [--resume]\n"
    "\n"
    "Builds the packing of INPUT.toml, relaxes it if [relax] asks, excites the wave and\n"
    "integrates for run.duration, recording per-layer signals to the HDF5 run file.\n"
    "\n"
    "  --out FILE.h5      output file (overrides output.file)\n"
    "  --set key=value    override any input key by its dotted path, value read as TOML\n"
    "                     (a bare word is a string); repeatable\n"
    "  --resume           continue the run file from its last checkpoint (written every\n"
    "                     output.checkpoint_every samples) up to run.duration; the input\n"
    "                     may differ only in run.duration and [output]\n"
    "  --help             this text\n";

constexpr const char* kRunFlags[] = {"--resume"};

}  // namespace

int run_subcommand(int argc, char** argv, Communicator& communicator) {
  CommonArguments args = parse_common_arguments(argc, argv, kRunFlags);
  if (args.help) {
    if (communicator.rank() == 0) std::fputs(kRunHelp, stdout);
    return kExitOk;
  }
  if (args.json) throw UsageError{"unknown option '--json'"};
  if (args.file.empty()) throw UsageError{"run needs an INPUT.toml"};
  if (!args.out.empty()) args.overrides.push_back("output.file=" + toml_string(args.out));
  const Input input = load_input(args.file, args.overrides);
  Simulation simulation(input, communicator);
  const bool talk = communicator.rank() == 0;
  ProgressLine line(stderr);
  const long particles = static_cast<long>(simulation.particle_count());
  Simulation::ProgressFn progress;
  if (talk && input.output.progress)
    progress = [&](long step, long steps, double wall) {
      line.update(step, steps, wall, particles);
    };
  simulation.run(input.output.file, progress, has_flag(args, "--resume"));
  line.finish();
  if (talk) {
    const auto& ts = simulation.time_step();
    std::printf("granwave: wrote %s (%ld samples, %ld particles, %ld steps of %.4g s)\n",
                input.output.file.c_str(), ts.steps / ts.steps_per_sample + 1, particles, ts.steps,
                ts.dt);
    std::printf("granwave: %.4g particle-steps per second\n", simulation.last_speed());
  }
  return kExitOk;
}

}  // namespace granwave
