// `granwave eigen INPUT.toml --out FILE.h5 [--json]`: eigenmodes and density of states of
// the packing's frozen contact network (physics.md section 9, docs/user-guide.md).
#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

#include "granwave/app/cli.hpp"
#include "granwave/config/input.hpp"
#include "granwave/eigen/eigen_analysis.hpp"
#include "granwave/eigen/petsc_system.hpp"
#include "granwave/simulation/setup.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

const char* kEigenHelp =
    "usage: granwave eigen INPUT.toml --out FILE.h5 [--json] [--set key=value]...\n"
    "                      [-eps_* -st_* -mat_mumps_* ... PETSc/SLEPc options]\n"
    "\n"
    "Freezes the contact network of INPUT.toml's packing (relaxed first if [relax] asks),\n"
    "assembles the stiffness K and the mass M on the z-slabs of the MPI ranks and solves\n"
    "K x = omega^2 M x with SLEPc. [eigen] method chooses \"all\" modes, an \"interval\"\n"
    "[f_min, f_max] (spectrum slicing) or a \"dos\" estimate for large packings.\n"
    "\n"
    "  --out FILE.h5      eigen file (docs/file-format.md); required\n"
    "  --json             print n_dofs, n_modes, f_min_hz, f_max_hz, dos_peaks_hz and\n"
    "                     wall_seconds as one JSON object on stdout\n"
    "  --set key=value    override any input key by its dotted path; repeatable\n"
    "  -option value      single-dash options go to PETSc/SLEPc (e.g. -eps_tol 1e-12)\n"
    "  --help             this text\n";

// Single-dash options (and their values) belong to PETSc; the rest is granwave's.
void split_petsc_options(int argc, char** argv, std::vector<char*>& ours,
                         std::vector<std::string>& petsc) {
  auto is_option = [](const std::string& a) {
    return a.size() > 1 && a[0] == '-' && a[1] != '-' && a != "-h" &&
           !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.';
  };
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (k < 2 || !is_option(a)) {
      ours.push_back(argv[k]);
      continue;
    }
    petsc.push_back(a);
    if (k + 1 < argc && !is_option(argv[k + 1]) && std::string(argv[k + 1]).rfind("--", 0) != 0)
      petsc.push_back(argv[++k]);
  }
}

// The packing as the wave run would excite it: built (or loaded), then relaxed with
// temporary damping if [relax] asks. Every rank relaxes the same whole packing serially,
// so all hold the same bits without any exchange.
Packing eigen_packing(const Input& input) {
  if (!input.relax.enabled) return build_packing(input);
  SerialCommunicator serial;
  Simulation simulation(input, serial);
  const RelaxRecord& outcome = simulation.relax();  // no excitation: not part of the network
  if (!outcome.converged)
    std::fprintf(stderr,
                 "granwave eigen: warning: relaxation stopped at relax.max_time with "
                 "E_kin/E_pot = %.3g\n",
                 outcome.ratio);
  return simulation.packing();
}

void print_json(const EigenSummary& s, double wall_seconds) {
  std::printf("{\"n_dofs\": %lld, \"n_modes\": %lld, \"f_min_hz\": %.10g, \"f_max_hz\": %.10g, ",
              static_cast<long long>(s.n_dofs), static_cast<long long>(s.n_modes), s.f_min_hz,
              s.f_max_hz);
  std::printf("\"dos_peaks_hz\": [");
  for (std::size_t k = 0; k < s.dos_peaks_hz.size(); ++k)
    std::printf("%s%.10g", k ? ", " : "", s.dos_peaks_hz[k]);
  std::printf("], \"wall_seconds\": %.6g}\n", wall_seconds);
}

}  // namespace

int eigen_subcommand(int argc, char** argv, Communicator& communicator) {
  std::vector<char*> ours;
  std::vector<std::string> petsc_options;
  split_petsc_options(argc, argv, ours, petsc_options);
  CommonArguments args = parse_common_arguments(static_cast<int>(ours.size()), ours.data());
  const bool talk = communicator.rank() == 0;
  if (args.help) {
    if (talk) std::fputs(kEigenHelp, stdout);
    return kExitOk;
  }
  if (args.file.empty()) throw UsageError{"eigen needs an INPUT.toml"};
  if (args.out.empty()) throw UsageError{"eigen needs --out FILE.h5"};
  const Input input = load_input(args.file, args.overrides);
  const Packing packing = eigen_packing(input);

  PetscSession session(petsc_options);
  EigenFileRecord record = analyse_modes(input, packing, PETSC_COMM_WORLD);
  record.granwave_version = GRANWAVE_VERSION;
  if (talk) {
    write_eigen_file(args.out, record);
    const EigenSummary summary = summarise(record);
    if (args.json) {
      print_json(summary, record.wall_seconds);
    } else {
      std::printf("granwave: wrote %s (%lld DOFs, %lld modes, %.6g .. %.6g Hz, %.3g s)\n",
                  args.out.c_str(), static_cast<long long>(summary.n_dofs),
                  static_cast<long long>(summary.n_modes), summary.f_min_hz, summary.f_max_hz,
                  record.wall_seconds);
    }
  }
  return kExitOk;
}

}  // namespace granwave
