// granwave: sound propagation in dry granular materials. See docs/user-guide.md.
// Under mpirun the bar is split along z over the ranks; one process runs serially.
#include <mpi.h>

#include <memory>

#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/run/cli.hpp"

int main(int argc, char** argv) {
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
    status = granwave::cli_main(argc, argv, *communicator);
  }
  MPI_Finalize();
  return status;
}
