#pragma once
// A file that opens but holds something no granwave writer produces: a wrong shape, type,
// range, id or a non-finite value. It is bad input, like a bad key in a TOML file, so the
// drivers exit 2 and name the file and the object inside it.
#include <stdexcept>
#include <string>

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

}  // namespace granwave
