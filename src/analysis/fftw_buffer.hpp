#pragma once
// FFTW buffers for the analysis layer's transforms (private to src/analysis). Plans are
// made with FFTW_ESTIMATE on fftw_malloc'd (aligned) buffers, so that the same input gives
// the same bits on every run.
#include <fftw3.h>

#include <cstddef>
#include <memory>
#include <new>

namespace granwave::analysis_detail {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

template <class T>
using FftwBuffer = std::unique_ptr<T[], FftwFree>;

template <class T>
FftwBuffer<T> fftw_buffer(std::size_t n) {
  auto* p = static_cast<T*>(fftw_malloc(sizeof(T) * (n == 0 ? 1 : n)));
  if (p == nullptr) throw std::bad_alloc();
  return FftwBuffer<T>(p);
}

}  // namespace granwave::analysis_detail
