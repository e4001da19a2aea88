#pragma once
/// @file detail/sphere_kernels.hpp
/// @brief Internal (`detail`): the per-component arithmetic of the spheres/disks path (theory
/// §3.6, §3.7, §5, §6, §6.1) on plain arrays: the mid-overlap geometry, the objective core,
/// Type 3 and Type 2 in closed form, the robust basis and the mode coordinates (their checks:
/// sphere_checks.hpp). No Eigen expression inside, so that `SphereContact`'s measures
/// (spheres.hpp) and the batched kernels (batch_kernels.hpp) run exactly the same operations and
/// give bitwise the same results.


#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "../config.hpp"
#include "../contact.hpp"
#include "../curvature.hpp"
#include "../deformation.hpp"
#include "../modes.hpp"
#include "../motion.hpp"
#include "../rigid.hpp"
#include "../rolling.hpp"
#include "../status.hpp"
#include "../types.hpp"


ROLLKIN_BEGIN_NAMESPACE

namespace detail {

template <class S, int N>
using Arr = std::array<S, static_cast<std::size_t>(N)>;

/// The scalar data of a sphere contact (the members of `SphereContact`).
template <class S, int D>
struct SphereGeometry {
  Arr<S, D> x_p, x_q;  ///< centres
  Arr<S, D> n;         ///< unit normal, out of p
  Arr<S, D> r_p, r_q;  ///< lever arms x^c − x_p, x^c − x_q
  S rho_p, rho_q;      ///< radii
  S ell;               ///< |x_q − x_p|
  S reff;              ///< R* = ρpρq/(ρp+ρq)
  S coupling;          ///< ½(ρp−ρq)/(ρp+ρq), the sliding coupling of Type 3
};

/// A pair motion as plain arrays (the kernels' input).
template <class S, int D>
struct MotionArrays {
  Arr<S, D> du_p, du_q;
  Arr<S, rot_dim(D)> dth_p, dth_q;
};

template <class S, int N, class Derived>
ROLLKIN_INLINE Arr<S, N> to_arr(const Eigen::MatrixBase<Derived>& v) {
  Arr<S, N> a;
  for (int i = 0; i < N; ++i) a[static_cast<std::size_t>(i)] = v.coeff(i);
  return a;
}
template <class S, int D>
ROLLKIN_INLINE MotionArrays<S, D> motion_arrays(const PairMotion<S, D>& m) {
  return {to_arr<S, D>(m.du_p), to_arr<S, D>(m.du_q), to_arr<S, rot_dim(D)>(m.dth_p),
          to_arr<S, rot_dim(D)>(m.dth_q)};
}

template <class S, int N>
ROLLKIN_INLINE Eigen::Matrix<S, N, 1> to_vec(const Arr<S, N>& a) {
  if constexpr (N == 1) {
    return Eigen::Matrix<S, 1, 1>(a[0]);
  } else if constexpr (N == 2) {
    return vec_of<S>(a[0], a[1]);
  } else {
    static_assert(N == 3, "rollkin: to_vec is for 1- to 3-vectors");
    return vec_of<S>(a[0], a[1], a[2]);
  }
}

/// Whether `mul_add` fuses for S: where the target has a fused multiply-add instruction, which a
/// compiler may also contract a·b + c into (-ffp-contract=fast, GCC's default, or `on`).
template <class S>
inline constexpr bool kFusedMulAdd =
#if defined(__FP_FAST_FMA) || defined(__FMA__) || defined(__AVX2__) || defined(__ARM_FEATURE_FMA) || \
    defined(__aarch64__)
    std::is_same_v<S, double> || std::is_same_v<S, float>;
#else
    false;
#endif

/// a·b + c: one fused multiply-add where the target has one (kFusedMulAdd), else a·b + c rounded
/// twice (no FMA instruction for the compiler to contract into). Every multiply-add of the
/// kernels goes through it, so that no product is left for the compiler to contract in one
/// context and not in another: the per-contact functions and the vectorised batched kernels
/// round alike whatever -march and -ffp-contract (without it, AVX2/AVX-512 builds differed by
/// a few ulp).
template <class S>
ROLLKIN_INLINE S mul_add(const S& a, const S& b, const S& c) {
  if constexpr (kFusedMulAdd<S>) {
    return std::fma(a, b, c);
  } else {
    return a * b + c;
  }
}
/// a·b − c·d, with `mul_add`.
template <class S>
ROLLKIN_INLINE S diff_of_products(const S& a, const S& b, const S& c, const S& d) {
  return mul_add(a, b, S(-(c * d)));
}

/// w × r (3D), w perp(r) (2D), per component.
template <class S, int D>
ROLLKIN_INLINE Arr<S, D> cross_rv(const Arr<S, rot_dim(D)>& w, const Arr<S, D>& r) {
  if constexpr (D == 2) {
    return {-w[0] * r[1], w[0] * r[0]};
  } else {
    return {diff_of_products(w[1], r[2], w[2], r[1]), diff_of_products(w[2], r[0], w[0], r[2]),
            diff_of_products(w[0], r[1], w[1], r[0])};
  }
}
/// u + w × r (3D), u + w perp(r) (2D): in 2D each product is fused with its sum (`mul_add`).
template <class S, int D>
ROLLKIN_INLINE Arr<S, D> add_cross_rv(const Arr<S, D>& u, const Arr<S, rot_dim(D)>& w, const Arr<S, D>& r) {
  if constexpr (D == 2) {
    return {mul_add(S(-w[0]), r[1], u[0]), mul_add(w[0], r[0], u[1])};
  } else {
    const Arr<S, 3> x = cross_rv<S, 3>(w, r);
    return {u[0] + x[0], u[1] + x[1], u[2] + x[2]};
  }
}
/// a × b as a rotation (3D), (a × b)·e3 (2D).
template <class S, int D>
ROLLKIN_INLINE Arr<S, rot_dim(D)> cross_vv(const Arr<S, D>& a, const Arr<S, D>& b) {
  if constexpr (D == 2) {
    return {diff_of_products(a[0], b[1], a[1], b[0])};
  } else {
    return {diff_of_products(a[1], b[2], a[2], b[1]), diff_of_products(a[2], b[0], a[0], b[2]),
            diff_of_products(a[0], b[1], a[1], b[0])};
  }
}
template <class S, int N>
ROLLKIN_INLINE S dot(const Arr<S, N>& a, const Arr<S, N>& b) {
  S s = a[0] * b[0];
  for (std::size_t i = 1; i < static_cast<std::size_t>(N); ++i) s = mul_add(a[i], b[i], s);
  return s;
}

/// R* and the sliding coupling from the radii: one division.
template <class S, int D>
ROLLKIN_INLINE void sphere_radii(SphereGeometry<S, D>& g) {
  const S inv_sum = S(1) / (g.rho_p + g.rho_q);
  g.reff = g.rho_p * g.rho_q * inv_sum;
  g.coupling = S(0.5) * (g.rho_p - g.rho_q) * inv_sum;
}

/// |x_q − x_p|², the one square root of the geometry is taken by the caller (the batched kernels
/// take it for a whole block at once: a loop with a call to std::sqrt does not vectorise).
template <class S, int D>
ROLLKIN_INLINE S centre_distance2(const Arr<S, D>& x_p, const Arr<S, D>& x_q) {
  Arr<S, D> l;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) l[i] = x_q[i] - x_p[i];
  return dot<S, D>(l, l);
}

/// The mid-overlap geometry (see the file comment), given ell = sqrt(centre_distance2).
template <class S, int D>
ROLLKIN_INLINE SphereGeometry<S, D> sphere_geometry(const Arr<S, D>& x_p, const Arr<S, D>& x_q,
                                                    S rho_p, S rho_q, S ell) {
  SphereGeometry<S, D> g;
  g.x_p = x_p;
  g.x_q = x_q;
  g.rho_p = rho_p;
  g.rho_q = rho_q;
  g.ell = ell;
  const S inv = S(1) / ell;
  const S delta = (rho_p + rho_q) - ell;
  const S a_p = mul_add(S(-0.5), delta, rho_p), a_q = mul_add(S(-0.5), delta, rho_q);  // ρ − δ/2
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) {
    g.n[i] = (x_q[i] - x_p[i]) * inv;
    g.r_p[i] = a_p * g.n[i];
    g.r_q[i] = -(a_q * g.n[i]);
  }
  sphere_radii(g);
  return g;
}
template <class S, int D>
ROLLKIN_INLINE SphereGeometry<S, D> sphere_geometry(const Arr<S, D>& x_p, const Arr<S, D>& x_q,
                                                    S rho_p, S rho_q) {
  using std::sqrt;
  return sphere_geometry<S, D>(x_p, x_q, rho_p, rho_q, sqrt(centre_distance2<S, D>(x_p, x_q)));
}

/// The same with a contact point of the caller's.
template <class S, int D>
ROLLKIN_INLINE SphereGeometry<S, D> sphere_geometry_at(const Arr<S, D>& x_p, const Arr<S, D>& x_q,
                                                       S rho_p, S rho_q, const Arr<S, D>& x_c, S ell) {
  SphereGeometry<S, D> g;
  g.x_p = x_p;
  g.x_q = x_q;
  g.rho_p = rho_p;
  g.rho_q = rho_q;
  g.ell = ell;
  const S inv = S(1) / ell;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) {
    g.n[i] = (x_q[i] - x_p[i]) * inv;
    g.r_p[i] = x_c[i] - x_p[i];
    g.r_q[i] = x_c[i] - x_q[i];
  }
  sphere_radii(g);
  return g;
}
template <class S, int D>
ROLLKIN_INLINE SphereGeometry<S, D> sphere_geometry_at(const Arr<S, D>& x_p, const Arr<S, D>& x_q,
                                                       S rho_p, S rho_q, const Arr<S, D>& x_c) {
  using std::sqrt;
  return sphere_geometry_at<S, D>(x_p, x_q, rho_p, rho_q, x_c, sqrt(centre_distance2<S, D>(x_p, x_q)));
}

/// The objective core and the contact-point velocities (theory §2).
template <class S, int D>
struct SphereCore {
  Arr<S, D> dv_p, dv_q;  ///< material velocities at x^c
  Arr<S, D> d;           ///< du^def = dv^q − dv^p
  Arr<S, rot_dim(D)> w;  ///< dθ^rel
};

template <class S, int D>
ROLLKIN_INLINE SphereCore<S, D> sphere_core(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m) {
  SphereCore<S, D> c;
  c.dv_p = add_cross_rv<S, D>(m.du_p, m.dth_p, g.r_p);
  c.dv_q = add_cross_rv<S, D>(m.du_q, m.dth_q, g.r_q);
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) c.d[i] = c.dv_q[i] - c.dv_p[i];
  for (std::size_t i = 0; i < static_cast<std::size_t>(rot_dim(D)); ++i) c.w[i] = m.dth_q[i] - m.dth_p[i];
  return c;
}

/// P a = a − (n·a) n, given n·a.
template <class S, int D>
ROLLKIN_INLINE Arr<S, D> tangential(const Arr<S, D>& n, const Arr<S, D>& a, S na) {
  Arr<S, D> t;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) t[i] = mul_add(S(-na), n[i], a[i]);
  return t;
}

/// Type 3 (eq. 11) for spheres: R*(dθ^rel × n) + ½(ρp−ρq)/(ρp+ρq) P du^def, given n·du^def.
template <class S, int D>
ROLLKIN_INLINE Arr<S, D> sphere_type3(const SphereGeometry<S, D>& g, const SphereCore<S, D>& c, S dn) {
  const Arr<S, D> wxn = cross_rv<S, D>(c.w, g.n);
  const Arr<S, D> pd = tangential<S, D>(g.n, c.d, dn);
  Arr<S, D> u;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) u[i] = mul_add(g.reff, wxn[i], S(g.coupling * pd[i]));
  return u;
}

/// Contact travel [dr_p; dr_q] = Type 3 ± ½ du^def (theory §3.6), given Type 3 u.
template <class S, int D>
ROLLKIN_INLINE void sphere_travel(const Arr<S, D>& u, const SphereCore<S, D>& c, S* t) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) {
    t[i] = mul_add(S(0.5), c.d[i], u[i]);
    t[D + i] = mul_add(S(-0.5), c.d[i], u[i]);
  }
}

/// Type 2 vector (theory §3.7 with λ = n, h_i t_i summed to r^p × n), given n·du^def.
template <class S, int D>
ROLLKIN_INLINE Arr<S, D> sphere_type2(const SphereGeometry<S, D>& g, const SphereCore<S, D>& c, S dn) {
  const Arr<S, D> wxn = cross_rv<S, D>(c.w, g.n);
  const Arr<S, D> pd = tangential<S, D>(g.n, c.d, dn);
  const S a = dot<S, D>(g.r_p, g.n), b = dot<S, D>(g.r_q, g.n);
  const S inv_ell = S(1) / g.ell;
  const S k_roll = a * b * inv_ell, k_slide = S(0.5) * (a + b) * inv_ell;
  Arr<S, D> v;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) v[i] = diff_of_products(k_roll, wxn[i], k_slide, pd[i]);
  if constexpr (D == 3) {
    const Arr<S, 3> rxn = cross_vv<S, 3>(g.r_p, g.n);  // 0 for the mid-overlap point
    const S k_h = k_slide * dot<S, 3>(c.w, g.n);
    for (std::size_t i = 0; i < 3; ++i) v[i] = mul_add(S(-k_h), rxn[i], v[i]);
  }
  return v;
}

/// The robust basis of theory §6.1 (`tangent_basis`), per component, t1 and t2 (3D) or t1 (2D).
template <class S, int D>
struct SphereBasis {
  Arr<S, D> t1, t2;
};

/// The unnormalised t1 of the robust basis and its squared length (3D; 2D: t1 = perp(n), tt = 1).
template <class S, int D>
struct BasisSeed {
  Arr<S, D> t;
  S tt;
};

template <class S, int D>
ROLLKIN_INLINE BasisSeed<S, D> basis_seed(const Arr<S, D>& n) {
  BasisSeed<S, D> s;
  if constexpr (D == 2) {
    s.t = {-n[1], n[0]};
    s.tt = S(1);
  } else {
    using std::abs;
    const S a0 = abs(n[0]), a1 = abs(n[1]), a2 = abs(n[2]);
    const bool k0 = (a0 <= a1) & (a0 <= a2), k1 = !k0 & (a1 <= a2), k2 = !k0 & !k1;  // no && (branches)
    const S e0 = k0 ? S(1) : S(0), e1 = k1 ? S(1) : S(0), e2 = k2 ? S(1) : S(0);
    const S nk = k0 ? n[0] : (k1 ? n[1] : n[2]);  // n·e_k
    s.t = {mul_add(S(-nk), n[0], e0), mul_add(S(-nk), n[1], e1), mul_add(S(-nk), n[2], e2)};
    s.tt = dot<S, 3>(s.t, s.t);
  }
  return s;
}

/// The basis from its seed and norm = sqrt(seed.tt) (ignored in 2D).
template <class S, int D>
ROLLKIN_INLINE SphereBasis<S, D> basis_from_seed(const Arr<S, D>& n, const BasisSeed<S, D>& seed, S norm) {
  SphereBasis<S, D> b;
  if constexpr (D == 2) {
    (void)norm;
    b.t1 = seed.t;
    b.t2 = {S(0), S(0)};
  } else {
    const S inv = S(1) / norm;
    for (std::size_t i = 0; i < 3; ++i) b.t1[i] = seed.t[i] * inv;
    b.t2 = cross_vv<S, 3>(n, b.t1);
  }
  return b;
}

template <class S, int D>
ROLLKIN_INLINE SphereBasis<S, D> sphere_basis(const Arr<S, D>& n) {
  using std::sqrt;
  const BasisSeed<S, D> seed = basis_seed<S, D>(n);
  return basis_from_seed<S, D>(n, seed, D == 3 ? sqrt(seed.tt) : S(1));
}

template <class S, int D>
ROLLKIN_INLINE SphereBasis<S, D> sphere_basis(const TangentBasis<S, D>& basis) {
  SphereBasis<S, D> b;
  for (int i = 0; i < D; ++i) {
    b.t1[static_cast<std::size_t>(i)] = basis.matrix(i, 0);
    b.t2[static_cast<std::size_t>(i)] = D == 3 ? basis.matrix(i, D - 2) : S(0);
  }
  return b;
}

template <class S, int D>
ROLLKIN_INLINE TangentBasis<S, D> tangent_basis_of(const SphereBasis<S, D>& b) {
  TangentBasis<S, D> t;
  for (int i = 0; i < D; ++i) {
    t.matrix(i, 0) = b.t1[static_cast<std::size_t>(i)];
    if constexpr (D == 3) t.matrix(i, 1) = b.t2[static_cast<std::size_t>(i)];
  }
  return t;
}

/// The mode coordinates y (theory §6, layout of `Modes`) for compile-time options.
template <RollingCoordinates Rolling, RigidCoordinates Rigid, class S, int D>
ROLLKIN_INLINE void sphere_decompose(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>& b, S* y) {
  using M = Modes<S, D>;
  constexpr std::size_t d = static_cast<std::size_t>(D), r = static_cast<std::size_t>(rot_dim(D));
  const SphereCore<S, D> c = sphere_core(g, m);
  const S dn = dot<S, D>(g.n, c.d);
  y[M::i_normal] = dn;
  y[M::i_tangential] = dot<S, D>(b.t1, c.d);
  if constexpr (D == 2) {
    Arr<S, D> u;
    if constexpr (Rolling == RollingCoordinates::type3) {
      u = sphere_type3(g, c, dn);
    } else {
      u = cross_rv<S, D>(c.w, g.n);
    }
    y[M::i_rolling] = dot<S, D>(b.t1, u);
  } else {
    // The rolling coordinates without forming u (theory §6): t_i·P du^def = t_i·du^def, and with
    // t2 = n × t1, t1·(dθ^rel × n) = dθ^rel·t2 and t2·(dθ^rel × n) = −dθ^rel·t1.
    y[M::i_tangential + 1] = dot<S, D>(b.t2, c.d);
    const S wt1 = dot<S, 3>(c.w, b.t1), wt2 = dot<S, 3>(c.w, b.t2);
    if constexpr (Rolling == RollingCoordinates::type3) {
      y[M::i_rolling] = mul_add(g.reff, wt2, S(g.coupling * y[M::i_tangential]));
      y[M::i_rolling + 1] = diff_of_products(g.coupling, y[M::i_tangential + 1], g.reff, wt1);
    } else {
      y[M::i_rolling] = wt2;
      y[M::i_rolling + 1] = -wt1;
    }
    y[M::i_twist] = dot<S, 3>(c.w, g.n);
  }
  if constexpr (Rigid == RigidCoordinates::contact_mean) {
    for (std::size_t i = 0; i < d; ++i) y[M::i_translation + i] = S(0.5) * (c.dv_p[i] + c.dv_q[i]);
    for (std::size_t i = 0; i < r; ++i) y[M::i_rotation + i] = S(0.5) * (m.dth_p[i] + m.dth_q[i]);
  } else {
    // Option B (rigid.hpp): dΩ = l × (du^q − du^p)/ℓ² + (½(dθ^p+dθ^q)·l/ℓ²) l, dw_c = ½(du^p+du^q) + dΩ × (x^c − x^m)
    Arr<S, D> l, dq, xm;
    for (std::size_t i = 0; i < d; ++i) {
      l[i] = g.x_q[i] - g.x_p[i];
      dq[i] = m.du_q[i] - m.du_p[i];
      xm[i] = mul_add(S(-0.5), S(g.x_p[i] + g.x_q[i]), S(g.x_p[i] + g.r_p[i]));  // x^c − x^m
    }
    const S inv_ell2 = S(1) / dot<S, D>(l, l);
    Arr<S, rot_dim(D)> om = cross_vv<S, D>(l, dq);
    for (std::size_t i = 0; i < r; ++i) om[i] *= inv_ell2;
    if constexpr (D == 3) {
      Arr<S, 3> sth;
      for (std::size_t i = 0; i < 3; ++i) sth[i] = m.dth_p[i] + m.dth_q[i];
      const S k = S(0.5) * dot<S, 3>(sth, l) * inv_ell2;
      for (std::size_t i = 0; i < 3; ++i) om[i] = mul_add(k, l[i], om[i]);
    }
    const Arr<S, D> ox = cross_rv<S, D>(om, xm);
    for (std::size_t i = 0; i < d; ++i) y[M::i_translation + i] = mul_add(S(0.5), S(m.du_p[i] + m.du_q[i]), ox[i]);
    for (std::size_t i = 0; i < r; ++i) y[M::i_rotation + i] = om[i];
  }
}

/// `sphere_decompose` for run-time options: each of the four choices inlined (a call site with
/// constant options keeps only its own; no lambda, which GCC would not inline).
template <class S, int D>
ROLLKIN_INLINE void sphere_decompose(const DecompositionOptions& o, const SphereGeometry<S, D>& g,
                                     const MotionArrays<S, D>& m, const SphereBasis<S, D>& b, S* y) {
  using RC = RollingCoordinates;
  using GC = RigidCoordinates;
  if (o.rolling == RC::type1) {
    if (o.rigid == GC::branch)
      sphere_decompose<RC::type1, GC::branch>(g, m, b, y);
    else
      sphere_decompose<RC::type1, GC::contact_mean>(g, m, b, y);
  } else if (o.rigid == GC::branch) {
    sphere_decompose<RC::type3, GC::branch>(g, m, b, y);
  } else {
    sphere_decompose<RC::type3, GC::contact_mean>(g, m, b, y);
  }
}

/// The switch over the decomposition options for a caller that picks a compile-time kernel per
/// call (batch.hpp): f(integral_constant...) for the four choices. The per-contact functions use
/// the inlined `sphere_decompose(options, ...)` above instead (GCC keeps this lambda out of line).
template <class F>
ROLLKIN_INLINE decltype(auto) visit_options(const DecompositionOptions& o, F&& f) {
  using RC = RollingCoordinates;
  using GC = RigidCoordinates;
  if (o.rolling == RC::type1) {
    if (o.rigid == GC::branch) return f(std::integral_constant<RC, RC::type1>{}, std::integral_constant<GC, GC::branch>{});
    return f(std::integral_constant<RC, RC::type1>{}, std::integral_constant<GC, GC::contact_mean>{});
  }
  if (o.rigid == GC::branch) return f(std::integral_constant<RC, RC::type3>{}, std::integral_constant<GC, GC::branch>{});
  return f(std::integral_constant<RC, RC::type3>{}, std::integral_constant<GC, GC::contact_mean>{});
}

}  // namespace detail

ROLLKIN_END_NAMESPACE
