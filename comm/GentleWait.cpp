#include "comm/GentleWait.hpp"

#include "comm/MpiCheck.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace csm::comm {

namespace {
/// A sleep that doubles from 20 µs to a 250 µs ceiling.
class Backoff {
 public:
  void pause() {
    std::this_thread::sleep_for(delay_);
    delay_ = std::min(delay_ * 2, std::chrono::microseconds(250));
  }

 private:
  std::chrono::microseconds delay_{20};
};
}  // namespace

void waitGently(MPI_Request& request) { waitAllGently(1, &request); }

void waitAllGently(int count, MPI_Request* requests) {
  Backoff backoff;
  int done = 0;
  checkMpi(MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE), "MPI_Testall");
  while (!done) {
    backoff.pause();
    checkMpi(MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE), "MPI_Testall");
  }
}

MPI_Status probeGently(int source, int tag, MPI_Comm comm) {
  Backoff backoff;
  MPI_Status status;
  int pending = 0;
  checkMpi(MPI_Iprobe(source, tag, comm, &pending, &status), "MPI_Iprobe");
  while (!pending) {
    backoff.pause();
    checkMpi(MPI_Iprobe(source, tag, comm, &pending, &status), "MPI_Iprobe");
  }
  return status;
}

}  // namespace csm::comm
