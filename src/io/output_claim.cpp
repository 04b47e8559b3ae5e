#include "granwave/io/output_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace granwave {

namespace {

bool same_inode(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// What the holder wrote into the lock file: "pid N on HOST".
std::string holder_of(int fd) {
  char text[320] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
  return holder.empty() ? "another process" : holder;
}

void write_holder(int fd) {
  char host[256] = "?";
  if (::gethostname(host, sizeof host) != 0) std::strcpy(host, "?");
  host[sizeof host - 1] = '\0';
  const std::string text = "pid " + std::to_string(::getpid()) + " on " + host + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, text.data(), text.size(), 0);
}

bool flock_unsupported(int error) {
  return error == ENOSYS || error == EOPNOTSUPP || error == ENOLCK || error == EINVAL;
}

}  // namespace

std::string claim_lock_path(const std::string& path) { return path + ".lock"; }

OutputClaim::OutputClaim(const std::string& path) : lock_path_(claim_lock_path(path)) {
  std::error_code ignored;  // a folder that cannot be made shows as the open's failure
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  // The holder removes the lock file before it lets go, so a file opened just before
  // that may be one nobody finds any more: lock it, then check that it is still the one
  // at the path, else start again with the new one.
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      state_ = State::refused;
      reason_ = "cannot create the lock file " + lock_path_ + ": " + std::strerror(errno);
      return;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      if (error == EWOULDBLOCK) {
        state_ = State::refused;
        reason_ = path + " is being written by " + holder_of(fd) + " (lock " + lock_path_ + ")";
      } else {
        state_ = flock_unsupported(error) ? State::unsupported : State::refused;
        reason_ = "cannot lock " + lock_path_ + ": " + std::strerror(error);
      }
      ::close(fd);
      if (state_ == State::unsupported) ::unlink(lock_path_.c_str());
      return;
    }
    struct stat opened {
    }, named{};
    if (::fstat(fd, &opened) == 0 && ::stat(lock_path_.c_str(), &named) == 0 &&
        same_inode(opened, named)) {
      fd_ = fd;
      state_ = State::held;
      write_holder(fd);
      return;
    }
    ::close(fd);
  }
  state_ = State::refused;
  reason_ = "cannot lock " + lock_path_ + ": it keeps being replaced";
}

void OutputClaim::release() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // before the lock goes: see the constructor
  ::close(fd_);
  fd_ = -1;
}

OutputClaim::~OutputClaim() { release(); }

OutputClaim::OutputClaim(OutputClaim&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      state_(other.state_),
      lock_path_(std::move(other.lock_path_)),
      reason_(std::move(other.reason_)) {}

OutputClaim& OutputClaim::operator=(OutputClaim&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    state_ = other.state_;
    lock_path_ = std::move(other.lock_path_);
    reason_ = std::move(other.reason_);
  }
  return *this;
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::equivalent(a, b, error)) return true;
  const fs::path ca = fs::weakly_canonical(a, error);
  if (error) return false;
  const fs::path cb = fs::weakly_canonical(b, error);
  return !error && ca == cb;
}

}  // namespace granwave
