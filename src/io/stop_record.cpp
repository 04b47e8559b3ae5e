#include "granwave/io/stop_record.hpp"

#include <hdf5.h>

#include "granwave/io/hdf5_io.hpp"

namespace granwave {

namespace {
constexpr const char* kStopped = "stopped";
}

void write_stop_reason(RunFileWriter& writer, const std::string& reason) {
  h5::write_string_attribute(static_cast<hid_t>(writer.file_id()), kStopped, reason);
}

std::optional<std::string> read_stop_reason(const std::string& path) {
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  if (!h5::has_attribute(file.get(), kStopped)) return std::nullopt;
  return h5::read_string_attribute(file.get(), kStopped);
}

}  // namespace granwave
