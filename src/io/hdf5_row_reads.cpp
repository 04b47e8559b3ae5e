// Reading chosen rows of a dataset, and opening a file that every process reads together
// (granwave/io/hdf5_io.hpp): what lets each rank read only its share of a saved state.
#include <algorithm>
#include <cstdint>
#include <string>

#include "granwave/io/hdf5_io.hpp"
#include "hdf5_types.hpp"

namespace granwave::h5 {

File open_shared_file(const std::string& path, hid_t access) {
  if (access == H5P_DEFAULT) return open_file(path, H5F_ACC_RDONLY);
  File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access));
  if (!file) throw_error(path, "open the file");
  return file;
}

template <class T>
std::vector<T> read_dataset_rows(hid_t parent, const std::string& name,
                                 std::span<const RowRun> runs, hid_t transfer) {
  Dataset dataset(
      check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), parent, "open dataset '" + name + "'"));
  const std::vector<hsize_t> shape = dataset_dims(dataset.get());
  if (shape.empty()) throw_error_at(parent, "read rows of the scalar dataset '" + name + "'");
  hsize_t width = 1, rows = 0;
  for (std::size_t d = 1; d < shape.size(); ++d) width *= shape[d];
  for (const RowRun& run : runs) {
    if (run.first + run.count > shape[0])
      throw_error_at(
          parent, "read rows beyond the " + std::to_string(shape[0]) + " rows of '" + name + "'");
    rows += run.count;
  }
  std::vector<T> values(static_cast<std::size_t>(rows * width));
  // A dataset without elements (history of a law without any) has no storage to read from;
  // its shape is the same on every process, so all skip the read alike.
  if (width == 0 || shape[0] == 0) return values;
  Dataspace file_space(check_id(H5Dget_space(dataset.get()), parent, "get the dataspace"));
  check_status(H5Sselect_none(file_space.get()), parent, "select no rows of '" + name + "'");
  std::vector<hsize_t> start(shape.size(), 0), count = shape;
  for (const RowRun& run : runs) {
    if (run.count == 0) continue;
    start[0] = run.first;
    count[0] = run.count;
    check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_OR, start.data(), nullptr,
                                     count.data(), nullptr),
                 parent, "select rows of '" + name + "'");
  }
  // A process without rows still takes part in the collective read, with empty selections.
  const hsize_t memory_rows = std::max<hsize_t>(rows * width, 1);
  Dataspace memory(
      check_id(H5Screate_simple(1, &memory_rows, nullptr), parent, "create the rows' dataspace"));
  if (values.empty())
    check_status(H5Sselect_none(memory.get()), parent, "select no rows of '" + name + "'");
  T none{};
  check_status(H5Dread(dataset.get(), TypeOf<T>::memory(), memory.get(), file_space.get(), transfer,
                       values.empty() ? &none : values.data()),
               parent, "read rows of dataset '" + name + "'");
  return values;
}

#define GRANWAVE_INSTANTIATE_ROW_READS(T)                                                          \
  template std::vector<T> read_dataset_rows<T>(hid_t, const std::string&, std::span<const RowRun>, \
                                               hid_t);

GRANWAVE_INSTANTIATE_ROW_READS(double)
GRANWAVE_INSTANTIATE_ROW_READS(std::int64_t)
GRANWAVE_INSTANTIATE_ROW_READS(std::int32_t)
GRANWAVE_INSTANTIATE_ROW_READS(std::uint8_t)

#undef GRANWAVE_INSTANTIATE_ROW_READS

}  // namespace granwave::h5
