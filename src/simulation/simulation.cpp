#include "granwave/simulation/simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <utility>

#include "granwave/core/message_text.hpp"
#include "granwave/domain/layer_reducer.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/run_file_summary.hpp"
#include "granwave/io/state_validation.hpp"
#include "granwave/io/stop_record.hpp"
#include "granwave/simulation/packing_state.hpp"
#include "granwave/simulation/wall_setup.hpp"
#include "granwave/sources/sources.hpp"

namespace granwave {

namespace {

// neighbor.skin, else a tenth of packing.radius, or for a packing file (whose particles
// packing.radius does not describe) a tenth of its largest radius.
double skin_of(const Input& input, double largest_radius) {
  return input.neighbor.skin.value_or(
      0.1 * (input.packing.type == "file" ? largest_radius : input.packing.radius));
}

Integrator make_integrator(const Input& input, const Packing& packing, double dt,
                           double largest_radius, Communicator& comm) {
  const double skin = skin_of(input, largest_radius);
  return Integrator(make_contact_law(input.contact),
                    {input.background.gamma_b, input.background.gamma_br}, dt, packing.box, skin,
                    comm);
}

double layer_volume(const Packing& packing) {
  return packing.box.length(0) * packing.box.length(1) * packing.layer_spacing;
}

}  // namespace

Simulation::Extremes Simulation::extremes_of(const ParticleStore& p, Communicator& comm) {
  // Every rank holds particles (there are at least as many layers as ranks); the
  // reductions run on every rank alike.
  const double big = std::numeric_limits<double>::max();
  double m = big, small_r = big, large_r = 0.0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    m = std::min(m, p.mass[i]);
    small_r = std::min(small_r, p.radius[i]);
    large_r = std::max(large_r, p.radius[i]);
  }
  Extremes out{-comm.max_all(-m), -comm.max_all(-small_r), comm.max_all(large_r)};
  if (out.smallest_mass == big) out = {1.0, 0.0, 0.0};  // no particle anywhere
  return out;
}

Simulation::Simulation(const Input& input, Communicator& communicator)
    : input_(input),
      communicator_(communicator),
      loaded_(input.packing.type == "file" ? std::optional(read_packing_share(input, communicator))
                                           : std::nullopt),
      packing_(loaded_ ? std::move(loaded_->packing)
                       : build_packing_share(input, communicator.rank(), communicator.size())),
      extremes_(extremes_of(packing_.particles, communicator)),
      time_step_(choose_time_step(input, extremes_.smallest_mass)),
      integrator_(
          make_integrator(input, packing_, time_step_.dt, extremes_.largest_radius, communicator)),
      probe_(packing_.n_layers, layer_volume(packing_)),
      monitor_(monitor_limits(input, extremes_.smallest_radius)) {
  if (!time_step_.warning.empty() && communicator_.rank() == 0)
    std::fprintf(stderr, "granwave: warning: %s\n", time_step_.warning.c_str());
  halo_width_ = 2.0 * extremes_.largest_radius + skin_of(input_, extremes_.largest_radius);
  if (communicator_.size() > packing_.n_layers)
    throw input_.error("packing.layers", "cannot split " + count_text(packing_.n_layers, "layer") +
                                             " over " + count_text(communicator_.size(), "rank"));
  // Before the particles travel: their records carry the walls' history columns. A packing
  // file's walls continue where they were, with their contacts' history if they are the
  // same walls.
  const SavedWalls saved =
      loaded_ ? SavedWalls{loaded_->wall_names, loaded_->wall_state} : SavedWalls{};
  integrator_.set_walls(make_walls(input_, packing_.particles, packing_.box, communicator_, saved));
  const WallSet& walls = integrator_.walls();
  if (saved.names != walls.names() || packing_.particles.attached.size() != walls.history_columns())
    packing_.particles.set_attached_columns(walls.history_columns());
  if (loaded_) {
    adopt_packing_file();
    return;
  }
  // Each rank built the layers of its own slab (layer_share) of a lattice of nx x ny per layer.
  const std::int64_t per_layer = std::int64_t{input_.packing.nx} * input_.packing.ny;
  communicator_.distribute(packing_.particles, nullptr, packing_.box, packing_.layer_z,
                           std::vector<std::int64_t>(packing_.n_layers, per_layer), halo_width_);
}

void Simulation::adopt_packing_file() {
  // Each rank read the particles its slab owns (read_packing_share): distribute() keeps
  // them all, with the contact history of the file.
  communicator_.distribute(packing_.particles, &loaded_->contacts, packing_.box, packing_.layer_z,
                           loaded_->particles_per_layer, halo_width_);
  integrator_.adopt_contacts(std::move(loaded_->contacts));
  relax_ = loaded_->relax;
  from_rest_ = true;
  loaded_.reset();
}

std::int64_t Simulation::particle_count() {
  std::int64_t n = static_cast<std::int64_t>(packing_.particles.n_local());
  communicator_.sum_all(std::span<std::int64_t>(&n, 1));
  return n;
}

std::vector<std::string> Simulation::global_fields() const {
  std::vector<std::string> names = global_field_names();
  for (std::string& name : wall_signal_names(integrator_.walls())) names.push_back(std::move(name));
  return names;
}

const Sample& Simulation::sample(std::span<std::int64_t> also_sum) {
  probe_.sample(packing_.particles, record_, integrator_.entry_state_changes(), communicator_,
                also_sum);
  const Sample& s = probe_.add_globals(wall_signal_values(integrator_.walls()));
  // The global energies are reduced over the ranks: every rank decides alike. A NaN or
  // inf velocity makes E_kin non-finite, so this also checks the velocities at no cost.
  // On a breach, the state check names the particle if it can.
  // What the walls put in is no breach: the bound is on the energy, the walls' contacts'
  // included, less the walls' work.
  const WallSet& walls = integrator_.walls();
  const double energy =
      s.global(kGlobalEkin) + s.global(kGlobalEpot) + walls.contact_energy() - walls.work();
  if (const MonitorBreach breach = monitor_.energy(energy)) {
    check_state(integrator_.steps());
    monitor_.stop(integrator_.steps(), time(), breach);
  }
  return s;
}

void Simulation::check_state(long step) {
  const PairPlan* pairs = integrator_.has_pair_plan() ? &integrator_.pair_plan() : nullptr;
  const MonitorBreach here =
      check_particles(packing_.particles, pairs, integrator_.dt(), monitor_.limits());
  if (const MonitorBreach breach = agree_on_breach(communicator_, here))
    monitor_.stop(step, time(), breach);
}

const Sample& Simulation::sample_on_root() {
  sample();
  return probe_.gather_to_root(communicator_);
}

const RelaxRecord& Simulation::prepare() {
  relax();
  if (from_rest_) {
    // The wave starts from rest: the relaxed packing's residual motion is dropped.
    ParticleStore& p = packing_.particles;
    for (int d = 0; d < 3; ++d)
      for (std::size_t i = 0; i < p.n_local(); ++i) p.v[d][i] = p.w[d][i] = 0.0;
  }
  excite();
  return relax_;
}

std::vector<double> Simulation::measured_layer_z() const {
  return layer_mean_z(packing_.particles.r[2]);
}

std::vector<double> Simulation::reference_layer_z() const {
  return layer_mean_z(packing_.particles.r0[2]);
}

std::vector<double> Simulation::layer_mean_z(const ParticleStore::Column& z_of) const {
  const ParticleStore& p = packing_.particles;
  const std::size_t n = p.n_local();
  std::vector<double> rows(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    rows[2 * i] = z_of[i];
    rows[2 * i + 1] = 1.0;
  }
  const std::vector<double> sums = layer_sums(communicator_, rows, 2, std::span(p.layer.data(), n),
                                              std::span(p.id.data(), n), packing_.n_layers);
  std::vector<double> z(packing_.n_layers);
  for (int l = 0; l < packing_.n_layers; ++l)
    z[l] = sums[2 * l + 1] > 0.0 ? sums[2 * l] / sums[2 * l + 1] : packing_.layer_z[l];
  return z;
}

void Simulation::excite() {
  ParticleStore& p = packing_.particles;
  p.set_reference_state();
  layer_z_ = reference_layer_z();
  const SourceInput& s = input_.source;
  const auto vec = [](const std::array<double, 3>& a) { return Vec3{a[0], a[1], a[2]}; };
  if (s.type == "velocity_pulse") {
    apply_velocity_pulse(p, s.layer.value_or(1), vec(s.velocity), vec(s.angular_velocity));
  } else if (s.type == "layer_shift") {
    apply_layer_shift(p, s.layer.value_or(0), vec(s.displacement));
  } else if (s.type == "standing_wave") {
    // The lattice heights make the profile an exact mode over the layer index; the mean z
    // (the default) follows a relaxed packing's layers.
    const std::vector<double>& z = s.standing_wave_z == "lattice" ? packing_.layer_z : layer_z_;
    apply_standing_wave(p, z, packing_.box.lo.z, packing_.box.length(2), s.modes, s.amplitude);
  } else if (s.type == "wall_cosine") {
    // The source wall moves on its own schedule from t = 0 (make_walls).
  } else {
    throw input_.error("source.type",
                       "source type '" + s.type + "' is not available in this version");
  }
  integrator_.restart_clock();
  integrator_.initialize(p, &record_);
  monitor_.start("run");
}

StateShare Simulation::resume_checkpoint(const std::string& path) const {
  if (!std::filesystem::exists(path))
    throw input_.error("output.file", "--resume: there is no run file '" + path + "' to continue");
  try {
    require_file_kind(path, file_kind::run, "`granwave run --resume`");
  } catch (const FileKindError& e) {
    throw input_.error("output.file", e.what());
  }
  if (const auto stopped = read_stop_reason(path))
    throw input_.error("output.file", "--resume: '" + path +
                                          "' holds a run that its monitor stopped (" + *stopped +
                                          "); the same input would compute the same failure "
                                          "again: change the input and start a new run");
  if (!has_checkpoint(path))
    throw input_.error("output.file",
                       "--resume: '" + path + "' has no checkpoint (set output.checkpoint_every)");
  const RunFileSummary stored = read_run_file_summary(path);
  if (trajectory_toml(stored.input_toml) != trajectory_toml(input_.toml_text)) {
    std::string differences;
    for (const std::string& d : trajectory_differences(stored.input_toml, input_.toml_text))
      differences += (differences.empty() ? "" : "; ") + d;
    throw input_.error("output.file",
                       "--resume: the input differs from the run being resumed ('" + path +
                           "'): " + differences +
                           "; only run.duration and [output] other than output.interval may "
                           "change");
  }
  const CheckpointRecord scalars = read_checkpoint_scalars(path);
  check_checkpoint_counts(scalars, static_cast<std::size_t>(stored.signal_rows), stored.snapshots,
                          path);
  // Every rank reads only its slab's rows; the ids must be those of /packing/id.
  StateShare share = read_slab(communicator_, path, "checkpoint", packing_,
                               stored.has_packing_ids ? "packing/id" : "");
  if (scalars.step > time_step_.steps)
    throw input_.error("run.duration", "--resume: the checkpoint is already past run.duration");
  CheckpointRecord& state = share.state;
  state.step = scalars.step;
  state.time = scalars.time;
  state.samples_written = scalars.samples_written;
  state.snapshots_written = scalars.snapshots_written;
  state.entry_state_changes = scalars.entry_state_changes;
  state.energy_reference = scalars.energy_reference;
  return share;
}

}  // namespace granwave
