#pragma once
// Compile cost of the typed tests: the library's function templates for float/double x 2D/3D
// (with plain Eigen vectors and matrices as arguments) are instantiated once, in
// unit/instantiate_float.cpp and unit/instantiate_double.cpp, and declared `extern template`
// in every other test TU by this header, so that each TU no longer compiles its own copy
// (the instantiation of these kernels is most of a typed test TU's compile time). The tests
// call exactly the same functions; only where their code is generated changes. Inline
// helpers (ROLLKIN_INLINE) and calls with other argument types (Eigen expressions, autodiff
// scalars) are still instantiated where they are used.
//
// A TU that defines ROLLKIN_TEST_INSTANTIATE_DEFINITIONS before including this header gets no
// extern declarations and writes ROLLKIN_TEST_INSTANTIATE(, S, D) itself.
#include <rollkin/detail/instantiation_list.hpp>  // the list of <rollkin/extern.hpp>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/configs.hpp"

// The list (X is `extern` or empty; S the scalar): that of the library's opt-in instantiations
// (<rollkin/extern.hpp>) without its batched kernels (test_batch.cpp is also built alone, with
// -fopenmp and with -march=native).
#define ROLLKIN_TEST_INSTANTIATE(X, S) ROLLKIN_INSTANTIATIONS(X, S)

#ifndef ROLLKIN_TEST_INSTANTIATE_DEFINITIONS
#if ROLLKIN_TEST_FLOAT
ROLLKIN_TEST_INSTANTIATE(extern, float)
#endif
ROLLKIN_TEST_INSTANTIATE(extern, double)
#endif
