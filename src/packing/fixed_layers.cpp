#include "granwave/packing/fixed_layers.hpp"

#include <stdexcept>

namespace granwave {

std::vector<bool> fixed_layer_flags(int layers, const std::vector<int>& fixed_layers) {
  std::vector<bool> fixed(layers, false);
  for (int l : fixed_layers) {
    const int layer = l < 0 ? layers + l : l;
    if (layer < 0 || layer >= layers) throw std::invalid_argument("fixed layer index out of range");
    fixed[layer] = true;
  }
  return fixed;
}

}  // namespace granwave
