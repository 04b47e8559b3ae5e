#pragma once
// Structure-aware damage to a valid granwave HDF5 file, driven by fuzz bytes: the file stays
// a well-formed HDF5 file (libhdf5 parses it), while what granwave's readers find inside is
// wrong in ways a bit flip rarely reaches: special values (NaN, Inf, huge, negative) in
// datasets and attributes, other shapes and types, missing or swapped objects, other text.
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <string>
#include <vector>

namespace granwave::fuzz {

// The datasets and attributes of a file, as paths, listed once from the undamaged template.
struct FileObjects {
  std::vector<std::string> datasets;                            // "/packing/state/id"
  std::vector<std::pair<std::string, std::string>> attributes;  // (object path, name)
};

FileObjects list_objects(hid_t file);

// Applies between one and four damages chosen by `fuzz` to the open (read-write) `file`.
// A damage that HDF5 refuses (an object an earlier one removed) is skipped.
void damage_file(hid_t file, const FileObjects& objects, FuzzedDataProvider& fuzz);

}  // namespace granwave::fuzz
