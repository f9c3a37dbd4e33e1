#pragma once
/// Checked HDF5 calls and an owning handle, for the checkpoint's implementation files only.
#include "comm/Checkpoint.hpp"
#include "comm/Watchdog.hpp"

#include <hdf5.h>

#include <string>
#include <utility>

namespace csm::comm {

/// The innermost description on HDF5's error stack (where the failure was first detected, e.g.
/// "data error detected by Fletcher32 checksum"), then clears the stack; empty if none.
inline std::string hdf5_reason() {
  std::string reason;
  auto innermost = [](unsigned, const H5E_error2_t* error, void* data) -> herr_t {
    if (error->desc && *error->desc) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, innermost, &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason;
}

/// A watchdog that h5_check arms when an HDF5 call fails, with what was being written.
struct FailureFuse {
  Watchdog& dog;
  std::string context;  ///< what is being written, for the message
};

/// Installed by the checkpoint writer for the length of a parallel write, so that the fuse is
/// armed before the exception unwinds. A call that failed on one rank alone (a full disk met by
/// the rank that flushes the metadata) leaves the other ranks in a collective call that rank
/// never makes again, and unwinding itself closes handles collectively; the fuse then ends the
/// job with the failure's message instead of a hang.
inline thread_local const FailureFuse* h5_failure_fuse = nullptr;

/// Throws CheckpointError with `what` (and HDF5's reason) when an HDF5 call returned a
/// negative id or status.
inline hid_t h5_check(hid_t rc, const std::string& what) {
  if (rc >= 0) return rc;
  const std::string reason = hdf5_reason();
  const std::string message = reason.empty() ? what : what + " (HDF5: " + reason + ")";
  if (h5_failure_fuse)
    h5_failure_fuse->dog.arm(h5_failure_fuse->context + message +
                             ", with the other ranks perhaps waiting in HDF5");
  throw CheckpointError(message);
}

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer close, const std::string& what)
      : id_(h5_check(id, what)), close_(close) {}
  ~H5Handle() { reset(); }
  H5Handle(H5Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  H5Handle& operator=(H5Handle&& other) noexcept {
    reset();
    id_ = std::exchange(other.id_, -1);
    close_ = other.close_;
    return *this;
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;

  [[nodiscard]] hid_t get() const { return id_; }
  /// Gives up ownership (the caller closes).
  hid_t release() { return std::exchange(id_, -1); }
  void reset() {
    if (id_ >= 0) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// The table names used as group names.
inline const char* table_name(micro::StateTable table) {
  switch (table) {
    case micro::StateTable::ve:
      return "ve";
    case micro::StateTable::grain:
      return "grain";
    case micro::StateTable::contact:
      return "contact";
  }
  return "?";
}

/// Silences HDF5's own error printing: every failure becomes one CheckpointError message.
inline void silence_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace csm::comm
