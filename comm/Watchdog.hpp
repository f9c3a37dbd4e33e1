#pragma once
/// A thread that aborts the MPI job when an armed wait makes no progress before its deadline.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace csm::comm {

/// Owns one background thread. `arm(what)` starts a deadline for the named wait, `disarm()`
/// ends it; if a deadline passes while armed, the thread prints what was awaited and calls
/// MPI_Abort on MPI_COMM_WORLD, so a lost worker never hangs the job. A non-positive
/// deadline disables the watchdog.
class Watchdog {
 public:
  explicit Watchdog(double deadline_s);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void arm(std::string what);
  void disarm();

 private:
  void watch();

  std::chrono::duration<double> deadline_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool armed_ = false;
  bool quit_ = false;
  std::string what_;
  std::chrono::steady_clock::time_point armed_at_;
  std::thread thread_;
};

/// Arms a watchdog for the lifetime of a scope.
class WatchdogScope {
 public:
  WatchdogScope(Watchdog& dog, std::string what) : dog_(dog) { dog_.arm(std::move(what)); }
  ~WatchdogScope() { dog_.disarm(); }
  WatchdogScope(const WatchdogScope&) = delete;
  WatchdogScope& operator=(const WatchdogScope&) = delete;

 private:
  Watchdog& dog_;
};

}  // namespace csm::comm
