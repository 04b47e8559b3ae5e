#pragma once
// Writing and shape-checked reading of double datasets, for the io files that store many
// of them (ensemble and mode files). Private to the io layer.
#include <hdf5.h>

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "granwave/io/hdf5_io.hpp"

namespace granwave::io_detail {

// dims empty: one dimension of v.size().
inline void put(hid_t g, const char* name, const std::vector<double>& v,
                std::vector<hsize_t> dims = {}) {
  if (dims.empty()) dims = {v.size()};
  h5::write_dataset<double>(g, name, std::span<const double>(v), dims);
}

// Throws std::runtime_error naming `where` and the dataset if the shape is not `expected`.
inline std::vector<double> get(hid_t g, const char* name, const std::vector<hsize_t>& expected,
                               const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<double> v = h5::read_dataset<double>(g, name, &dims);
  if (dims != expected) throw std::runtime_error(where + "/" + name + ": unexpected shape");
  return v;
}

}  // namespace granwave::io_detail
