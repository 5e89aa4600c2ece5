#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ptdoe/evaluation/mpi.hpp"

namespace ptdoe::evaluation::mpi {
namespace {

constexpr int kRequestTag = 1;
constexpr int kResultTag = 2;
constexpr int kStopTag = 3;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

Bytes receive(int source, int tag, MPI_Status& status) {
  check(MPI_Probe(source, tag, MPI_COMM_WORLD, &status), "probe");
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Bytes bytes(static_cast<std::size_t>(count));
  check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
  return bytes;
}

void send(const Bytes& bytes, int destination, int tag) {
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD), "send");
}

// Rank 0's side: requests wait here until a worker is free; results are collected by polling, so
// that every MPI call is made from the thread that runs the command.
class MpiEvaluator final : public Evaluator {
 public:
  explicit MpiEvaluator(int size) : busy_(static_cast<std::size_t>(size), false) { busy_[0] = true; }
  ~MpiEvaluator() override {
    // Results still on their way would reach the next evaluator: collect and drop them.
    cancel();
    try {
      while (running_ > 0) poll();
    } catch (...) {
    }
  }

  void map(std::vector<Request> requests) override {
    outstanding_ += requests.size();
    for (auto& request : requests) {
      if (cancelled_) finished_.push_back(cancelled_result(request.id));
      else waiting_.push_back(std::move(request));
    }
    dispatch();
  }

  std::vector<Result> synchronize_some(std::chrono::milliseconds wait) override {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (finished_.empty() && outstanding_ > 0) {
      if (!poll()) {
        if (std::chrono::steady_clock::now() >= deadline) break;
        std::this_thread::sleep_for(std::chrono::microseconds(100));  // short against any trial, idle for the workers
      }
    }
    std::vector<Result> out(std::make_move_iterator(finished_.begin()), std::make_move_iterator(finished_.end()));
    finished_.clear();
    outstanding_ -= out.size();
    return out;
  }

  // Requests not yet sent come back cancelled; those running on a worker finish (a rank cannot be
  // interrupted from here; an interrupt reaches every rank through mpirun).
  void cancel() override {
    cancelled_ = true;
    for (const auto& request : waiting_) finished_.push_back(cancelled_result(request.id));
    waiting_.clear();
  }

  std::size_t outstanding() const override { return outstanding_; }
  int workers() const override { return static_cast<int>(busy_.size()) - 1; }

 private:
  // Sends the most costly waiting request to each free worker.
  void dispatch() {
    for (std::size_t worker = 1; worker < busy_.size() && !waiting_.empty(); ++worker) {
      if (busy_[worker]) continue;
      const auto next = most_costly(waiting_);
      send(encode_request(*next), static_cast<int>(worker), kRequestTag);
      waiting_.erase(next);
      busy_[worker] = true;
      ++running_;
    }
  }

  // Takes one finished result if one has arrived; true when it did.
  bool poll() {
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status), "probe");
    if (!arrived) return false;
    Result result = decode_result(receive(status.MPI_SOURCE, kResultTag, status));
    busy_[static_cast<std::size_t>(status.MPI_SOURCE)] = false;
    --running_;
    finished_.push_back(std::move(result));
    dispatch();
    return true;
  }

  std::vector<bool> busy_;
  std::deque<Request> waiting_;
  std::vector<Result> finished_;
  std::size_t outstanding_ = 0;
  int running_ = 0;
  bool cancelled_ = false;
};

}  // namespace

bool available() { return true; }

bool launched_with_several_ranks() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size != nullptr && std::atoi(size) > 1;
}

Session::Session(int& argc, char**& argv) {
  check(MPI_Init(&argc, &argv), "initialisation");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (rank_ == 0) {
    for (int worker = 1; worker < size_; ++worker) MPI_Send(nullptr, 0, MPI_BYTE, worker, kStopTag, MPI_COMM_WORLD);
  }
  MPI_Finalize();
}

int Session::serve(const EngineLookup& find, const std::atomic<bool>& stop) {
  sim::SharedCache cache;  // this rank's: what its trials share
  while (true) {
    MPI_Status status;
    check(MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "probe");
    if (status.MPI_TAG == kStopTag) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStopTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return 0;
    }
    const Bytes bytes = receive(0, kRequestTag, status);
    Result result;
    try {
      result = evaluate(decode_request(bytes, find), stop, &cache);
    } catch (const std::exception& error) {  // bytes that are not a request: a failed result, not a hung manager
      result.status = "failed";
      result.message = error.what();
    }
    send(encode_result(result), 0, kResultTag);
  }
}

std::unique_ptr<Evaluator> Session::evaluator() {
  if (rank_ != 0) throw std::logic_error("only rank 0 hands out requests");
  return std::make_unique<MpiEvaluator>(size_);
}

}  // namespace ptdoe::evaluation::mpi
