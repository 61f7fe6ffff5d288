// Variable-length exchanges between all ranks of a communicator, for trivially copyable
// records sent as bytes (distributed/). One MPI_Alltoall of the counts, then one
// MPI_Alltoallv of the records: every rank receives, per sender rank, what it was sent, in
// the order sent. Bytes are not converted: the ranks run on machines of one kind. MPI counts
// are ints: one exchange carries less than 2 GiB per rank.
#pragma once

#include <mpi.h>

#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace rdem {

template <class T>
std::vector<std::vector<T>> exchangeAllToAll(MPI_Comm comm, const std::vector<std::vector<T>>& outgoing) {
  static_assert(std::is_trivially_copyable_v<T>, "records travel as bytes");
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  if (static_cast<int>(outgoing.size()) != ranks) throw std::logic_error("exchangeAllToAll: one list per rank");
  std::vector<int> sendBytes(ranks), receiveBytes(ranks), sendAt(ranks + 1, 0), receiveAt(ranks + 1, 0);
  for (int r = 0; r < ranks; ++r) sendBytes[r] = static_cast<int>(outgoing[r].size() * sizeof(T));
  MPI_Alltoall(sendBytes.data(), 1, MPI_INT, receiveBytes.data(), 1, MPI_INT, comm);
  for (int r = 0; r < ranks; ++r) {
    sendAt[r + 1] = sendAt[r] + sendBytes[r];
    receiveAt[r + 1] = receiveAt[r] + receiveBytes[r];
  }
  std::vector<char> sent(static_cast<size_t>(sendAt[ranks])), received(static_cast<size_t>(receiveAt[ranks]));
  for (int r = 0; r < ranks; ++r)
    if (sendBytes[r]) std::memcpy(sent.data() + sendAt[r], outgoing[r].data(), static_cast<size_t>(sendBytes[r]));
  MPI_Alltoallv(sent.data(), sendBytes.data(), sendAt.data(), MPI_BYTE, received.data(), receiveBytes.data(),
                receiveAt.data(), MPI_BYTE, comm);
  std::vector<std::vector<T>> incoming(ranks);
  for (int r = 0; r < ranks; ++r) {
    incoming[r].resize(static_cast<size_t>(receiveBytes[r]) / sizeof(T));
    if (receiveBytes[r])
      std::memcpy(static_cast<void*>(incoming[r].data()), received.data() + receiveAt[r],
                  static_cast<size_t>(receiveBytes[r]));
  }
  return incoming;
}

/// Every rank's records, concatenated in rank order, on every rank.
template <class T>
std::vector<T> gatherAll(MPI_Comm comm, const std::vector<T>& mine) {
  static_assert(std::is_trivially_copyable_v<T>, "records travel as bytes");
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int myBytes = static_cast<int>(mine.size() * sizeof(T));
  std::vector<int> bytes(ranks), at(ranks + 1, 0);
  MPI_Allgather(&myBytes, 1, MPI_INT, bytes.data(), 1, MPI_INT, comm);
  for (int r = 0; r < ranks; ++r) at[r + 1] = at[r] + bytes[r];
  std::vector<T> all(static_cast<size_t>(at[ranks]) / sizeof(T));
  MPI_Allgatherv(mine.data(), myBytes, MPI_BYTE, static_cast<void*>(all.data()), bytes.data(), at.data(), MPI_BYTE,
                 comm);
  return all;
}

}  // namespace rdem
