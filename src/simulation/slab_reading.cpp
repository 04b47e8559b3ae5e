// Saved states read by slab (see granwave/simulation/slab_reading.hpp).
#include "granwave/simulation/slab_reading.hpp"

#include <optional>

#include "granwave/core/message_text.hpp"
#include "granwave/domain/slab_decomposition.hpp"
#include "granwave/io/state_validation.hpp"
#include "granwave/parallel_io/collective_file_access.hpp"
#include "granwave/simulation/packing_state.hpp"
#include "granwave/simulation/setup.hpp"

namespace granwave {
namespace {

// The slabs of Communicator::distribute, decided from the state's counts per layer.
class SlabAgreement final : public ShareAgreement {
 public:
  SlabAgreement(Communicator& communicator, const Packing& packing)
      : communicator_(communicator), packing_(packing) {}
  int rank() const override { return communicator_.rank(); }
  int ranks() const override { return communicator_.size(); }
  void plan(const std::vector<std::int64_t>& particles_per_layer) override {
    if (ranks() > 1)
      slabs_.emplace(particles_per_layer, packing_.layer_z, packing_.box.lo.z, packing_.box.hi.z,
                     ranks());
  }
  bool keeps(double z) const override {
    return !slabs_ || slabs_->rank_of_z(packing_.box.wrap(2, z)) == rank();
  }
  void sum(std::span<std::int64_t> values) override { communicator_.sum_all(values); }

 private:
  Communicator& communicator_;
  const Packing& packing_;
  std::optional<SlabDecomposition> slabs_;
};

PlacementFrame frame_of(const Packing& packing) {
  PlacementFrame frame{.layer_z = packing.layer_z, .layer_spacing = packing.layer_spacing};
  for (int d = 0; d < 3; ++d) {
    frame.lo[d] = packing.box.lo[d];
    frame.hi[d] = packing.box.hi[d];
    frame.periodic[d] = packing.box.periodic[d];
  }
  return frame;
}

}  // namespace

StateShare read_slab(Communicator& communicator, const std::string& path, const std::string& group,
                     const Packing& packing, const std::string& reference_ids) {
  const std::unique_ptr<SharedFileAccess> shared = collective_file_access(communicator);
  ShareSource source{path, group, 0, 0, reference_ids};
  if (shared) {
    source.file_access = shared->file_access();
    source.transfer = shared->transfer();
  }
  SlabAgreement agreement(communicator, packing);
  return read_state_share(source, packing.n_layers, frame_of(packing), agreement);
}

PackingFileShare read_packing_share(const Input& input, Communicator& communicator) {
  check_available(input);
  const std::string& path = input.packing.path;
  PackingFileShare out;
  try {
    const PackingFileRecord header = read_packing_header(path);
    out.packing = packing_frame_of(header);
    out.relax = header.relax;
  } catch (const std::runtime_error& e) {
    throw input.error("packing.path", e.what());
  }
  if (communicator.size() > out.packing.n_layers)
    throw input.error("packing.layers", "cannot split " +
                                            count_text(out.packing.n_layers, "layer") + " over " +
                                            count_text(communicator.size(), "rank"));
  StateShare share;
  try {
    share = read_slab(communicator, path, "packing/state", out.packing);
  } catch (const std::runtime_error& e) {
    throw input.error("packing.path", e.what());
  }
  out.packing.particles = particles_from_state(share.state);
  out.contacts = contacts_from_state(share.state);
  out.particles_per_layer = std::move(share.particles_per_layer);
  out.wall_names = share.state.wall_names;
  out.wall_state = share.state.wall_state;
  return out;
}

}  // namespace granwave
