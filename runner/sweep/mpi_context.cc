#include "runner/sweep/mpi_context.h"

#include <cstdlib>
#include <stdexcept>

#ifdef FINWING_HAVE_MPI
// The C API only (no deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace finwing::sweep {
namespace {

MpiContext& MutableMpi() {
  static MpiContext context;
  return context;
}

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

}  // namespace

const MpiContext& Mpi() { return MutableMpi(); }

#ifdef FINWING_HAVE_MPI

MpiSession::MpiSession() {
  int already = 0;
  MPI_Initialized(&already);
  if (already || !LaunchedByMpi()) return;
  MPI_Init(nullptr, nullptr);
  initialized_ = true;
  MpiContext& c = MutableMpi();
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
}

MpiSession::~MpiSession() {
  if (!initialized_) return;
  MPI_Finalize();
  MpiContext& c = MutableMpi();
  c.rank_ = 0;
  c.size_ = 1;
}

void MpiContext::Send(int to, int tag, const std::string& text) const {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag,
           MPI_COMM_WORLD);
}

namespace {
int ReceiveImpl(int from, int& tag, std::string& text) {
  MPI_Status status;
  MPI_Probe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  text.assign(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG,
           MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  tag = status.MPI_TAG;
  return status.MPI_SOURCE;
}
}  // namespace

int MpiContext::Receive(int& tag, std::string& text) const {
  return ReceiveImpl(MPI_ANY_SOURCE, tag, text);
}

void MpiContext::ReceiveFrom(int from, int& tag, std::string& text) const {
  ReceiveImpl(from, tag, text);
}

#else

MpiSession::MpiSession() {
  if (LaunchedByMpi() && std::getenv("OMPI_COMM_WORLD_SIZE") &&
      std::atoi(std::getenv("OMPI_COMM_WORLD_SIZE")) > 1) {
    throw std::runtime_error(
        "started by mpirun, but this finwing was built without MPI "
        "(FINWING_MPI=OFF); every rank would run the whole sweep");
  }
}
MpiSession::~MpiSession() = default;
void MpiContext::Send(int, int, const std::string&) const {
  throw std::logic_error("MPI not built");
}
int MpiContext::Receive(int&, std::string&) const {
  throw std::logic_error("MPI not built");
}
void MpiContext::ReceiveFrom(int, int&, std::string&) const {
  throw std::logic_error("MPI not built");
}

#endif

}  // namespace finwing::sweep
