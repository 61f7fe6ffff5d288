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

/// The exchange, with its buffers kept between calls (the ghosts' refresh, every step): once
/// they have grown, an exchange allocates nothing.
template <class T>
class AllToAll {
  static_assert(std::is_trivially_copyable_v<T>, "records travel as bytes");

 public:
  /// outgoing[r]: the records for rank r; incoming[r] is then what rank r sent this one.
  void exchange(MPI_Comm comm, const std::vector<std::vector<T>>& outgoing, std::vector<std::vector<T>>& incoming) {
    int ranks = 1;
    MPI_Comm_size(comm, &ranks);
    if (static_cast<int>(outgoing.size()) != ranks) throw std::logic_error("exchangeAllToAll: one list per rank");
    sendBytes_.assign(ranks, 0);
    receiveBytes_.assign(ranks, 0);
    sendAt_.assign(ranks + 1, 0);
    receiveAt_.assign(ranks + 1, 0);
    for (int r = 0; r < ranks; ++r) sendBytes_[r] = static_cast<int>(outgoing[r].size() * sizeof(T));
    MPI_Alltoall(sendBytes_.data(), 1, MPI_INT, receiveBytes_.data(), 1, MPI_INT, comm);
    for (int r = 0; r < ranks; ++r) {
      sendAt_[r + 1] = sendAt_[r] + sendBytes_[r];
      receiveAt_[r + 1] = receiveAt_[r] + receiveBytes_[r];
    }
    sent_.resize(static_cast<size_t>(sendAt_[ranks]));
    received_.resize(static_cast<size_t>(receiveAt_[ranks]));
    for (int r = 0; r < ranks; ++r)
      if (sendBytes_[r]) std::memcpy(sent_.data() + sendAt_[r], outgoing[r].data(), static_cast<size_t>(sendBytes_[r]));
    MPI_Alltoallv(sent_.data(), sendBytes_.data(), sendAt_.data(), MPI_BYTE, received_.data(), receiveBytes_.data(),
                  receiveAt_.data(), MPI_BYTE, comm);
    incoming.resize(ranks);
    for (int r = 0; r < ranks; ++r) {
      incoming[r].resize(static_cast<size_t>(receiveBytes_[r]) / sizeof(T));
      if (receiveBytes_[r])
        std::memcpy(static_cast<void*>(incoming[r].data()), received_.data() + receiveAt_[r],
                    static_cast<size_t>(receiveBytes_[r]));
    }
  }

 private:
  std::vector<int> sendBytes_, receiveBytes_, sendAt_, receiveAt_;
  std::vector<char> sent_, received_;
};

template <class T>
std::vector<std::vector<T>> exchangeAllToAll(MPI_Comm comm, const std::vector<std::vector<T>>& outgoing) {
  std::vector<std::vector<T>> incoming;
  AllToAll<T>().exchange(comm, outgoing, incoming);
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
