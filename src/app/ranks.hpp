#pragma once
// The processes a run is shared by: the MPI ranks of `mpirun -np N openpost run DECK` (Debian's
// OpenMPI; docs/montecarlo.md), or this process alone. MPI is started only when the process was
// launched by an MPI launcher (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK set), and only in a
// build with MPI (OPENPOST_WITH_MPI: the normal build when the MPI packages are installed).
//
// A Monte Carlo run's rule: sample i is flown by rank i mod N; the other ranks send each row to
// rank 0 as it finishes, and rank 0 alone holds the output folder, journals the rows and writes
// the files. Every other run (a trajectory, a search) is flown by rank 0; the others do nothing.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace openpost::app {

class Ranks {
 public:
  Ranks(int& argc, char**& argv);  // MPI_Init_thread (MPI_THREAD_SERIALIZED) when launched by mpirun
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;
  Ranks(Ranks&&) = delete;
  Ranks& operator=(Ranks&&) = delete;
  ~Ranks();  // MPI_Finalize

  [[nodiscard]] std::size_t rank() const { return rank_; }
  [[nodiscard]] std::size_t size() const { return size_; }

  // Rank 0's `values` to every rank.
  void broadcast(std::vector<std::size_t>& values) const;
  // To rank 0: one finished row (a samples.csv line), then, once, that this rank is done.
  void send_row(const std::string& line) const;
  void send_done() const;
  // Rank 0: each row the other ranks sent, to `take`; with `until_all_done`, waits until every
  // other rank said it is done (else takes only what has arrived).
  void receive_rows(const std::function<void(std::string)>& take, bool until_all_done);

 private:
  std::size_t rank_ = 0;
  std::size_t size_ = 1;
  std::size_t done_ = 0;  // rank 0: the other ranks that said they are done
  bool mpi_ = false;
};

}  // namespace openpost::app
