#pragma once
// Saved states read by slab: each rank reads only the rows of the particles its slab will
// own (granwave/io/state_share.hpp), with the slabs Communicator::distribute makes from the
// whole state's particles per layer, so that distribute() then keeps every particle read.
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/io/state_share.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

// This rank's share of the state in group `group` of `path`, for a bar of `packing`'s box
// and layers. Collective; `reference_ids` as in ShareSource.
StateShare read_slab(Communicator& communicator, const std::string& path, const std::string& group,
                     const Packing& packing, const std::string& reference_ids = {});

// A packing file (packing.type = "file") as this rank's share: its particles, the contact
// entries they own, its relaxation record and the whole packing's particles per layer.
struct PackingFileShare {
  Packing packing;
  ContactList contacts;
  RelaxRecord relax;
  std::vector<std::int64_t> particles_per_layer;
  std::string wall_names;  // the saved walls (checkpoint.hpp), if the file has any
  std::vector<double> wall_state;
};
// Collective. Throws InputError naming packing.path (or packing.layers for more ranks than
// layers), alike on every rank.
PackingFileShare read_packing_share(const Input& input, Communicator& communicator);

}  // namespace granwave
