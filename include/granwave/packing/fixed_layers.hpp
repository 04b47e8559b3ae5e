#pragma once
// Which of `layers` layers are held fixed, from the input's list (negative entries count
// from the last layer: -1 is the last). Throws std::invalid_argument for an entry outside
// the packing. Shared by every packing built in layers.
#include <vector>

namespace granwave {

std::vector<bool> fixed_layer_flags(int layers, const std::vector<int>& fixed_layers);

}  // namespace granwave
