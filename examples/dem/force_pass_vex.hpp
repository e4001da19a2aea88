#pragma once
// Pass 1 of the driver's force loop (force_pass.hpp) on the VEX (AVX) encoding of the same SSE2
// arithmetic, chosen once per run by rollkin::detail::vex_encoding() (the CPU has AVX and
// ROLLKIN_SIMD is not `generic`), as the LAMMPS pair style's compute() does (docs/pair-style.md
// "Cost"). The same operations in the same order, so the same bits (docs/contact-law.md "The
// driver's step").
#include "force_pass.hpp"

#include <rollkin/detail/batch_simd.hpp>

#include <cstddef>

namespace dem {

/// RowsPass::run compiled for target "avx" (no FMA): a free function, since GCC ignores a
/// target attribute on a member template's definition; `flatten` inlines the pass and all it
/// calls (the law included) into this clone, so none of it runs the SSE2 copy.
template <int Dim, bool Diag, bool OnlyCandidates, bool Ellipses, bool Off>
ROLLKIN_TARGET_VEX __attribute__((flatten)) void rows_pass_vex(
    RowsPass<Dim>& pass, std::size_t i0, std::size_t i1, const Mat<Dim>& L, const Vec<Dim>* shift,
    typename RowsPass<Dim>::BlockSums& out) {
  pass.template run<Diag, OnlyCandidates, Ellipses, Off>(i0, i1, L, shift, out);
}

/// Pass 1 over the rows [i0, i1): the VEX clone if `vex` (vex_encoding(), read once per
/// evaluation), else the generic code.
template <bool Diag, bool OnlyCandidates, bool Ellipses = false, bool Off = false, int Dim>
inline void run_rows(RowsPass<Dim>& pass, bool vex, std::size_t i0, std::size_t i1,
                     const Mat<Dim>& L, const Vec<Dim>* shift,
                     typename RowsPass<Dim>::BlockSums& out) {
#if ROLLKIN_SIMD_DISPATCH
  if (vex) {
    rows_pass_vex<Dim, Diag, OnlyCandidates, Ellipses, Off>(pass, i0, i1, L, shift, out);
    return;
  }
#else
  (void)vex;
#endif
  pass.template run<Diag, OnlyCandidates, Ellipses, Off>(i0, i1, L, shift, out);
}

}  // namespace dem
