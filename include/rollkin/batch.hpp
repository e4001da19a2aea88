#pragma once
/// @file batch.hpp
/// @brief Batched sphere/disk kernels over a DEM code's own arrays: the particle arrays (x, v, ω,
/// radius) and a contact list (p, q), in AoS or SoA layout, viewed through `Eigen::Map`s without a
/// copy. Every kernel gives, for each contact, bitwise the result of the per-contact checked path
/// of spheres.hpp — `make_sphere_contact(x[p], x[q], ρ[p], ρ[q])`, then the measure on
/// `PairMotion{v[p], v[q], ω[p], ω[q]}` — with the status that path reports, and runs it
/// vectorised across contacts (blocks of `kBatchBlock`, plain loops the compiler vectorises),
/// optionally on several OpenMP threads (`Execution::threads`; compile with -fopenmp).
///
/// Outputs are W × count arrays (W values per contact): AoS, `Eigen::Map<Matrix<S, W, Dynamic>>`
/// (contact k's values contiguous), or SoA, `Eigen::Map<Matrix<S, W, Dynamic, RowMajor>>` (one
/// array per value). On a failed status the values are the fallback of the per-contact path (0).
///
/// Vector paths (`Execution::simd`, detail/batch_simd.hpp): by default the kernels run compiled
/// for the CPU's widest vector unit (AVX2 + FMA, AVX-512), chosen at run time; they agree with the
/// generic path to 16 ε times the contact's motion scale (docs/api.md) and are bitwise
/// reproducible. The bitwise identity below is the generic path's (`SimdPath::generic`).
///
/// Bitwise identity: each contact runs the same inlined per-component arithmetic as the
/// per-contact functions (detail/sphere_kernels.hpp), with every multiply-add written out as one
/// `mul_add` (a fused multiply-add where the target has one: x86-64 with FMA, e.g. -march=native
/// on Haswell or later, and AArch64; else a·b + c, which such a target cannot contract) and the
/// square roots correctly rounded on both paths (not Eigen's AVX-512 packet sqrt). So nothing is
/// left for the compiler to contract or approximate in one context and not the other. It holds
/// for float and double at -O1 to -O3, with or without -march=native (SSE2, AVX2 + FMA,
/// AVX-512), whatever -ffp-contract and EIGEN_FAST_MATH, for GCC and Clang (tests: test_batch.cpp,
/// also built with -march=native as batch_native), when the per-contact and the batched calls
/// are compiled with the same target flags: FMA or not is chosen at compile time, so a TU built
/// for FMA and one built without round differently. It does not hold under -ffast-math,
/// -fassociative-math or -Ofast (reassociation: the two then agree to rounding only).
///
/// Several measures of the same contacts: `batch::measures` (batch_measures.hpp) computes them in
/// one pass, with n and the tangent basis, each output bitwise its function below.
///
/// OpenMP: the kernels' definitions differ with and without -fopenmp, so compile every TU of one
/// program that instantiates a batched kernel with the same setting. On a machine shared with
/// other work, OMP_WAIT_POLICY=passive keeps idle threads from spinning.


#include <utility>

#include "detail/batch_kernels.hpp"
#include "batch_measures.hpp"
#include "detail/batch_runner.hpp"
#include "detail/batch_simd.hpp"
#include "batch_views.hpp"
#include "config.hpp"
#include "modes.hpp"
#include "status.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief The batched kernels (see the file comment). Each writes W values per contact into `out`
/// (an `Eigen::Map` W × count, AoS or SoA, or an `ArraySpan`) and, if `status` is not null, the
/// per-contact status into status[0 .. count).
namespace batch {

/// The vector path a batched call with `ex` runs (never `automatic`): `ex.simd`, ROLLKIN_SIMD or
/// the CPU's widest, lowered to one the CPU and compiler have (detail/batch_simd.hpp).
inline SimdPath simd_path(const Execution& ex = {}) { return detail::resolve_simd_path(ex.simd); }
/// Whether this CPU and build run path p (`generic` and `automatic` always do).
inline bool simd_supported(SimdPath p) { return p == SimdPath::automatic || detail::resolve_simd_path(p) == p; }

/// The 12-mode (6 in 2D) coordinates y of every contact (theory §6), on the robust basis
/// `tangent_basis(n)`: W = 12 (3D) or 6 (2D).
template <class S, int D, class I, class Out>
void decompose(const SphereBatch<S, D, I>& in, Out&& y, Status* status = nullptr,
               const DecompositionOptions& options = {}, const Execution& ex = {}) {
  detail::visit_options(options, [&](auto ro, auto ri) {
    detail::run_kernel<detail::DecomposeKernel<decltype(ro)::value, decltype(ri)::value>>(
        in, std::forward<Out>(y), status, ex);
  });
}
/// du^def (eq. 1): W = D.
template <class S, int D, class I, class Out>
void deformation(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr, const Execution& ex = {}) {
  detail::run_kernel<detail::DeformationKernel>(in, std::forward<Out>(out), status, ex);
}
/// n·du^def: W = 1.
template <class S, int D, class I, class Out>
void normal_deformation(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                        const Execution& ex = {}) {
  detail::run_kernel<detail::NormalDeformationKernel>(in, std::forward<Out>(out), status, ex);
}
/// Sliding P du^def: W = D.
template <class S, int D, class I, class Out>
void tangential_deformation(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                            const Execution& ex = {}) {
  detail::run_kernel<detail::TangentialDeformationKernel>(in, std::forward<Out>(out), status, ex);
}
/// dθ^rel (eq. 2): W = 3 (3D) or 1 (2D).
template <class S, int D, class I, class Out>
void relative_rotation(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                       const Execution& ex = {}) {
  detail::run_kernel<detail::RelativeRotationKernel>(in, std::forward<Out>(out), status, ex);
}
/// Type 1 rolling dθ^rel × n (eq. 5): W = D.
template <class S, int D, class I, class Out>
void rolling_type1_cross_n(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                           const Execution& ex = {}) {
  detail::run_kernel<detail::Type1CrossNKernel>(in, std::forward<Out>(out), status, ex);
}
/// Twist dθ^rel·n (eq. 6), 3D only: W = 1.
template <class S, int D, class I, class Out>
void twist(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr, const Execution& ex = {}) {
  static_assert(D == 3, "rollkin::batch::twist: there is no twist mode in 2D");
  detail::run_kernel<detail::TwistKernel>(in, std::forward<Out>(out), status, ex);
}
/// Type 3 rolling (eq. 11): W = D.
template <class S, int D, class I, class Out>
void rolling_type3(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                   const Execution& ex = {}) {
  detail::run_kernel<detail::Type3Kernel>(in, std::forward<Out>(out), status, ex);
}
/// Contact travel [dr_p; dr_q] (theory §3.6): W = 2D.
template <class S, int D, class I, class Out>
void contact_travel(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                    const Execution& ex = {}) {
  detail::run_kernel<detail::TravelKernel>(in, std::forward<Out>(out), status, ex);
}
/// Type 2 rolling vector (eqs. 8–10): W = D.
template <class S, int D, class I, class Out>
void rolling_type2_vector(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                          const Execution& ex = {}) {
  detail::run_kernel<detail::Type2Kernel>(in, std::forward<Out>(out), status, ex);
}
/// Option C rigid coordinates [dw_c; dΩ] (theory §5): W = D + R.
template <class S, int D, class I, class Out>
void rigid_coordinates(const SphereBatch<S, D, I>& in, Out&& out, Status* status = nullptr,
                       const Execution& ex = {}) {
  detail::run_kernel<detail::RigidKernel>(in, std::forward<Out>(out), status, ex);
}

}  // namespace batch

ROLLKIN_END_NAMESPACE
