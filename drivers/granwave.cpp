// granwave: sound propagation in dry granular materials. See docs/user-guide.md.
// Under mpirun the bar is split along z over the ranks; one process runs serially.
#include <mpi.h>

#include <cstdlib>
#include <memory>

#include "granwave/app/cli.hpp"
#include "granwave/parallel/mpi_communicator.hpp"

namespace {

// Every subcommand of the command line; a new one is one line here.
constexpr granwave::Subcommand kSubcommands[] = {
    {"run", "INPUT.toml      build, excite, integrate and record a wave run",
     granwave::run_subcommand},
    {"analyze", "FILE.h5     time of flight, dispersion, spectral ratio, stiffness -> /analysis",
     granwave::analyze_subcommand},
    {"lattice", "INPUT.toml  Bloch dispersion branches of the input's FCC lattice",
     granwave::lattice_subcommand},
    {"relax", "INPUT.toml --out PACKING.h5   relax a packing and save it for later runs",
     granwave::relax_subcommand},
    {"ensemble", "INPUT.toml --realizations R --out FILE.h5   averages over seeded packings",
     granwave::ensemble_subcommand},
    {"eigen", "INPUT.toml    eigenmodes and density of states of the frozen contact network",
     granwave::eigen_subcommand},
    {"modes", "INPUT.toml --realizations R --out FILE.h5   standing waves, mode transfer rates",
     granwave::modes_subcommand},
    {"master-equation", "--modes K1,K2 --out ME.h5   energy transfer between modes, eq. 5.2",
     granwave::master_equation_subcommand},
};

// Started by an MPI launcher (Open MPI, or any PMI/PMIx one)? A plain start skips
// MPI_Init, which would spawn Open MPI's singleton daemon to compete for the cores.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (!launched_by_mpi()) {
    granwave::SerialCommunicator serial;
    return granwave::cli_main(argc, argv, serial, kSubcommands);
  }
  MPI_Init(&argc, &argv);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int status = 0;
  {
    std::unique_ptr<granwave::Communicator> communicator;
    if (ranks > 1)
      communicator = std::make_unique<granwave::MpiCommunicator>(MPI_COMM_WORLD);
    else
      communicator = std::make_unique<granwave::SerialCommunicator>();
    status = granwave::cli_main(argc, argv, *communicator, kSubcommands);
  }
  MPI_Finalize();
  return status;
}
