// `granwave relax INPUT.toml --out PACKING.h5`: build the packing, relax it, save it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/app/run_log.hpp"
#include "granwave/config/input.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

void print_relax_json(const CommonOptions& o, const RelaxRecord& r) {
  print_json(JsonObject{{"file", o.out},
                        {"method", r.method},
                        {"converged", r.converged},
                        {"steps", r.steps},
                        {"time", r.time},
                        {"wall_seconds", r.wall_seconds},
                        {"ekin_epot_ratio", r.ratio},
                        {"coordination_number", r.coordination_number},
                        {"n_contacts", r.n_contacts},
                        {"epot", r.epot},
                        {"force_residual", r.force_residual},
                        {"torque_residual", r.torque_residual},
                        {"mean_contact_force", r.mean_contact_force}});
}

void print_relax_summary(const CommonOptions& o, const RelaxRecord& r) {
  std::printf(
      "granwave: relaxed (%s) %s after %s (%.6g s simulated, %.3g s wall): "
      "E_kin/E_pot = %.3g, force residual %.3g\n",
      r.method.c_str(), r.converged ? "converged" : "NOT converged",
      count_text(r.steps, "step").c_str(), r.time, r.wall_seconds, r.ratio, r.force_residual);
  std::printf("granwave: coordination number %.6f (%s), E_pot = %.6g J\n", r.coordination_number,
              count_text(r.n_contacts, "contact").c_str(), r.epot);
  std::printf("granwave: wrote %s\n", o.out.c_str());
}

int relax(const CommonOptions& o, const Invocation& in) {
  require_file(o, "relax", "an INPUT.toml");
  Communicator& communicator = in.communicator;
  std::vector<std::string> overrides = o.overrides;
  overrides.insert(overrides.begin(), "relax.enabled=true");
  const Input input = load_input(o.file, overrides);
  const std::string log_file = log_path(o, o.out);
  const OutputClaim claim = guard_outputs(
      communicator, {o.out, {staging_path(o.out), log_file}, {o.file, packing_input(input)}});
  const int rank = communicator.rank();
  RunLog log(log_file, communicator);
  log.write_header(in, input.toml_text);
  if (o.verbose_on(rank)) print_effective_input(input.toml_text);
  Simulation simulation(input, communicator);
  announce(o, log, rank, time_step_text(input, simulation.time_step()));
  simulation.set_relax_progress(relax_progress(o, log, rank));
  const RelaxRecord& outcome = simulation.relax();
  const PackingFileRecord record = simulation.packing_file_record();
  if (rank == 0) {
    write_packing_file(o.out, record);
    log.write("wrote " + o.out);
    if (o.json) print_relax_json(o, outcome);
    if (o.summary_on(0)) print_relax_summary(o, outcome);
  }
  return outcome.converged ? kExitOk : kExitRuntimeFailure;
}

}  // namespace

SubcommandRun define_relax(CLI::App& app) {
  app.description(
      "Builds the packing of INPUT.toml (e.g. a weakly polydisperse FCC bar), relaxes it\n"
      "as [relax] says (relax.enabled is implied; relax.method = \"damped\" or \"fire\") and\n"
      "saves the relaxed state (positions, velocities, radii, contact history) to a packing\n"
      "file that runs load with packing.type = \"file\", packing.path = \"PACKING.h5\".\n"
      "Prints the relaxation outcome: steps, E_kin/E_pot, coordination number.");
  auto o = std::make_shared<CommonOptions>();
  add_file(app, *o, "INPUT.toml", "the input file (docs/input-reference.md)");
  add_out(app, *o, "PACKING.h5", "the packing file to write");
  add_set(app, *o, "override any input key by its dotted path; repeatable");
  add_json(app, *o, "print the relaxation outcome as one JSON object instead of the summary");
  add_verbosity(app, *o, "also print the effective input first");
  add_log(app, *o);
  return [o](const Invocation& in) { return relax(*o, in); };
}

}  // namespace granwave
