// File kinds (see granwave/io/file_kind.hpp).
#include "granwave/io/file_kind.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

#include "granwave/io/file_error.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave {
namespace {

// What each kind is called in messages.
constexpr std::array<std::pair<std::string_view, std::string_view>, 10> kNouns = {{
    {file_kind::run, "run file"},
    {file_kind::analysis, "analysis file"},
    {file_kind::packing, "packing file"},
    {file_kind::realization, "realization file"},
    {file_kind::ensemble, "ensemble file"},
    {file_kind::mode_realization, "mode realization file"},
    {file_kind::modes, "modes file"},
    {file_kind::master_equation, "master-equation file"},
    {file_kind::lattice, "lattice file"},
    {file_kind::eigen, "eigen file"},
}};

std::string_view noun_of(std::string_view kind) {
  for (const auto& [k, noun] : kNouns)
    if (k == kind) return noun;
  return {};
}

std::string with_article(std::string_view noun) {
  const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != noun.npos;
  return (vowel ? "an " : "a ") + std::string(noun);
}

// Why `path` cannot be read as a file, or "" when it can: H5Fis_hdf5 answers "no" for a
// missing, unreadable or directory path alike, which would be a misleading message.
std::string unreadable_reason(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return std::strerror(errno);
  struct stat info {};
  const bool directory = ::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode);
  ::close(fd);
  return directory ? "it is a directory" : "";
}

void require_readable(const std::string& path) {
  if (const std::string reason = unreadable_reason(path); !reason.empty())
    throw FileKindError(path + ": cannot read the file: " + reason);
}

}  // namespace

void write_file_kind(hid_t root, std::string_view kind) {
  h5::write_string_attribute(root, "kind", kind);
  h5::write_int_attribute(root, "format_version", kFileFormatVersion);
}

std::string file_kind_of(hid_t root) {
  if (h5::has_attribute(root, "kind")) {
    const std::string kind = h5::read_string_attribute(root, "kind");
    return kind == "lattice" ? std::string(file_kind::lattice) : kind;
  }
  if (h5::has_link(root, "signals")) return std::string(file_kind::run);
  if (h5::has_link(root, "eigen")) return std::string(file_kind::eigen);
  return {};
}

std::string file_kind_of(const std::string& path) {
  require_readable(path);
  const h5::ScopedErrorSilence silence;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw FileKindError(path + " is not an HDF5 file");
  return read_or_refuse(path, [&] {
    const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
    return file_kind_of(file.get());
  });
}

std::string describe_file_kind(std::string_view kind) {
  if (kind.empty()) return "an HDF5 file of no granwave kind";
  const std::string_view noun = noun_of(kind);
  if (noun.empty()) return "an HDF5 file of kind " + std::string(kind);
  return with_article(noun) + " (kind " + std::string(kind) + ")";
}

void require_file_kind(hid_t root, const std::string& path, std::string_view expected,
                       std::string_view reader) {
  const std::string kind = file_kind_of(root);
  if (kind != expected)
    throw FileKindError(path + " is " + describe_file_kind(kind) + "; " + std::string(reader) +
                        " reads " + std::string(noun_of(expected)) + "s (" + std::string(expected) +
                        ")");
  if (h5::has_attribute(root, "format_version")) {
    const std::int64_t version = h5::read_int64_attribute(root, "format_version");
    if (version > kFileFormatVersion)
      throw FileKindError(path + " has format_version " + std::to_string(version) +
                          ", newer than this build reads (" + std::to_string(kFileFormatVersion) +
                          "): use a newer granwave");
  }
}

void require_file_kind(const std::string& path, std::string_view expected,
                       std::string_view reader) {
  require_readable(path);
  const h5::ScopedErrorSilence silence;
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw FileKindError(path + " is not an HDF5 file; " + std::string(reader) + " reads " +
                        std::string(noun_of(expected)) + "s (" + std::string(expected) + ")");
  read_or_refuse(path, [&] {
    const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
    require_file_kind(file.get(), path, expected, reader);
  });
}

}  // namespace granwave
