// The restart state of a Simulation: to and from the run file's /checkpoint. Each rank's
// rows on the way out (arrange_rows), its slab's share on the way in.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "granwave/simulation/environment_setting.hpp"
#include "granwave/simulation/packing_state.hpp"
#include "granwave/simulation/record_columns.hpp"
#include "granwave/simulation/run_output.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

// The checkpoint's [N] and [N,3] arrays in ParticleStore::double_columns() order.
std::vector<std::vector<double>*> checkpoint_arrays(CheckpointRecord& c) {
  return {&c.radius,      &c.mass,     &c.inertia,   &c.inv_mass,
          &c.inv_inertia, &c.position, &c.velocity,  &c.angular_velocity,
          &c.force,       &c.torque,   &c.position0, &c.rotation};
}

// Every array of a checkpoint, by dataset name (docs/file-format.md): a row per particle,
// and a row per contact list entry.
constexpr const char* kParticleArrays[] = {
    "id",          "layer",       "fixed",    "radius",           "mass",  "inertia", "inv_mass",
    "inv_inertia", "position",    "velocity", "angular_velocity", "force", "torque",  "position0",
    "rotation",    "wall_history"};
constexpr const char* kEntryArrays[] = {"owner_id", "partner_id", "shift", "touching", "history"};

// Rows of a rank's share in each piece of a streamed checkpoint (docs/performance.md,
// "Memory per rank"): 24 MB of the largest array, the entries' shifts. The environment's
// GRANWAVE_CHECKPOINT_PIECE_ROWS overrides it, so that tests write many small pieces.
std::size_t checkpoint_piece_rows() {
  return static_cast<std::size_t>(
      positive_environment_setting("GRANWAVE_CHECKPOINT_PIECE_ROWS", 1L << 20));
}

}  // namespace

void Simulation::fill_checkpoint_array(std::string_view name, CheckpointRecord& c,
                                       std::size_t first_row, std::size_t rows) const {
  const ParticleStore& p = packing_.particles;
  const ContactList& list = integrator_.contacts();
  const auto part = [&](const auto& column, std::size_t width, auto& out) {
    out.assign(column.begin() + first_row * width, column.begin() + (first_row + rows) * width);
  };
  // checkpoint_arrays' order: five [N] arrays, then seven [N,3].
  const char* array_names[] = {"radius",      "mass",     "inertia",   "inv_mass",
                               "inv_inertia", "position", "velocity",  "angular_velocity",
                               "force",       "torque",   "position0", "rotation"};
  const std::array<const std::array<ParticleStore::Column, 3>*, 7> vectors{&p.r, &p.v,  &p.w,  &p.f,
                                                                           &p.t, &p.r0, &p.phi};
  const auto columns = p.double_columns();
  for (int a = 0; a < 12; ++a) {
    if (name != array_names[a]) continue;
    std::vector<double>& out = *checkpoint_arrays(c)[a];
    if (a < 5) return part(*columns[a], 1, out);
    out = interleaved(*vectors[a - 5], rows, first_row);
    return;
  }
  if (name == "id") return part(p.id, 1, c.id);
  if (name == "layer") return part(p.layer, 1, c.layer);
  if (name == "fixed") return part(p.fixed, 1, c.fixed);
  if (name == "partner_id") return part(list.partner_id, 1, c.partner_id);
  if (name == "touching") return part(list.touching, 1, c.touching);
  if (name == "history") return part(list.history, list.history_size(), c.history);
  if (name == "wall_history") {
    const std::size_t k = p.attached.size();
    c.wall_history.resize(rows * k);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < k; ++j) c.wall_history[i * k + j] = p.attached[j][first_row + i];
    return;
  }
  if (name == "shift") {
    c.shift.resize(3 * rows);
    for (std::size_t e = 0; e < rows; ++e) {
      const Vec3& shift = list.shift(first_row + e);
      for (int d = 0; d < 3; ++d) c.shift[3 * e + d] = shift[d];
    }
  } else if (name == "owner_id") {
    // Entry e belongs to the owner whose run [offset[o], offset[o + 1]) holds it.
    c.owner_id.resize(rows);
    std::size_t o = static_cast<std::size_t>(
        std::upper_bound(list.offset.begin(), list.offset.end(), first_row) - list.offset.begin() -
        1);
    for (std::size_t e = 0; e < rows; ++e) {
      while (list.end(o) <= first_row + e) ++o;
      c.owner_id[e] = list.owner_id[o];
    }
  }
}

CheckpointRecord Simulation::checkpoint_scalars(std::int64_t samples_written,
                                                std::int64_t snapshots_written) {
  CheckpointRecord c;
  c.history_size = integrator_.contacts().history_size();
  const WallSet& walls = integrator_.walls();
  c.wall_history_size = static_cast<int>(walls.history_columns());
  // Without walls the record carries none of their attributes (older files' layout).
  if (!walls.empty()) {
    c.wall_names = walls.names();
    c.wall_state = walls.saved_state();
  }
  c.step = integrator_.steps();
  c.time = time();
  c.samples_written = samples_written;
  c.snapshots_written = snapshots_written;
  std::vector<std::int64_t> changes{integrator_.entry_state_changes()};
  communicator_.sum_all(changes);
  c.entry_state_changes = changes[0];
  c.energy_reference = monitor_.reference();
  return c;
}

CheckpointRecord Simulation::checkpoint_record(std::int64_t samples_written,
                                               std::int64_t snapshots_written, bool shared) {
  CheckpointRecord c = checkpoint_scalars(samples_written, snapshots_written);
  const std::size_t n = packing_.particles.n_local(), e = integrator_.contacts().offset.back();
  for (const char* name : kParticleArrays) fill_checkpoint_array(name, c, 0, n);
  for (const char* name : kEntryArrays) fill_checkpoint_array(name, c, 0, e);
  const auto arrays = checkpoint_arrays(c);
  RecordColumns particles{{{&c.id}, {&c.layer}, {&c.fixed}}, {}};
  for (int a = 0; a < 12; ++a) particles.doubles.push_back({arrays[a], a < 5 ? 1 : 3});
  if (c.wall_history_size > 0) particles.doubles.push_back({&c.wall_history, c.wall_history_size});
  RecordColumns entries{{{&c.owner_id}, {&c.partner_id}, {&c.touching}}, {{&c.shift, 3}}};
  if (c.history_size > 0) entries.doubles.push_back({&c.history, c.history_size});
  c.particle_rows = arrange_rows(communicator_, particles, shared);
  c.entry_rows = arrange_rows(communicator_, entries, shared);
  return c;
}

void Simulation::write_checkpoint(RunOutput& output, std::int64_t samples_written,
                                  std::int64_t snapshots_written) {
  const ParticleStore& p = packing_.particles;
  const ContactList& list = integrator_.contacts();
  const std::size_t n = p.n_local(), entries = list.offset.back();
  // Rows in key order here: the owners (the store's particles, by id) and, per owner, the
  // partners by id (the list's order). Then each array can go to the file as it is made.
  const bool in_order = std::is_sorted(p.id.begin(), p.id.begin() + n) &&
                        std::is_sorted(list.owner_id.begin(), list.owner_id.end());
  std::int64_t first_owner = 0, last_owner = 0;
  bool any = false;
  for (std::size_t o = 0; o < list.n_owners(); ++o)
    if (list.end(o) > list.begin(o)) {
      if (!any) first_owner = list.owner_id[o];
      last_owner = list.owner_id[o];
      any = true;
    }
  // Both collective alike on every rank; the windows exist alike everywhere or nowhere.
  const std::optional<RowWindow> particle_rows = streaming_window(
      communicator_, output.shared(), n, n ? p.id[0] : 0, n ? p.id[n - 1] : 0, in_order);
  const std::optional<RowWindow> entry_rows =
      streaming_window(communicator_, output.shared(), entries, first_owner, last_owner, in_order);
  if (!particle_rows || !entry_rows) {
    // Rows that wandered past a neighbour's slab, or a file rank 0 writes alone: the whole
    // record at once, through rank 0 where needed.
    const CheckpointRecord state =
        checkpoint_record(samples_written, snapshots_written, output.shared());
    output.write_together([&](std::int64_t file, std::int64_t transfer) {
      write_checkpoint_into(file, transfer, state);
    });
    return;
  }
  CheckpointRecord state = checkpoint_scalars(samples_written, snapshots_written);
  state.particle_rows = *particle_rows;
  state.entry_rows = *entry_rows;
  // Each array goes out in pieces of at most about checkpoint_piece_rows() of a rank's rows, so
  // that the write holds a piece of one array rather than the whole of the largest (the
  // entries' shifts, 24 bytes per entry). Every piece is a collective write: the count is
  // the largest any rank needs, agreed by all.
  const double pieces_here =
      std::ceil(double(std::max(n, entries)) / double(checkpoint_piece_rows()));
  const auto pieces = static_cast<std::size_t>(std::max(1.0, communicator_.max_all(pieces_here)));
  output.write_together([&](std::int64_t file, std::int64_t transfer) {
    write_checkpoint_arrays_into(
        file, transfer, state, n, entries, pieces,
        [&](std::string_view name, CheckpointRecord& record, std::size_t first, std::size_t rows) {
          fill_checkpoint_array(name, record, first, rows);
        });
  });
}

void Simulation::restore(CheckpointRecord c, const std::vector<std::int64_t>& particles_per_layer) {
  packing_.particles = particles_from_state(c);
  WallSet& walls = integrator_.walls();
  if (packing_.particles.attached.size() != walls.history_columns())
    packing_.particles.set_attached_columns(walls.history_columns());
  if (!c.wall_state.empty()) walls.restore_state(c.wall_state);
  // The saved entries carry the history; the neighbour build matches them by ids.
  ContactList saved = contacts_from_state(c);
  // Every owned side counted its entries' changes; the total is what matters.
  const std::int64_t changes = communicator_.rank() == 0 ? c.entry_state_changes : 0;
  const std::int64_t step = c.step;
  // Freed before the neighbour build, which holds the saved and the new list at once.
  c = CheckpointRecord{};
  communicator_.distribute(packing_.particles, &saved, packing_.box, packing_.layer_z,
                           particles_per_layer, halo_width());
  // The layer positions were measured on the reference state, which the checkpoint keeps.
  layer_z_ = reference_layer_z();
  integrator_.resume(packing_.particles, std::move(saved), step, changes);
}

}  // namespace granwave
