// granwave: sound propagation in dry granular materials. See docs/user-guide.md.
// Under mpirun the bar is split along z over the ranks; one process runs serially.
#include <hdf5.h>
#include <mpi.h>

#include <cstdlib>
#include <memory>

#include "granwave/app/cli.hpp"
#include "granwave/parallel/mpi_communicator.hpp"

namespace {

// Every subcommand of the command line; a new one is one line here.
constexpr granwave::Subcommand kSubcommands[] = {
    {"run", "build, excite, integrate and record a wave run", granwave::define_run},
    {"analyze", "time of flight, dispersion, spectral ratio, stiffness -> FILE.analysis.h5",
     granwave::define_analyze},
    {"lattice", "Bloch dispersion branches of the input's FCC lattice", granwave::define_lattice},
    {"relax", "relax a packing and save it for later runs", granwave::define_relax},
    {"ensemble", "averages over seeded packings", granwave::define_ensemble},
    {"eigen", "eigenmodes and density of states of the frozen contact network",
     granwave::define_eigen, true},
    {"modes", "standing waves, mode transfer rates", granwave::define_modes},
    {"master-equation", "energy transfer between the modes of --modes K1,K2,... (eq. 5.2)",
     granwave::define_master_equation},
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
  // Every file is closed by its owner before main returns. HDF5's own exit handler would
  // close again whatever a failed write (a full disk) left half-closed, and crash there.
  H5dont_atexit();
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
