#pragma once
// Tags of every point-to-point message granwave sends, in one place so that no two kinds
// of message can meet by accident. Collectives need none.

namespace granwave {

enum class MessageTag : int {
  // ghosts' positions, velocities and spins, owner to ghost holder
  halo_update = 17,
  // exchange_with_neighbours, rank to rank + 1 (counts, then data), and rank to rank - 1;
  // with two ranks both neighbours are one rank, and the tags keep the directions apart
  to_upper_rank = 7301,
  to_lower_rank = 7302,
  // the same for migration and the halo rebuild
  rebuild_to_upper_rank = 7303,
  rebuild_to_lower_rank = 7304,
};

constexpr int tag(MessageTag t) { return static_cast<int>(t); }

}  // namespace granwave
