#pragma once
// Parallel I/O: opening one HDF5 file from every rank of a communicator with the MPI-IO
// driver and collective transfers. The only place (with the communicator) where the run
// file meets MPI; the io layer takes the result as opaque property lists.
#include <memory>

#include "granwave/domain/communicator.hpp"
#include "granwave/io/signal_series.hpp"

namespace granwave {

// For an MpiCommunicator of several ranks, the access that lets its ranks write one run
// file together (rank 0 is the root); null for one process (the file is then written with
// the sec2 driver, without MPI).
std::unique_ptr<SharedFileAccess> collective_file_access(Communicator& communicator);

}  // namespace granwave
