#pragma once
// Checks on what a reader loads before anything trusts it: no index, id or size read from
// a file is used unchecked. Each check throws FileError naming the file and dataset.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "granwave/io/checkpoint.hpp"
#include "granwave/io/packing_file.hpp"

namespace granwave {

// Where a state came from: the file and the group holding its arrays (e.g. "/checkpoint").
// For a rank's share of the state, the file rows its particle and entry rows come from, so
// that messages name rows of the file (empty: row k is the file's row k).
struct StateOrigin {
  std::string file;
  std::string group;
  std::span<const std::int64_t> particle_rows = {}, entry_rows = {};
};

// The values of a particle and contact-list state (the arrays of CheckpointRecord): ids
// non-negative and unique; layers in [0, n_layers); flags 0 or 1; radius, mass and inertia
// finite and positive; inverse mass and inertia positive for mobile particles and zero for
// fixed ones; every vector finite; entries grouped by owner, owner and partner distinct
// particles of the state; history finite.
void validate_state(const CheckpointRecord& state, const StateOrigin& origin, int n_layers);

// validate_state for one rank's share of a state (origin naming its file rows): the same
// checks, but a partner that is not among the share's particles may be another rank's.
// Returns those partners' ids, ascending and once each, for the caller to look up.
std::vector<std::int64_t> validate_state_share(const CheckpointRecord& share,
                                               const StateOrigin& origin, int n_layers);

// The scalars of a checkpoint: step, samples and snapshots non-negative, time finite and
// non-negative.
void validate_checkpoint_scalars(const CheckpointRecord& state, const StateOrigin& origin);

// The bar of a packing file: at least one layer and one particle, a finite box with lo < hi,
// a positive layer spacing, layer_z finite and increasing with one value per layer.
void validate_packing_geometry(const PackingFileRecord& packing, const std::string& path);
// The same but for the particles, which a reader of its share counts itself.
void validate_packing_frame(const PackingFileRecord& packing, const std::string& path);

// The bar a state is placed in: its box and the nominal z of each layer.
struct PlacementFrame {
  double lo[3] = {0, 0, 0};
  double hi[3] = {0, 0, 0};
  bool periodic[3] = {false, false, false};
  std::span<const double> layer_z;
  double layer_spacing = 0.0;
};

// Where the particles of a valid state sit: every position within the box widened by one box
// length on each side (a wave moves particles by far less), and every particle's z within
// two layer spacings of its layer's nominal z (across the boundary where z is periodic), so
// a layer label cannot send a particle's signal or fixing to another part of the bar.
void validate_placement(const CheckpointRecord& state, const StateOrigin& origin,
                        const PlacementFrame& frame);

// A checkpoint read from run file `path` (whose contents are `run`): its state valid for a
// bar of n_layers layers, its particles those of /packing/id, and no more samples or
// snapshots claimed than the file holds.
void check_checkpoint_against_run(const CheckpointRecord& checkpoint, const RunFileContents& run,
                                  const std::string& path, int n_layers);
// Only the last part: no more samples than `signal_rows` rows of /signals/time, no more
// snapshots than `snapshots`.
void check_checkpoint_counts(const CheckpointRecord& checkpoint, std::size_t signal_rows,
                             std::int64_t snapshots, const std::string& path);

// Pairs of particle ids (i, j), two per row, that must name particles of `ids` (any
// order), each pair two distinct particles. Returns the pairs as indices into `ids`.
std::vector<std::int64_t> pair_indices(std::span<const std::int64_t> ids,
                                       std::span<const std::int64_t> pairs,
                                       const StateOrigin& origin);

}  // namespace granwave
