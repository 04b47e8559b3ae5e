#pragma once
// The walls of an input ([walls.<name>] and source.type = "wall_cosine") as engine objects,
// and their signals in the run file (/signals/global/wall_<name>_<quantity>).
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/walls.hpp"

namespace granwave {

// Collective (the packing's extent is reduced over the ranks; each rank passes its share,
// any overlap between the shares allowed). A wall without a position is placed against the
// packing (touching, without overlap). Throws InputError naming walls.<name> (or its
// position) for a wall that particles overlap at start or that cuts a periodic axis.
// `saved` (a packing file's walls): a wall of the same name without a position in the
// input continues from the saved position and motion, overlaps allowed (the packing was
// pressed against it).
struct SavedWalls {
  std::string names;          // comma-separated
  std::vector<double> state;  // WallSet::saved_state() of those walls
};
WallSet make_walls(const Input& input, const ParticleStore& particles, const Box& box,
                   Communicator& communicator, const SavedWalls& saved = {});

// The wall signals' names and, in the same order, their values now.
std::vector<std::string> wall_signal_names(const WallSet& walls);
std::vector<double> wall_signal_values(const WallSet& walls);

}  // namespace granwave
