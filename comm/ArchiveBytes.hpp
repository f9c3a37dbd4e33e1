#pragma once
/// Boost.Serialization to and from byte strings, and their broadcast: how states and settings
/// travel between ranks.
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <mpi.h>

#include <sstream>
#include <string>

namespace csm::comm {

/// The binary archive of `value`.
template <class T>
[[nodiscard]] std::string to_bytes(const T& value) {
  std::ostringstream stream;
  {
    boost::archive::binary_oarchive archive(stream);
    archive << value;
  }
  return std::move(stream).str();
}

/// Loads `value` from to_bytes' output.
template <class T>
void from_bytes(const std::string& bytes, T& value) {
  std::istringstream stream(bytes);
  boost::archive::binary_iarchive archive(stream);
  archive >> value;
}

/// Makes `bytes` on every rank of `comm` equal to those of `root`.
void broadcast_bytes(MPI_Comm comm, std::string& bytes, int root);

/// Makes `value` on every rank equal to that of `root`, through its archive.
template <class T>
void broadcast_value(MPI_Comm comm, T& value, int root, int my_rank) {
  std::string bytes = my_rank == root ? to_bytes(value) : std::string();
  broadcast_bytes(comm, bytes, root);
  if (my_rank != root) from_bytes(bytes, value);
}

}  // namespace csm::comm
