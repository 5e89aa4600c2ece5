#pragma once
// The MPI backend. Under `mpirun -np N doe ...` rank 0 runs the command (it alone reads the plan
// and writes the store) and hands requests to ranks 1..N-1 as they become free, the most costly
// waiting one first; each worker runs one request at a time in process (the scene's `threads` for
// its own parallelism), with a cache of its own (a shared heap is built once per rank: the same bits
// as anywhere else). Open MPI has no fault tolerance: a rank that dies ends the job, and what the
// store had committed stays for `--resume`.

#include <atomic>
#include <memory>

#include "ptdoe/evaluation/evaluator.hpp"
#include "ptdoe/evaluation/wire.hpp"

namespace ptdoe::evaluation::mpi {

// Whether this build has the MPI backend.
bool available();
// Whether this process was started by mpirun (Open MPI's environment) with more than one rank.
bool launched_with_several_ranks();

// MPI from initialisation to finalisation. One per process.
class Session {
 public:
  Session(int& argc, char**& argv);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  // Rank 0 tells every worker to stop; then MPI is finalised.
  ~Session();
  int rank() const { return rank_; }
  int size() const { return size_; }
  // A worker rank's life: run the requests rank 0 sends until it says stop. Returns 0.
  int serve(const EngineLookup& find, const std::atomic<bool>& stop);
  // Rank 0: an evaluator whose workers are the other ranks (one evaluator at a time).
  std::unique_ptr<Evaluator> evaluator();

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace ptdoe::evaluation::mpi
