// One rank's share of a saved state (see granwave/io/state_share.hpp).
#include "granwave/io/state_share.hpp"

#include <algorithm>
#include <optional>
#include <type_traits>

#include "granwave/io/file_error.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "state_arrays.hpp"

namespace granwave {
namespace {

using Runs = std::vector<h5::RowRun>;

void add_row(Runs& runs, hsize_t row) {
  if (!runs.empty() && runs.back().first + runs.back().count == row)
    ++runs.back().count;
  else
    runs.push_back({row, 1});
}

std::vector<std::int64_t> rows_of(const Runs& runs) {
  std::vector<std::int64_t> rows;
  for (const h5::RowRun& run : runs)
    for (hsize_t k = 0; k < run.count; ++k)
      rows.push_back(static_cast<std::int64_t>(run.first + k));
  return rows;
}

// Calls visit(first_row, values) for dataset `name` read in consecutive chunks, the same
// chunks on every rank.
template <class T, class Visit>
void scan(hid_t group, const std::string& name, hsize_t rows, hid_t transfer, Visit&& visit) {
  for (hsize_t first = 0; first < rows; first += kShareScanRows) {
    const h5::RowRun run{first, std::min<hsize_t>(kShareScanRows, rows - first)};
    visit(first, h5::read_dataset_rows<T>(group, name, std::span(&run, 1), transfer));
  }
}

h5::Group open_path(hid_t file, const std::string& path) {
  return h5::Group(
      h5::check_id(H5Gopen2(file, path.c_str(), H5P_DEFAULT), file, "open group '/" + path + "'"));
}

// Every rank throws the refusal of the first rank that has one (exact sums of fixed size:
// which ranks refuse, then that rank's object and problem, one byte per slot).
void agree(ShareAgreement& agreement, const std::optional<FileError>& mine,
           const std::string& file) {
  if (agreement.ranks() == 1) {
    if (mine) throw *mine;
    return;
  }
  std::vector<std::int64_t> refusing(agreement.ranks(), 0);
  refusing[agreement.rank()] = mine ? 1 : 0;
  agreement.sum(refusing);
  const auto first = std::find(refusing.begin(), refusing.end(), 1);
  if (first == refusing.end()) return;
  constexpr std::size_t kBytes = 2048;
  std::vector<std::int64_t> text(kBytes, 0);
  if (first - refusing.begin() == agreement.rank()) {
    const std::string prefix = file + ":" + mine->object() + ": ";
    std::string what = mine->what();
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    const std::string message = mine->object() + '\n' + what;
    for (std::size_t k = 0; k < std::min(kBytes, message.size()); ++k)
      text[k] = static_cast<unsigned char>(message[k]);
  }
  agreement.sum(text);
  std::string message;
  for (std::int64_t c : text)
    if (c != 0) message.push_back(static_cast<char>(c));
  const std::size_t cut = message.find('\n');
  throw FileError(file, message.substr(0, cut), message.substr(cut + 1));
}

struct Reading {
  const ShareSource& source;
  hid_t group, transfer;
  std::string object(const char* name) const { return "/" + source.group + "/" + name; }
  [[noreturn]] void refuse(const char* name, const std::string& problem) const {
    throw FileError(source.path, object(name), problem);
  }
};

// The particles per layer; refuses layers outside the bar and ids that are negative, not
// ascending, or (with a reference) not those of the reference dataset.
std::vector<std::int64_t> scan_layers_and_ids(const Reading& r, hid_t file, hsize_t n,
                                              int n_layers) {
  std::vector<std::int64_t> per_layer(static_cast<std::size_t>(std::max(n_layers, 0)), 0);
  scan<std::int32_t>(r.group, "layer", n, r.transfer, [&](hsize_t first, const auto& layers) {
    for (std::size_t k = 0; k < layers.size(); ++k) {
      if (layers[k] < 0 || layers[k] >= n_layers)
        r.refuse("layer", "row " + std::to_string(first + k) + " holds layer " +
                              std::to_string(layers[k]) + "; the bar has layers 0 to " +
                              std::to_string(n_layers - 1));
      ++per_layer[layers[k]];
    }
  });
  std::optional<h5::Group> reference_group;
  std::string reference_name;
  if (!r.source.reference_ids.empty()) {
    const std::string& path = r.source.reference_ids;
    reference_group.emplace(open_path(file, path.substr(0, path.rfind('/'))));
    reference_name = path.substr(path.rfind('/') + 1);
    h5::Dataset reference(
        h5::check_id(H5Dopen2(reference_group->get(), reference_name.c_str(), H5P_DEFAULT), file,
                     "open dataset '/" + path + "'"));
    const std::vector<hsize_t> dims = h5::dataset_dims(reference.get());
    if (dims.size() != 1 || dims[0] != n)
      r.refuse("id", "names other particles than /" + path + " (" + std::to_string(n) + " and " +
                         std::to_string(dims.empty() ? 0 : dims[0]) + " ids)");
  }
  std::int64_t previous = -1;
  scan<std::int64_t>(r.group, "id", n, r.transfer, [&](hsize_t first, const auto& ids) {
    std::vector<std::int64_t> expected;
    if (reference_group) {
      const h5::RowRun run{first, ids.size()};
      expected = h5::read_dataset_rows<std::int64_t>(reference_group->get(), reference_name,
                                                     std::span(&run, 1), r.transfer);
    }
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::string row = "row " + std::to_string(first + k);
      if (ids[k] < 0) r.refuse("id", row + " holds the negative id " + std::to_string(ids[k]));
      if (ids[k] <= previous)
        r.refuse("id", row + " holds id " + std::to_string(ids[k]) + " after id " +
                           std::to_string(previous) + ": ids must be unique and ascending");
      if (!expected.empty() && expected[k] != ids[k])
        r.refuse("id", "names other particles than /" + r.source.reference_ids + " (" + row + ": " +
                           std::to_string(ids[k]) + " and " + std::to_string(expected[k]) + ")");
      previous = ids[k];
    }
  });
  return per_layer;
}

// The rows this rank keeps: those whose z its slab owns.
Runs kept_particle_rows(const Reading& r, hsize_t n, const ShareAgreement& agreement) {
  Runs runs;
  scan<double>(r.group, "position", n, r.transfer, [&](hsize_t first, const auto& position) {
    for (std::size_t k = 0; 3 * k + 2 < position.size(); ++k)
      if (agreement.keeps(position[3 * k + 2])) add_row(runs, first + k);
  });
  return runs;
}

// The entries of the kept owners (`owners` ascending); refuses owners out of order.
Runs kept_entry_rows(const Reading& r, hsize_t entries, std::span<const std::int64_t> owners) {
  Runs runs;
  std::size_t mine = 0;
  std::int64_t previous = -1;
  scan<std::int64_t>(r.group, "owner_id", entries, r.transfer, [&](hsize_t first, const auto& o) {
    for (std::size_t k = 0; k < o.size(); ++k) {
      if (o[k] < previous)
        r.refuse("owner_id", "row " + std::to_string(first + k) + " holds owner id " +
                                 std::to_string(o[k]) + " after " + std::to_string(previous) +
                                 ": entries must be grouped by owner in ascending id order");
      previous = o[k];
      while (mine < owners.size() && owners[mine] < o[k]) ++mine;
      if (mine < owners.size() && owners[mine] == o[k]) add_row(runs, first + k);
    }
  });
  return runs;
}

// Partners (ascending) that the id column lacks, found in one more scan of it.
std::vector<std::int64_t> missing_partners(const Reading& r, hsize_t n,
                                           const std::vector<std::int64_t>& partners) {
  std::vector<std::int64_t> missing;
  std::size_t next = 0;
  scan<std::int64_t>(r.group, "id", n, r.transfer, [&](hsize_t, const auto& ids) {
    for (std::int64_t id : ids) {
      for (; next < partners.size() && partners[next] < id; ++next)
        missing.push_back(partners[next]);
      if (next < partners.size() && partners[next] == id) ++next;
    }
  });
  missing.insert(missing.end(), partners.begin() + static_cast<std::ptrdiff_t>(next),
                 partners.end());
  return missing;
}

void read_arrays(const Reading& r, CheckpointRecord& record, Rows which, const Runs& runs) {
  for_each_array(record, [&](const char* name, auto& values, const Shape& shape) {
    using T = typename std::remove_cvref_t<decltype(values)>::value_type;
    if (shape.rows == which) values = h5::read_dataset_rows<T>(r.group, name, runs, r.transfer);
  });
}

StateShare read_share(const ShareSource& source, int n_layers, const PlacementFrame& frame,
                      ShareAgreement& agreement) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_shared_file(source.path, static_cast<hid_t>(source.file_access));
  const h5::Group group = open_path(file.get(), source.group);
  const Reading r{source, group.get(), static_cast<hid_t>(source.transfer)};
  const StateOrigin origin{source.path, "/" + source.group};
  const StateLayout layout = read_state_layout(group.get(), origin);
  if (layout.particles == 0) r.refuse("id", "holds no particles");
  StateShare share;
  share.particles = static_cast<std::int64_t>(layout.particles);
  share.entries = static_cast<std::int64_t>(layout.entries);
  share.particles_per_layer = scan_layers_and_ids(r, file.get(), layout.particles, n_layers);
  agreement.plan(share.particles_per_layer);
  CheckpointRecord& state = share.state;
  state.history_size = layout.history_size;
  state.wall_history_size = layout.wall_history_size;
  state.wall_names = layout.wall_names;
  state.wall_state = layout.wall_state;
  const Runs particle_runs = kept_particle_rows(r, layout.particles, agreement);
  read_arrays(r, state, Rows::kParticles, particle_runs);
  const Runs entry_runs = kept_entry_rows(r, layout.entries, state.id);
  read_arrays(r, state, Rows::kEntries, entry_runs);

  const std::vector<std::int64_t> particle_rows = rows_of(particle_runs);
  const std::vector<std::int64_t> entry_rows = rows_of(entry_runs);
  const StateOrigin local{origin.file, origin.group, particle_rows, entry_rows};
  std::optional<FileError> refusal;
  std::vector<std::int64_t> remote;
  try {
    remote = validate_state_share(state, local, n_layers);
    validate_placement(state, local, frame);
  } catch (const FileError& e) {
    refusal = e;
  }
  agree(agreement, refusal, source.path);
  std::vector<std::int64_t> kept{static_cast<std::int64_t>(state.owner_id.size())};
  agreement.sum(kept);
  if (kept[0] != share.entries)
    r.refuse("owner_id", std::to_string(share.entries - kept[0]) + " entries name owner ids that " +
                             origin.group + "/id lacks");
  const std::vector<std::int64_t> missing = missing_partners(r, layout.particles, remote);
  if (!missing.empty()) {
    const auto k = std::find(state.partner_id.begin(), state.partner_id.end(), missing.front()) -
                   state.partner_id.begin();
    refusal = FileError(source.path, r.object("partner_id"),
                        "row " + std::to_string(entry_rows[k]) + " names particle id " +
                            std::to_string(missing.front()) + ", which the state lacks");
  }
  agree(agreement, refusal, source.path);
  return share;
}

}  // namespace

StateShare read_state_share(const ShareSource& source, int n_layers, const PlacementFrame& frame,
                            ShareAgreement& agreement) {
  return read_or_refuse(source.path,
                        [&] { return read_share(source, n_layers, frame, agreement); });
}

}  // namespace granwave
