#include "granwave/io/file_error.hpp"

#include <utility>

namespace granwave {

FileError::FileError(std::string file, std::string object, const std::string& problem)
    : std::runtime_error(file + (object.empty() ? "" : ":" + object) + ": " + problem),
      file_(std::move(file)),
      object_(std::move(object)) {}

FileError file_error_from(const std::string& file, const std::exception& error) {
  // HDF5 failures read "FILE:OBJECT: failed to ..." or "FILE: failed to ...": keep the
  // object, drop the repeated file name.
  std::string what = error.what();
  if (what.starts_with(file + ":")) {
    what.erase(0, file.size() + 1);
    const auto colon = what.find(": ");
    if (what.starts_with("/") && colon != std::string::npos)
      return FileError(file, what.substr(0, colon), what.substr(colon + 2));
    if (what.starts_with(" ")) what.erase(0, 1);
  }
  return FileError(file, "", what);
}

}  // namespace granwave
