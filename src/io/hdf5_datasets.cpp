// Whole datasets and time-growing datasets of granwave/io/hdf5_io.hpp.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>

#include "granwave/io/hdf5_io.hpp"
#include "hdf5_types.hpp"

namespace granwave::h5 {
namespace {

hsize_t element_count(const std::vector<hsize_t>& dims) {
  return std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
}

void remove_link_if_present(hid_t parent, const std::string& name) {
  if (has_link(parent, name)) {
    check_status(H5Ldelete(parent, name.c_str(), H5P_DEFAULT), parent,
                 "replace dataset '" + name + "'");
  }
}

// Why writing `bytes` to the file at `path` may have failed when the driver gives no
// reason (MPI-IO reports a short write without an errno): the process's file-size limit or
// a full file system; empty if neither.
std::string write_failure_reason(const std::string& path, std::uint64_t bytes) {
  if (path.empty()) return {};
  struct stat file {};
  const std::uint64_t size = ::stat(path.c_str(), &file) == 0 ? std::uint64_t(file.st_size) : 0;
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size + bytes >= limit.rlim_cur)
    return std::string(std::strerror(EFBIG)) + " (the file-size limit, ulimit -f, is " +
           std::to_string(limit.rlim_cur) + " bytes)";
  const std::size_t slash = path.rfind('/');
  const std::string directory = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  struct statvfs space {};
  if (::statvfs(directory.c_str(), &space) == 0 &&
      std::uint64_t(space.f_bavail) * space.f_frsize < bytes)
    return std::string(std::strerror(ENOSPC)) + " (" +
           std::to_string(std::uint64_t(space.f_bavail) * space.f_frsize) + " bytes free)";
  return {};
}

}  // namespace

H5T_class_t dataset_type_class(hid_t parent, const std::string& name) {
  Dataset dataset(
      check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), parent, "open dataset '" + name + "'"));
  Datatype type(check_id(H5Dget_type(dataset.get()), parent, "get the type of '" + name + "'"));
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class == H5T_NO_CLASS) throw_error_at(parent, "get the type class of '" + name + "'");
  return type_class;
}

std::vector<hsize_t> dataset_dims(hid_t dataset) {
  Dataspace space(check_id(H5Dget_space(dataset), dataset, "get the dataspace"));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw_error_at(dataset, "get the rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) {
    check_status(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), dataset,
                 "get the dimensions");
  }
  return dims;
}

template <class T>
Dataset write_dataset(hid_t parent, const std::string& name, std::span<const T> values,
                      const std::vector<hsize_t>& dims) {
  return write_dataset_rows<T>(parent, name, values, dims, RowWindow{}, H5P_DEFAULT);
}

template <class T>
Dataset create_table(hid_t parent, const std::string& name, const std::vector<hsize_t>& whole) {
  remove_link_if_present(parent, name);
  // Contiguous layout; a zero-sized dataspace is valid and gives an empty dataset.
  Dataspace space(check_id(H5Screate_simple(static_cast<int>(whole.size()), whole.data(), nullptr),
                           parent, "create the dataspace of '" + name + "'"));
  return Dataset(check_id(H5Dcreate2(parent, name.c_str(), TypeOf<T>::file(), space.get(),
                                     H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          parent, "create dataset '" + name + "'"));
}

template <class T>
void write_table_rows(hid_t parent, const std::string& name, hid_t dataset,
                      std::span<const T> values, const std::vector<hsize_t>& dims, hsize_t first,
                      hid_t transfer) {
  if (element_count(dims) != values.size() || dims.empty())
    throw std::invalid_argument(describe_location(parent) + ": rows of dataset '" + name +
                                "' do not match their shape");
  Dataspace space(check_id(H5Dget_space(dataset), parent, "get the dataspace of '" + name + "'"));
  const std::vector<hsize_t> whole = dataset_dims(dataset);
  if (whole.size() != dims.size() || first + dims[0] > whole[0])
    throw std::invalid_argument(describe_location(parent) + ": rows of dataset '" + name +
                                "' outside the table");
  if (element_count(whole) == 0) return;  // nothing anywhere: every process skips
  // Every process writes, with an empty selection if it holds no rows (collective I/O).
  Dataspace memory(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                            parent, "create the memory dataspace of '" + name + "'"));
  std::vector<hsize_t> start(dims.size(), 0);
  start[0] = first;
  const bool none = values.empty();
  check_status(none ? H5Sselect_none(space.get())
                    : H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                          dims.data(), nullptr),
               parent, "select the rows of '" + name + "'");
  if (none) check_status(H5Sselect_none(memory.get()), parent, "select no rows of '" + name + "'");
  // Asked before the write: any HDF5 call after a failure would clear its error stack.
  const std::string path = file_name_of(parent);
  const herr_t written = H5Dwrite(dataset, TypeOf<T>::memory(), memory.get(), space.get(), transfer,
                                  none ? nullptr : values.data());
  std::string reason;
  if (written < 0) reason = write_failure_reason(path, element_count(whole) * sizeof(T));
  check_status(written, parent,
               "write rows of dataset '" + name + "'" + (reason.empty() ? "" : ": " + reason));
}

template <class T>
Dataset write_dataset_rows(hid_t parent, const std::string& name, std::span<const T> values,
                           const std::vector<hsize_t>& dims, const RowWindow& window,
                           hid_t transfer) {
  if (element_count(dims) != values.size() || (dims.empty() && !window.whole())) {
    throw std::invalid_argument(describe_location(parent) + ": dataset '" + name + "' has " +
                                std::to_string(values.size()) +
                                " values, which does not match its shape");
  }
  std::vector<hsize_t> whole = dims;
  if (!window.whole()) whole[0] = static_cast<hsize_t>(window.total);
  if (!window.whole() && (window.first < 0 || window.first + dims[0] > whole[0]))
    throw std::invalid_argument(describe_location(parent) + ": rows of dataset '" + name +
                                "' outside the table");
  Dataset dataset = create_table<T>(parent, name, whole);
  if (window.whole()) {
    if (!values.empty())
      check_status(
          H5Dwrite(dataset.get(), TypeOf<T>::memory(), H5S_ALL, H5S_ALL, transfer, values.data()),
          parent, "write dataset '" + name + "'");
    return dataset;
  }
  write_table_rows<T>(parent, name, dataset.get(), values, dims, static_cast<hsize_t>(window.first),
                      transfer);
  return dataset;
}

template <class T>
std::vector<T> read_dataset(hid_t parent, const std::string& name, std::vector<hsize_t>* dims) {
  Dataset dataset(
      check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), parent, "open dataset '" + name + "'"));
  const std::vector<hsize_t> shape = dataset_dims(dataset.get());
  std::vector<T> values(static_cast<std::size_t>(element_count(shape)));
  if (!values.empty()) {
    check_status(
        H5Dread(dataset.get(), TypeOf<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        parent, "read dataset '" + name + "'");
  }
  if (dims != nullptr) *dims = shape;
  return values;
}

Dataset create_growing_dataset(hid_t parent, const std::string& name, hsize_t row_length,
                               hsize_t chunk_rows) {
  const bool two_dimensional = row_length > 0;
  const int rank = two_dimensional ? 2 : 1;
  const hsize_t initial[2] = {0, row_length};
  const hsize_t maximum[2] = {H5S_UNLIMITED, row_length};
  // Chunk dimensions must be positive even for an empty row.
  const hsize_t chunk[2] = {std::max<hsize_t>(chunk_rows, 1), std::max<hsize_t>(row_length, 1)};
  Dataspace space(check_id(H5Screate_simple(rank, initial, maximum), parent,
                           "create the dataspace of '" + name + "'"));
  PropertyList creation(
      check_id(H5Pcreate(H5P_DATASET_CREATE), parent, "create a dataset creation property list"));
  check_status(H5Pset_chunk(creation.get(), rank, chunk), parent,
               "set the chunking of '" + name + "'");
  // Chunks are allocated as the dataset grows, not at the first write into them: parallel
  // HDF5 (1.10) cannot allocate chunks during a collective write to a dataset created by
  // one process, and the run file's series are written collectively on several ranks.
  // Every row is written right after the dataset grows to hold it, so the chunks are not
  // filled at allocation (by default they are, with zeros: a memset of every new chunk).
  check_status(H5Pset_alloc_time(creation.get(), H5D_ALLOC_TIME_EARLY), parent,
               "set the allocation time of '" + name + "'");
  check_status(H5Pset_fill_time(creation.get(), H5D_FILL_TIME_NEVER), parent,
               "set the fill time of '" + name + "'");
  remove_link_if_present(parent, name);
  return Dataset(check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                     creation.get(), H5P_DEFAULT),
                          parent, "create dataset '" + name + "'"));
}

void append_row(hid_t dataset, hsize_t row_index, std::span<const double> row) {
  append_rows(dataset, row_index, 1, row, row.size());
}

void append_rows(hid_t dataset, hsize_t first_row, hsize_t rows, std::span<const double> values,
                 hsize_t stride) {
  std::vector<hsize_t> dims = dataset_dims(dataset);
  if (dims.empty() || dims.size() > 2) throw_error_at(dataset, "append to a non-1-D/2-D dataset");
  const hsize_t row_length = dims.size() == 2 ? dims[1] : 1;
  if (rows == 0) return;
  if (stride < row_length || values.size() < (rows - 1) * stride + row_length) {
    throw std::invalid_argument(describe_location(dataset) + ": " + std::to_string(rows) +
                                " rows of " + std::to_string(row_length) +
                                " values do not fit in " + std::to_string(values.size()));
  }
  dims[0] = first_row + rows;
  check_status(H5Dset_extent(dataset, dims.data()), dataset, "extend along time");
  if (row_length == 0) return;  // nothing to store in zero-width rows

  Dataspace file_space(check_id(H5Dget_space(dataset), dataset, "get the dataspace"));
  const hsize_t start[2] = {first_row, 0};
  const hsize_t count[2] = {rows, row_length};
  check_status(
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
      dataset, "select rows from " + std::to_string(first_row));
  // The values as a [rows, stride] array of which the first row_length columns are taken.
  const hsize_t memory_dims[2] = {rows, stride};
  Dataspace memory_space(
      check_id(H5Screate_simple(2, memory_dims, nullptr), dataset, "create the rows' dataspace"));
  const hsize_t memory_start[2] = {0, 0};
  check_status(H5Sselect_hyperslab(memory_space.get(), H5S_SELECT_SET, memory_start, nullptr, count,
                                   nullptr),
               dataset, "select the rows in memory");
  check_status(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                        H5P_DEFAULT, values.data()),
               dataset, "write rows from " + std::to_string(first_row));
}

#define GRANWAVE_INSTANTIATE_DATASET_IO(T)                                                      \
  template Dataset write_dataset<T>(hid_t, const std::string&, std::span<const T>,              \
                                    const std::vector<hsize_t>&);                               \
  template Dataset write_dataset_rows<T>(hid_t, const std::string&, std::span<const T>,         \
                                         const std::vector<hsize_t>&, const RowWindow&, hid_t); \
  template Dataset create_table<T>(hid_t, const std::string&, const std::vector<hsize_t>&);     \
  template void write_table_rows<T>(hid_t, const std::string&, hid_t, std::span<const T>,       \
                                    const std::vector<hsize_t>&, hsize_t, hid_t);               \
  template std::vector<T> read_dataset<T>(hid_t, const std::string&, std::vector<hsize_t>*);

GRANWAVE_INSTANTIATE_DATASET_IO(double)
GRANWAVE_INSTANTIATE_DATASET_IO(std::int64_t)
GRANWAVE_INSTANTIATE_DATASET_IO(std::int32_t)
GRANWAVE_INSTANTIATE_DATASET_IO(std::uint8_t)

#undef GRANWAVE_INSTANTIATE_DATASET_IO

}  // namespace granwave::h5
