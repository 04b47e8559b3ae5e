// `granwave run INPUT.toml`: build, excite, integrate and record one wave run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/app/progress.hpp"
#include "granwave/app/run_log.hpp"
#include "granwave/config/input.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/io/file_error.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/simulation/simulation.hpp"
#include "granwave/simulation/timing_breakdown.hpp"

namespace granwave {

namespace {

struct RunOptions {
  CommonOptions common;
  bool resume = false;
  std::string final_packing;  // --final-packing: the end state as a packing file
};

// With walls, where the run stands on its way to rest: the kinetic energy, the
// coordination number and each wall's stress, all from the last sample, so that the
// numbers on one line belong to one moment (empty without walls).
std::string convergence_text(const Simulation& simulation) {
  const WallSet& walls = simulation.integrator_walls();
  if (walls.empty()) return "";
  const Sample& s = simulation.last_sample();
  char text[96];
  std::snprintf(text, sizeof text, "E_kin %.3g J  C %.3f  stress [Pa]", s.global(kGlobalEkin),
                s.global(kCoordination));
  std::string out = text;
  const std::vector<std::string> fields = simulation.global_fields();
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::string& name = walls.spec(w).name;
    const auto field = std::find(fields.begin(), fields.end(), "wall_" + name + "_stress");
    const bool sampled =
        field != fields.end() && std::size_t(field - fields.begin()) < s.globals.size();
    const double stress = sampled ? s.global(int(field - fields.begin())) : walls.stress(w);
    std::snprintf(text, sizeof text, " %s %.4g", name.c_str(), stress);
    out += text;
  }
  return out;
}

// The log's and the terminal's account of the finished run, on rank 0.
void report_run(const RunOptions& o, RunLog& log, const Input& input, Simulation& simulation,
                long particles, int ranks) {
  const auto& ts = simulation.time_step();
  const long samples = ts.steps / ts.steps_per_sample + 1;
  const std::string table = timing_table(simulation.last_timing(), ranks);
  log.write(table);
  if (o.common.json)
    print_json(JsonObject{{"file", input.output.file},
                          {"samples", samples},
                          {"particles", particles},
                          {"steps", ts.steps},
                          {"dt", ts.dt},
                          {"particle_steps_per_second", simulation.last_speed()}});
  char wrote[512];
  std::snprintf(wrote, sizeof wrote, "wrote %s (%s, %s, %s of %.4g s)", input.output.file.c_str(),
                count_text(samples, "sample").c_str(), count_text(particles, "particle").c_str(),
                count_text(ts.steps, "step").c_str(), ts.dt);
  char speed[64];
  std::snprintf(speed, sizeof speed, "%.4g particle-steps per second", simulation.last_speed());
  log.write(std::string(wrote) + "\n" + speed);
  if (!o.common.summary_on(0)) return;
  std::printf("%s", table.c_str());
  std::printf("granwave: %s\ngranwave: %s\n", wrote, speed);
}

// Where the run writes: the staging name, moved to `out` once complete. A resumed run
// continues the staged file a killed run left, else a copy of the file in place (so that
// a kill leaves `out` as it was); with neither, `out`, which --resume refuses by name.
// Rank 0 decides (and copies) before any rank reads the file.
struct RunFileTarget {
  std::string path;
  bool copied = false;  // a copy of `out` made for this --resume (on rank 0)
};

RunFileTarget run_file_to_write(Communicator& communicator, const std::string& out, bool resume) {
  const std::string staging = staging_path(out);
  if (!resume) return {staging};
  bool staged = false, copied = false;
  if (communicator.rank() == 0) {
    std::error_code error;
    staged = std::filesystem::exists(staging, error);
    // Only a regular file is copied: anything else is left for the resume's own checks
    // to refuse by name (a directory, a missing file).
    if (!staged && std::filesystem::is_regular_file(out, error)) {
      copy_to_staging(out);
      staged = copied = true;
    }
  }
  return {decided_by_root(communicator, staged) ? staging : out, copied};
}

// `text` with every `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// Runs into the target. A refused --resume of a copy (bad input, damaged checkpoint:
// nothing written yet) takes the copy back, so that no stale copy is resumed later, and
// its message names the file the user gave, not the copy.
void run_into(Simulation& simulation, const RunFileTarget& target, const std::string& out,
              const Simulation::ProgressFn& progress, bool resume) {
  std::error_code ignored;
  try {
    simulation.run(target.path, progress, resume);
  } catch (const InputError& e) {
    if (!target.copied) throw;
    std::filesystem::remove(target.path, ignored);
    const std::string head = InputError(e.file(), e.line(), e.key(), "").what();
    const std::string problem = std::string(e.what()).substr(head.size());
    throw InputError(e.file(), e.line(), e.key(), replaced(problem, target.path, out));
  } catch (const FileError& e) {
    if (!target.copied) throw;
    std::filesystem::remove(target.path, ignored);
    const std::string head = FileError(e.file(), e.object(), "").what();
    const std::string problem = std::string(e.what()).substr(head.size());
    throw FileError(replaced(e.file(), target.path, out), e.object(),
                    replaced(problem, target.path, out));
  }
}

int run_wave(const RunOptions& o, const Invocation& in) {
  require_file(o.common, "run", "an INPUT.toml");
  Communicator& communicator = in.communicator;
  std::vector<std::string> overrides = o.common.overrides;
  // The name goes into the stored input, and TOML text is UTF-8.
  if (!is_utf8(o.common.out))
    throw UsageError{"--out: the run file's name must be UTF-8 (it is stored in the input)"};
  if (!o.common.out.empty())
    overrides.push_back(
        override_with_origin("output.file=" + toml_string(o.common.out), "--out " + o.common.out));
  const Input input = load_input(o.common.file, overrides);
  const std::string& out = input.output.file;
  const std::string log_file = log_path(o.common, out);
  const std::string staging = staging_path(out);
  std::vector<std::string> also_written{staging, staging + ".xdmf", out + ".xdmf", log_file};
  if (!o.final_packing.empty()) also_written.push_back(o.final_packing);
  const OutputClaim claim =
      guard_outputs(communicator, {out, also_written, {o.common.file, packing_input(input)}});
  const int rank = communicator.rank();
  RunLog log(log_file, communicator, o.resume);
  log.write_header(in, input.toml_text);
  if (o.common.verbose_on(rank)) print_effective_input(input.toml_text);
  Simulation simulation(input, communicator);
  announce(o.common, log, rank, time_step_text(input, simulation.time_step()));
  simulation.set_relax_progress(relax_progress(o.common, log, rank));
  const bool show = input.output.progress && o.common.verbosity != Verbosity::quiet;
  ProgressLine line(show ? stderr : nullptr, log.on() ? &log : nullptr);
  const long particles = static_cast<long>(simulation.particle_count());
  Simulation::ProgressFn progress;
  if (rank == 0 && line.any())
    progress = [&](long step, long steps, double wall) {
      line.update(step, steps, wall, particles, convergence_text(simulation));
    };
  const RunFileTarget target = run_file_to_write(communicator, out, o.resume);
  try {
    run_into(simulation, target, out, progress, o.resume);
  } catch (const RunStopped& stopped) {
    line.finish();
    log.write(std::string("granwave: ") + stopped.what());
    throw;
  }
  if (rank == 0 && target.path != out) publish_run_file(out);
  line.finish();
  if (!o.final_packing.empty()) {
    // Collective; the next stage of a protocol starts from it (packing.type = "file").
    const PackingFileRecord record = simulation.packing_file_record();
    if (rank == 0) {
      write_packing_file(o.final_packing, record);
      log.write("wrote " + o.final_packing);
    }
  }
  if (rank == 0) report_run(o, log, input, simulation, particles, communicator.size());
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
  app.add_option("--final-packing", o->final_packing,
                 "also save the state at the end as a packing file (walls and their\n"
                 "contacts included), for a later run with packing.type = \"file\"")
      ->type_name("PACKING.h5");
  add_verbosity(app, o->common, "also print the effective input first");
  add_log(app, o->common);
  return [o](const Invocation& in) { return run_wave(*o, in); };
}

}  // namespace granwave
