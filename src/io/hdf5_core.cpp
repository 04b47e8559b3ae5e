// Error reporting, links, groups and attributes of granwave/io/hdf5_io.hpp.
#include <stdexcept>

#include "granwave/io/hdf5_io.hpp"

namespace granwave::h5 {
namespace {

// What HDF5 recorded about the last failure: the API function that failed and the
// innermost (most specific) reason, e.g. an errno text from the file driver.
struct ErrorStackSummary {
  std::string innermost;
  std::string api_function;
  std::string api_description;
};

herr_t collect_error(unsigned depth, const H5E_error2_t* error, void* data) {
  auto* summary = static_cast<ErrorStackSummary*>(data);
  // Walking upward, depth 0 is the innermost entry and the last one is the API call.
  if (depth == 0 && error->desc != nullptr) summary->innermost = error->desc;
  if (error->func_name != nullptr) summary->api_function = error->func_name;
  summary->api_description = error->desc != nullptr ? error->desc : "";
  return 0;
}

// Must run before any other HDF5 call: most API calls clear the error stack on entry.
std::string take_hdf5_error_detail() {
  ErrorStackSummary summary;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &summary);
  H5Eclear2(H5E_DEFAULT);
  if (summary.api_function.empty()) return "no HDF5 error detail";
  std::string detail = summary.api_function + ": " + summary.api_description;
  if (!summary.innermost.empty() && summary.innermost != summary.api_description) {
    detail += " (" + summary.innermost + ")";
  }
  return detail;
}

std::string name_of(hid_t location, ssize_t (*getter)(hid_t, char*, size_t)) {
  const ssize_t length = getter(location, nullptr, 0);
  if (length <= 0) return {};
  std::string name(static_cast<std::size_t>(length) + 1, '\0');
  getter(location, name.data(), name.size());
  name.resize(static_cast<std::size_t>(length));
  return name;
}

ssize_t file_name_getter(hid_t location, char* buffer, size_t size) {
  return H5Fget_name(location, buffer, size);
}
ssize_t object_name_getter(hid_t location, char* buffer, size_t size) {
  return H5Iget_name(location, buffer, size);
}

Datatype variable_string_type() {
  Datatype type(H5Tcopy(H5T_C_S1));
  if (!type || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    throw_error("HDF5", "create a variable-length string type");
  }
  return type;
}

// Creates `name` on `object` (replacing any old one) and writes `buffer` into it.
void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                     hid_t space, const void* buffer) {
  if (has_attribute(object, name)) {
    check_status(H5Adelete(object, name.c_str()), object, "replace attribute '" + name + "'");
  }
  Attribute attribute(
      check_id(H5Acreate2(object, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), object,
               "create attribute '" + name + "'"));
  check_status(H5Awrite(attribute.get(), memory_type, buffer), object,
               "write attribute '" + name + "'");
}

Attribute open_attribute(hid_t object, const std::string& name) {
  return Attribute(check_id(H5Aopen(object, name.c_str(), H5P_DEFAULT), object,
                            "open attribute '" + name + "'"));
}

// Reads a numeric attribute of any stored numeric type, converted to `memory_type`.
template <class T>
std::vector<T> read_numeric_attribute(hid_t object, const std::string& name, hid_t memory_type) {
  Attribute attribute = open_attribute(object, name);
  Dataspace space(check_id(H5Aget_space(attribute.get()), object,
                           "get the dataspace of attribute '" + name + "'"));
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) throw_error_at(object, "size attribute '" + name + "'");
  std::vector<T> values(static_cast<std::size_t>(count));
  if (count > 0) {
    check_status(H5Aread(attribute.get(), memory_type, values.data()), object,
                 "read attribute '" + name + "'");
  }
  return values;
}

template <class T>
T read_scalar_attribute(hid_t object, const std::string& name, hid_t memory_type) {
  std::vector<T> values = read_numeric_attribute<T>(object, name, memory_type);
  if (values.size() != 1) {
    throw std::runtime_error(describe_location(object) + ": attribute '" + name + "' has " +
                             std::to_string(values.size()) + " values, expected one");
  }
  return values.front();
}

}  // namespace

std::string file_name_of(hid_t location) { return name_of(location, file_name_getter); }

std::string describe_location(hid_t location) {
  const std::string file = name_of(location, file_name_getter);
  const std::string object = name_of(location, object_name_getter);
  if (file.empty()) return "<unknown HDF5 object>";
  return object.empty() ? file : file + ":" + object;
}

void throw_error(const std::string& context, const std::string& what) {
  const std::string detail = take_hdf5_error_detail();
  throw std::runtime_error(context + ": failed to " + what + ": " + detail);
}

void throw_error_at(hid_t location, const std::string& what) {
  const std::string detail = take_hdf5_error_detail();  // before describe_location clears it
  throw std::runtime_error(describe_location(location) + ": failed to " + what + ": " + detail);
}

hid_t check_id(hid_t id, hid_t location, const std::string& what) {
  if (id < 0) throw_error_at(location, what);
  return id;
}

void check_status(herr_t status, hid_t location, const std::string& what) {
  if (status < 0) throw_error_at(location, what);
}

File open_file(const std::string& path, unsigned flags) {
  PropertyList access(H5Pcreate(H5P_FILE_ACCESS));
  // HDF5's file lock (shared for readers, so readers never block one another) is kept, but
  // where the file system has none (a read-only archive, some network mounts) reading
  // goes on without it.
  if (!access || H5Pset_fapl_sec2(access.get()) < 0 ||
      H5Pset_file_locking(access.get(), true, true) < 0) {
    throw_error(path, "set up the file access properties");
  }
  File file(H5Fopen(path.c_str(), flags, access.get()));
  if (!file) {
    const bool writing = flags == H5F_ACC_RDWR;
    try {
      throw_error(path, writing ? "open the file for writing" : "open the file");
    } catch (const std::runtime_error& e) {
      if (std::string_view(e.what()).find("lock") == std::string_view::npos) throw;
      throw std::runtime_error(std::string(e.what()) + " (another program has it open" +
                               (writing ? "" : " for writing") +
                               ", e.g. h5py in mode 'r+' or 'a': close it there)");
    }
  }
  return file;
}

bool has_link(hid_t parent, const std::string& name) {
  const htri_t exists = H5Lexists(parent, name.c_str(), H5P_DEFAULT);
  if (exists < 0) throw_error_at(parent, "look up '" + name + "'");
  return exists > 0;
}

bool has_attribute(hid_t object, const std::string& name) {
  const htri_t exists = H5Aexists(object, name.c_str());
  if (exists < 0) throw_error_at(object, "look up attribute '" + name + "'");
  return exists > 0;
}

Group open_group(hid_t parent, const std::string& name) {
  return Group(
      check_id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), parent, "open group '" + name + "'"));
}

Group open_or_create_group(hid_t parent, const std::string& name) {
  if (has_link(parent, name)) return open_group(parent, name);
  return Group(check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        parent, "create group '" + name + "'"));
}

std::vector<std::string> link_names(hid_t group) {
  H5G_info_t info;
  check_status(H5Gget_info(group, &info), group, "list the group");
  std::vector<std::string> names;
  names.reserve(info.nlinks);
  for (hsize_t index = 0; index < info.nlinks; ++index) {
    const ssize_t length =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, index, nullptr, 0, H5P_DEFAULT);
    if (length < 0) throw_error_at(group, "get the name of link " + std::to_string(index));
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, index, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

void write_string_attribute(hid_t object, const std::string& name, std::string_view value) {
  const Datatype type = variable_string_type();
  Dataspace space(check_id(H5Screate(H5S_SCALAR), object, "create a scalar dataspace"));
  const std::string terminated(value);  // HDF5 reads variable-length strings up to a NUL
  const char* pointer = terminated.c_str();
  write_attribute(object, name, type.get(), type.get(), space.get(), &pointer);
}

void write_int_attribute(hid_t object, const std::string& name, int value) {
  Dataspace space(check_id(H5Screate(H5S_SCALAR), object, "create a scalar dataspace"));
  write_attribute(object, name, H5T_STD_I32LE, H5T_NATIVE_INT, space.get(), &value);
}

void write_int64_attribute(hid_t object, const std::string& name, std::int64_t value) {
  Dataspace space(check_id(H5Screate(H5S_SCALAR), object, "create a scalar dataspace"));
  write_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), &value);
}

void write_double_attribute(hid_t object, const std::string& name, double value) {
  Dataspace space(check_id(H5Screate(H5S_SCALAR), object, "create a scalar dataspace"));
  write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), &value);
}

void write_double_array_attribute(hid_t object, const std::string& name,
                                  std::span<const double> values) {
  const hsize_t size = values.size();
  Dataspace space(check_id(H5Screate_simple(1, &size, nullptr), object,
                           "create the dataspace of attribute '" + name + "'"));
  write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), values.data());
}

void write_int64_array_attribute(hid_t object, const std::string& name,
                                 std::span<const std::int64_t> values) {
  const hsize_t size = values.size();
  Dataspace space(check_id(H5Screate_simple(1, &size, nullptr), object,
                           "create the dataspace of attribute '" + name + "'"));
  write_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), values.data());
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  Attribute attribute = open_attribute(object, name);
  Datatype stored(
      check_id(H5Aget_type(attribute.get()), object, "get the type of attribute '" + name + "'"));
  if (H5Tget_class(stored.get()) != H5T_STRING) {
    throw std::runtime_error(describe_location(object) + ": attribute '" + name +
                             "' is not a string");
  }
  const htri_t variable = H5Tis_variable_str(stored.get());
  if (variable < 0) throw_error_at(object, "inspect attribute '" + name + "'");
  if (variable > 0) {
    const Datatype memory = variable_string_type();
    char* pointer = nullptr;
    check_status(H5Aread(attribute.get(), memory.get(), &pointer), object,
                 "read attribute '" + name + "'");
    std::string value = pointer != nullptr ? std::string(pointer) : std::string();
    H5free_memory(pointer);
    return value;
  }
  // Fixed-size string (as other tools may write): read the raw bytes and cut the padding.
  const std::size_t size = H5Tget_size(stored.get());
  std::string value(size, '\0');
  Datatype memory(check_id(H5Tcopy(H5T_C_S1), object, "copy the string type"));
  check_status(H5Tset_size(memory.get(), size), object, "size the string type");
  check_status(H5Tset_strpad(memory.get(), H5T_STR_NULLPAD), object, "pad the string type");
  if (size > 0) {
    check_status(H5Aread(attribute.get(), memory.get(), value.data()), object,
                 "read attribute '" + name + "'");
  }
  const std::size_t end = value.find('\0');
  if (end != std::string::npos) value.resize(end);
  return value;
}

std::int64_t read_int64_attribute(hid_t object, const std::string& name) {
  return read_scalar_attribute<std::int64_t>(object, name, H5T_NATIVE_INT64);
}

double read_double_attribute(hid_t object, const std::string& name) {
  return read_scalar_attribute<double>(object, name, H5T_NATIVE_DOUBLE);
}

std::vector<double> read_double_array_attribute(hid_t object, const std::string& name) {
  return read_numeric_attribute<double>(object, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> read_int64_array_attribute(hid_t object, const std::string& name) {
  return read_numeric_attribute<std::int64_t>(object, name, H5T_NATIVE_INT64);
}

}  // namespace granwave::h5
