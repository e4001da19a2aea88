#pragma once
// The scalar types and dimensions the typed tests run on, as Catch2 type lists:
// ROLLKIN_TEST_CONFIGS for TEMPLATE_TEST_CASE_SIG's (S, D) pairs, ROLLKIN_TEST_SCALARS for
// TEMPLATE_TEST_CASE's scalar types. Every test runs on float and double in the ci preset; the
// asan preset compiles with ROLLKIN_TEST_FLOAT=0 (CMake option ROLLKIN_TEST_FLOAT=OFF), which
// keeps double only. The float and double instantiations are the same template code, so the
// sanitizers see every code path in double, and the sanitized build costs about half as much.
#ifndef ROLLKIN_TEST_FLOAT
#define ROLLKIN_TEST_FLOAT 1
#endif

#if ROLLKIN_TEST_FLOAT
#define ROLLKIN_TEST_CONFIGS (float, 2), (float, 3), (double, 2), (double, 3)
#define ROLLKIN_TEST_SCALARS float, double
#else
#define ROLLKIN_TEST_CONFIGS (double, 2), (double, 3)
#define ROLLKIN_TEST_SCALARS double
#endif

// The sanitized build (CMake option ROLLKIN_TEST_SANITIZED, the asan preset) runs the long seeded
// sweeps on a sixteenth of their inputs; the ci preset runs them whole.
#ifndef ROLLKIN_TEST_SANITIZED
#define ROLLKIN_TEST_SANITIZED 0
#endif
inline constexpr int rollkin_test_sweep_divisor = ROLLKIN_TEST_SANITIZED ? 16 : 1;
