#pragma once
// What the CPU can run, asked once. Kernels compiled for AVX2 + FMA (files named *_avx2.cpp,
// built with -mavx2 -mfma by cmake/seaway_module.cmake and ocean/CMakeLists.txt) are called
// only when this says yes, so the binaries still run on an x86-64 without them.

namespace seaway::core {

/// True when the CPU runs AVX2 and FMA (x86-64); false elsewhere.
bool cpu_has_avx2_fma();

}  // namespace seaway::core
