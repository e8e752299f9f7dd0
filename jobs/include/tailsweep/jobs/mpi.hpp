// One run over several processes (mpirun, srun): rank 0 runs the sweep,
// writes the one file and the one journal, computes jobs on its own threads
// and hands the other ranks chunks of jobs, longest first; they compute
// each chunk on their threads and send the results back in the journal's
// encoding. Without TAILSWEEP_WITH_MPI, or in a process no MPI launcher
// started, there is one rank and nothing is initialised.
#pragma once

namespace tailsweep::jobs {

/// MPI for the life of the process (MPI_Init_thread .. MPI_Finalize),
/// initialised only when an MPI launcher started the process.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
};

/// Whether this build can run over MPI.
bool mpi_built();

/// Ranks of the running MPI session (1 without one).
int mpi_ranks();

/// A rank > 0: computes the chunks of jobs rank 0 hands out, on `threads`
/// threads (0: all cores), until rank 0 has no more.
void serve_jobs(int threads);

/// Ends every rank after a failure on this one (MPI_Abort); returns
/// without an MPI session of several ranks.
void abort_ranks(int status);

}  // namespace tailsweep::jobs
