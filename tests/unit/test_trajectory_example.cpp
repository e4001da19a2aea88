// The complete example of docs/unit-checking-details.md, "Incremental laws in full": a
// user's own tangential spring law, checked over time (kept in step with the page).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing/catch2_trajectory.hpp>
#include <rollkin/testing/trajectory.hpp>
#include <rollkin/transport.hpp>

#include "support/catch.hpp"

namespace {
// ---- begin example (docs/unit-checking-details.md)
// A Cundall–Strack tangential spring, written against rollkin's types. `Transport` chooses how
// the stored spring is carried into the new tangent plane.
enum class Transport { rollkin, projection };

template <Transport T>
struct MySpring {
  using Scalar = double;
  static constexpr int Dim = 3;
  double kt = 1e5;
  struct State {
    Eigen::Vector3d xi = Eigen::Vector3d::Zero();  // the spring
    Eigen::Vector3d n_old;                         // the normal of the last step
  };
  State start(const rollkin::Contact<double, 3>& c) const { return {Eigen::Vector3d::Zero(), c.n()}; }
  rollkin::check::ContactResponse<double, 3> step(State& s, const rollkin::Contact<double, 3>& c,
                                                  const rollkin::PairMotion<double, 3>& dm, double) const {
    if (T == Transport::rollkin) {
      // turn the spring with the contact: the least rotation n_old -> n and the pair's mean
      // spin about the mid-step normal
      const auto frame = rollkin::frame_rotation(s.n_old, c.n(), rollkin::frame_spin(s.n_old, c.n(), dm));
      s.xi = rollkin::transport_tangential(frame.value(), s.xi).value();
    } else {
      s.xi -= s.xi.dot(c.n()) * c.n();  // LAMMPS-style: project onto the new tangent plane
    }
    s.xi += rollkin::tangential_deformation(c, dm);  // the step's sliding, eq. (1)
    s.n_old = c.n();
    rollkin::check::ContactResponse<double, 3> r;
    r.force = -kt * s.xi;                   // on q
    r.torque_q = c.r_q().cross(r.force);    // about q's reference point
    r.torque_p = -c.r_p().cross(r.force);   // the reaction on p
    return r;
  }
};
// ---- end example
}  // namespace

TEST_CASE("unit-checking example: a user's spring is objective over time with rollkin's transport, not with projection", "[trajectory][example]") {
  const auto good = rollkin::check::trajectory_check(MySpring<Transport::rollkin>{});
  INFO(good.message());
  CHECK(good.ok);
  CHECK(good.verdict == rollkin::check::ObjectivityVerdict::in_the_limit);
  CHECK(good.order == Catch::Approx(1.0).margin(0.1));
  ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(MySpring<Transport::rollkin>{});

  const auto bad = rollkin::check::trajectory_check(MySpring<Transport::projection>{});
  INFO(bad.message());
  CHECK_FALSE(bad.ok);
  CHECK(bad.verdict == rollkin::check::ObjectivityVerdict::not_objective);
  const auto& w = bad.worst();
  CHECK(w.trajectory == "spheres, mixed");
}
