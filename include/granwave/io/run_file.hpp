#pragma once
// The HDF5 run file (docs/file-format.md, "Run file"), written by one process.
// (Under MPI the /signals series are appended by all ranks together with
// SignalSeriesWriter, granwave/io/signal_series.hpp, while this writer has the file closed;
// see granwave/simulation/run_output.hpp.)
// Crash safety: the root attribute `complete` is 0 from creation and set to 1 only by
// finish(), after everything is written; the caller flushes while samples are appended
// (granwave/simulation/run_output.hpp: at least once a second) so that a crash leaves a
// readable but obviously incomplete file.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "granwave/io/row_window.hpp"

namespace granwave {

struct RunFileHeader {
  std::string granwave_version;
  std::string input_toml;  // the full input after overrides
  int mpi_ranks = 1;
};

struct PackingRecord {
  std::vector<std::int64_t> id;
  std::vector<double> radius;
  std::vector<double> position0;  // [N,3] row-major, at excitation
  std::vector<std::int32_t> layer;
  std::vector<std::uint8_t> fixed;
  double coordination_number = 0.0;
  std::int64_t n_contacts = 0;
  double volume_fraction = 0.0;
  double box_lo[3] = {0, 0, 0};
  double box_hi[3] = {0, 0, 0};
  double layer_spacing = 0.0;
  RowWindow rows;  // which particles' rows the arrays hold (scalars are the whole bar's)
};

// The contact network at excitation time, one row per contact (i < j by id).
struct ContactNetworkRecord {
  std::vector<std::int64_t> pairs;  // [C,2] ids
  std::vector<double> normal;       // [C,3] unit normal from j to i
  std::vector<double> branch;       // [C,3] r_i - r_j (periodic image resolved)
  std::vector<double> overlap;      // [C]
  std::vector<double> kn;           // [C] normal stiffness (tangent, at the current overlap)
  std::vector<double> kt;           // [C] tangential stiffness
  RowWindow rows;                   // which contacts' rows the arrays hold
};

// Names of the per-layer fields and of the global fields, in storage order.
struct SignalLayout {
  std::vector<std::string> layer_fields;   // /signals/<name> [T, L]
  std::vector<std::string> global_fields;  // /signals/global/<name> [T]
  std::vector<double> layer_z;             // [L]
};

// One particle snapshot (all particles, sorted by id).
struct SnapshotRecord {
  double time = 0.0;
  std::vector<std::int64_t> id;
  std::vector<double> position, velocity, angular_velocity, force;  // [N,3]
  std::vector<double> radius;                                       // [N]
  RowWindow rows;                                                   // which particles' rows
};

// What the XDMF sidecar (path + ".xdmf") lists of one snapshot.
struct SnapshotEntry {
  int index = 0;      // the NNNNNN of /snapshots/NNNNNN
  double time = 0.0;  // s
  std::int64_t particles = 0;
};

// One row of /perf/timing: a phase's wall time on the ranks (docs/file-format.md).
struct PhaseTiming {
  std::string phase;  // force, neighbor, communication, output, other, total, relax
  double min_seconds = 0.0, avg_seconds = 0.0, max_seconds = 0.0;
  double percent = 0.0;  // avg_seconds over the avg_seconds of "total"
  bool operator==(const PhaseTiming&) const = default;
};

// One row of /perf/communication: one kind of point-to-point send, over the ranks.
struct ExchangeTraffic {
  std::string exchange;  // rebuild, halo_update, neighbour_exchange, general
  std::int64_t messages_sum = 0, messages_max = 0;  // over the ranks, and the busiest rank's
  std::int64_t bytes_sum = 0, bytes_max = 0;
  bool operator==(const ExchangeTraffic&) const = default;
};

// /perf/communication: what the ranks exchanged in the step loop (docs/file-format.md).
// The counts are the same on every rank (decided collectively).
struct CommunicationRecord {
  std::int64_t rebuilds = 0, general_migrations = 0, general_halos = 0;
  std::int64_t layer_reductions = 0, general_layer_reductions = 0;
  std::vector<ExchangeTraffic> traffic;  // empty: no /perf/communication (older files)
  bool operator==(const CommunicationRecord&) const = default;
};

struct PerfRecord {
  std::int64_t steps = 0;
  std::int64_t particles = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  // The force pass's SIMD target (integrate/simd_target.hpp), the lowest of any rank's;
  // empty in files of older versions.
  std::string simd_target;
  std::vector<PhaseTiming> timing;  // /perf/timing; none in files of older versions
  CommunicationRecord communication;
};

class RunFileWriter {
 public:
  // Creates (truncates) the file, writes the root attributes with complete = 0.
  RunFileWriter(const std::string& path, const RunFileHeader& header, const SignalLayout& layout);
  ~RunFileWriter();
  RunFileWriter(const RunFileWriter&) = delete;
  RunFileWriter& operator=(const RunFileWriter&) = delete;

  // Continues an existing run file after a restart: opens it read-write, sets complete = 0,
  // cuts every /signals time series back to `keep_samples` rows, deletes the snapshots with
  // index >= `keep_snapshots` (rewriting the XDMF sidecar) and removes /perf. The writer then
  // carries on as if the first run had stopped right there: the next append_sample is row
  // keep_samples, the next snapshot is number keep_snapshots. The signal layout comes from
  // the file. Everything else (root attributes, /packing, /checkpoint) is kept.
  // Throws std::runtime_error naming the file if it has fewer samples or snapshots than
  // asked to keep, or is not a run file of this writer.
  static std::unique_ptr<RunFileWriter> reopen(const std::string& path, std::int64_t keep_samples,
                                               std::int64_t keep_snapshots);

  void write_packing(const PackingRecord& packing);
  void write_contacts(const ContactNetworkRecord& contacts);
  // Pushes everything written so far to disk: a crash after it loses nothing before it,
  // and the file stays readable. About half a millisecond, so not after every sample.
  void flush();
  // layer_values: [n_layer_fields * L], field-major (field f, layer l at f*L + l);
  // global_values: [n_global_fields].
  void append_sample(double time, std::span<const double> layer_values,
                     std::span<const double> global_values);
  // Several samples at once (one HDF5 write per dataset): times [K], layer_values
  // [K * n_layer_fields * L] (sample after sample, each as append_sample takes it),
  // global_values [K * n_global_fields].
  void append_samples(std::span<const double> times, std::span<const double> layer_values,
                      std::span<const double> global_values);
  // Stored under /snapshots/NNNNNN; also rewrites the XDMF sidecar (path + ".xdmf").
  void write_snapshot(const SnapshotRecord& snapshot);
  // The snapshots in the file so far, as the sidecar lists them.
  const std::vector<SnapshotEntry>& snapshots() const;
  // Rewrites the sidecar of the run file at `path` for `snapshots` (atomically), for
  // snapshots that all ranks wrote together (write_snapshot_group) while no writer held
  // the file.
  static void write_snapshot_sidecar(const std::string& path,
                                     std::span<const SnapshotEntry> snapshots);
  void write_perf(const PerfRecord& perf);
  // Replaces the root attributes (a resumed run records its input, version and ranks).
  void update_header(const RunFileHeader& header);
  // Sets complete = 1 and closes the file. Without it the file stays complete = 0.
  void finish();

  // The open file, for code that adds its own groups to the run file (write_checkpoint).
  // Stays owned by the writer: do not close it. Throws std::logic_error after finish().
  // The HDF5 file handle (an hid_t; kept as its integer type so that includers of this
  // header need not see hdf5.h).
  std::int64_t file_id() const;

 private:
  RunFileWriter();  // an empty writer, for reopen()
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reading back (tests, analysis, restarts).
struct RunFileContents {
  bool complete = false;
  std::string granwave_version;
  std::string input_toml;
  int mpi_ranks = 0;
  PackingRecord packing;
  ContactNetworkRecord contacts;
  std::vector<double> time;                     // [T]
  std::vector<double> layer_z;                  // [L]
  std::vector<std::string> layer_fields;        // names found under /signals
  std::vector<std::vector<double>> layer_data;  // per field, [T*L] row-major (t, l)
  std::vector<std::string> global_fields;
  std::vector<std::vector<double>> global_data;  // per field, [T]
  PerfRecord perf;
  int n_snapshots = 0;
};

RunFileContents read_run_file(const std::string& path);

}  // namespace granwave
