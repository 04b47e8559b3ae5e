#include "granwave/io/staged_file.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "granwave/io/hdf5_io.hpp"
#include "xdmf.hpp"

namespace granwave {

std::string staging_path(const std::string& path) { return path + ".partial"; }

void write_staged_file(const std::string& path, const std::function<void(hid_t root)>& fill) {
  const std::string staging = staging_path(path);
  const h5::ScopedErrorSilence silence;
  {
    // One writing process: the POSIX driver, as for run files.
    h5::PropertyList access(H5Pcreate(H5P_FILE_ACCESS));
    if (!access || H5Pset_fapl_sec2(access.get()) < 0)
      h5::throw_error(staging, "set up the file access properties");
    h5::File file(H5Fcreate(staging.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()));
    if (!file) h5::throw_error(staging, "create the file");
    try {
      fill(file.get());
      if (file.close() < 0) h5::throw_error(staging, "close the file");
    } catch (...) {
      file.reset();
      std::remove(staging.c_str());
      throw;
    }
  }
  std::error_code error;
  std::filesystem::rename(staging, path, error);
  if (error) {
    std::remove(staging.c_str());
    throw std::runtime_error(path + ": cannot move the file into place: " + error.message());
  }
}

void publish_run_file(const std::string& path) {
  const std::string staging = staging_path(path);
  std::error_code error;
  std::filesystem::rename(staging, path, error);
  if (error)
    throw std::runtime_error(staging + ": cannot move the finished run file to " + path + ": " +
                             error.message());
  io_detail::move_xdmf_sidecar(staging, path);
}

void copy_to_staging(const std::string& path) {
  const std::string staging = staging_path(path);
  std::error_code error;
  std::filesystem::copy_file(path, staging, std::filesystem::copy_options::overwrite_existing,
                             error);
  if (error)
    throw std::runtime_error(path + ": cannot copy it to " + staging +
                             " to continue it there: " + error.message());
}

}  // namespace granwave
