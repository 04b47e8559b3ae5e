#pragma once
// The products of one analysis as an HDF5 group (tof, dispersion, frequency_space, srt,
// stiffness and the attributes of the analysis), docs/file-format.md "Analysis file".
// Internal to src/reports.
#include "granwave/io/hdf5_handles.hpp"
#include "granwave/reports/analysis_report.hpp"

namespace granwave::analysis_groups {

// Fills the empty group `group` with `report`.
void write_products(hid_t group, const AnalysisReport& report);

}  // namespace granwave::analysis_groups
