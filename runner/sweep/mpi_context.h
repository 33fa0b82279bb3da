// MPI for the grid runner, when finwing is built with FINWING_MPI and the
// process was started by mpirun/srun (detected from the launcher's
// environment), so that a plain `finwing sweep` never initialises MPI.
#pragma once

#include <string>

namespace finwing::sweep {

class MpiContext {
 public:
  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // Point-to-point text messages (MPI builds only; tags are the runner's).
  void Send(int to, int tag, const std::string& text) const;
  // Receives from any rank; returns the sender and sets tag and text.
  int Receive(int& tag, std::string& text) const;
  // Receives from `from` with any tag.
  void ReceiveFrom(int from, int& tag, std::string& text) const;

 private:
  friend class MpiSession;
  int rank_ = 0;
  int size_ = 1;
};

// The process's MPI context (size 1 when MPI is not active).
const MpiContext& Mpi();

// Initialises MPI if launched by an MPI launcher; finalises on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool initialized_ = false;
};

}  // namespace finwing::sweep
