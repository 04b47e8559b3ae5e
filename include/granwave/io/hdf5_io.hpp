#pragma once
// Small checked helpers over the HDF5 C API, shared by the writers and readers of every
// granwave file (run, analysis, packing, ...). Every failure throws
// std::runtime_error naming the file, the object and what failed, plus HDF5's own innermost
// message; callers hold a ScopedErrorSilence so HDF5 does not also print its stack.
//
// Writing helpers replace an existing attribute or dataset of the same name, so that
// rewriting (e.g. `complete`, or a second write_packing) is not an error.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "granwave/io/hdf5_handles.hpp"
#include "granwave/io/row_window.hpp"

namespace granwave::h5 {

// ---- errors -------------------------------------------------------------------------
// "<file>:<object path>" for an open identifier, for messages.
std::string describe_location(hid_t location);
// The name of the file that holds an open identifier (empty if HDF5 cannot tell).
std::string file_name_of(hid_t location);
// Throws "<context>: failed to <what>: <HDF5 detail>"; reads HDF5's error stack first.
[[noreturn]] void throw_error(const std::string& context, const std::string& what);
[[noreturn]] void throw_error_at(hid_t location, const std::string& what);
// Returns `id` if it is valid, else throws as throw_error_at(location, what).
hid_t check_id(hid_t id, hid_t location, const std::string& what);
void check_status(herr_t status, hid_t location, const std::string& what);

// ---- files --------------------------------------------------------------------------
// Opens an existing file with the serial (sec2) driver: run files have one writing process
// even though the library is the MPI build. `flags` is H5F_ACC_RDONLY or H5F_ACC_RDWR.
File open_file(const std::string& path, unsigned flags);
// Opens an existing file for reading with the file access list `access` (the MPI-IO one
// every process of a job opens it with, collectively), or as open_file for H5P_DEFAULT.
File open_shared_file(const std::string& path, hid_t access);

// ---- links and groups ---------------------------------------------------------------
// `name` is a single path component (no '/') relative to `parent`.
bool has_link(hid_t parent, const std::string& name);
bool has_attribute(hid_t object, const std::string& name);
Group open_group(hid_t parent, const std::string& name);
Group open_or_create_group(hid_t parent, const std::string& name);
// Names of the links directly under `group`, in name order.
std::vector<std::string> link_names(hid_t group);

// ---- attributes ---------------------------------------------------------------------
// Strings are stored as variable-length UTF-8: their bytes live in the global heap, not in
// the object header, so they are not subject to the 64 KiB object-header attribute limit
// (the full input TOML can be longer). Embedded NUL characters are not supported.
void write_string_attribute(hid_t object, const std::string& name, std::string_view value);
void write_int_attribute(hid_t object, const std::string& name, int value);
void write_int64_attribute(hid_t object, const std::string& name, std::int64_t value);
void write_double_attribute(hid_t object, const std::string& name, double value);
void write_double_array_attribute(hid_t object, const std::string& name,
                                  std::span<const double> values);
void write_int64_array_attribute(hid_t object, const std::string& name,
                                 std::span<const std::int64_t> values);

// Readers convert from whatever numeric type is stored; strings may be fixed or variable.
std::string read_string_attribute(hid_t object, const std::string& name);
std::int64_t read_int64_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::vector<double> read_double_array_attribute(hid_t object, const std::string& name);
std::vector<std::int64_t> read_int64_array_attribute(hid_t object, const std::string& name);

// ---- datasets -----------------------------------------------------------------------
// T is one of double, std::int64_t, std::int32_t, std::uint8_t (explicitly instantiated).
// `values` holds the row-major data of shape `dims`; zero-sized dims are allowed.
template <class T>
Dataset write_dataset(hid_t parent, const std::string& name, std::span<const T> values,
                      const std::vector<hsize_t>& dims);
// The same for a table that processes write together into one shared file: `values` are
// rows [window.first, window.first + dims[0]) of a dataset of window.total_or(dims[0])
// rows. Every process calls it alike (creation is collective), an empty share included;
// `transfer` is the collective transfer list (H5P_DEFAULT for one process).
template <class T>
Dataset write_dataset_rows(hid_t parent, const std::string& name, std::span<const T> values,
                           const std::vector<hsize_t>& dims, const RowWindow& window,
                           hid_t transfer);
// The two halves of write_dataset_rows, for a table written in pieces: create_table makes
// the contiguous dataset of shape `whole` (replacing a link of that name; collective in a
// shared file), and each write_table_rows call writes `values`, rows [first, first +
// dims[0]) of it. In a shared file every process makes the same calls, with no rows if it
// has none in a piece.
template <class T>
Dataset create_table(hid_t parent, const std::string& name, const std::vector<hsize_t>& whole);
template <class T>
void write_table_rows(hid_t parent, const std::string& name, hid_t dataset,
                      std::span<const T> values, const std::vector<hsize_t>& dims, hsize_t first,
                      hid_t transfer);
// Reads the whole dataset, converting to T; the shape goes to *dims if given.
template <class T>
std::vector<T> read_dataset(hid_t parent, const std::string& name,
                            std::vector<hsize_t>* dims = nullptr);
// Rows [first, first + count) of a dataset's first axis.
struct RowRun {
  hsize_t first = 0, count = 0;
};
// Reads the rows of `runs` (ascending and disjoint) of dataset `name`, converting to T: the
// runs' rows one after the other, each with all its columns. With the collective transfer
// list of a file opened by every process (open_shared_file) every process calls it, each
// with its own runs (none too); H5P_DEFAULT for one process.
template <class T>
std::vector<T> read_dataset_rows(hid_t parent, const std::string& name,
                                 std::span<const RowRun> runs, hid_t transfer);
std::vector<hsize_t> dataset_dims(hid_t dataset);
// The stored element class of dataset `name` (H5T_FLOAT, H5T_INTEGER, ...): read_dataset
// converts between numeric types, so readers that must refuse an integer time axis ask.
H5T_class_t dataset_type_class(hid_t parent, const std::string& name);

// A double dataset that grows along its first (time) axis: shape [0] when row_length is 0,
// else [0, row_length]; chunked with `chunk_rows` rows per chunk.
Dataset create_growing_dataset(hid_t parent, const std::string& name, hsize_t row_length,
                               hsize_t chunk_rows);
// Extends the dataset to row_index + 1 rows and writes `row` (row_length values, or one
// value for a 1-D dataset) there.
void append_row(hid_t dataset, hsize_t row_index, std::span<const double> row);
// Extends the dataset to first_row + rows rows and writes them in one call: row k's
// row_length values start at values[k * stride] (stride >= row_length).
void append_rows(hid_t dataset, hsize_t first_row, hsize_t rows, std::span<const double> values,
                 hsize_t stride);

}  // namespace granwave::h5
