#include "comm/GentleWait.hpp"

#include "comm/MpiCheck.hpp"

#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace csm::comm {

namespace {
/// A sleep that doubles from 20 µs to a ceiling of 100 µs for the first 10 ms of a wait and
/// 250 µs after that: the replies of a Newton iteration of a small scene come within a few ms
/// (a coarse sleep there cost the smoke scene 4 % of its throughput), while a long wait (a
/// worker's batch of a large scene) is best polled rarely (each MPI test costs ~10 µs of CPU).
class Backoff {
 public:
  Backoff() {
    // Linux rounds a sleep up by the thread's timer slack (50 µs by default), on top of the
    // wake-up; without it a 100 µs sleep takes ~120 µs here instead of ~180 µs.
    static const int no_slack = prctl(PR_SET_TIMERSLACK, 1UL);
    (void)no_slack;
  }

  void pause() {
    std::this_thread::sleep_for(delay_);
    const auto ceiling = std::chrono::steady_clock::now() - start_ < std::chrono::milliseconds(10)
                             ? std::chrono::microseconds(100)
                             : std::chrono::microseconds(250);
    delay_ = std::min(delay_ * 2, ceiling);
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::microseconds delay_{20};
};
}  // namespace

void wait_gently(MPI_Request& request) { wait_all_gently(1, &request); }

void wait_all_gently(int count, MPI_Request* requests) {
  Backoff backoff;
  int done = 0;
  check_mpi(MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE), "MPI_Testall");
  while (!done) {
    backoff.pause();
    check_mpi(MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE), "MPI_Testall");
  }
}

MPI_Status probe_gently(int source, int tag, MPI_Comm comm) {
  Backoff backoff;
  MPI_Status status;
  int pending = 0;
  check_mpi(MPI_Iprobe(source, tag, comm, &pending, &status), "MPI_Iprobe");
  while (!pending) {
    backoff.pause();
    check_mpi(MPI_Iprobe(source, tag, comm, &pending, &status), "MPI_Iprobe");
  }
  return status;
}

}  // namespace csm::comm
