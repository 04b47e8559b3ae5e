#pragma once
// Restart state inside the run file: /checkpoint holds everything the integrator needs to
// continue from a step with bitwise identical results, plus how much of the file's output
// (samples, snapshots) belongs to that state, so that RunFileWriter::reopen can cut off what
// the interrupted run wrote after it.
//
// Layout: scalars are attributes of /checkpoint (step, time, samples_written,
// snapshots_written, entry_state_changes, history_size, format_version); every array is a
// dataset of that group named as its member below, [N] / [N,3] / [E] / [E,3] /
// [E, history_size]. Doubles are stored as IEEE binary64 without conversion, so that
// denormals and signed zeros come back bit for bit.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "granwave/io/run_file.hpp"

namespace granwave {

struct CheckpointRecord {
  std::int64_t step = 0;  // integrator steps done since t = 0
  double time = 0.0;
  std::int64_t samples_written = 0;  // rows in /signals/time that belong to this state
  std::int64_t snapshots_written = 0;
  std::int64_t entry_state_changes = 0;
  // The energy monitor's reference E_0 (simulation/run_monitor.hpp), so that a resumed run
  // checks against the same bound as the uninterrupted one; none before the monitor took
  // it, or in files of older versions.
  std::optional<double> energy_reference;
  // Owned particles, any order, N rows:
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> layer;
  std::vector<std::uint8_t> fixed;
  std::vector<double> radius, mass, inertia, inv_mass, inv_inertia;  // [N]
  std::vector<double> position, velocity, angular_velocity, force, torque, position0,
      rotation;  // [N,3]
  // Contact list entries, E rows, grouped by owner:
  int history_size = 0;
  std::vector<std::int64_t> owner_id, partner_id;  // [E]
  std::vector<double> shift;                       // [E,3]
  std::vector<std::uint8_t> touching;              // [E]
  std::vector<double> history;                     // [E * history_size]
  // Walls (integrate/walls.hpp), when the run has any: each particle's wall-contact
  // history, [N, wall_history_size], and every wall's saved state (attributes wall_names,
  // comma-separated, and wall_state [walls * 3 + 1]: position, velocity, acceleration of
  // each wall, then the walls' total work; all absent in a run without walls).
  int wall_history_size = 0;
  std::vector<double> wall_history;
  std::string wall_names;
  std::vector<double> wall_state;
  // Which rows of the whole state the arrays hold (the scalars are the whole state's).
  RowWindow particle_rows, entry_rows;
};

// Writes /checkpoint into the writer's open file, replacing a previous one so that a crash
// during the write leaves the previous checkpoint or none, never a half-written one: the
// record goes to /checkpoint_new first, which then takes the place of /checkpoint.
// Throws std::invalid_argument for arrays of inconsistent lengths (nothing is written),
// std::logic_error after writer.finish().
void write_checkpoint(RunFileWriter& writer, const CheckpointRecord& record);
// The same into an open file (an hid_t): by one process with the whole record (transfer
// H5P_DEFAULT), or by every rank together into a file opened with MPI-IO, each with its
// rows (the record's windows, scalars alike everywhere) and the collective transfer list.
void write_checkpoint_into(std::int64_t file, std::int64_t transfer,
                           const CheckpointRecord& record);

// The same with the arrays made piece by piece: each array (one of the dataset names in
// docs/file-format.md, /checkpoint) is created, then written in `pieces` parts, part k
// being rows [k rows / pieces, (k + 1) rows / pieces) of this process's `particles` or
// `entries` rows, each filled by `fill(name, record, first_row, rows)` into the record's
// array of that name just before it is written; the array is freed at the end. The write
// thus holds a piece of one array instead of the whole state. `record` has the scalars,
// history_size and windows; `pieces` (at least 1) must be alike on every process of a
// shared file. Throws std::invalid_argument, before the group is replaced, if a filled
// piece has the wrong length.
using CheckpointArrayFill = std::function<void(std::string_view name, CheckpointRecord& record,
                                               std::size_t first_row, std::size_t rows)>;
void write_checkpoint_arrays_into(std::int64_t file, std::int64_t transfer,
                                  CheckpointRecord& record, std::size_t particles,
                                  std::size_t entries, std::size_t pieces,
                                  const CheckpointArrayFill& fill);

// Reads /checkpoint of a run file; throws std::runtime_error naming the file if there is
// none or it is inconsistent.
CheckpointRecord read_checkpoint(const std::string& path);

// Only the scalars of /checkpoint (step, time, counters), checked as read_checkpoint does;
// the arrays are left empty (each rank reads its rows: granwave/io/state_share.hpp).
CheckpointRecord read_checkpoint_scalars(const std::string& path);

// Whether the run file has a /checkpoint; throws std::runtime_error naming the file if it
// cannot be opened (a missing file is an error, not "no checkpoint").
bool has_checkpoint(const std::string& path);

}  // namespace granwave
