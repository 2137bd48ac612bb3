#include "ranks.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef OPENPOST_WITH_MPI
#include <mpi.h>
#endif

namespace openpost::app {

namespace {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

#ifdef OPENPOST_WITH_MPI
constexpr int kRowTag = 1;
constexpr int kDoneTag = 2;
#endif

}  // namespace

#ifdef OPENPOST_WITH_MPI

Ranks::Ranks(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) throw std::runtime_error("MPI does not give MPI_THREAD_SERIALIZED");
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  rank_ = static_cast<std::size_t>(rank);
  size_ = static_cast<std::size_t>(size);
  mpi_ = true;
}

Ranks::~Ranks() {
  if (mpi_) MPI_Finalize();
}

void Ranks::broadcast(std::vector<std::size_t>& values) const {
  if (!mpi_) return;
  unsigned long long count = values.size();
  MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<unsigned long long> data(values.begin(), values.end());
  data.resize(count);
  MPI_Bcast(data.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  values.assign(data.begin(), data.end());
}

void Ranks::send_row(const std::string& line) const {
  MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kRowTag, MPI_COMM_WORLD);
}

void Ranks::send_done() const {
  if (mpi_ && rank_ != 0) MPI_Send(nullptr, 0, MPI_CHAR, 0, kDoneTag, MPI_COMM_WORLD);
}

void Ranks::receive_rows(const std::function<void(std::string)>& take, bool until_all_done) {
  if (!mpi_ || size_ == 1) return;
  for (;;) {
    if (until_all_done && done_ + 1 == size_) return;
    MPI_Status status;
    int waiting = 0;
    if (until_all_done) {
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    } else {
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) return;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string line(static_cast<std::size_t>(length), '\0');
    MPI_Recv(line.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kDoneTag)
      ++done_;
    else
      take(std::move(line));
  }
}

#else

Ranks::Ranks([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
  if (launched_by_mpi())
    throw std::runtime_error("this openpost was built without MPI (install libopenmpi-dev and build again), "
                             "but it was launched by mpirun");
}
Ranks::~Ranks() = default;
void Ranks::broadcast([[maybe_unused]] std::vector<std::size_t>& values) const {}
void Ranks::send_row([[maybe_unused]] const std::string& line) const {}
void Ranks::send_done() const {}
void Ranks::receive_rows([[maybe_unused]] const std::function<void(std::string)>& take,
                         [[maybe_unused]] bool until_all_done) {}

#endif

}  // namespace openpost::app
