#pragma once
// Between the saved form of a state (CheckpointRecord, as in /checkpoint and packing files)
// and the in-memory particles and contact list.
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/io/checkpoint.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

// All particles of the record as owned particles, ordered by id.
ParticleStore particles_from_state(const CheckpointRecord& state);
// The saved contact-list entries with their history; the next neighbour build matches them
// to pairs by ids.
ContactList contacts_from_state(const CheckpointRecord& state);
// The geometry of a packing file (box, layers), without particles.
Packing packing_frame_of(const PackingFileRecord& file);
// The whole packing of a packing file (geometry and particles; contacts separately).
Packing packing_from_file(const PackingFileRecord& file);

}  // namespace granwave
