#include "hdf5_mutator.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace granwave::fuzz {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

herr_t add_attributes(hid_t object, const std::string& path, FileObjects& objects) {
  const int n = H5Aget_num_attrs(object);
  for (int i = 0; i < n; ++i) {
    char name[256] = {};
    if (H5Aget_name_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
                           H5P_DEFAULT) > 0)
      objects.attributes.emplace_back(path, name);
  }
  return 0;
}

herr_t visit_link(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto& objects = *static_cast<FileObjects*>(data);
  const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
  if (object < 0) return 0;
  const std::string path = std::string("/") + name;
  if (H5Iget_type(object) == H5I_DATASET) objects.datasets.push_back(path);
  add_attributes(object, path, objects);
  H5Oclose(object);
  return 0;
}

// A value a reader must not trust blindly, or an arbitrary one.
double special_value(FuzzedDataProvider& fuzz) {
  static constexpr double kValues[] = {
      kNaN,          kInf,   -kInf,   -1.0,     0.0, 1e308, -1e308, 2147483648.0,
      -2147483649.0, 9.3e18, -9.3e18, 4.9e-324, 1.0, 0.5,   255.0,  1e6};
  if (fuzz.ConsumeBool()) return fuzz.PickValueInArray(kValues);
  return fuzz.ConsumeFloatingPoint<double>();
}

std::int64_t as_integer(double v) {
  if (!(std::fabs(v) < 9.2e18))
    return v < 0 ? std::numeric_limits<std::int64_t>::min()
                 : std::numeric_limits<std::int64_t>::max();
  return static_cast<std::int64_t>(v);
}

struct Values {
  std::vector<hsize_t> dims;
  std::vector<double> data;  // every element converted to double; empty if not numeric
  H5T_class_t type_class = H5T_NO_CLASS;
};

Values read_values(hid_t dataset) {
  Values v;
  const hid_t space = H5Dget_space(dataset);
  const int rank = H5Sget_simple_extent_ndims(space);
  v.dims.resize(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, v.dims.data(), nullptr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  const hid_t type = H5Dget_type(dataset);
  v.type_class = H5Tget_class(type);
  H5Tclose(type);
  if ((v.type_class == H5T_FLOAT || v.type_class == H5T_INTEGER) && n > 0 && n < (1 << 22)) {
    v.data.resize(static_cast<std::size_t>(n));
    if (H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data.data()) < 0)
      v.data.clear();
  }
  return v;
}

// Replaces the dataset at `path` by one of `dims` and type `type` holding `data` (repeated
// or cut to the new size; zeros when there is none).
void rewrite_dataset(hid_t file, const std::string& path, const std::vector<hsize_t>& dims,
                     hid_t type, const std::vector<double>& data) {
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<double> values(n, 0.0);
  for (hsize_t i = 0; i < n && !data.empty(); ++i) values[i] = data[i % data.size()];
  if (H5Ldelete(file, path.c_str(), H5P_DEFAULT) < 0) return;
  const hid_t space = dims.empty()
                          ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t dataset =
      H5Dcreate2(file, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (dataset >= 0) {
    if (n > 0) H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(dataset);
  }
  H5Sclose(space);
}

hid_t same_or_other_type(const Values& v, FuzzedDataProvider& fuzz, bool other) {
  static const hid_t kTypes[] = {H5T_NATIVE_DOUBLE, H5T_NATIVE_FLOAT, H5T_NATIVE_INT64,
                                 H5T_NATIVE_INT32,  H5T_NATIVE_UINT8, H5T_NATIVE_INT8};
  if (!other) return v.type_class == H5T_INTEGER ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  return fuzz.PickValueInArray(kTypes);
}

void set_values(hid_t file, const std::string& path, FuzzedDataProvider& fuzz) {
  const hid_t dataset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (dataset < 0) return;
  Values v = read_values(dataset);
  if (!v.data.empty()) {
    const double value = special_value(fuzz);
    const bool all = fuzz.ConsumeIntegralInRange(0, 7) == 0;
    const std::size_t at = fuzz.ConsumeIntegralInRange<std::size_t>(0, v.data.size() - 1);
    for (std::size_t i = 0; i < v.data.size(); ++i)
      if (all || i == at)
        v.data[i] = v.type_class == H5T_INTEGER ? double(as_integer(value)) : value;
    // Integers beyond 2^53 lose bits through double; the damage is the point, not the bits.
    H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data.data());
  }
  H5Dclose(dataset);
}

void reshape_or_retype(hid_t file, const std::string& path, FuzzedDataProvider& fuzz) {
  const hid_t dataset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (dataset < 0) return;
  Values v = read_values(dataset);
  H5Dclose(dataset);
  const bool retype = fuzz.ConsumeBool();
  std::vector<hsize_t> dims = v.dims;
  if (!retype) {
    dims.resize(fuzz.ConsumeIntegralInRange(0, 3));
    for (hsize_t& d : dims) d = fuzz.ConsumeIntegralInRange<hsize_t>(0, 70);
  }
  rewrite_dataset(file, path, dims, same_or_other_type(v, fuzz, retype), v.data);
}

void damage_attribute(hid_t file, const std::pair<std::string, std::string>& at,
                      FuzzedDataProvider& fuzz) {
  const hid_t object = H5Oopen(file, at.first == "/" ? "/" : at.first.c_str(), H5P_DEFAULT);
  if (object < 0) return;
  const char* name = at.second.c_str();
  const int how = fuzz.ConsumeIntegralInRange(0, 3);
  if (H5Aexists(object, name) > 0) H5Adelete(object, name);
  if (how == 1 || how == 2) {  // a number (or a few) where there was whatever
    std::vector<double> values(how == 1 ? 1 : fuzz.ConsumeIntegralInRange(0, 5));
    for (double& x : values) x = special_value(fuzz);
    const hsize_t n = values.size();
    const hid_t space = how == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
    const hid_t type = fuzz.ConsumeBool() ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    const hid_t a = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) {
      if (n > 0) H5Awrite(a, H5T_NATIVE_DOUBLE, values.data());
      H5Aclose(a);
    }
    H5Sclose(space);
  } else if (how == 3) {  // other text (the stored input, a version, a kind)
    const std::string text = fuzz.ConsumeRandomLengthString(512);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, text.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) {
      H5Awrite(a, type, text.c_str());
      H5Aclose(a);
    }
    H5Sclose(space);
    H5Tclose(type);
  }  // how == 0: the attribute is gone
  H5Oclose(object);
}

void swap_datasets(hid_t file, const std::string& a, const std::string& b) {
  if (a == b || H5Lmove(file, a.c_str(), file, "/fuzz_swap", H5P_DEFAULT, H5P_DEFAULT) < 0) return;
  H5Lmove(file, b.c_str(), file, a.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  H5Lmove(file, "/fuzz_swap", file, b.c_str(), H5P_DEFAULT, H5P_DEFAULT);
}

}  // namespace

FileObjects list_objects(hid_t file) {
  FileObjects objects;
  add_attributes(file, "/", objects);
  H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, visit_link, &objects);
  return objects;
}

void damage_file(hid_t file, const FileObjects& objects, FuzzedDataProvider& fuzz) {
  const auto pick_dataset = [&]() -> const std::string& {
    return objects
        .datasets[fuzz.ConsumeIntegralInRange<std::size_t>(0, objects.datasets.size() - 1)];
  };
  const int damages = fuzz.ConsumeIntegralInRange(1, 4);
  for (int i = 0; i < damages && !objects.datasets.empty(); ++i) {
    switch (fuzz.ConsumeIntegralInRange(0, 5)) {
      case 0:
      case 1:
        set_values(file, pick_dataset(), fuzz);
        break;
      case 2:
        reshape_or_retype(file, pick_dataset(), fuzz);
        break;
      case 3:
        H5Ldelete(file, pick_dataset().c_str(), H5P_DEFAULT);
        break;
      case 4: {
        const std::string& a = pick_dataset();
        swap_datasets(file, a, pick_dataset());
        break;
      }
      default:
        if (!objects.attributes.empty())
          damage_attribute(file,
                           objects.attributes[fuzz.ConsumeIntegralInRange<std::size_t>(
                               0, objects.attributes.size() - 1)],
                           fuzz);
    }
  }
}

}  // namespace granwave::fuzz
