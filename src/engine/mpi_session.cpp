#include "engine/mpi_session.h"

#include <cstdlib>

#ifdef GOUGE_WITH_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only (the C++ bindings are deprecated and not linked)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>

#include "core/error.h"
#endif

namespace gouge {

#ifdef GOUGE_WITH_MPI

namespace {

// Open MPI's mpirun, Slurm's srun (PMIx or PMI2) and MPICH's hydra set one of these.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

int checked(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(INT_MAX))
    throw Error("a message between ranks exceeds 2 GiB: use more ranks for this cell");
  return static_cast<int>(bytes);
}

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator() {
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
  }
  int rank() const override { return m_rank; }
  int size() const override { return m_size; }
  void max_in_place(std::span<double> v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }
  void sum_in_place(std::span<std::int64_t> v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  }
  Bytes send_receive(const Bytes& message, int to, int from) override {
    const int dest = to < 0 ? MPI_PROC_NULL : to, source = from < 0 ? MPI_PROC_NULL : from;
    std::uint64_t out_size = message.size(), in_size = 0;
    MPI_Sendrecv(&out_size, 1, MPI_UINT64_T, dest, 1, &in_size, 1, MPI_UINT64_T, source, 1,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Bytes in(from < 0 ? 0 : in_size);
    MPI_Sendrecv(message.data(), checked(message.size()), MPI_BYTE, dest, 2, in.data(),
                 checked(in.size()), MPI_BYTE, source, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return in;
  }
  Bytes send_receive(const Bytes& message, int to, int from, std::size_t expected) override {
    const int dest = to < 0 ? MPI_PROC_NULL : to, source = from < 0 ? MPI_PROC_NULL : from;
    Bytes in(from < 0 ? 0 : expected);
    MPI_Sendrecv(message.data(), checked(message.size()), MPI_BYTE, dest, 2, in.data(),
                 checked(in.size()), MPI_BYTE, source, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return in;
  }
  void send_receive_all(std::span<const Exchange> exchanges, std::span<Bytes> in) override {
    std::vector<MPI_Request>& requests = m_requests;
    requests.clear();
    requests.reserve(2 * exchanges.size());
    for (std::size_t k = 0; k < exchanges.size(); ++k) {
      const auto& e = exchanges[k];
      if (e.from < 0) {
        in[k].clear();
        continue;
      }
      in[k].resize(e.expected_bytes);
      requests.emplace_back();
      MPI_Irecv(in[k].data(), checked(in[k].size()), MPI_BYTE, e.from, 10 + static_cast<int>(k),
                MPI_COMM_WORLD, &requests.back());
    }
    for (std::size_t k = 0; k < exchanges.size(); ++k) {
      const auto& e = exchanges[k];
      if (e.to < 0) continue;
      requests.emplace_back();
      MPI_Isend(e.message.data(), checked(e.message.size()), MPI_BYTE, e.to, 10 + static_cast<int>(k),
                MPI_COMM_WORLD, &requests.back());
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  }
  std::vector<Bytes> gather_to_root(const Bytes& message) override {
    std::uint64_t size = message.size();
    std::vector<std::uint64_t> sizes(m_rank == 0 ? m_size : 0);
    MPI_Gather(&size, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    std::vector<Bytes> out;
    if (m_rank == 0) {
      out.resize(m_size);
      out[0] = message;
      for (int r = 1; r < m_size; ++r) {
        out[r].resize(sizes[r]);
        MPI_Recv(out[r].data(), checked(sizes[r]), MPI_BYTE, r, 3, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
    } else {
      MPI_Send(message.data(), checked(message.size()), MPI_BYTE, 0, 3, MPI_COMM_WORLD);
    }
    return out;
  }
  Bytes broadcast_from_root(const Bytes& message) override {
    std::uint64_t size = message.size();
    MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    Bytes out = m_rank == 0 ? message : Bytes(size);
    MPI_Bcast(out.data(), checked(out.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
    return out;
  }
  [[noreturn]] void abort(int exit_code) override {
    MPI_Abort(MPI_COMM_WORLD, exit_code);
    std::exit(exit_code);
  }

 private:
  int m_rank = 0, m_size = 1;
  std::vector<MPI_Request> m_requests;  // (reused: the ghost exchange runs every step)
};

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  MPI_Init(&argc, &argv);
  m_world = std::make_unique<MpiCommunicator>();
  set_world_communicator(m_world.get());
}

MpiSession::~MpiSession() {
  if (!m_world) return;
  set_world_communicator(nullptr);
  m_world.reset();
  MPI_Finalize();
}

bool built_with_mpi() { return true; }

#else

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
bool built_with_mpi() { return false; }

#endif

}  // namespace gouge
