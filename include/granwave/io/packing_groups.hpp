#pragma once
// /packing, /packing/contacts and the snapshots of the run file, written into an open file (an
// hid_t, kept as its integer type like RunFileWriter::file_id): by one process holding whole
// records with transfer H5P_DEFAULT (RunFileWriter), or by every rank together into a
// file opened with MPI-IO, each with its rows of the records (their RowWindow, the scalars
// alike on every rank) and the collective transfer list (granwave/simulation/run_output).
// Throws std::invalid_argument for arrays of inconsistent lengths before writing.
#include <cstdint>
#include <functional>
#include <string_view>

#include "granwave/io/run_file.hpp"

namespace granwave {

void write_packing_group(std::int64_t file, std::int64_t transfer, const PackingRecord& packing);
void write_contacts_group(std::int64_t file, std::int64_t transfer,
                          const ContactNetworkRecord& contacts);
// The same with the arrays made one at a time: `fill(name, record)` fills the array of
// that dataset name (pairs, normal, branch, overlap, kn, kt), which is written and freed, so
// that the write holds one array's copy at a time. `record` has the window; `contacts` is
// the rows this process writes.
using ContactArrayFill = std::function<void(std::string_view name, ContactNetworkRecord& record)>;
void write_contacts_group_arrays(std::int64_t file, std::int64_t transfer,
                                 ContactNetworkRecord& record, std::size_t contacts,
                                 const ContactArrayFill& fill);
// /snapshots/NNNNNN for `index` (the XDMF sidecar is RunFileWriter's).
void write_snapshot_group(std::int64_t file, std::int64_t transfer, int index,
                          const SnapshotRecord& snapshot);

}  // namespace granwave
