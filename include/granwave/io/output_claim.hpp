#pragma once
// An exclusive claim on an output path for as long as a command writes it, so that a
// second command aimed at the same output is refused before it writes anything (its
// log and staging file included). The claim is an flock(2) on the sidecar PATH.lock,
// independent of HDF5's own file locking (which readers are told to switch off, and
// which a second writer meets only after it has truncated the file).
#include <string>

namespace granwave {

class OutputClaim {
 public:
  enum class State { held, refused, unsupported };

  // Tries once, never waits: held() on success; refused() with reason() naming the
  // holder's pid and host when another process holds it (or the lock file cannot be
  // made); unsupported() when the file system has no flock (Lustre without -o flock),
  // where the command goes on without a claim.
  explicit OutputClaim(const std::string& path);
  OutputClaim() = default;
  ~OutputClaim();  // removes PATH.lock, then lets go of the lock
  OutputClaim(OutputClaim&& other) noexcept;
  OutputClaim& operator=(OutputClaim&& other) noexcept;
  OutputClaim(const OutputClaim&) = delete;
  OutputClaim& operator=(const OutputClaim&) = delete;

  State state() const { return state_; }
  const std::string& reason() const { return reason_; }
  const std::string& lock_path() const { return lock_path_; }

 private:
  void release();
  int fd_ = -1;
  State state_ = State::unsupported;
  std::string lock_path_, reason_;
};

// PATH.lock, the claim's sidecar.
std::string claim_lock_path(const std::string& path);

// Whether `a` and `b` name the same file: the same device and inode (through symbolic and
// hard links) when both exist, else the same normalised path.
bool same_file(const std::string& a, const std::string& b);

}  // namespace granwave
