#pragma once
// Owning wrappers around HDF5 identifiers (hid_t). Every kind of HDF5 object has its own
// close function; encoding it in the type means an identifier can neither leak on an
// exception path nor be released with the wrong H5*close.
#include <hdf5.h>

#include <utility>

namespace granwave::h5 {

using CloseFunction = herr_t (*)(hid_t);

template <CloseFunction Close>
class Handle {
 public:
  Handle() = default;
  // Takes ownership of `id`; a negative id (a failed HDF5 call) gives an empty handle.
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }

  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  explicit operator bool() const { return valid(); }

  // Closes now and reports HDF5's status, for callers that must know whether the close
  // (which may flush data) succeeded. The destructor ignores the status since it cannot
  // throw.
  herr_t close() {
    herr_t status = 0;
    if (valid()) status = Close(std::exchange(id_, H5I_INVALID_HID));
    return status;
  }
  void reset() { (void)close(); }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using Attribute = Handle<H5Aclose>;
using PropertyList = Handle<H5Pclose>;
using Object = Handle<H5Oclose>;  // any object opened with H5Oopen

// While alive, HDF5's automatic error printing to stderr is off, so that expected failures
// (probing for optional objects) and failures turned into exceptions do not spam the
// terminal. The previous handler is restored afterwards. The error stack itself is still
// recorded, which is how the exceptions get their HDF5 detail.
class ScopedErrorSilence {
 public:
  ScopedErrorSilence() {
    H5Eget_auto2(H5E_DEFAULT, &previous_function_, &previous_data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~ScopedErrorSilence() { H5Eset_auto2(H5E_DEFAULT, previous_function_, previous_data_); }
  ScopedErrorSilence(const ScopedErrorSilence&) = delete;
  ScopedErrorSilence& operator=(const ScopedErrorSilence&) = delete;

 private:
  H5E_auto2_t previous_function_ = nullptr;
  void* previous_data_ = nullptr;
};

}  // namespace granwave::h5
