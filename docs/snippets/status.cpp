// docs/api.md "Bad input": statuses, fallbacks and exceptions.
#include <rollkin/rollkin.hpp>

#include <cstdio>
#include <limits>

int main() {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  int failures = 0;
  auto expect = [&](bool ok, const char* what) {
    std::printf("%-60s %s\n", what, ok ? "ok" : "FAILED");
    failures += !ok;
  };

  // 1. A normal that is not of unit length is rejected, not silently normalised.
  const Vector3d x_p(0, 0, 0), x_q(0, 0, 2), x_c(0, 0, 1);
  const auto bad = rollkin::make_contact(x_p, x_q, x_c, Vector3d(0, 0, 1.1),
                                         Matrix3d::Zero(), Matrix3d::Zero());
  expect(bad.status() == rollkin::Status::non_unit_normal, "non-unit normal -> non_unit_normal");
  try {
    (void)bad.value();
    expect(false, "value() throws on a bad status");
  } catch (const rollkin::Error& e) {
    std::printf("  rollkin::Error: %s\n", e.what());
    expect(e.status() == rollkin::Status::non_unit_normal, "value() throws rollkin::Error");
  }

  // 2. Flat on flat: a valid contact, but Type 3 rolling is undefined (K^p + K^q = 0).
  const Vector3d n(0, 0, 1);
  const auto flat = rollkin::make_contact(x_p, x_q, x_c, n, rollkin::plane_curvature<double, 3>(),
                                          rollkin::plane_curvature<double, 3>());
  expect(flat.ok(), "flat-flat contact is valid");
  const rollkin::Contact<double, 3> c = flat.value();
  expect(c.type3_status() == rollkin::Status::singular_curvature_sum,
         "flat-flat: type3_status() == singular_curvature_sum");
  rollkin::PairMotion<double, 3> m;  // aggregate: zero-initialised
  m.dth_q = Vector3d(0.01, 0, 0);
  const auto t3 = rollkin::rolling_type3(c, m);
  expect(!t3.ok() && t3.value_or_fallback().isZero(),
         "flat-flat: Type 3 reports the status, fallback value 0");
  // The Type 1 coordinates are always available.
  rollkin::DecompositionOptions type1;
  type1.rolling = rollkin::RollingCoordinates::type1;
  expect(rollkin::decompose(c, m, type1).ok(), "flat-flat: Type 1 decomposition is ok");

  // 3. Type 2 along a direction parallel to the branch vector (here t = n, l ∥ n).
  const auto t2n = rollkin::rolling_type2_normal(c, m);
  expect(t2n.status() == rollkin::Status::direction_parallel_to_branch && t2n.value_or_fallback() == 0,
         "Type 2 along n with l parallel to n -> direction_parallel_to_branch, 0");

  // 4. NaN in a motion: make_motion reports it; the measures with a status do too.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto mm = rollkin::make_motion(Vector3d(nan, 0, 0), Vector3d::Zero(), Vector3d::Zero(),
                                       Vector3d::Zero());
  expect(mm.status() == rollkin::Status::non_finite_input, "NaN motion -> non_finite_input");

  // 5. Every status has a message.
  for (int s = 0; s <= static_cast<int>(rollkin::Status::point_not_on_surface); ++s)
    std::printf("  %d: %s\n", s, rollkin::describe(static_cast<rollkin::Status>(s)));
  return failures;
}
