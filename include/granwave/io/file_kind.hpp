#pragma once
// The root attributes `kind` and `format_version` that every granwave HDF5 file carries
// (docs/file-format.md, "File kinds"), and the check every reader makes before it reads,
// so that a file of another kind is refused with a plain sentence instead of an HDF5 error.
#include <stdexcept>
#include <string>
#include <string_view>

#include "granwave/io/hdf5_handles.hpp"

namespace granwave {

namespace file_kind {
inline constexpr std::string_view run = "granwave_run";
inline constexpr std::string_view analysis = "granwave_analysis";
inline constexpr std::string_view packing = "granwave_packing";
inline constexpr std::string_view realization = "granwave_realization";
inline constexpr std::string_view ensemble = "granwave_ensemble";
inline constexpr std::string_view mode_realization = "granwave_mode_realization";
inline constexpr std::string_view modes = "granwave_modes";
inline constexpr std::string_view master_equation = "granwave_master_equation";
inline constexpr std::string_view lattice = "granwave_lattice";
inline constexpr std::string_view eigen = "granwave_eigen";
}  // namespace file_kind

// The version of the layout of every kind; a reader refuses files of a newer one.
inline constexpr int kFileFormatVersion = 1;

// A file that is not the kind a reader wants (or no HDF5 file at all). Drivers exit 2.
class FileKindError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `kind` and `format_version` = kFileFormatVersion on the root group `root`.
void write_file_kind(hid_t root, std::string_view kind);

// The kind of an open file: its `kind` attribute (the "lattice" of older builds read as
// granwave_lattice), else, for files of builds that wrote none, recognised by structure
// (/signals: a run file, /eigen: an eigen file); "" when it is none of these.
std::string file_kind_of(hid_t root);
// The same for a file on disk; throws FileKindError when it is not an HDF5 file.
std::string file_kind_of(const std::string& path);

// "a lattice file (kind granwave_lattice)", "an HDF5 file of no granwave kind".
std::string describe_file_kind(std::string_view kind);

// Throws FileKindError unless the file is of kind `expected` and of a format version this
// build reads: "<path> is a lattice file (kind granwave_lattice); <reader> reads run files
// (granwave_run)". `reader` names who reads, e.g. "`granwave analyze`".
void require_file_kind(hid_t root, const std::string& path, std::string_view expected,
                       std::string_view reader);
void require_file_kind(const std::string& path, std::string_view expected, std::string_view reader);

}  // namespace granwave
