// The MPI backend's entry points in a build without MPI (no libopenmpi-dev when it was configured).

#include <stdexcept>

#include "ptdoe/evaluation/mpi.hpp"

namespace ptdoe::evaluation::mpi {

bool available() { return false; }
bool launched_with_several_ranks() { return false; }

Session::Session(int&, char**&) {
  throw std::runtime_error("this doe was built without MPI (install libopenmpi-dev and rebuild to run under mpirun)");
}
Session::~Session() = default;
int Session::serve(const EngineLookup&, const std::atomic<bool>&) { return 1; }
std::unique_ptr<Evaluator> Session::evaluator() { return nullptr; }

}  // namespace ptdoe::evaluation::mpi
