// Unit file of batch.hpp: every batched kernel gives, for every contact, bitwise the value and
// the status of the per-contact checked path of spheres.hpp (make_sphere_contact, then the
// measure), whatever the layout of the particle arrays (AoS, SoA, strided inside a particle
// struct), of the contact list and of the output (AoS, SoA), with and without image shifts, and
// whatever the thread count (also built with OpenMP as rollkin_batch_openmp_tests), on the
// generic vector path; the other paths (SimdPath) agree with it to 16 ulp and are bitwise
// reproducible. Bad lanes (zero radius, coincident centres, NaN, overflow) get the per-contact
// status and the value 0.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <tuple>
#include <type_traits>
#include <vector>

#include "support/catch.hpp"
#include "support/random_geometry.hpp"

// The (S, D) configurations: ROLLKIN_TEST_CONFIGS, or, in the -march=native build of this file
// (rollkin_batch_native_tests, tests/CMakeLists.txt), one per scalar type, for compile time: 2D
// float (its sums of products are where contraction differed) and 3D double (the DEM case).
#if ROLLKIN_BATCH_TEST_NATIVE
#define ROLLKIN_BATCH_TEST_CONFIGS (float, 2), (double, 3)
#else
#define ROLLKIN_BATCH_TEST_CONFIGS ROLLKIN_TEST_CONFIGS
#endif

namespace {

/// A seeded particle system in AoS arrays and a contact list with bad lanes mixed in.
template <class S, int D>
struct System {
  static constexpr int R = rk::rot_dim(D);
  int np = 0, nc = 0;
  std::vector<S> x, v, w, radius;  // D, D, R, 1 per particle
  std::vector<int> p, q;
  std::vector<S> shift_x, shift_v;  // D per contact

  explicit System(std::uint64_t seed, int n_particles = 120, int n_contacts = 64 * 4 + 23)
      : np(n_particles), nc(n_contacts) {
    Rng g(seed);
    for (int i = 0; i < np; ++i) {
      for (int c = 0; c < D; ++c) x.push_back(S(3.0 * g.uniform()));
      for (int c = 0; c < D; ++c) v.push_back(S(g.uniform()));
      for (int c = 0; c < R; ++c) w.push_back(S(g.uniform()));
      radius.push_back(S(1.25 + 0.75 * g.uniform()));
    }
    const S nan = std::numeric_limits<S>::quiet_NaN(), mx = std::numeric_limits<S>::max();
    radius[3] = S(0);                   // invalid_size
    x[std::size_t(D * 5 + D - 1)] = nan;  // non_finite_input (contact)
    w[std::size_t(R * 7)] = nan;          // non_finite_input (motion)
    v[std::size_t(D * 9)] = mx;           // 9 and 10: du^q − du^p overflows
    v[std::size_t(D * 10)] = -mx;
    for (int k = 0; k < nc; ++k) {
      const int a = static_cast<int>((g.uniform() + 1.0) * 0.5 * np) % np;
      const int b = (a + 1 + static_cast<int>((g.uniform() + 1.0) * 0.5 * (np - 1)) % (np - 1)) % np;
      p.push_back(a);
      q.push_back(b);
      for (int c = 0; c < D; ++c) shift_x.push_back(S(g.uniform() > 0.5 ? 6 : 0));
      for (int c = 0; c < D; ++c) shift_v.push_back(S(0.1 * g.uniform()));
    }
    const int bad[][2] = {{3, 4}, {5, 6}, {7, 8}, {9, 10}, {11, 11}, {12, 3}, {6, 5}};
    for (std::size_t i = 0; i < std::size(bad) && 13 * i + 1 < std::size_t(nc); ++i) {
      const std::size_t k = 13 * i + 1;
      p[k] = bad[i][0];
      q[k] = bad[i][1];
      for (int c = 0; c < D; ++c) shift_x[D * k + std::size_t(c)] = S(0);
    }
  }

  template <int N>
  static Eigen::Map<const rk::Vec<S, N>> at(const std::vector<S>& a, int i) {
    return Eigen::Map<const rk::Vec<S, N>>(a.data() + N * i);
  }
};

template <class S, int W>
struct Result {
  std::vector<S> y;  // AoS, W per contact
  std::vector<rk::Status> status;
};

/// The per-contact checked path for contact k: make_sphere_contact, then `measure`.
template <int W, class S, int D, class Measure>
Result<S, W> per_contact(const System<S, D>& s, bool shifts, Measure&& measure) {
  constexpr int R = rk::rot_dim(D);
  Result<S, W> r{std::vector<S>(std::size_t(W * s.nc), S(0)), std::vector<rk::Status>(std::size_t(s.nc))};
  for (int k = 0; k < s.nc; ++k) {
    const int a = s.p[std::size_t(k)], b = s.q[std::size_t(k)];
    rk::Vec<S, D> xq = System<S, D>::template at<D>(s.x, b), vq = System<S, D>::template at<D>(s.v, b);
    if (shifts) {
      xq += System<S, D>::template at<D>(s.shift_x, k);
      vq += System<S, D>::template at<D>(s.shift_v, k);
    }
    const auto c = rk::make_sphere_contact(System<S, D>::template at<D>(s.x, a), xq, s.radius[std::size_t(a)],
                                           s.radius[std::size_t(b)]);
    S* y = r.y.data() + W * k;
    if (!c.ok()) {
      r.status[std::size_t(k)] = c.status();
      continue;
    }
    const rk::PairMotion<S, D> m{System<S, D>::template at<D>(s.v, a), vq, System<S, D>::template at<R>(s.w, a),
                                 System<S, D>::template at<R>(s.w, b)};
    r.status[std::size_t(k)] = measure(c.value(), m, y);
  }
  return r;
}

/// A measure without a status of its own: non_finite_input for a non-finite motion, then
/// non_finite_result if the value overflowed (value 0 on both), as batch.hpp documents.
/// `value()` is evaluated for a finite motion only: the unchecked per-contact functions assert
/// one in debug builds.
template <class F, class S>
rk::Status plain(F&& value, bool motion_finite, S* y) {
  if (!motion_finite) return rk::Status::non_finite_input;
  const Eigen::VectorXd f = rk::check::flatten(value());
  if (!f.allFinite()) return rk::Status::non_finite_result;
  for (Eigen::Index i = 0; i < f.size(); ++i) y[i] = S(f(i));
  return rk::Status::ok;
}
template <class S, int D>
rk::Status checked(const rk::Checked<rk::Modes<S, D>>& modes, S* y) {
  for (int i = 0; i < rk::motion_dim(D); ++i) y[i] = modes.value_or_fallback().y(i);
  return modes.status();
}
template <class V, class S>
rk::Status checked(const V& value, S* y) {
  const Eigen::VectorXd f = rk::check::flatten(value.value_or_fallback());
  for (Eigen::Index i = 0; i < f.size(); ++i) y[i] = S(f(i));
  return value.status();
}

/// [dw_c; dΩ] and [dr_p; dr_q] as one vector each (the batch's layout).
template <class S, int D>
Eigen::Matrix<S, D + rk::rot_dim(D), 1> rigid_vector(const rk::SphereContact<S, D>& c, const rk::PairMotion<S, D>& m) {
  const auto r = rk::rigid_coordinates(c, m);
  Eigen::Matrix<S, D + rk::rot_dim(D), 1> v;
  v << r.dw_c, r.dOmega;
  return v;
}
template <class S, int D>
rk::Checked<Eigen::Matrix<S, 2 * D, 1>> travel_vector(const rk::SphereContact<S, D>& c, const rk::PairMotion<S, D>& m) {
  const auto t = rk::contact_travel(c, m);
  Eigen::Matrix<S, 2 * D, 1> v;
  v << t.value_or_fallback().dr_p, t.value_or_fallback().dr_q;
  return {v, t.status()};
}

/// Counts of bitwise differences between a batch result (in a W × nc output of any layout) and
/// the per-contact result.
template <int W, class S, class Out>
int differences(const Result<S, W>& ref, const Out& out, const std::vector<rk::Status>& status) {
  int bad = 0;
  for (Eigen::Index k = 0; k < out.cols(); ++k) {
    if (status[std::size_t(k)] != ref.status[std::size_t(k)]) ++bad;
    for (int c = 0; c < W; ++c) {
      const S a = out(c, k), b = ref.y[std::size_t(W * k + c)];
      if (std::memcmp(&a, &b, sizeof(S)) != 0) {
        if (bad < 3) UNSCOPED_INFO("contact " << k << " value " << c << ": " << a << " vs " << b);
        ++bad;
      }
    }
  }
  return bad;
}

/// Runs `run(batch, out, status, execution)` on every input layout × output layout × thread
/// count and compares with the per-contact path `measure`.
template <int W, class S, int D, class Run, class Measure>
void check_kernel(const System<S, D>& s, Run&& run, Measure&& measure, bool shifts = false) {
  constexpr int R = rk::rot_dim(D);
  const Result<S, W> ref = per_contact<W>(s, shifts, measure);
  const Eigen::Index np = s.np, nc = s.nc;
  // AoS: D × np column-major maps of the vectors.
  using MX = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;
  using MW = Eigen::Map<const Eigen::Matrix<S, R, Eigen::Dynamic>>;
  using MS = Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>;
  using MI = Eigen::Map<const Eigen::VectorXi>;
  const auto aos = rk::sphere_batch(MX(s.x.data(), D, np), MX(s.v.data(), D, np), MW(s.w.data(), R, np),
                                    MS(s.radius.data(), np), MI(s.p.data(), nc), MI(s.q.data(), nc));
  // SoA: row-major copies (one array per component).
  const Eigen::Matrix<S, D, Eigen::Dynamic, Eigen::RowMajor> xs = MX(s.x.data(), D, np), vs = MX(s.v.data(), D, np);
  const Eigen::Matrix<S, R, Eigen::Dynamic, Eigen::RowMajor> ws = MW(s.w.data(), R, np);
  const auto soa = rk::sphere_batch(xs, vs, ws, MS(s.radius.data(), np), MI(s.p.data(), nc), MI(s.q.data(), nc));
  // Strided: one struct per particle {x, v, w, radius, pad}, and the contact list as pairs.
  constexpr int st = 2 * D + R + 2;
  // At least one record and one pair, so that the maps' offsets never apply to a null pointer
  // (an empty batch maps zero columns of them).
  std::vector<S> parts(std::size_t(st * std::max<Eigen::Index>(np, 1)));
  for (Eigen::Index i = 0; i < np; ++i) {
    S* o = parts.data() + st * i;
    for (int c = 0; c < D; ++c) o[c] = s.x[std::size_t(D * i + c)], o[D + c] = s.v[std::size_t(D * i + c)];
    for (int c = 0; c < R; ++c) o[2 * D + c] = s.w[std::size_t(R * i + c)];
    o[2 * D + R] = s.radius[std::size_t(i)];
  }
  std::vector<int> pairs(std::size_t(2 * std::max<Eigen::Index>(nc, 1)));
  for (Eigen::Index k = 0; k < nc; ++k) {
    pairs[std::size_t(2 * k)] = s.p[std::size_t(k)];
    pairs[std::size_t(2 * k + 1)] = s.q[std::size_t(k)];
  }
  using Outer = Eigen::OuterStride<>;
  using Inner = Eigen::InnerStride<>;
  // ω: R × np with outer stride st; for R = 1 (2D) a row vector, whose stride is the inner one.
  using WStride = std::conditional_t<R == 1, Inner, Outer>;
  const auto strided = rk::sphere_batch(
      Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>, 0, Outer>(parts.data(), D, np, Outer(st)),
      Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>, 0, Outer>(parts.data() + D, D, np, Outer(st)),
      Eigen::Map<const Eigen::Matrix<S, R, Eigen::Dynamic>, 0, WStride>(parts.data() + 2 * D, R, np, WStride(st)),
      Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>, 0, Inner>(parts.data() + 2 * D + R, np, Inner(st)),
      Eigen::Map<const Eigen::VectorXi, 0, Eigen::InnerStride<2>>(pairs.data(), nc),
      Eigen::Map<const Eigen::VectorXi, 0, Eigen::InnerStride<2>>(pairs.data() + 1, nc));
  using MD = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;
  const MD dx(s.shift_x.data(), D, nc), dv(s.shift_v.data(), D, nc);
  const rk::SphereBatch<S, D, int> inputs[] = {aos, soa, strided};
  const char* names[] = {"AoS", "SoA", "strided"};
  for (int l = 0; l < 3; ++l) {
    const auto in = shifts ? inputs[l].with_shifts(dx, dv) : inputs[l];
    for (const int threads : {1, 2, 3, 0}) {
      CAPTURE(names[l], threads);
      std::vector<rk::Status> status(std::size_t(nc), rk::Status::not_tangent);
      Eigen::Matrix<S, W, Eigen::Dynamic> y_aos = Eigen::Matrix<S, W, Eigen::Dynamic>::Constant(W, nc, S(-7));
      run(in, Eigen::Map<Eigen::Matrix<S, W, Eigen::Dynamic>>(y_aos.data(), W, nc), status.data(),
          rk::Execution{threads, rk::SimdPath::generic});
      CHECK(differences<W>(ref, y_aos, status) == 0);
      Eigen::Matrix<S, W, Eigen::Dynamic, Eigen::RowMajor> y_soa(W, nc);
      y_soa.setConstant(S(-7));
      std::vector<rk::Status> status2(std::size_t(nc), rk::Status::not_tangent);
      run(in, Eigen::Map<Eigen::Matrix<S, W, Eigen::Dynamic, Eigen::RowMajor>>(y_soa.data(), W, nc),
          status2.data(), rk::Execution{threads, rk::SimdPath::generic});
      CHECK(differences<W>(ref, y_soa, status2) == 0);
    }
  }
  // No status array: the values alone.
  Eigen::Matrix<S, W, Eigen::Dynamic> y(W, nc);
  run(shifts ? aos.with_shifts(dx, dv) : aos, Eigen::Map<Eigen::Matrix<S, W, Eigen::Dynamic>>(y.data(), W, nc),
      nullptr, rk::Execution{1, rk::SimdPath::generic});
  CHECK(differences<W>(ref, y, ref.status) == 0);
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("batch: decompose is bitwise the per-contact decompose", "[batch]",
                       ((typename S, int D), S, D), ROLLKIN_BATCH_TEST_CONFIGS) {
  using RC = rk::RollingCoordinates;
  using GC = rk::RigidCoordinates;
  constexpr int W = rk::motion_dim(D);
  const System<S, D> s(0xBA7C);
  for (const RC ro : {RC::type3, RC::type1}) {
    for (const GC ri : {GC::contact_mean, GC::branch}) {
      const rk::DecompositionOptions o{ro, ri};
      const auto run = [&](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
        rk::batch::decompose(in, out, st, o, ex);
      };
      const auto measure = [&](const rk::SphereContact<S, D>& c, const rk::PairMotion<S, D>& m, S* y) {
        return checked(rk::decompose(c, m, o), y);
      };
      for (const bool shifts : {false, true}) {
        CAPTURE(shifts);
        check_kernel<W>(s, run, measure, shifts);
      }
    }
  }
  // Every status of the documented bad lanes occurs (so the comparison covered them).
  const Result<S, W> ref = per_contact<W>(
      s, false, [](const auto& c, const auto& m, S* y) { return checked(rk::decompose(c, m), y); });
  for (const rk::Status st : {rk::Status::ok, rk::Status::invalid_size, rk::Status::coincident_reference_points,
                              rk::Status::non_finite_input, rk::Status::non_finite_result}) {
    CAPTURE(rk::describe(st));
    CHECK(std::count(ref.status.begin(), ref.status.end(), st) > 0);
  }
}

TEMPLATE_TEST_CASE_SIG("batch: the single measures are bitwise the per-contact measures", "[batch]",
                       ((typename S, int D), S, D), ROLLKIN_BATCH_TEST_CONFIGS) {
  constexpr int R = rk::rot_dim(D);
  using C = rk::SphereContact<S, D>;
  using M = rk::PairMotion<S, D>;
  const System<S, D> s(0xBA7D);
  SECTION("deformation") {
    check_kernel<D>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::deformation(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return plain([&] { return rk::deformation(c, m); }, m.finite(), y); });
  }
  SECTION("normal_deformation") {
    check_kernel<1>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::normal_deformation(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return plain([&] { return rk::normal_deformation(c, m); }, m.finite(), y); });
  }
  SECTION("tangential_deformation") {
    check_kernel<D>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::tangential_deformation(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return plain([&] { return rk::tangential_deformation(c, m); }, m.finite(), y); });
  }
  SECTION("relative_rotation") {
    check_kernel<R>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::relative_rotation(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return plain([&] { return rk::relative_rotation(c, m); }, m.finite(), y); });
  }
  SECTION("rolling_type1_cross_n") {
    check_kernel<D>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::rolling_type1_cross_n(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return plain([&] { return rk::rolling_type1_cross_n(c, m); }, m.finite(), y); });
  }
  if constexpr (D == 3) {
    SECTION("twist") {
      check_kernel<1>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
        rk::batch::twist(in, out, st, ex);
      }, [](const C& c, const M& m, S* y) { return plain([&] { return rk::twist(c, m); }, m.finite(), y); });
    }
  }
  SECTION("rigid_coordinates") {
    check_kernel<D + R>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::rigid_coordinates(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) {
      return plain([&] { return rigid_vector(c, m); }, m.finite(), y);
    });
  }
  SECTION("rolling_type3") {
    check_kernel<D>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::rolling_type3(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return checked(rk::rolling_type3(c, m), y); });
  }
  SECTION("rolling_type2_vector") {
    check_kernel<D>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::rolling_type2_vector(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) { return checked(rk::rolling_type2_vector(c, m), y); });
  }
  SECTION("contact_travel") {
    check_kernel<2 * D>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
      rk::batch::contact_travel(in, out, st, ex);
    }, [](const C& c, const M& m, S* y) {
      return checked(travel_vector(c, m), y);
    });
  }
}

TEST_CASE("batch: empty batch and a batch smaller than a block", "[batch]") {
  const System<double, 3> s(0xBA7E, 20, 5);
  check_kernel<12>(s, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
    rk::batch::decompose(in, out, st, {}, ex);
  }, [](const auto& c, const auto& m, double* y) { return checked(rk::decompose(c, m), y); });
  const System<double, 3> e(0xBA7F, 20, 0);
  check_kernel<12>(e, [](const auto& in, auto&& out, rk::Status* st, const rk::Execution& ex) {
    rk::batch::decompose(in, out, st, {}, ex);
  }, [](const auto&, const auto&, double*) { return rk::Status::ok; });
}

namespace {
/// The per-contact references of batch::measures' outputs, in the order of Outputs.
template <class S, int D>
struct MeasuresReference {
  static constexpr int R = rk::rot_dim(D), M = rk::motion_dim(D);
  using C = rk::SphereContact<S, D>;
  using PM = rk::PairMotion<S, D>;
  Result<S, D> n, deformation, tangential, type1, type3, type2;
  Result<S, D*(D - 1)> basis;
  Result<S, M> modes;
  Result<S, 1> normal, twist;
  Result<S, R> relative;
  Result<S, 2 * D> travel;
  Result<S, D + R> rigid;
  explicit MeasuresReference(const System<S, D>& s, const rk::DecompositionOptions& o) {
    n = per_contact<D>(s, true, [](const C& c, const PM&, S* y) { return plain([&] { return c.n(); }, true, y); });
    basis = per_contact<D*(D - 1)>(s, true, [](const C& c, const PM&, S* y) {
      const auto t = rk::tangent_basis(c);
      Eigen::Matrix<S, D*(D - 1), 1> v;
      for (int j = 0; j < D - 1; ++j)
        for (int i = 0; i < D; ++i) v(D * j + i) = t.matrix(i, j);
      return plain([&] { return v; }, true, y);
    });
    modes = per_contact<M>(s, true, [&](const C& c, const PM& m, S* y) { return checked(rk::decompose(c, m, o), y); });
    deformation = per_contact<D>(s, true, [](const C& c, const PM& m, S* y) {
      return plain([&] { return rk::deformation(c, m); }, m.finite(), y);
    });
    normal = per_contact<1>(s, true, [](const C& c, const PM& m, S* y) {
      return plain([&] { return rk::normal_deformation(c, m); }, m.finite(), y);
    });
    tangential = per_contact<D>(s, true, [](const C& c, const PM& m, S* y) {
      return plain([&] { return rk::tangential_deformation(c, m); }, m.finite(), y);
    });
    relative = per_contact<R>(s, true, [](const C& c, const PM& m, S* y) {
      return plain([&] { return rk::relative_rotation(c, m); }, m.finite(), y);
    });
    rigid = per_contact<D + R>(s, true, [](const C& c, const PM& m, S* y) {
      return plain([&] { return rigid_vector(c, m); }, m.finite(), y);
    });
    type1 = per_contact<D>(s, true, [](const C& c, const PM& m, S* y) {
      return plain([&] { return rk::rolling_type1_cross_n(c, m); }, m.finite(), y);
    });
    if constexpr (D == 3)
      twist = per_contact<1>(s, true, [](const C& c, const PM& m, S* y) {
        return plain([&] { return rk::twist(c, m); }, m.finite(), y);
      });
    type3 = per_contact<D>(s, true, [](const C& c, const PM& m, S* y) { return checked(rk::rolling_type3(c, m), y); });
    travel = per_contact<2 * D>(s, true, [](const C& c, const PM& m, S* y) {
      return checked(travel_vector(c, m), y);
    });
    type2 = per_contact<D>(s, true, [](const C& c, const PM& m, S* y) { return checked(rk::rolling_type2_vector(c, m), y); });
  }
};

/// AoS arrays for every output of batch::measures.
template <class S, int D>
struct AllOutputs {
  static constexpr int R = rk::rot_dim(D), M = rk::motion_dim(D);
  template <int W>
  using A = Eigen::Matrix<S, W, Eigen::Dynamic>;
  A<D> n, deformation, tangential, type1, type3, type2;
  A<D*(D - 1)> basis;
  A<M> modes;
  A<1> normal, twist;
  A<R> relative;
  A<2 * D> travel;
  A<D + R> rigid;
  explicit AllOutputs(Eigen::Index nc) {
    for (auto* a : {&n, &deformation, &tangential, &type1, &type3, &type2}) a->setConstant(D, nc, S(-7));
    basis.setConstant(D * (D - 1), nc, S(-7));
    modes.setConstant(M, nc, S(-7));
    normal.setConstant(1, nc, S(-7));
    twist.setConstant(1, nc, S(-7));
    relative.setConstant(R, nc, S(-7));
    travel.setConstant(2 * D, nc, S(-7));
    rigid.setConstant(D + R, nc, S(-7));
  }
  rk::batch::Outputs<S, D> outputs() {
    rk::batch::Outputs<S, D> o;
    o.normal = rk::array_span<D>(n);
    o.basis = rk::array_span<D*(D - 1)>(basis);
    o.modes = rk::array_span<M>(modes);
    o.deformation = rk::array_span<D>(deformation);
    o.normal_deformation = rk::array_span<1>(normal);
    o.tangential_deformation = rk::array_span<D>(tangential);
    o.relative_rotation = rk::array_span<R>(relative);
    o.rolling_type1_cross_n = rk::array_span<D>(type1);
    if constexpr (D == 3) o.twist = rk::array_span<1>(twist);
    o.rolling_type3 = rk::array_span<D>(type3);
    o.rolling_type2_vector = rk::array_span<D>(type2);
    o.contact_travel = rk::array_span<2 * D>(travel);
    o.rigid_coordinates = rk::array_span<D + R>(rigid);
    return o;
  }
};

/// The first status other than ok among the given references, contact by contact.
template <class... Res>
std::vector<rk::Status> first_failure(std::size_t nc, const Res&... r) {
  std::vector<rk::Status> st(nc, rk::Status::ok);
  for (std::size_t k = 0; k < nc; ++k)
    for (const rk::Status s : {r.status[k]...})
      if (st[k] == rk::Status::ok) st[k] = s;
  return st;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("batch: measures gives the requested outputs in one pass, each bitwise its own kernel",
                       "[batch]", ((typename S, int D), S, D), ROLLKIN_BATCH_TEST_CONFIGS) {
  constexpr int R = rk::rot_dim(D), M = rk::motion_dim(D);
  const System<S, D> s(0xBA80);
  const rk::DecompositionOptions o{rk::RollingCoordinates::type1, rk::RigidCoordinates::contact_mean};
  const MeasuresReference<S, D> ref(s, o);
  const Eigen::Index np = s.np, nc = s.nc;
  using MX = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;
  using MW = Eigen::Map<const Eigen::Matrix<S, R, Eigen::Dynamic>>;
  using MI = Eigen::Map<const Eigen::VectorXi>;
  using MD = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;
  const auto in = rk::sphere_batch(MX(s.x.data(), D, np), MX(s.v.data(), D, np), MW(s.w.data(), R, np),
                                   Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>(s.radius.data(), np),
                                   MI(s.p.data(), nc), MI(s.q.data(), nc))
                      .with_shifts(MD(s.shift_x.data(), D, nc), MD(s.shift_v.data(), D, nc));
  SECTION("every output, AoS") {
    for (const int threads : {1, 2}) {
      CAPTURE(threads);
      AllOutputs<S, D> all(nc);  // -7 everywhere
      auto out = all.outputs();
      out.options = o;
      std::vector<rk::Status> status(std::size_t(nc), rk::Status::not_tangent);
      rk::batch::measures(in, out, status.data(), rk::Execution{threads, rk::SimdPath::generic});
      CHECK(differences<D>(ref.n, all.n, ref.n.status) == 0);
      CHECK(differences<D*(D - 1)>(ref.basis, all.basis, ref.basis.status) == 0);
      CHECK(differences<M>(ref.modes, all.modes, ref.modes.status) == 0);
      CHECK(differences<D>(ref.deformation, all.deformation, ref.deformation.status) == 0);
      CHECK(differences<1>(ref.normal, all.normal, ref.normal.status) == 0);
      CHECK(differences<D>(ref.tangential, all.tangential, ref.tangential.status) == 0);
      CHECK(differences<R>(ref.relative, all.relative, ref.relative.status) == 0);
      CHECK(differences<D + R>(ref.rigid, all.rigid, ref.rigid.status) == 0);
      CHECK(differences<D>(ref.type1, all.type1, ref.type1.status) == 0);
      CHECK(differences<D>(ref.type3, all.type3, ref.type3.status) == 0);
      CHECK(differences<D>(ref.type2, all.type2, ref.type2.status) == 0);
      CHECK(differences<2 * D>(ref.travel, all.travel, ref.travel.status) == 0);
      std::vector<rk::Status> expected;
      if constexpr (D == 3) {
        CHECK(differences<1>(ref.twist, all.twist, ref.twist.status) == 0);
        expected = first_failure(std::size_t(nc), ref.n, ref.basis, ref.modes, ref.deformation, ref.normal,
                                 ref.tangential, ref.relative, ref.type1, ref.twist, ref.type3, ref.type2, ref.travel,
                                 ref.rigid);
      } else {
        expected = first_failure(std::size_t(nc), ref.n, ref.basis, ref.modes, ref.deformation, ref.normal,
                                 ref.tangential, ref.relative, ref.type1, ref.type3, ref.type2, ref.travel, ref.rigid);
      }
      CHECK(status == expected);
      // The mixed statuses occurred: an invalid contact, a non-finite motion (n valid, the rest not).
      CHECK(std::count(status.begin(), status.end(), rk::Status::invalid_size) > 0);
      CHECK(std::count(status.begin(), status.end(), rk::Status::non_finite_input) > 0);
      std::size_t n_ok_motion_bad = 0;
      for (std::size_t k = 0; k < std::size_t(nc); ++k)
        n_ok_motion_bad += ref.n.status[k] == rk::Status::ok && status[k] == rk::Status::non_finite_input;
      CHECK(n_ok_motion_bad > 0);
    }
  }
  SECTION("two outputs, SoA") {
    for (const int threads : {1, 2}) {
      CAPTURE(threads);
      Eigen::Matrix<S, D, Eigen::Dynamic, Eigen::RowMajor> n(D, nc), t3(D, nc);
      n.setConstant(S(-7));
      t3.setConstant(S(-7));
      rk::batch::Outputs<S, D> out;
      out.normal = Eigen::Map<Eigen::Matrix<S, D, Eigen::Dynamic, Eigen::RowMajor>>(n.data(), D, nc);
      out.rolling_type3 = Eigen::Map<Eigen::Matrix<S, D, Eigen::Dynamic, Eigen::RowMajor>>(t3.data(), D, nc);
      std::vector<rk::Status> status(std::size_t(nc), rk::Status::not_tangent);
      rk::batch::measures(in, out, status.data(), rk::Execution{threads, rk::SimdPath::generic});
      CHECK(differences<D>(ref.n, n, ref.n.status) == 0);
      CHECK(differences<D>(ref.type3, t3, ref.type3.status) == 0);
      CHECK(status == first_failure(std::size_t(nc), ref.n, ref.type3));
    }
  }
}

namespace {
/// The largest deviation of out from ref (W × nc each) in units of ε·scale[k] for contact k;
/// infinite where a failed contact's fallback (0) is not the same 0.
template <class S, class A>
double ulps_from(const A& ref, const A& out, const std::vector<double>& scale) {
  double worst = 0;
  for (Eigen::Index k = 0; k < ref.cols(); ++k) {
    const double err = double((out.col(k) - ref.col(k)).cwiseAbs().maxCoeff());
    if (ref.col(k).isZero(0) && err != 0) return std::numeric_limits<double>::infinity();
    if (!(err <= scale[std::size_t(k)] * 1e9)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, err / (scale[std::size_t(k)] * double(std::numeric_limits<S>::epsilon())));
  }
  return worst;
}
/// The motion scale of contact k: max |du| and L |dθ| over its two particles, L = max(1, ρ_p,
/// ρ_q, ℓ) (the lever arms are at most ℓ/2 + |ρ_p − ρ_q|/2): the motion outputs are sums of such
/// terms, and their bound is in ulps of it.
template <class S, int D>
std::vector<double> motion_scales(const System<S, D>& s) {
  constexpr int R = rk::rot_dim(D);
  std::vector<double> sc(std::size_t(s.nc), 0.0);
  for (int k = 0; k < s.nc; ++k) {
    const std::size_t a = std::size_t(s.p[std::size_t(k)]), b = std::size_t(s.q[std::size_t(k)]);
    double ell2 = 0;
    for (int c = 0; c < D; ++c)
      ell2 += std::pow(double(s.x[D * b + std::size_t(c)]) + double(s.shift_x[D * std::size_t(k) + std::size_t(c)]) -
                           double(s.x[D * a + std::size_t(c)]), 2);
    const double rho = std::max({1.0, double(s.radius[a]), double(s.radius[b]), std::sqrt(ell2)});
    double m = 0;
    for (int c = 0; c < D; ++c) {
      m = std::max({m, std::abs(double(s.v[D * a + std::size_t(c)])),
                    std::abs(double(s.v[D * b + std::size_t(c)]) + double(s.shift_v[D * std::size_t(k) + std::size_t(c)]))});
    }
    for (int c = 0; c < R; ++c)
      for (const std::size_t i : {a, b}) m = std::max(m, rho * std::abs(double(s.w[R * i + std::size_t(c)])));
    sc[std::size_t(k)] = std::isfinite(m) ? m : 1.0;
  }
  return sc;
}
template <class A>
bool same_bits(const A& a, const A& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(typename A::Scalar) * std::size_t(a.size())) == 0;
}
/// The bound of docs/api.md: a vector path's values are within this many ε of the generic path's,
/// ε times the contact's motion scale (`motion_scales`; 1 for n and the basis): FMA contraction
/// rounds each product-sum once instead of twice.
constexpr double kSimdUlps = 16;
}  // namespace

TEMPLATE_TEST_CASE_SIG("batch: every vector path is the generic one to 16 ulp, bitwise reproducible", "[batch]",
                       ((typename S, int D), S, D), ROLLKIN_BATCH_TEST_CONFIGS) {
  constexpr int R = rk::rot_dim(D), M = rk::motion_dim(D);
  using P = rk::SimdPath;
  const System<S, D> s(0xBA81, 150, 64 * 5 + 37);
  const Eigen::Index np = s.np, nc = s.nc;
  using MX = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;
  using MW = Eigen::Map<const Eigen::Matrix<S, R, Eigen::Dynamic>>;
  using MI = Eigen::Map<const Eigen::VectorXi>;
  const auto in = rk::sphere_batch(MX(s.x.data(), D, np), MX(s.v.data(), D, np), MW(s.w.data(), R, np),
                                   Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>(s.radius.data(), np),
                                   MI(s.p.data(), nc), MI(s.q.data(), nc))
                      .with_shifts(MX(s.shift_x.data(), D, nc), MX(s.shift_v.data(), D, nc));
  // The same contact list laid out with a stride: the same bits on each vector path.
  std::vector<int> pairs(std::size_t(2 * nc));
  for (std::size_t k = 0; k < std::size_t(nc); ++k) pairs[2 * k] = s.p[k], pairs[2 * k + 1] = s.q[k];
  auto in_strided = in;
  in_strided.p = rk::aos<1>(pairs.data(), 2);
  in_strided.q = rk::aos<1>(pairs.data() + 1, 2);
  const rk::DecompositionOptions o{rk::RollingCoordinates::type3, rk::RigidCoordinates::branch};
  const auto run = [&](const rk::Execution& ex, std::vector<rk::Status>& status, bool strided = false) {
    AllOutputs<S, D> all(nc);
    auto out = all.outputs();
    out.options = o;
    status.assign(std::size_t(nc), rk::Status::not_tangent);
    rk::batch::measures(strided ? in_strided : in, out, status.data(), ex);
    return all;
  };
  const auto outputs = [](AllOutputs<S, D>& a) {
    return std::make_tuple(&a.n, &a.basis, &a.modes, &a.deformation, &a.normal, &a.tangential, &a.relative,
                           &a.type1, &a.twist, &a.type3, &a.type2, &a.travel, &a.rigid);
  };
  const std::vector<double> scales = motion_scales(s), ones(std::size_t(nc), 1.0);
  std::vector<rk::Status> st_generic;
  AllOutputs<S, D> generic = run(rk::Execution{1, P::generic}, st_generic);
  CHECK(rk::batch::simd_path(rk::Execution{1, P::generic}) == P::generic);
  CHECK(rk::batch::simd_supported(P::generic));
  for (const P path : {P::avx2, P::avx512}) {
    CAPTURE(int(path));
    if (!rk::batch::simd_supported(path)) {
      CHECK(int(rk::batch::simd_path(rk::Execution{1, path})) < int(path));  // the widest path below it
      WARN("this CPU or compiler has no path " << int(path) << ": not exercised");
      continue;
    }
    CHECK(rk::batch::simd_path(rk::Execution{1, path}) == path);
    std::vector<rk::Status> st1, st2, st3;
    AllOutputs<S, D> one = run(rk::Execution{1, path}, st1), two = run(rk::Execution{2, path}, st2);
    const AllOutputs<S, D> one_strided = run(rk::Execution{1, path}, st3, true);
    CHECK(st1 == st_generic);
    CHECK(st2 == st_generic);
    CHECK(st3 == st_generic);
    CHECK(same_bits(one.modes, one_strided.modes));
    CHECK(same_bits(one.type3, one_strided.type3));
    CHECK(same_bits(one.twist, one_strided.twist));
    int differing = 0, output = 0;
    std::apply([&](auto*... g) {
      std::apply([&](auto*... a) {
        std::apply([&](auto*... b) {
          const auto each = [&](const auto* ref, const auto* x, const auto* y) {
            const double u = ulps_from<S>(*ref, *x, output < 2 ? ones : scales);  // n, basis: unit vectors
            CAPTURE(output, u);
            ++output;
            CHECK(u <= kSimdUlps);
            CHECK(same_bits(*x, *y));  // bitwise reproducible: the same path on 1 and 2 threads
            differing += !same_bits(*ref, *x);
          };
          (each(g, a, b), ...);
        }, outputs(two));
      }, outputs(one));
    }, outputs(generic));
    // batch::decompose on the same path: the modes of measures, bitwise (the same kernel).
    Eigen::Matrix<S, M, Eigen::Dynamic> y(M, nc);
    rk::batch::decompose(in, y, nullptr, o, rk::Execution{1, path});
    CHECK(same_bits(y, one.modes));
    // The vector paths' gather and scatter (4 × 4 transposes) with strides: each particle a record
    // {x, v, ω, radius, pad}, the output padded to M + 1 values per contact; the same bits.
    constexpr int st = 2 * D + R + 2;
    std::vector<S> parts(std::size_t(st * np));
    for (Eigen::Index i = 0; i < np; ++i) {
      S* r = parts.data() + st * i;
      for (int c = 0; c < D; ++c) r[c] = s.x[std::size_t(D * i + c)], r[D + c] = s.v[std::size_t(D * i + c)];
      for (int c = 0; c < R; ++c) r[2 * D + c] = s.w[std::size_t(R * i + c)];
      r[2 * D + R] = s.radius[std::size_t(i)];
      r[2 * D + R + 1] = std::numeric_limits<S>::quiet_NaN();  // read by no path
    }
    auto in_records = in;
    in_records.x = rk::aos<D>(parts.data(), st);
    in_records.v = rk::aos<D>(parts.data() + D, st);
    in_records.omega = rk::aos<R>(parts.data() + 2 * D, st);
    in_records.radius = rk::aos<1>(parts.data() + 2 * D + R, st);
    Eigen::Matrix<S, M + 1, Eigen::Dynamic> padded = Eigen::Matrix<S, M + 1, Eigen::Dynamic>::Constant(M + 1, nc, S(-7));
    using Padded = Eigen::Map<Eigen::Matrix<S, M, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;
    rk::batch::decompose(in_records, Padded(padded.data(), M, nc, Eigen::OuterStride<>(M + 1)), nullptr, o,
                         rk::Execution{1, path});
    CHECK(same_bits(Eigen::Matrix<S, M, Eigen::Dynamic>(padded.topRows(M)), y));
    CHECK((padded.row(M).array() == S(-7)).all());
    // batch::measures from the same records (its gather is decompose's, on each path): every
    // output and status bitwise those of the packed arrays.
    {
      AllOutputs<S, D> rec(nc);
      auto out = rec.outputs();
      out.options = o;
      std::vector<rk::Status> st4(std::size_t(nc), rk::Status::not_tangent);
      rk::batch::measures(in_records, out, st4.data(), rk::Execution{1, path});
      CHECK(st4 == st_generic);
      int same = 0, count = 0;
      std::apply([&](auto*... a) {
        std::apply([&](auto*... r) { ((same += same_bits(*a, *r), ++count), ...); }, outputs(rec));
      }, outputs(one));
      CHECK(same == count);
    }
    // Without image shifts, x, v and ω of one stride are gathered together (LAMMPS's arrays;
    // BlockOps::gather_rows): measures' modes are decompose's bits (its own gather), from the
    // packed arrays and from the records, and the records give the packed arrays' every output.
    {
      auto plain = in, records = in_records;
      plain.shift_x = records.shift_x = {};
      plain.shift_v = records.shift_v = {};
      std::vector<rk::Status> st5, st6;
      AllOutputs<S, D> a(nc), r(nc);
      auto out_a = a.outputs(), out_r = r.outputs();
      out_a.options = out_r.options = o;
      st5.assign(std::size_t(nc), rk::Status::not_tangent);
      st6 = st5;
      rk::batch::measures(plain, out_a, st5.data(), rk::Execution{1, path});
      rk::batch::measures(records, out_r, st6.data(), rk::Execution{1, path});
      Eigen::Matrix<S, M, Eigen::Dynamic> y_plain(M, nc), y_records(M, nc);
      std::vector<rk::Status> st7(static_cast<std::size_t>(nc)), st8 = st7;
      rk::batch::decompose(plain, y_plain, st7.data(), o, rk::Execution{1, path});
      rk::batch::decompose(records, y_records, st8.data(), o, rk::Execution{1, path});
      CHECK(same_bits(a.modes, y_plain));
      CHECK(same_bits(r.modes, y_records));
      CHECK(same_bits(y_plain, y_records));
      CHECK(st5 == st6);
      CHECK(!same_bits(a.modes, one.modes));  // the shifts mattered: a different input
      int same = 0, count = 0;
      std::apply([&](auto*... x) {
        std::apply([&](auto*... z) { ((same += same_bits(*x, *z), ++count), ...); }, outputs(r));
      }, outputs(a));
      CHECK(same == count);
    }
    // SoA outputs (one row per value, item stride 1) are written in place, not through the
    // block's arrays and the scatter: the AoS outputs' bits, the failed lanes' fallbacks included.
    {
      using Soa = Eigen::Matrix<S, D, Eigen::Dynamic, Eigen::RowMajor>;
      using Row = Eigen::Matrix<S, 1, Eigen::Dynamic>;
      Soa t3(D, nc), t1(D, nc);
      Row nd(1, nc), tw(1, nc);
      t3.setConstant(S(-7));
      t1.setConstant(S(-7));
      nd.setConstant(S(-7));
      tw.setConstant(S(-7));
      rk::batch::Outputs<S, D> out;
      out.rolling_type3 = Eigen::Map<Soa>(t3.data(), D, nc);
      out.rolling_type1_cross_n = Eigen::Map<Soa>(t1.data(), D, nc);
      out.normal_deformation = Eigen::Map<Row>(nd.data(), 1, nc);
      if constexpr (D == 3) out.twist = Eigen::Map<Row>(tw.data(), 1, nc);
      std::vector<rk::Status> st9(std::size_t(nc), rk::Status::not_tangent);
      rk::batch::measures(in, out, st9.data(), rk::Execution{1, path});
      CHECK(same_bits(Eigen::Matrix<S, D, Eigen::Dynamic>(t3), one.type3));
      CHECK(same_bits(Eigen::Matrix<S, D, Eigen::Dynamic>(t1), one.type1));
      CHECK(same_bits(nd, one.normal));
      if constexpr (D == 3) CHECK(same_bits(tw, one.twist));
      CHECK(std::count(st9.begin(), st9.end(), rk::Status::ok) < std::ptrdiff_t(nc));  // failed lanes occurred
    }
    // How many outputs differ from generic's in some bit (FMA contraction: at -O2 and above; the
    // ci preset's -O1 forms no FMA, so there the paths may round alike).
    INFO(differing << " outputs differ from the generic path's in some bit");
  }
}

TEST_CASE("batch: the automatic vector path is ROLLKIN_SIMD's, else the widest the CPU has", "[batch][simd_env]") {
  using P = rk::SimdPath;
  const char* env = std::getenv("ROLLKIN_SIMD");
  const P widest = rk::batch::simd_supported(P::avx512) ? P::avx512
                   : rk::batch::simd_supported(P::avx2) ? P::avx2 : P::generic;
  P expected = widest;
  if (env && std::strcmp(env, "generic") == 0) expected = P::generic;
  if (env && std::strcmp(env, "avx2") == 0 && widest == P::avx512) expected = P::avx2;
  CAPTURE(env ? env : "(unset)");
  CHECK(rk::batch::simd_path() == expected);
  CHECK(rk::batch::simd_path(rk::Execution{2}) == expected);
}

#if ROLLKIN_BATCH_TEST_NATIVE
#include <fstream>
#include <string>
// The native build is what it claims: the kernels take their fused multiply-add path, and on a
// CPU with AVX-512 (/proc/cpuinfo's avx512f) the square roots use the AVX-512 instruction whose
// Eigen counterpart was not correctly rounded. Without AVX-512 that part is skipped (FMA and
// AVX2 are still covered by the bitwise tests above).
TEST_CASE("batch: the native build runs the FMA kernels, and AVX-512 where the CPU has it", "[batch]") {
  CHECK(rk::detail::kFusedMulAdd<double>);
  CHECK(rk::detail::kFusedMulAdd<float>);
  std::ifstream cpuinfo("/proc/cpuinfo");
  const std::string text((std::istreambuf_iterator<char>(cpuinfo)), std::istreambuf_iterator<char>());
  if (text.find(" avx512f") == std::string::npos) {
    WARN("this CPU has no AVX-512 (or no /proc/cpuinfo): the AVX-512 square roots are not exercised");
    return;
  }
#if defined(__AVX512F__)
  SUCCEED("compiled for AVX-512");
#else
  FAIL("the CPU has avx512f, but -march=native did not enable __AVX512F__");
#endif
}
#endif
