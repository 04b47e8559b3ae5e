#pragma once
// A file that opens but holds something no granwave writer produces: a wrong shape, type,
// range, id or a non-finite value. It is bad input, like a bad key in a TOML file, so the
// drivers exit 2 and name the file and the object inside it.
#include <stdexcept>
#include <string>

#include "granwave/io/file_kind.hpp"

namespace granwave {

class FileError : public std::runtime_error {
 public:
  // what() is "FILE:OBJECT: problem" (OBJECT an HDF5 path such as /checkpoint/layer; the
  // ":OBJECT" part is left out when it is empty).
  FileError(std::string file, std::string object, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& object() const { return object_; }

 private:
  std::string file_;
  std::string object_;
};

// The FileError for a failure `error` met while reading `file` (a dataset or attribute
// that is missing or of a type no conversion reads, a structure HDF5 cannot follow): such a
// file opens but lacks what every writer writes, so it is bad input, not a runtime failure.
FileError file_error_from(const std::string& file, const std::exception& error);

// Runs the reader `read` of `file`, turning its failures into FileError. A FileKindError
// (a file of another kind) passes unchanged.
template <class Read>
auto read_or_refuse(const std::string& file, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const FileError&) {
    throw;
  } catch (const std::runtime_error& error) {
    if (dynamic_cast<const FileKindError*>(&error) != nullptr) throw;
    throw file_error_from(file, error);
  }
}

}  // namespace granwave
