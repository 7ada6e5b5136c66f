#pragma once
/// \file distributed.hpp
/// Batch evaluation of designs on threads and, in a build with MPI (CMake option
/// PKMFE_WITH_MPI), on the processes of `mpirun -np N pkmfe optimize` (docs/optimisation.md,
/// "On several machines"). Rank 0 runs the optimiser; each batch is split by index into N
/// contiguous blocks (rank r evaluates designs [r n / N, (r + 1) n / N)), each rank evaluates
/// its block on its threads, and the evaluations are gathered to rank 0 in batch order. A
/// design's evaluation is a pure function of the design (evaluate.hpp) and is sent bit for bit,
/// so the result does not depend on the number of processes or threads. The other ranks serve
/// batches until rank 0 releases them with its exit code. Without MPI there is one process.
///
/// The job's processes and two collectives on bytes (broadcast_bytes(), gather_bytes()) are
/// also what `mpirun -np N pkmfe sweep` shares its grid with (io/pipelines/sweep.hpp,
/// SweepProcesses): this is the only translation unit compiled with MPI, so the installed
/// library (pkmfe::io) does not depend on it.
#include <cstdint>
#include <pkmfe/optimize/evaluate.hpp>
#include <vector>

namespace pkmfe {

/// Joins the MPI job for the program's lifetime (MPI_Init, MPI_Finalize at destruction) when
/// the program was started by mpirun (its environment says so); does nothing in a build without
/// MPI or for a program started on its own (one process, no MPI start-up cost).
class ProcessGroup {
 public:
  ProcessGroup(int& argc, char**& argv);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
};

/// This process's rank in the job (0 without MPI).
int process_rank();
/// The number of processes of the job (1 without MPI).
int process_count();

/// Every rank calls it with its bytes; rank 0's are returned on every rank (the others'
/// arguments are ignored). The argument itself on one process.
std::vector<std::uint8_t> broadcast_bytes(const std::vector<std::uint8_t>& bytes);

/// Every rank calls it with its bytes; rank 0 gets each rank's, in rank order (the others get
/// nothing). {bytes} on one process.
std::vector<std::vector<std::uint8_t>> gather_bytes(const std::vector<std::uint8_t>& bytes);

/// The evaluations of designs `xs` (each one value per variable), in the order of `xs`: on
/// `threads` threads (>= 1) of each process, split over the processes when called on rank 0
/// of a job of several processes (the other ranks must be in serve_batches()).
std::vector<DesignEvaluation> evaluate_batch(const DesignEvaluator& evaluator,
                                             const std::vector<std::vector<double>>& xs,
                                             int threads);

/// Ranks > 0: evaluates the blocks of the batches rank 0 sends (with `evaluator` on `threads`
/// threads; a null evaluator, when this rank could not read the model, marks its designs
/// failed) until rank 0 calls release_processes(); returns the exit code rank 0 gave.
int serve_batches(const DesignEvaluator* evaluator, int threads);

/// Rank 0 of a job of several processes: ends the other ranks' serve_batches() with
/// `exit_code`. Nothing on one process.
void release_processes(int exit_code);

}  // namespace pkmfe
