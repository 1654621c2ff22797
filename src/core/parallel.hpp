#pragma once
// The one parallel primitive: the only place that names OpenMP.
// Static scheduling gives each index to the same thread whatever the load, and every loop
// body writes only its own index, so results do not depend on the thread count.

#include <omp.h>

#include <cstddef>

namespace freshflow {

/// Calls body(i) for every i in [0, n), in parallel. One index, or one thread, runs the plain
/// loop: an OpenMP region costs a futex wake-up even for a team of one (about 300 regions a
/// step of the Krylov solvers; 10 % of a small 2D case's run on one thread, by perf).
template <class Body>
void for_each_index(std::size_t n, Body&& body) {
  if (n <= 1 || omp_get_max_threads() == 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) body(static_cast<std::size_t>(i));
}

/// Sets the number of threads every later loop uses (`--threads N`); 0 keeps the default.
inline void set_thread_count(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

/// True inside a parallel loop: a loop there runs on its own thread (no nested team).
inline bool in_parallel_loop() {
  return omp_in_parallel() != 0;
}

inline int thread_count() {
  return omp_get_max_threads();
}

}  // namespace freshflow
