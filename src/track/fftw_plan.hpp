#pragma once
// FFTW3 helpers: the planner is not thread-safe (FFTW manual §5.4), execution is.

#include <cstddef>
#include <mutex>

#include <fftw3.h>

#include "frate/errors.hpp"

namespace frate::detail {

/// The one lock around FFTW's planner (plan creation and destruction).
inline std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

/// An FFTW-aligned array, freed on scope exit.
template <typename T>
class FftwBuffer {
 public:
  explicit FftwBuffer(std::size_t n) : p_(static_cast<T*>(fftw_malloc(sizeof(T) * (n ? n : 1)))) {
    if (p_ == nullptr) throw Error("out of memory for an FFT buffer");
  }
  ~FftwBuffer() { fftw_free(p_); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  T* data() { return p_; }

 private:
  T* p_;
};

}  // namespace frate::detail
