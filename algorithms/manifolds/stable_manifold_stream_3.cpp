// See stable_manifold_stream_3.h.
#include "flowcert/algorithms/manifolds/stable_manifold_stream_3.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace flowcert {

void for_each_stable_manifold_3(const PointSet& sites, const DelaunayComplex& complex,
                                const std::vector<Simplex>& critical, unsigned threads,
                                const StableManifoldVisitor& visit,
                                const std::function<void(std::size_t done)>& progress,
                                const StableManifoldVisitor& unlocked_visit) {
  if (sites.dimension() != 3) throw std::invalid_argument("for_each_stable_manifold_3: the sites must lie in R³");
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, critical.size())));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex lock;
  std::exception_ptr failure;
  std::size_t done = 0;
  auto work = [&] {
    const Kernel kernel(sites);
    // the pieces' bounding planes are computed here, on the worker: visitors query each piece
    // several times (the critical points and probes in its cell), under the lock
    const InflowOptions options;
    try {
      for (std::size_t i = next++; i < critical.size() && !stop; i = next++) {
        const StableManifold3 manifold = stable_manifold_3(kernel, complex, critical[i], options);
        if (unlocked_visit) unlocked_visit(i, manifold);
        const std::lock_guard<std::mutex> guard(lock);
        if (stop) break;
        visit(i, manifold);
        ++done;
        if (progress) progress(done);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> guard(lock);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
    for (std::thread& w : workers) w.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace flowcert
