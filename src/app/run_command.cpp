// `granwave run INPUT.toml`: build, excite, integrate and record one wave run.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "granwave/app/cli.hpp"
#include "granwave/app/progress.hpp"
#include "granwave/config/input.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

struct RunOptions {
  CommonOptions common;
  bool resume = false;
};

int run_wave(const RunOptions& o, Communicator& communicator) {
  require_file(o.common, "run", "an INPUT.toml");
  std::vector<std::string> overrides = o.common.overrides;
  // The name goes into the stored input, and TOML text is UTF-8.
  if (!is_utf8(o.common.out))
    throw UsageError{"--out: the run file's name must be UTF-8 (it is stored in the input)"};
  if (!o.common.out.empty()) overrides.push_back("output.file=" + toml_string(o.common.out));
  const Input input = load_input(o.common.file, overrides);
  const int rank = communicator.rank();
  if (o.common.verbose_on(rank)) print_effective_input(input.toml_text);
  Simulation simulation(input, communicator);
  const auto& ts = simulation.time_step();
  if (o.common.verbose_on(rank))
    std::fprintf(stderr, "granwave: dt = %.6g s, %ld steps, %ld steps per sample\n", ts.dt,
                 ts.steps, ts.steps_per_sample);
  ProgressLine line(stderr);
  const long particles = static_cast<long>(simulation.particle_count());
  Simulation::ProgressFn progress;
  if (rank == 0 && input.output.progress && o.common.verbosity != Verbosity::quiet)
    progress = [&](long step, long steps, double wall) {
      line.update(step, steps, wall, particles);
    };
  simulation.run(input.output.file, progress, o.resume);
  line.finish();
  const long samples = ts.steps / ts.steps_per_sample + 1;
  if (rank == 0 && o.common.json)
    print_json(JsonObject{{"file", input.output.file},
                          {"samples", samples},
                          {"particles", particles},
                          {"steps", ts.steps},
                          {"dt", ts.dt},
                          {"particle_steps_per_second", simulation.last_speed()}});
  if (o.common.summary_on(rank)) {
    std::printf("granwave: wrote %s (%ld samples, %ld particles, %ld steps of %.4g s)\n",
                input.output.file.c_str(), samples, particles, ts.steps, ts.dt);
    std::printf("granwave: %.4g particle-steps per second\n", simulation.last_speed());
  }
  return kExitOk;
}

}  // namespace

SubcommandRun define_run(CLI::App& app) {
  app.description(
      "Builds the packing of INPUT.toml, relaxes it if [relax] asks, excites the wave and\n"
      "integrates for run.duration, recording per-layer signals to the HDF5 run file.");
  auto o = std::make_shared<RunOptions>();
  add_file(app, o->common, "INPUT.toml", "the input file (docs/input-reference.md)");
  add_out(app, o->common, "FILE.h5", "the run file to write (overrides output.file)",
          "output.file of the input");
  add_set(app, o->common,
          "override any input key by its dotted path, value read as TOML\n"
          "(a bare word is a string); repeatable");
  add_json(app, o->common,
           "print file, samples, particles, steps, dt and\n"
           "particle_steps_per_second as one JSON object");
  app.add_flag("--resume", o->resume,
               "continue the run file from its last checkpoint (written every\n"
               "output.checkpoint_every samples) up to run.duration; the input\n"
               "may differ only in run.duration and [output]");
  add_verbosity(app, o->common, "also print the effective input and the time step first");
  return [o](const Invocation& in) { return run_wave(*o, in.communicator); };
}

}  // namespace granwave
