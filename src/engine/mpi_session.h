#pragma once
// MPI for one `gouge run` across ranks: started when the process was launched by mpirun or
// srun (their environment says so), finalized when the session ends. Without a launcher, or in
// a gouge built without MPI, the run has one rank and no MPI is touched.
#include <memory>

#include "engine/communicator.h"

namespace gouge {

class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return m_world != nullptr; }

 private:
  std::unique_ptr<Communicator> m_world;
};

// Whether this gouge was built with MPI (the `gouge --version` line says it).
bool built_with_mpi();

}  // namespace gouge
