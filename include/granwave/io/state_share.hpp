#pragma once
// One rank's share of a saved state (/checkpoint of a run file, /packing/state of a packing
// file), read by hyperslab so that no rank holds the whole state: the particles this rank
// will own and the contact entries they own. Every rank of a job calls read_state_share
// together, with the same arguments; the reads are collective (the MPI-IO access and
// transfer lists of granwave/parallel_io), or plain for one process.
//
// How a rank finds its rows (the rows of a state are in id order, which need not be layer
// order): every rank reads the small `layer` column in chunks of kShareScanRows rows and
// counts the particles per layer, which fixes the slabs; then the `position` column in
// chunks, keeping the rows whose z its slab owns (as Communicator::distribute would), and
// the `owner_id` column likewise, keeping the entries of the owners it keeps. Memory per
// rank is its share plus one chunk, whatever the number of particles.
//
// Validation stays complete: what needs the whole state (ids unique, layers in range,
// owners in ascending order, counts) is checked during the scans, which every rank reads
// alike and so refuses alike; the rest is checked on each rank's share, and the first
// rank's refusal is handed to every rank through a fixed-size exact sum, so that every
// rank throws the same FileError (no rank goes on into a collective alone).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "granwave/io/checkpoint.hpp"
#include "granwave/io/state_validation.hpp"

namespace granwave {

// Rows read per chunk of a scan: 64 Ki rows of [N,3] doubles are 1.5 MiB.
inline constexpr std::int64_t kShareScanRows = 65536;

// What the reader asks of the job it reads for (the caller's communicator and slabs).
class ShareAgreement {
 public:
  virtual ~ShareAgreement() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // Called once with the whole state's particles per layer (the same on every rank).
  virtual void plan(const std::vector<std::int64_t>& particles_per_layer) = 0;
  // After plan(): whether this rank owns a particle at height z.
  virtual bool keeps(double z) const = 0;
  // Exact sum over the ranks, in place; every rank calls it alike.
  virtual void sum(std::span<std::int64_t> values) = 0;
};

struct ShareSource {
  std::string path;
  std::string group;                           // "checkpoint" or "packing/state"
  std::int64_t file_access = 0, transfer = 0;  // hid_t lists; H5P_DEFAULT (0) for one process
  // A dataset (e.g. "packing/id") the state's ids must equal row by row; empty: none.
  std::string reference_ids;
};

struct StateShare {
  CheckpointRecord state;  // this rank's particles in file order and their entries; no scalars
  std::vector<std::int64_t> particles_per_layer;  // of the whole state
  std::int64_t particles = 0, entries = 0;        // rows of the whole state
};

// Throws FileError naming the file and dataset, on every rank alike, for a state that is not
// valid for a bar of n_layers layers placed in `frame` (validate_state, validate_placement),
// whose ids are not ascending, or that holds no particles.
StateShare read_state_share(const ShareSource& source, int n_layers, const PlacementFrame& frame,
                            ShareAgreement& agreement);

}  // namespace granwave
