#include "packing/loop_threads.hpp"

#include "packing/error.hpp"

#include <exception>
#include <fmt/format.h>
#include <omp.h>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace bijam {

namespace {
thread_local std::size_t threads_of_this_thread = 1;
} // namespace

std::size_t loop_threads() {
  return threads_of_this_thread;
}

LoopThreads::LoopThreads(std::size_t threads) : previous_(threads_of_this_thread) {
  if (threads < 1 || threads > max_loop_threads)
    throw InputError(fmt::format("threads = {} must lie in [1, {}]", threads, max_loop_threads));
  threads_of_this_thread = threads;
}

LoopThreads::~LoopThreads() {
  threads_of_this_thread = previous_;
}

namespace detail {

void run_on_threads(std::size_t threads, void (*work)(void*, std::size_t), void* context) {
#if defined(__SSE2__)
  const unsigned mode = _mm_getcsr();
#endif
  std::exception_ptr failure;
#pragma omp parallel num_threads(static_cast <int>(threads))
  {
    // OpenMP may start fewer threads than asked (a nested region gets one): each then does
    // every part whose number it is, modulo the team's size, so every part is done once.
    const auto first = static_cast<std::size_t>(omp_get_thread_num());
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
#if defined(__SSE2__)
    const unsigned own = _mm_getcsr();
    _mm_setcsr(mode);
#endif
    for (std::size_t t = first; t < threads; t += team) {
      try {
        work(context, t);
      } catch (...) {
#pragma omp critical(bijam_loop_failure)
        if (!failure)
          failure = std::current_exception();
      }
    }
#if defined(__SSE2__)
    _mm_setcsr(own);
#endif
  }
  if (failure)
    std::rethrow_exception(failure);
}

} // namespace detail

} // namespace bijam
