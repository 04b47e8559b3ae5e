#include "granwave/io/file_error.hpp"

#include <utility>

namespace granwave {

FileError::FileError(std::string file, std::string object, const std::string& problem)
    : std::runtime_error(file + (object.empty() ? "" : ":" + object) + ": " + problem),
      file_(std::move(file)),
      object_(std::move(object)) {}

}  // namespace granwave
