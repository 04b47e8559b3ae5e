// `granwave eigen INPUT.toml --out FILE.h5 [--json]`: eigenmodes and density of states of
// the packing's frozen contact network (physics.md section 9, docs/user-guide.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "granwave/app/cli.hpp"
#include "granwave/app/output_guard.hpp"
#include "granwave/app/run_log.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/eigen/eigen_analysis.hpp"
#include "granwave/eigen/petsc_system.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/reports/json_output.hpp"
#include "granwave/simulation/setup.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

// The packing as the wave run would excite it: built (or loaded), then relaxed with
// temporary damping if [relax] asks. Every rank relaxes the same whole packing serially,
// so all hold the same bits without any exchange.
Packing eigen_packing(const Input& input, const CommonOptions& o, RunLog& log, int rank) {
  if (!input.relax.enabled) return build_packing(input);
  SerialCommunicator serial;
  Simulation simulation(input, serial);
  simulation.set_relax_progress(relax_progress(o, log, rank));
  const RelaxRecord& outcome = simulation.relax();  // no excitation: not part of the network
  if (!outcome.converged && rank == 0) {
    char warning[160];
    std::snprintf(warning, sizeof warning,
                  "warning: relaxation stopped at relax.max_time with E_kin/E_pot = %.3g",
                  outcome.ratio);
    std::fprintf(stderr, "granwave eigen: %s\n", warning);
    log.write(warning);
  }
  return simulation.packing();
}

void print_eigen_json(const std::string& out, const EigenSummary& s, const EigenFileRecord& r) {
  JsonObject json{{"file", out},
                  {"n_dofs", s.n_dofs},
                  {"n_modes", s.n_modes},
                  {"f_min_hz", s.f_min_hz},
                  {"f_max_hz", s.f_max_hz},
                  {"dos_peaks_hz", s.dos_peaks_hz},
                  {"wall_seconds", r.wall_seconds},
                  {"phase_seconds", JsonObject{{"network", r.phase_seconds.network},
                                               {"assembly", r.phase_seconds.assembly},
                                               {"spectrum", r.phase_seconds.spectrum},
                                               {"count_checks", r.phase_seconds.count_checks}}}};
  // The accuracy the kernel polynomial estimate was run for, with the vectors it took.
  if (!r.kpm_moments.empty()) {
    json["kpm_vectors"] = r.kpm_vectors;
    json["kpm_count_error"] = r.kpm_count_error;
  }
  print_json(json);
}

int eigen(const CommonOptions& o, const Invocation& in) {
  require_file(o, "eigen", "an INPUT.toml");
  const Input input = load_input(o.file, o.overrides);
  const bool talk = in.communicator.rank() == 0;
  const std::string log_file = log_path(o, o.out);
  const OutputClaim claim = guard_outputs(
      in.communicator, {o.out, {staging_path(o.out), log_file}, {o.file, packing_input(input)}});
  RunLog log(log_file, in.communicator);
  log.write_header(in, input.toml_text);
  if (o.verbose_on(in.communicator.rank())) print_effective_input(input.toml_text);
  const Packing packing = eigen_packing(input, o, log, in.communicator.rank());

  PetscSession session(in.petsc_options);
  EigenFileRecord record = analyse_modes(input, packing, PETSC_COMM_WORLD);
  // Every rank holds the same options, so all refuse alike before anything is written.
  session.require_all_used();
  record.granwave_version = GRANWAVE_VERSION;
  if (!talk) return kExitOk;
  const std::size_t checked = record.check_frequency.size();
  if (checked < static_cast<std::size_t>(record.count_checks_asked)) {
    char note[200];
    std::snprintf(note, sizeof note,
                  "note: %zu of eigen.count_checks = %d exact counts run at %s (each factorises "
                  "K - sigma M; docs/input-reference.md)",
                  checked, record.count_checks_asked, count_text(record.n_dofs, "DOF").c_str());
    std::fprintf(stderr, "granwave eigen: %s\n", note);
    log.write(note);
  }
  write_eigen_file(o.out, record);
  const EigenSummary summary = summarise(record);
  if (o.json) print_eigen_json(o.out, summary, record);
  char wrote[512];
  std::snprintf(wrote, sizeof wrote, "wrote %s (%s, %s, %.6g .. %.6g Hz, %.3g s)", o.out.c_str(),
                count_text(summary.n_dofs, "DOF").c_str(),
                count_text(summary.n_modes, "mode").c_str(), summary.f_min_hz, summary.f_max_hz,
                record.wall_seconds);
  log.write(wrote);
  if (o.summary_on(0)) std::printf("granwave: %s\n", wrote);
  return kExitOk;
}

}  // namespace

SubcommandRun define_eigen(CLI::App& app) {
  app.description(
      "Freezes the contact network of INPUT.toml's packing (relaxed first if [relax] asks),\n"
      "assembles the stiffness K and the mass M on the z-slabs of the MPI ranks and solves\n"
      "K x = omega^2 M x with SLEPc. [eigen] method chooses \"all\" modes, an \"interval\"\n"
      "[f_min, f_max] (spectrum slicing) or a \"dos\" estimate for large packings.");
  app.footer(
      "PETSc/SLEPc options go to PETSc untouched: every -eps_*, -st_*, -ksp_*, -pc_*, -mat_*,\n"
      "-bv_*, -ds_*, -rg_*, -fn_*, -log_*, -options_* word with the value after it (e.g.\n"
      "-eps_tol 1e-12 -mat_mumps_icntl_14 50), and every word after `--`.");
  auto o = std::make_shared<CommonOptions>();
  add_file(app, *o, "INPUT.toml", "the input file (docs/input-reference.md)");
  add_out(app, *o, "FILE.h5", "the eigen file to write (docs/file-format.md)");
  add_set(app, *o, "override any input key by its dotted path; repeatable");
  add_json(app, *o,
           "print file, n_dofs, n_modes, f_min_hz, f_max_hz, dos_peaks_hz and\n"
           "wall_seconds as one JSON object instead of the summary");
  add_verbosity(app, *o, "also print the effective input first");
  add_log(app, *o);
  return [o](const Invocation& in) { return eigen(*o, in); };
}

}  // namespace granwave
