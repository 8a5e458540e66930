// Session (candela/distributed.h): MPI's life in the process, the launcher check, and the two
// ways a rank's failure reaches every rank (a collective outcome before the work, MPI_Abort
// during it).
#include <candela/distributed.h>
#include <candela/error.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace candela::distributed {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

Session::Session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED)
    abort("this MPI does not allow calls from more than one thread (MPI_THREAD_SERIALIZED)");
}

Session::~Session() {
  MPI_Finalize();
}

std::string Session::first_error(const std::string& mine) const {
  const int me = mine.empty() ? size_ : rank_;
  int first = size_;
  MPI_Allreduce(&me, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return {};
  int length = int(mine.size());
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::vector<char> text(mine.begin(), mine.end());
  text.resize(size_t(length));
  MPI_Bcast(text.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  return std::string(text.begin(), text.end());
}

void Session::abort(const std::string& message) const {
  std::fprintf(stderr, "candela: rank %d: %s\n", rank_, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::exit(1);
}

}  // namespace candela::distributed
