// `irme batch` on MPI ranks; see irme/batch_mpi/batch_mpi.hpp.
#include "irme/batch_mpi/batch_mpi.hpp"

#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <mpi.h>

#include "irme/core/error.hpp"

namespace irme::batch_mpi {

using namespace irme::reliability;

namespace {

enum Tag : int { kReady = 1, kResult = 2, kTask = 3, kStop = 4, kSetup = 5 };

// Finalises MPI on every way out.
struct MpiSession {
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
};

void send_text(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string recv_text(int source, int tag, MPI_Status* status) {
  MPI_Status probe;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);
  int n = 0;
  MPI_Get_count(&probe, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, status);
  return s;
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiOutcome run_batch_mpi(const Manifest& m, const BatchOptions& o, const RowRunner& runner) {
  MpiSession session;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MpiOutcome out;
  out.root = rank == 0;
  if (size == 1) {
    out.summary = run_batch(m, o, runner);
    return out;
  }
  // Set-up on rank 0; its verdict (empty = fine) goes to every rank.
  std::vector<std::size_t> pending;
  std::string setup_error;
  if (rank == 0) {
    try {
      pending = prepare_batch(m, o);
    } catch (const InputError& e) {
      setup_error = e.what();
    }
  }
  int len = static_cast<int>(setup_error.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
  setup_error.resize(static_cast<std::size_t>(len));
  MPI_Bcast(setup_error.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
  if (!setup_error.empty()) throw InputError("", setup_error);

  if (rank == 0) {
    std::size_t next = 0, finished = m.rows.size() - pending.size();
    int active = size - 1;
    while (active > 0) {
      MPI_Status st;
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
      const int worker = st.MPI_SOURCE;
      const std::string msg = recv_text(worker, st.MPI_TAG, &st);
      if (st.MPI_TAG == kResult) {
        // "<row index>\n<results line>"
        const auto nl = msg.find('\n');
        const std::size_t i = std::stoul(msg.substr(0, nl));
        const std::string line = msg.substr(nl + 1);
        record_row(i, line, o);
        ++finished;
        if (o.log) o.log(fmt::format("batch: {}/{} {} (rank {})", finished, m.rows.size(), line.substr(0, line.size() - 1), worker));
      }
      if (next < pending.size()) {
        send_text(std::to_string(pending[next++]), worker, kTask);
      } else {
        send_text("", worker, kStop);
        --active;
      }
    }
    out.summary = finish_batch(m, o, m.rows.size() - pending.size());
    return out;
  }
  send_text("", 0, kReady);
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    const std::string msg = recv_text(0, st.MPI_TAG, &st);
    if (st.MPI_TAG == kStop) break;
    const std::size_t i = std::stoul(msg);
    const RowResult r = run_row(m, i, runner, o);
    send_text(std::to_string(i) + "\n" + results_line(m.rows[i].id, r), 0, kResult);
  }
  return out;
}

}  // namespace irme::batch_mpi
