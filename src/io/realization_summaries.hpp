#pragma once
// The per-realization table (`realizations` group: one row per realization, in index
// order) that ensemble files and mode files both carry.
#include <hdf5.h>

#include <vector>

#include "granwave/io/ensemble_file.hpp"

namespace granwave {

// `with_wave` adds the columns only a wave ensemble has (first-lobe speed, clapping).
void write_realization_summaries(hid_t parent, const std::vector<RealizationSummary>& all,
                                 bool with_wave);

}  // namespace granwave
