#pragma once
// A loop over independent items, forked over OpenMP threads only where it pays. A serial
// loop does not enter an OpenMP region at all: libgomp ends every region, even one of a single
// thread (an `if` clause that is false), with a futex wake-up, a system call that costs more
// than a small loop's body and that a run of a few lines makes thousands of times a second.

#include <exception>

namespace floatsweep::core {

/// f(k) for k in [0, count): on `threads` OpenMP threads (dynamic schedule) when `parallel`
/// and threads > 1 and count > 1, else in order on the caller's thread. The first exception
/// thrown is rethrown after the loop (an exception must not leave a parallel region).
template <typename F>
void parallel_for(int count, int threads, bool parallel, F&& f) {
  if (!parallel || threads <= 1 || count <= 1) {
    for (int k = 0; k < count; ++k) f(k);
    return;
  }
  std::exception_ptr failure;
#pragma omp parallel for num_threads(threads) schedule(dynamic)
  for (int k = 0; k < count; ++k) {
    try {
      f(k);
    } catch (...) {
#pragma omp critical(floatsweep_parallel_for_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace floatsweep::core
