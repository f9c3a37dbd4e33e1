#include "comm/Watchdog.hpp"

#include <mpi.h>

#include <cstdio>

namespace csm::comm {

Watchdog::Watchdog(double deadline_s) : deadline_(deadline_s) {
  if (deadline_s > 0.0) thread_ = std::thread([this] { watch(); });
}

Watchdog::~Watchdog() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Watchdog::arm(std::string what) {
  {
    std::lock_guard lock(mutex_);
    armed_ = true;
    what_ = std::move(what);
    armed_at_ = std::chrono::steady_clock::now();
  }
  wake_.notify_all();
}

void Watchdog::disarm() {
  std::lock_guard lock(mutex_);
  armed_ = false;
}

void Watchdog::watch() {
  std::unique_lock lock(mutex_);
  while (!quit_) {
    if (!armed_) {
      wake_.wait(lock, [this] { return quit_ || armed_; });
      continue;
    }
    const auto deadline =
        armed_at_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(deadline_);
    const auto armed_at = armed_at_;
    // Woken early by quit, disarm or re-arm (a new armed_at_): the deadline is rechecked.
    if (wake_.wait_until(lock, deadline, [&] { return quit_ || !armed_ || armed_at_ != armed_at; }))
      continue;
    std::fprintf(stderr, "csm watchdog: no progress for %.1f s while %s; aborting the MPI job\n",
                 deadline_.count(), what_.c_str());
    std::fflush(stderr);
    // MPI_Abort from this thread is the last resort: the main thread is stuck in a wait.
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
}

}  // namespace csm::comm
