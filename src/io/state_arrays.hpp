#pragma once
// The particle and contact-list arrays of a CheckpointRecord as datasets of one HDF5 group
// (layout in granwave/io/checkpoint.hpp). Shared by /checkpoint of run files and by
// packing files, so that a saved packing carries exactly what a restart carries.
#include <hdf5.h>

#include <string>

#include "granwave/io/checkpoint.hpp"
#include "granwave/io/state_validation.hpp"

namespace granwave {

// Writes history_size and every array into `group`; throws std::invalid_argument for
// arrays of inconsistent lengths before writing anything. With the record's row windows
// and a collective `transfer`, every rank writes its rows of one shared file.
void write_state_arrays(hid_t group, const CheckpointRecord& record, hid_t transfer = H5P_DEFAULT);
// Reads them back into `record` (its scalars other than history_size are left alone),
// checking types and shapes (FileError naming `origin`); the values are the caller's to
// check (validate_state), since only it knows the bar's number of layers.
void read_state_arrays(hid_t group, const StateOrigin& origin, CheckpointRecord& record);

}  // namespace granwave
