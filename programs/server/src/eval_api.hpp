// Evaluations for the browser (docs/api.md, "Evaluation"): POST /api/eval checks a
// request and queues it; one runner thread takes the queue in order and runs each
// evaluation's trial threads at a lower priority (nice 10), so that previews and parses,
// served by the HTTP workers at normal priority, go first. The stream of an evaluation
// follows its progress and ends with its result; closing it or DELETE cancels.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <thread>

namespace setplay::server {

class LibraryStore;
struct PreparedEval;  // the documents, scenarios and options, ready to run

inline constexpr std::uint64_t kMaxEvalTrials = 100'000;          // per setplay
inline constexpr std::uint64_t kMaxEvalTotalTrials = 1'000'000;   // over the setplays of a request

enum class EvalState { queued, running, done, cancelled, failed };
const char* eval_state_name(EvalState state);

// What a stream or a GET sees of an evaluation at one moment.
struct EvalSnapshot {
  EvalState state = EvalState::queued;
  std::uint64_t done = 0, total = 0;
  double seconds = 0;            // since it started running
  std::size_t queue_position = 0;  // evaluations before it, while queued
  std::string result;            // the eval JSON form (compact), once done
  std::string error;             // once failed
  std::uint64_t version = 0;     // grows with every change
};

class EvalQueue {
 public:
  // At most `max_waiting` evaluations queued beside the one running; finished ones are
  // kept `keep_finished` for a late stream, at most 16 of them. One that nobody follows
  // (no stream opened, no state fetched) for `follow_timeout` after its POST or its last
  // GET is cancelled, so that a client that never opens its stream frees the queue.
  EvalQueue(std::size_t max_waiting, std::chrono::milliseconds keep_finished,
            std::chrono::milliseconds follow_timeout);
  ~EvalQueue();  // cancels everything and joins the runner

  // Checks the request (text or library file, scenario, trials, jobs, seed) and queues
  // it; throws ApiError (400 bad request, 404 unknown file, 422 a text that does not
  // parse, 429 queue full). Returns the new id.
  std::string submit(const nlohmann::json& request, const LibraryStore& library);

  bool exists(const std::string& id);
  // Waits until the evaluation changed past `seen_version` or `timeout` passed; counts
  // as following it (see the constructor).
  std::optional<EvalSnapshot> wait(const std::string& id, std::uint64_t seen_version,
                                   std::chrono::milliseconds timeout);
  // Cancels a queued or running evaluation; its state afterwards (nullopt: unknown id).
  std::optional<EvalState> cancel(const std::string& id);
  // A stream opened / closed: the last one to close before the end cancels.
  void watch(const std::string& id);
  void unwatch(const std::string& id);
  void stop();  // cancels all, joins the runner; safe more than once

 private:
  struct Job;
  void run_loop();
  void expire_locked(std::chrono::steady_clock::time_point now);
  void cancel_unfollowed_locked(std::chrono::steady_clock::time_point now);
  void cancel_queued_locked(const std::shared_ptr<Job>& job);
  EvalSnapshot snapshot_locked(const Job& job) const;

  std::size_t max_waiting_;
  std::chrono::milliseconds keep_finished_;
  std::chrono::milliseconds follow_timeout_;
  std::mutex mutex_;
  std::condition_variable changed_;  // any job changed, or the queue grew
  std::map<std::string, std::shared_ptr<Job>> jobs_;
  std::deque<std::shared_ptr<Job>> waiting_;
  bool stopping_ = false;
  std::thread runner_;
};

}  // namespace setplay::server
