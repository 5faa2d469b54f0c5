#pragma once
// The ranks of one simulation and the few collective operations the engine needs: element-wise
// max and integer sum over all ranks, a paired send/receive with a neighbour, a gather to rank
// 0. One process (no MPI, or mpirun -np 1) is the serial communicator; mpi_communicator.cpp
// wraps MPI_COMM_WORLD. Every rank must make the same calls in the same order.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace gouge {

using Bytes = std::vector<std::byte>;

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void max_in_place(std::span<double> values) = 0;
  virtual void sum_in_place(std::span<std::int64_t> values) = 0;
  // Sends `message` to rank `to` and returns what rank `from` sent to this rank in its call
  // (-1: nobody). With `expected_bytes` known on both sides, one message instead of two.
  virtual Bytes send_receive(const Bytes& message, int to, int from) = 0;
  virtual Bytes send_receive(const Bytes& message, int to, int from, std::size_t expected_bytes) = 0;
  // Several such exchanges at once (one wait for all of them), each with its size known to
  // both sides; exchange k of one rank pairs with exchange k of its peers and its message
  // lands in received[k] (resized: buffers kept from call to call are not reallocated).
  struct Exchange {
    Bytes message;
    int to = -1, from = -1;
    std::size_t expected_bytes = 0;
  };
  virtual void send_receive_all(std::span<const Exchange> exchanges, std::span<Bytes> received) = 0;
  // Every rank's message, in rank order, on rank 0; an empty list on the others.
  virtual std::vector<Bytes> gather_to_root(const Bytes& message) = 0;
  // Rank 0's message on every rank.
  virtual Bytes broadcast_from_root(const Bytes& message) = 0;
  // Ends every rank of the job at once (an error on one rank must not leave the others waiting).
  [[noreturn]] virtual void abort(int exit_code) = 0;

  bool is_root() const { return rank() == 0; }
  bool any(bool flag) {
    double v = flag ? 1.0 : 0.0;
    max_in_place({&v, 1});
    return v > 0.0;
  }
};

// The one-rank communicator (shared, stateless).
Communicator& serial_communicator();
// The ranks of this job: MPI's world once mpi_session started it, else the serial one.
Communicator& world_communicator();
void set_world_communicator(Communicator* comm);  // null: back to serial

// Plain-old-data in and out of byte messages.
template <class T>
void append_pod(Bytes& out, const T* data, std::size_t count) {
  const auto* bytes = reinterpret_cast<const std::byte*>(data);
  out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

template <class T>
std::vector<T> pods_of(const Bytes& in) {
  std::vector<T> out(in.size() / sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), in.data(), out.size() * sizeof(T));
  return out;
}

}  // namespace gouge
