#include "rdopt/solver/parallel/mpi_pool.hpp"

#include <mpi.h>
#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace rdopt::solver::mpi {

namespace {

// Every call is by its profiling name (PMPI_...), which each MPI library
// defines as the real function: the sequential MUMPS under Ipopt exports a
// dummy MPI_Init, MPI_Comm_rank, MPI_Finalize and MPI_Wtime, and whichever
// library the loader sees first wins (Debian's link order gives every rank
// rank 0 and never finalises).

// The messages between rank 0 and a worker rank. A ready or reply message
// starts with a status byte: 1 success, 0 failure (then the reason).
enum Tag : int { kSetup = 1, kReady = 2, kJob = 3, kReply = 4, kQuit = 5 };

void send(const std::string& bytes, int rank, Tag tag) {
  PMPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

// The message whose envelope `probe` describes.
std::string receive(const MPI_Status& probe) {
  int n = 0;
  PMPI_Get_count(&probe, MPI_BYTE, &n);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  PMPI_Recv(bytes.data(), n, MPI_BYTE, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

// Waits for a message from `source` (or any) with `tag` (or any), until
// `until`: polled with a sleep that grows from 10 us to 0.1 ms, so that an
// idle rank leaves its core to the busy ones (blocking MPI calls spin, which
// on an oversubscribed machine takes a worker's core). Its envelope, or none.
std::optional<MPI_Status> wait_for(int source, int tag, std::optional<Clock::time_point> until, double* waited) {
  const auto t0 = Clock::now();
  auto nap = std::chrono::microseconds(10);
  while (true) {
    int flag = 0;
    MPI_Status status;
    PMPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      if (waited) *waited += std::chrono::duration<double>(Clock::now() - t0).count();
      return status;
    }
    if (until && Clock::now() >= *until) {
      if (waited) *waited += std::chrono::duration<double>(Clock::now() - t0).count();
      return std::nullopt;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(100));
  }
}

}  // namespace

Session::Session(int* argc, char*** argv) {
  int provided = 0;
  if (PMPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init failed");
  }
  // Naps of 10-100 us (wait_for) would each last 50 us longer by the default timer slack.
  ::prctl(PR_SET_TIMERSLACK, 1UL);
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (abort_) PMPI_Abort(MPI_COMM_WORLD, 3);
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) send("", r, kQuit);
  }
  PMPI_Finalize();
}

MpiPool::MpiPool(Session& session, double silence_limit_s)
    : session_(session),
      silence_limit_s_(silence_limit_s),
      busy_(static_cast<std::size_t>(session.size() - 1), false),
      carried_(busy_.size()) {
  if (session.rank() != 0) throw std::logic_error("MpiPool: only rank 0 hands out jobs");
  if (session.size() < 2) throw std::runtime_error("MpiPool: an MPI job of one rank has no workers");
}

MpiPool::~MpiPool() {
  const auto until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(silence_limit_s_));
  for (std::size_t w = 0; w < busy_.size(); ++w) {
    if (!busy_[w]) continue;
    const auto status = wait_for(static_cast<int>(w) + 1, kReply, until, nullptr);
    if (!status) {
      session_.abort_at_exit();
      return;
    }
    receive(*status);
    busy_[w] = false;
  }
}

void MpiPool::start(const std::string& setup) {
  for (int r = 1; r < session_.size(); ++r) send(setup, r, kSetup);
  std::string failure;
  for (int r = 1; r < session_.size(); ++r) {
    const std::string ready = receive(*wait_for(r, kReady, std::nullopt, nullptr));
    if ((ready.empty() || ready[0] != '\1') && failure.empty()) {
      failure = "rank " + std::to_string(r) + ": " + (ready.empty() ? std::string("no reason given") : ready.substr(1));
    }
  }
  if (!failure.empty()) throw std::runtime_error(failure);
}

std::vector<std::string> MpiPool::run(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                                      const OnReply& on_reply, std::size_t required) {
  if (closed_) throw std::runtime_error("MpiPool: stopped; it takes no more jobs");
  required = std::min(required, jobs.size());
  std::vector<std::string> results(jobs.size());
  WorkerSlots slots(jobs, carried_);
  auto dispatch = [&](std::size_t w) {
    const std::optional<std::size_t> next = slots.start_next(w);
    if (!next) return;
    send(jobs[*next], static_cast<int>(w) + 1, kJob);
    ++stats_.messages;
    stats_.bytes += static_cast<long long>(jobs[*next].size());
    busy_[w] = true;
  };
  for (std::size_t w = 0; w < busy_.size(); ++w) {
    if (!busy_[w]) dispatch(w);
  }
  std::string error;
  for (std::size_t required_done = 0; required_done < required;) {
    const auto [w, reply] = next_reply(slots, stop_at);
    count_job(std::chrono::duration<double>(Clock::now() - slots.since(w)).count());
    const bool ok = !reply.empty() && reply[0] == '\1';
    if (slots.late(w)) {
      if (ok) late_spares_.emplace_back(*slots.finish(w), reply.substr(1));
      dispatch(w);
      continue;
    }
    const std::size_t job = slots.job(w);
    if (trace_) {
      const auto at = [&](Clock::time_point t) { return std::chrono::duration<double>(t - started_).count(); };
      std::fprintf(trace_, "%lld,%zu,%d,%zu,%.6f,%.6f,%zu,%zu\n", batches_, job,
                   jobs[job].empty() ? -1 : static_cast<int>(static_cast<unsigned char>(jobs[job][0])), w + 1,
                   at(slots.since(w)), at(Clock::now()), jobs[job].size(), reply.size());
    }
    (void)slots.finish(w);
    results[job] = reply.empty() ? std::string() : reply.substr(1);
    if (!ok && job < required && error.empty()) error = reply.empty() ? std::string("an empty reply") : results[job];
    if (!ok && job >= required) results[job].clear();
    if (ok && on_reply) on_reply(job, results[job]);
    required_done += job < required;
    dispatch(w);
  }
  // Every free worker takes a spare; what still runs goes on, and the next run takes it back.
  for (std::size_t w = 0; w < busy_.size(); ++w) {
    if (!busy_[w]) dispatch(w);
  }
  slots.carry_out(carried_);
  ++batches_;
  if (!error.empty()) throw std::runtime_error("worker: " + error);
  return results;
}

std::pair<std::size_t, std::string> MpiPool::next_reply(const WorkerSlots& slots,
                                                        std::optional<Clock::time_point> stop_at) {
  const auto silence = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(silence_limit_s_));
  while (true) {
    // Wait at most until the stop time or the first worker's silence limit.
    Clock::time_point wake = Clock::now() + std::chrono::hours(1);
    if (stop_at) wake = std::min(wake, *stop_at);
    for (std::size_t w = 0; w < busy_.size(); ++w) {
      if (busy_[w]) wake = std::min(wake, slots.since(w) + silence);
    }
    const std::optional<MPI_Status> status = wait_for(MPI_ANY_SOURCE, kReply, wake, &usage_.wait_s);
    if (status) {
      std::string reply = receive(*status);
      const auto w = static_cast<std::size_t>(status->MPI_SOURCE - 1);
      ++stats_.messages;
      stats_.bytes += static_cast<long long>(reply.size());
      busy_[w] = false;
      return {w, std::move(reply)};
    }
    const Clock::time_point now = Clock::now();
    if (stop_at && now >= *stop_at) {
      closed_ = true;
      throw PoolStopped("MpiPool: stopped at its stop time");
    }
    for (std::size_t w = 0; w < busy_.size(); ++w) {
      if (busy_[w] && now - slots.since(w) >= silence) {
        closed_ = true;
        session_.abort_at_exit();
        throw WorkerHung("rank " + std::to_string(w + 1) + " was silent for " +
                         std::to_string(static_cast<long long>(silence_limit_s_)) + " s on one job");
      }
    }
  }
}

void serve(const std::function<ProcessPool::Work(const std::string& setup)>& prepare) {
  ProcessPool::Work work;
  while (true) {
    const MPI_Status status = *wait_for(0, MPI_ANY_TAG, std::nullopt, nullptr);
    const std::string message = receive(status);
    switch (status.MPI_TAG) {
      case kQuit:
        return;
      case kSetup:
        try {
          work = prepare(message);
          send("\1", 0, kReady);
        } catch (const std::exception& e) {
          send(std::string(1, '\0') + e.what(), 0, kReady);
        }
        break;
      case kJob: {
        std::string reply;
        try {
          if (!work) throw std::runtime_error("a job before the setup");
          reply = std::string(1, '\1') + work(message);
        } catch (const std::exception& e) {
          reply = std::string(1, '\0') + e.what();
        }
        send(reply, 0, kReply);
        break;
      }
      default:
        break;  // not rdopt's
    }
  }
}

}  // namespace rdopt::solver::mpi
