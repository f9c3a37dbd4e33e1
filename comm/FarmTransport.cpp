#include "comm/FarmTransport.hpp"

#include "comm/GentleWait.hpp"
#include "comm/MpiCheck.hpp"

#include <numeric>

namespace csm::comm {

std::vector<double> command_message(FarmCommand command, double argument,
                                    std::vector<double> payload) {
  payload.insert(payload.begin(), {static_cast<double>(command), argument});
  return payload;
}

MPI_Request post_send(MPI_Comm comm, int destination, int tag, const std::vector<double>& message) {
  MPI_Request request = MPI_REQUEST_NULL;
  check_mpi(MPI_Isend(message.data(), static_cast<int>(message.size()), MPI_DOUBLE, destination,
                      tag, comm, &request),
            "MPI_Isend");
  return request;
}

void send_gently(MPI_Comm comm, int destination, int tag, const std::vector<double>& message) {
  MPI_Request request = post_send(comm, destination, tag, message);
  wait_gently(request);
}

std::vector<double> receive_command(MPI_Comm comm) {
  MPI_Status status = probe_gently(0, kCommandTag, comm);
  int count = 0;
  check_mpi(MPI_Get_count(&status, MPI_DOUBLE, &count), "MPI_Get_count");
  std::vector<double> message(static_cast<std::size_t>(count));
  check_mpi(MPI_Recv(message.data(), count, MPI_DOUBLE, 0, kCommandTag, comm, MPI_STATUS_IGNORE),
            "MPI_Recv (command)");
  return message;
}

void send_reasons(MPI_Comm comm, const ReasonList& reasons) {
  const std::string bytes = pack_reasons(reasons);
  MPI_Request request = MPI_REQUEST_NULL;
  check_mpi(MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, 0, kReasonTag, comm,
                      &request),
            "MPI_Isend (reasons)");
  wait_gently(request);
}

ReasonList receive_reasons(MPI_Comm comm, int worker) {
  MPI_Status status = probe_gently(worker, kReasonTag, comm);
  int count = 0;
  check_mpi(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  std::string bytes(static_cast<std::size_t>(count), '\0');
  check_mpi(MPI_Recv(bytes.data(), count, MPI_CHAR, worker, kReasonTag, comm, MPI_STATUS_IGNORE),
            "MPI_Recv (reasons)");
  return unpack_reasons(bytes);
}

std::vector<std::string> exchange_bytes(MPI_Comm comm, const std::vector<std::string>& outgoing) {
  const int size = size_of(comm);
  std::vector<int> send_counts(static_cast<std::size_t>(size)),
      receive_counts(static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r)
    send_counts[static_cast<std::size_t>(r)] =
        static_cast<int>(outgoing[static_cast<std::size_t>(r)].size());
  check_mpi(MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, comm),
            "MPI_Alltoall");
  std::vector<int> send_offsets(static_cast<std::size_t>(size), 0),
      receive_offsets(static_cast<std::size_t>(size), 0);
  std::exclusive_scan(send_counts.begin(), send_counts.end(), send_offsets.begin(), 0);
  std::exclusive_scan(receive_counts.begin(), receive_counts.end(), receive_offsets.begin(), 0);
  const std::string send = std::accumulate(outgoing.begin(), outgoing.end(), std::string());
  std::string receive(static_cast<std::size_t>(receive_offsets.back() + receive_counts.back()),
                      '\0');
  check_mpi(
      MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, receive.data(),
                    receive_counts.data(), receive_offsets.data(), MPI_BYTE, comm),
      "MPI_Alltoallv");
  std::vector<std::string> incoming(static_cast<std::size_t>(size));
  for (std::size_t r = 0; r < incoming.size(); ++r)
    incoming[r] = receive.substr(static_cast<std::size_t>(receive_offsets[r]),
                                 static_cast<std::size_t>(receive_counts[r]));
  return incoming;
}

}  // namespace csm::comm
