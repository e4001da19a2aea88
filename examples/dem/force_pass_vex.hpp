#pragma once
// Pass 1 of the driver's force loop (force_pass.hpp) on the VEX (AVX) encoding of the same SSE2
// arithmetic, or (g++) on the EVEX (AVX-512VL) encoding of it, chosen once per run by
// pass_encoding() (rollkin::detail::vex_encoding(): the CPU has AVX and ROLLKIN_SIMD is not
// `generic`; EVEX: the CPU has AVX-512 and ROLLKIN_SIMD is unset or `avx512`), as the LAMMPS
// pair style's compute() does (docs/pair-style.md "Cost"). The same operations in the same
// order, so the same bits (docs/performance-history.md, "contact-law-speed.md before the law in lanes", "The driver's step").
#include "force_pass.hpp"

#include <rollkin/detail/batch_simd.hpp>

#include <cstddef>

namespace dem {

/// The encodings pass 1 runs in: the same arithmetic, the same bits.
enum class PassEncoding { generic, vex, evex };

/// RowsPass::run compiled for target "avx" (no FMA): a free function, since GCC ignores a
/// target attribute on a member template's definition; `flatten` inlines the pass and all it
/// calls (the law included) into this clone, so none of it runs the SSE2 copy.
template <int Dim, bool Diag, bool OnlyCandidates, bool Ellipses, bool Off>
ROLLKIN_TARGET_VEX __attribute__((flatten)) void rows_pass_vex(
    RowsPass<Dim>& pass, std::size_t i0, std::size_t i1, const Mat<Dim>& L, const Vec<Dim>* shift,
    typename RowsPass<Dim>::BlockSums& out) {
  pass.template run<Diag, OnlyCandidates, Ellipses, Off>(i0, i1, L, shift, out);
}

#if ROLLKIN_SIMD_DISPATCH && defined(__GNUC__) && !defined(__clang__)
#define DEM_PASS_EVEX 1
/// The same for target "avx512f,avx512vl" (g++ only): the same SSE2 operations on 32 vector
/// registers instead of 16, fewer spills (0.99 x the VEX clone's time on seed-3d with rolling,
/// docs/driver.md). AVX-512F brings FMA, so contraction is off in this clone (fp-contract=off:
/// g++ decides it per function, after inlining); clang contracts in its front end, hence
/// g++ only.
template <int Dim, bool Diag, bool OnlyCandidates, bool Ellipses, bool Off>
__attribute__((target("avx512f,avx512vl"), flatten, optimize("fp-contract=off"))) void
rows_pass_evex(RowsPass<Dim>& pass, std::size_t i0, std::size_t i1, const Mat<Dim>& L,
               const Vec<Dim>* shift, typename RowsPass<Dim>::BlockSums& out) {
  pass.template run<Diag, OnlyCandidates, Ellipses, Off>(i0, i1, L, shift, out);
}
#else
#define DEM_PASS_EVEX 0
#endif

/// The widest encoding this build, CPU and ROLLKIN_SIMD allow (read once per evaluation).
inline PassEncoding pass_encoding() {
  if (!rollkin::detail::vex_encoding()) return PassEncoding::generic;
  if (DEM_PASS_EVEX &&
      rollkin::detail::resolve_simd_path(rollkin::SimdPath::automatic) == rollkin::SimdPath::avx512)
    return PassEncoding::evex;
  return PassEncoding::vex;
}

/// Pass 1 over the rows [i0, i1) in encoding `enc` (pass_encoding(), or a narrower one).
template <bool Diag, bool OnlyCandidates, bool Ellipses = false, bool Off = false, int Dim>
inline void run_rows(RowsPass<Dim>& pass, PassEncoding enc, std::size_t i0, std::size_t i1,
                     const Mat<Dim>& L, const Vec<Dim>* shift,
                     typename RowsPass<Dim>::BlockSums& out) {
#if DEM_PASS_EVEX
  if (enc == PassEncoding::evex) {
    rows_pass_evex<Dim, Diag, OnlyCandidates, Ellipses, Off>(pass, i0, i1, L, shift, out);
    return;
  }
#endif
#if ROLLKIN_SIMD_DISPATCH
  if (enc != PassEncoding::generic) {
    rows_pass_vex<Dim, Diag, OnlyCandidates, Ellipses, Off>(pass, i0, i1, L, shift, out);
    return;
  }
#else
  (void)enc;
#endif
  pass.template run<Diag, OnlyCandidates, Ellipses, Off>(i0, i1, L, shift, out);
}

}  // namespace dem
