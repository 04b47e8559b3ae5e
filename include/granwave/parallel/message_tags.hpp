#pragma once
// Tags of every point-to-point message granwave sends, in one place so that no two kinds
// of message can meet by accident. Collectives need none.

namespace granwave {

enum class MessageTag : int {
  halo_update = 17,      // ghosts' positions, velocities and spins, owner to ghost holder
  to_upper_rank = 7301,  // exchange_with_neighbours, rank to rank + 1 (counts, then data)
  to_lower_rank = 7302,  // rank to rank - 1; with two ranks both neighbours are one rank,
                         // and the tags keep the directions apart
};

constexpr int tag(MessageTag t) { return static_cast<int>(t); }

}  // namespace granwave
