#pragma once

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace bijam {

// While alive, the thread treats subnormal doubles as zero (x86: MXCSR's FTZ and
// DAZ bits), and restores its previous mode when destroyed. Under damping the
// velocity of a disk without contacts decays geometrically, c^k v, into the
// subnormal range (below 2.2e-308), where every multiplication takes a
// microcode assist of about a hundred cycles: overdamped runs at delta = 0.1
// were five times slower per step than paper-damped ones for that reason alone.
// A subnormal velocity moves no disk (dt v is below half an ulp of any position),
// so flushing it changes no position, force or observable.
class DenormalsAsZero {
public:
#if defined(__SSE2__)
  DenormalsAsZero() : saved_(_mm_getcsr()) {
    _mm_setcsr(saved_ | flush_to_zero | denormals_are_zero);
  }
  ~DenormalsAsZero() {
    _mm_setcsr(saved_);
  }
#else
  DenormalsAsZero() = default;
#endif
  DenormalsAsZero(const DenormalsAsZero&) = delete;
  DenormalsAsZero& operator=(const DenormalsAsZero&) = delete;

private:
#if defined(__SSE2__)
  static constexpr unsigned flush_to_zero = 0x8000;
  static constexpr unsigned denormals_are_zero = 0x0040;
  unsigned saved_;
#endif
};

} // namespace bijam
