// Checks on loaded restart states and contact pairs (see granwave/io/state_validation.hpp).
#include "granwave/io/state_validation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "granwave/io/file_error.hpp"

namespace granwave {
namespace {

[[noreturn]] void refuse(const StateOrigin& origin, const std::string& dataset,
                         const std::string& problem) {
  throw FileError(origin.file, origin.group + "/" + dataset, problem);
}

template <class T>
std::string describe(T value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

// Row `row` of a dataset, for messages: its row in the file when `rows` maps them.
std::string at_row(std::size_t row, std::span<const std::int64_t> rows = {}) {
  return "row " + std::to_string(rows.empty() ? static_cast<std::int64_t>(row) : rows[row]);
}

void require_finite(std::span<const double> values, std::size_t width, const StateOrigin& origin,
                    const std::string& dataset, std::span<const std::int64_t> rows) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      refuse(origin, dataset, at_row(k / width, rows) + " holds " + describe(values[k]));
}

void require_positive(std::span<const double> values, const StateOrigin& origin,
                      const std::string& dataset) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!(std::isfinite(values[k]) && values[k] > 0.0))
      refuse(origin, dataset,
             at_row(k, origin.particle_rows) + " holds " + describe(values[k]) +
                 "; it must be finite and positive");
}

void require_flags(std::span<const std::uint8_t> values, const StateOrigin& origin,
                   const std::string& dataset, std::span<const std::int64_t> rows) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (values[k] > 1)
      refuse(origin, dataset,
             at_row(k, rows) + " holds " + std::to_string(values[k]) + "; it must be 0 or 1");
}

// Where each id sits in `ids`; refuses negative and repeated ids.
std::unordered_map<std::int64_t, std::size_t> index_ids(std::span<const std::int64_t> ids,
                                                        const StateOrigin& origin,
                                                        const std::string& dataset) {
  const auto rows = origin.particle_rows;
  std::unordered_map<std::int64_t, std::size_t> where;
  where.reserve(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] < 0)
      refuse(origin, dataset, at_row(k, rows) + " holds the negative id " + describe(ids[k]));
    const auto [it, fresh] = where.emplace(ids[k], k);
    if (!fresh)
      refuse(origin, dataset,
             "id " + describe(ids[k]) + " appears twice (" + at_row(it->second, rows) + " and " +
                 at_row(k, rows) + ")");
  }
  return where;
}

void validate_inverse(std::span<const double> inverse, std::span<const std::uint8_t> fixed,
                      const StateOrigin& origin, const std::string& dataset) {
  for (std::size_t k = 0; k < inverse.size(); ++k) {
    const bool ok = fixed[k] ? inverse[k] == 0.0 : std::isfinite(inverse[k]) && inverse[k] > 0.0;
    if (!ok)
      refuse(origin, dataset,
             at_row(k, origin.particle_rows) + " holds " + describe(inverse[k]) +
                 (fixed[k] ? "; a fixed particle has 0" : "; it must be finite and positive"));
  }
}

// Returns where each particle id sits, for the contact entries' checks.
std::unordered_map<std::int64_t, std::size_t> validate_particles(const CheckpointRecord& s,
                                                                 const StateOrigin& origin,
                                                                 int n_layers) {
  auto where = index_ids(s.id, origin, "id");
  for (std::size_t k = 0; k < s.layer.size(); ++k)
    if (s.layer[k] < 0 || s.layer[k] >= n_layers)
      refuse(origin, "layer",
             at_row(k, origin.particle_rows) + " holds layer " + std::to_string(s.layer[k]) +
                 "; the bar has layers 0 to " + std::to_string(n_layers - 1));
  require_flags(s.fixed, origin, "fixed", origin.particle_rows);
  require_positive(s.radius, origin, "radius");
  require_positive(s.mass, origin, "mass");
  require_positive(s.inertia, origin, "inertia");
  validate_inverse(s.inv_mass, s.fixed, origin, "inv_mass");
  validate_inverse(s.inv_inertia, s.fixed, origin, "inv_inertia");
  const std::pair<const char*, const std::vector<double>*> vectors[] = {
      {"position", &s.position},
      {"velocity", &s.velocity},
      {"angular_velocity", &s.angular_velocity},
      {"force", &s.force},
      {"torque", &s.torque},
      {"position0", &s.position0},
      {"rotation", &s.rotation}};
  for (const auto& [name, values] : vectors)
    require_finite(*values, 3, origin, name, origin.particle_rows);
  return where;
}

// Partners unknown to `known` are refused, or collected into *remote when it is given.
void validate_entries(const CheckpointRecord& s, const StateOrigin& origin,
                      const std::unordered_map<std::int64_t, std::size_t>& known,
                      std::vector<std::int64_t>* remote = nullptr) {
  const auto rows = origin.entry_rows;
  // The contact list is rebuilt owner by owner: an owner's entries must be contiguous.
  std::unordered_map<std::int64_t, std::size_t> owner_seen;
  for (std::size_t k = 0; k < s.owner_id.size(); ++k) {
    const std::int64_t owner = s.owner_id[k], partner = s.partner_id[k];
    if (!known.contains(owner))
      refuse(origin, "owner_id",
             at_row(k, rows) + " names particle id " + describe(owner) + ", which the state lacks");
    if (!known.contains(partner)) {
      if (remote == nullptr)
        refuse(origin, "partner_id",
               at_row(k, rows) + " names particle id " + describe(partner) +
                   ", which the state lacks");
      remote->push_back(partner);
    }
    if (owner == partner)
      refuse(origin, "partner_id",
             at_row(k, rows) + " pairs particle id " + describe(owner) + " with itself");
    const bool continues = k > 0 && s.owner_id[k - 1] == owner;
    if (!continues && !owner_seen.emplace(owner, k).second)
      refuse(origin, "owner_id",
             "the entries of owner id " + describe(owner) + " are not contiguous (" +
                 at_row(owner_seen[owner], rows) + " and " + at_row(k, rows) + ")");
  }
  require_finite(s.shift, 3, origin, "shift", rows);
  require_flags(s.touching, origin, "touching", rows);
  require_finite(s.history, std::max(1, s.history_size), origin, "history", rows);
  if (remote == nullptr) return;
  std::sort(remote->begin(), remote->end());
  remote->erase(std::unique(remote->begin(), remote->end()), remote->end());
}

}  // namespace

void validate_state(const CheckpointRecord& state, const StateOrigin& origin, int n_layers) {
  validate_entries(state, origin, validate_particles(state, origin, n_layers));
}

std::vector<std::int64_t> validate_state_share(const CheckpointRecord& share,
                                               const StateOrigin& origin, int n_layers) {
  std::vector<std::int64_t> remote;
  validate_entries(share, origin, validate_particles(share, origin, n_layers), &remote);
  return remote;
}

void validate_checkpoint_scalars(const CheckpointRecord& s, const StateOrigin& origin) {
  const std::pair<const char*, std::int64_t> counts[] = {
      {"step", s.step},
      {"samples_written", s.samples_written},
      {"snapshots_written", s.snapshots_written},
      {"entry_state_changes", s.entry_state_changes}};
  for (const auto& [name, value] : counts)
    if (value < 0)
      throw FileError(origin.file, origin.group,
                      std::string("attribute ") + name + " is negative (" + describe(value) + ")");
  if (!(std::isfinite(s.time) && s.time >= 0.0))
    throw FileError(
        origin.file, origin.group,
        "attribute time is " + describe(s.time) + "; it must be finite and non-negative");
}

void validate_packing_geometry(const PackingFileRecord& p, const std::string& path) {
  validate_packing_frame(p, path);
  if (p.state.id.empty()) throw FileError(path, "/packing/state/id", "holds no particles");
}

void validate_packing_frame(const PackingFileRecord& p, const std::string& path) {
  if (p.n_layers < 1)
    throw FileError(path, "/packing", "attribute n_layers is " + std::to_string(p.n_layers));
  if (static_cast<int>(p.layer_z.size()) != p.n_layers)
    throw FileError(path, "/packing/layer_z",
                    "holds " + std::to_string(p.layer_z.size()) +
                        " values for n_layers = " + std::to_string(p.n_layers));
  for (int d = 0; d < 3; ++d)
    if (!(std::isfinite(p.box_lo[d]) && std::isfinite(p.box_hi[d]) && p.box_lo[d] < p.box_hi[d]))
      throw FileError(path, "/packing",
                      "box_lo/box_hi along axis " + std::to_string(d) + " are " +
                          describe(p.box_lo[d]) + " and " + describe(p.box_hi[d]) +
                          "; they must be finite with lo < hi");
  if (!(std::isfinite(p.layer_spacing) && p.layer_spacing > 0.0))
    throw FileError(path, "/packing", "attribute layer_spacing is " + describe(p.layer_spacing));
  for (std::size_t k = 0; k < p.layer_z.size(); ++k)
    if (!std::isfinite(p.layer_z[k]) || (k > 0 && !(p.layer_z[k] > p.layer_z[k - 1])))
      throw FileError(path, "/packing/layer_z",
                      "row " + std::to_string(k) + " (" + describe(p.layer_z[k]) +
                          ") is not finite or not above the previous layer");
}

void validate_placement(const CheckpointRecord& s, const StateOrigin& origin,
                        const PlacementFrame& frame) {
  const std::size_t n = s.layer.size();
  for (std::size_t k = 0; k < n; ++k) {
    for (int d = 0; d < 3; ++d) {
      const double x = s.position[3 * k + d], length = frame.hi[d] - frame.lo[d];
      if (!(x >= frame.lo[d] - length && x <= frame.hi[d] + length))
        refuse(origin, "position",
               at_row(k, origin.particle_rows) + " puts a particle at " + describe(x) +
                   " along axis " + std::to_string(d) + ", far outside the box [" +
                   describe(frame.lo[d]) + ", " + describe(frame.hi[d]) + "]");
    }
    const auto layer = static_cast<std::size_t>(s.layer[k]);
    if (layer >= frame.layer_z.size()) continue;  // validate_state reports it
    // Walls press and move a sample far from its lattice (a tablet): its layers only
    // name the rows the particles started in, and the walls bound where they are.
    if (!s.wall_names.empty()) continue;
    double dz = std::abs(s.position[3 * k + 2] - frame.layer_z[layer]);
    if (frame.periodic[2]) {
      const double length = frame.hi[2] - frame.lo[2];
      dz = std::abs(dz - length * std::nearbyint(dz / length));
    }
    if (!(dz <= 2.0 * frame.layer_spacing))
      refuse(origin, "layer",
             at_row(k, origin.particle_rows) +
                 " labels a particle at z = " + describe(s.position[3 * k + 2]) + " as layer " +
                 std::to_string(layer) + " (nominal z = " + describe(frame.layer_z[layer]) +
                 "): more than two layer spacings away");
  }
}

void check_checkpoint_against_run(const CheckpointRecord& c, const RunFileContents& run,
                                  const std::string& path, int n_layers) {
  const StateOrigin origin{path, "/checkpoint"};
  validate_state(c, origin, n_layers);
  if (!run.packing.id.empty()) {
    std::vector<std::int64_t> saved(c.id.begin(), c.id.end());
    std::vector<std::int64_t> initial(run.packing.id.begin(), run.packing.id.end());
    std::sort(saved.begin(), saved.end());
    std::sort(initial.begin(), initial.end());
    if (saved != initial)
      refuse(origin, "id",
             "names other particles than /packing/id (" + std::to_string(saved.size()) + " and " +
                 std::to_string(initial.size()) + " ids)");
  }
  check_checkpoint_counts(c, run.time.size(), run.n_snapshots, path);
}

void check_checkpoint_counts(const CheckpointRecord& c, std::size_t signal_rows,
                             std::int64_t snapshots, const std::string& path) {
  if (static_cast<std::size_t>(c.samples_written) > signal_rows)
    throw FileError(path, "/checkpoint",
                    "attribute samples_written = " + std::to_string(c.samples_written) +
                        " exceeds the " + std::to_string(signal_rows) + " rows of /signals/time");
  if (c.snapshots_written > snapshots)
    throw FileError(path, "/checkpoint",
                    "attribute snapshots_written = " + std::to_string(c.snapshots_written) +
                        " exceeds the " + std::to_string(snapshots) + " snapshots in the file");
}

std::vector<std::int64_t> pair_indices(std::span<const std::int64_t> ids,
                                       std::span<const std::int64_t> pairs,
                                       const StateOrigin& origin) {
  const auto where = index_ids(ids, origin, "id");
  if (pairs.size() % 2 != 0) refuse(origin, "contacts/pairs", "needs two ids per row");
  std::vector<std::int64_t> indices(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto it = where.find(pairs[k]);
    if (it == where.end())
      refuse(origin, "contacts/pairs",
             at_row(k / 2) + " names particle id " + describe(pairs[k]) + ", which " +
                 origin.group + "/id lacks");
    indices[k] = static_cast<std::int64_t>(it->second);
  }
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2)
    if (pairs[k] == pairs[k + 1])
      refuse(origin, "contacts/pairs",
             at_row(k / 2) + " pairs particle id " + describe(pairs[k]) + " with itself");
  return indices;
}

}  // namespace granwave
