#pragma once
// Damage done with the HDF5 C API to copies of real files, for the tests that check every
// reader refuses them (corrupt_files_test.cpp, corrupt_files_ranks_test.cpp).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {

using Edit = std::function<void(hid_t file)>;

// Opens `path` for writing and applies `edit`.
inline void damage(const std::string& path, const Edit& edit) {
  h5::ScopedErrorSilence silence;
  h5::File f = h5::open_file(path, H5F_ACC_RDWR);
  edit(f.get());
}

// Replaces dataset `name` of `group_path` with `change`(its values), keeping its shape.
template <class T>
Edit change_dataset(const std::string& group_path, const std::string& name,
                    std::function<void(std::vector<T>&)> change) {
  return [=](hid_t file) {
    h5::Group g = h5::open_group(file, group_path.substr(0, group_path.find('/')));
    std::string rest = group_path.find('/') == std::string::npos
                           ? std::string()
                           : group_path.substr(group_path.find('/') + 1);
    h5::Group inner = rest.empty() ? std::move(g) : h5::open_group(g.get(), rest);
    std::vector<hsize_t> dims;
    std::vector<T> values = h5::read_dataset<T>(inner.get(), name, &dims);
    change(values);
    h5::write_dataset<T>(inner.get(), name, std::span<const T>(values), dims);
  };
}

// Removes dataset `name` of the group at `group_path` (a missing dataset, not a damaged one).
inline Edit delete_dataset(const std::string& group_path, const std::string& name) {
  return [=](hid_t file) {
    h5::Group g = h5::open_group(file, group_path);
    ASSERT_GE(H5Ldelete(g.get(), name.c_str(), H5P_DEFAULT), 0);
  };
}

inline void expect_file_error(const Outcome& o, const std::string& file,
                              const std::string& object) {
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(o.exited) << o;
  EXPECT_TRUE(Contains(o.err, file + ":" + object)) << o;
}

inline std::string copy_of(const TempDir& dir, const std::string& from, const std::string& name) {
  const std::string to = dir.path(name);
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  return to;
}

}  // namespace granwave::cli_test
