#include "granwave/parallel_io/collective_file_access.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <stdexcept>

#include "granwave/domain/debug_jitter.hpp"
#include "granwave/parallel/mpi_communicator.hpp"

namespace granwave {

std::unique_ptr<SharedFileAccess> collective_file_access(Communicator& communicator) {
  auto* mpi = dynamic_cast<MpiCommunicator*>(&communicator);
  if (mpi == nullptr || mpi->size() < 2) return nullptr;
  debug_jitter();  // the files opened with this access are opened collectively
  const hid_t file_access = H5Pcreate(H5P_FILE_ACCESS);
  const hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
  // Owned from here on, so that a failure below closes them.
  auto access = std::make_unique<SharedFileAccess>(file_access, transfer, mpi->rank() == 0);
  if (file_access < 0 || transfer < 0 ||
      H5Pset_fapl_mpio(file_access, mpi->native(), MPI_INFO_NULL) < 0 ||
      H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE) < 0)
    throw std::runtime_error("cannot set up parallel HDF5 (MPI-IO) file access");
  return access;
}

}  // namespace granwave
