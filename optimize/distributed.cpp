#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/optimize/distributed.hpp>
#include <pkmfe/solver/blas_threads.hpp>
#include <thread>
#ifdef PKMFE_WITH_MPI
#include <mpi.h>
#endif

namespace pkmfe {

namespace {

/// The designs [begin, end) of `xs` evaluated on `threads` threads (null evaluator: failed);
/// with fewer designs than threads, each design's sweep gets the spare ones.
std::vector<DesignEvaluation> evaluate_range(const DesignEvaluator* ev,
                                             const std::vector<std::vector<double>>& xs,
                                             std::size_t begin, std::size_t end, int threads) {
  const std::size_t n = end - begin;
  std::vector<DesignEvaluation> out(n);
  std::atomic<std::size_t> next{0};
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  const int per_design = std::max(1, threads / t);
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      if (ev != nullptr) {
        out[i] = ev->evaluate(xs[begin + i], per_design);
      } else {
        out[i].x = xs[begin + i];
        out[i].status = Status::failed;
        out[i].message = "process " + std::to_string(process_rank()) + " could not read the model";
      }
    }
  };
  std::vector<std::thread> pool;
  const ScopedBlasThreads blas(t);  // one BLAS thread per worker when t > 1
  for (int k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  return out;
}

#ifdef PKMFE_WITH_MPI

/// The first design index of rank `r`'s block of a batch of `n` designs on `p` ranks.
std::size_t block_begin(std::size_t n, int r, int p) {
  return n * static_cast<std::size_t>(r) / static_cast<std::size_t>(p);
}

/// Evaluations as MessagePack bytes (doubles as IEEE binary64, so bit for bit).
std::vector<std::uint8_t> pack(const std::vector<DesignEvaluation>& es) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : es)
    a.push_back({{"x", e.x},
                 {"s", static_cast<int>(e.status)},
                 {"m", e.message},
                 {"q", e.quantities},
                 {"v", e.violations},
                 {"f", e.feasible}});
  return nlohmann::json::to_msgpack(a);
}

void unpack(const std::uint8_t* data, std::size_t size, std::vector<DesignEvaluation>& out) {
  const nlohmann::json a = nlohmann::json::from_msgpack(data, data + size);
  for (const auto& j : a) {
    DesignEvaluation e;
    e.x = j.at("x").get<std::vector<double>>();
    e.status = static_cast<Status>(j.at("s").get<int>());
    e.message = j.at("m").get<std::string>();
    e.quantities = j.at("q").get<std::map<std::string, double>>();
    e.violations = j.at("v").get<std::vector<double>>();
    e.feasible = j.at("f").get<bool>();
    out.push_back(std::move(e));
  }
}

/// Rank 0 -> all: {kind, n, nx}: kind 1 a batch of n designs of nx variables follows, kind 0
/// the end (n: the exit code).
enum : long long { kRelease = 0, kBatch = 1 };

/// One batch on every rank: `xs` is rank 0's (the others receive it); the gathered evaluations
/// in batch order on rank 0, nothing elsewhere.
std::vector<DesignEvaluation> split_batch(const DesignEvaluator* ev,
                                          std::vector<std::vector<double>> xs, int threads,
                                          std::size_t n, std::size_t nx) {
  const int rank = process_rank(), p = process_count();
  std::vector<double> flat(n * nx);
  if (rank == 0)
    for (std::size_t i = 0; i < n; ++i) std::copy(xs[i].begin(), xs[i].end(), &flat[i * nx]);
  MPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  xs.assign(n, std::vector<double>(nx));
  for (std::size_t i = 0; i < n; ++i) std::copy(&flat[i * nx], &flat[i * nx] + nx, xs[i].begin());
  const auto mine =
      pack(evaluate_range(ev, xs, block_begin(n, rank, p), block_begin(n, rank + 1, p), threads));
  std::vector<DesignEvaluation> out;
  for (const auto& bytes : gather_bytes(mine)) unpack(bytes.data(), bytes.size(), out);
  return out;
}

bool g_joined = false;  ///< this process called MPI_Init (and must finalise)

/// Started by mpirun (OpenMPI, PMIx or MPICH's PMI set these): a program run on its own does
/// not initialise MPI, which would cost a second (OpenMPI starts a daemon for a singleton).
bool started_by_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

#endif

}  // namespace

#ifdef PKMFE_WITH_MPI

ProcessGroup::ProcessGroup(int& argc, char**& argv) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  int provided = 0;  // only the main thread calls MPI; the others evaluate designs
  if (!initialised && started_by_launcher() &&
      MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) == MPI_SUCCESS)
    g_joined = true;
}

ProcessGroup::~ProcessGroup() {
  if (g_joined) MPI_Finalize();
  g_joined = false;
}

int process_rank() {
  int r = 0;
  if (g_joined) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int process_count() {
  int n = 1;
  if (g_joined) MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::vector<std::uint8_t> broadcast_bytes(const std::vector<std::uint8_t>& bytes) {
  if (process_count() < 2) return bytes;
  unsigned long long size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<std::uint8_t> out = process_rank() == 0 ? bytes : std::vector<std::uint8_t>(size);
  MPI_Bcast(out.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD);
  return out;
}

std::vector<std::vector<std::uint8_t>> gather_bytes(const std::vector<std::uint8_t>& bytes) {
  const int rank = process_rank(), p = process_count();
  if (p < 2) return {bytes};
  int size = static_cast<int>(bytes.size());
  std::vector<int> sizes(p), offsets(p, 0);
  MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (int r = 1; r < p; ++r) offsets[r] = offsets[r - 1] + sizes[r - 1];
  std::vector<std::uint8_t> all(rank == 0 ? offsets[p - 1] + sizes[p - 1] : 0);
  MPI_Gatherv(bytes.data(), size, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  std::vector<std::vector<std::uint8_t>> out;
  if (rank == 0)
    for (int r = 0; r < p; ++r)
      out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + sizes[r]);
  return out;
}

std::vector<DesignEvaluation> evaluate_batch(const DesignEvaluator& evaluator,
                                             const std::vector<std::vector<double>>& xs,
                                             int threads) {
  if (process_count() < 2 || process_rank() != 0 || xs.empty())
    return evaluate_range(&evaluator, xs, 0, xs.size(), threads);
  long long header[3] = {kBatch, static_cast<long long>(xs.size()),
                         static_cast<long long>(xs.front().size())};
  MPI_Bcast(header, 3, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  return split_batch(&evaluator, xs, threads, xs.size(), xs.front().size());
}

int serve_batches(const DesignEvaluator* evaluator, int threads) {
  for (;;) {
    long long header[3] = {kRelease, 0, 0};
    MPI_Bcast(header, 3, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    if (header[0] == kRelease) return static_cast<int>(header[1]);
    split_batch(evaluator, {}, threads, static_cast<std::size_t>(header[1]),
                static_cast<std::size_t>(header[2]));
  }
}

void release_processes(int exit_code) {
  if (process_count() < 2 || process_rank() != 0) return;
  long long header[3] = {kRelease, exit_code, 0};
  MPI_Bcast(header, 3, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
}

#else

ProcessGroup::ProcessGroup(int&, char**&) {}
ProcessGroup::~ProcessGroup() = default;
int process_rank() { return 0; }
int process_count() { return 1; }
std::vector<std::uint8_t> broadcast_bytes(const std::vector<std::uint8_t>& bytes) { return bytes; }
std::vector<std::vector<std::uint8_t>> gather_bytes(const std::vector<std::uint8_t>& bytes) {
  return {bytes};
}

std::vector<DesignEvaluation> evaluate_batch(const DesignEvaluator& evaluator,
                                             const std::vector<std::vector<double>>& xs,
                                             int threads) {
  return evaluate_range(&evaluator, xs, 0, xs.size(), threads);
}

int serve_batches(const DesignEvaluator*, int) { return 0; }
void release_processes(int) {}

#endif

}  // namespace pkmfe
