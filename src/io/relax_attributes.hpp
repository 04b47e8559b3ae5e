#pragma once
// The attributes of a relaxation record (/relax), shared by run, packing and
// realization files.
#include <hdf5.h>

#include "granwave/io/packing_file.hpp"

namespace granwave {

void write_relax_attributes(hid_t group, const RelaxRecord& record);
RelaxRecord read_relax_attributes(hid_t group);

}  // namespace granwave
