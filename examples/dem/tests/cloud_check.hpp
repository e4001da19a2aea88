#pragma once
/// The driver's small 2D packings of disks, ellipses or ovals, shared by their tests: a seeded
/// cloud compressed at a constant rate, the shaped path at aspect 1 against the disk path, and
/// a dense packing run that must not refuse a pair and whose touching pairs must be the
/// shape's own contacts.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "driver_test_support.hpp"
#include "params_validate.hpp"
#include "protocol.hpp"
#include "support/catch.hpp"

namespace dem_test {

/// A random cloud of n particles of the shape (placed as the driver does, at solid fraction
/// 0.45 of the bounding circles), with seeded random velocities (and spins and friction if
/// `friction`; the rolling spring k_roll and limit mu_roll, off by default), compressed at a
/// constant rate to the particles' solid fraction `phi` in `steps` steps; its files go to a
/// fresh temporary folder named `name`.
inline dem::Run<2> cloud_2d(const std::string& shape, double aspect, int n, double phi, int steps,
                            const std::string& name, bool friction = false, double mu_roll = 0,
                            double k_roll = 0) {
  using namespace dem;
  Params p;
  apply_preset("tiny", p);
  p.dim = 2;
  p.n2 = n;
  p.shape = shape;
  p.aspect = aspect;
  p.phi0_2 = 0.45;
  p.mu_roll = mu_roll;
  p.k_roll = k_roll;
  p.out = fresh_temp_dir("rollkin_dem_test_" + name);
  validate(p);
  Run<2> r(p, p.out);
  r.quiet = true;
  r.setup();
  if (friction) r.sys.law = contact_law(p, true);
  std::mt19937_64 g(7);
  for (auto& v : r.sys.v) v = Vec<2>(uniform01(g) - 0.5, uniform01(g) - 0.5);
  if (friction)
    for (auto& w : r.sys.w) w(0) = 4 * (uniform01(g) - 0.5);
  const double shrink = 1 - std::sqrt(r.sys.solid_volume() / r.sys.volume() / phi);
  r.sys.Hdot = -shrink / (steps * r.sys.dt) * r.sys.H;
  return r;
}

/// 60 particles of the shape at aspect 1 and 60 disks from the same placement, compressed over
/// 400 steps side by side: the same contact count at every step; returns the largest
/// |dx| + |dw| and the largest number of contacts.
struct AgainstDisks {
  double worst = 0;
  std::size_t contacts = 0;
};
inline AgainstDisks aspect1_against_disks(const std::string& shape) {
  dem::Run<2> d = cloud_2d("disk", 1, 60, 0.75, 400, "cloud_disk");
  dem::Run<2> e = cloud_2d(shape, 1, 60, 0.75, 400, "cloud_" + shape);
  REQUIRE(e.sys.ellipses);
  REQUIRE(d.sys.x == e.sys.x);  // the same placement
  AgainstDisks r;
  for (int k = 0; k < 400; ++k) {
    d.sys.step();
    e.sys.step();
    r.contacts = std::max(r.contacts, d.sys.n_contacts);
    REQUIRE(d.sys.n_contacts == e.sys.n_contacts);
    for (std::size_t i = 0; i < d.sys.size(); ++i)
      r.worst = std::max(r.worst, (d.sys.x[i] - e.sys.x[i]).norm() + (d.sys.w[i] - e.sys.w[i]).norm());
  }
  return r;
}

/// 80 particles of the shape at aspects 1.5 and 3 compressed for 300 steps: no refusal, more
/// than 20 contacts, the bodies turn, and every pair of the list touches as `contact(s, i, j,
/// image shift)` (the shape's own contact, an EllipsoidContact<2>) says, away from grazing.
/// Calls `after(run, aspect)` at the end of each.
template <class PairContact, class After>
void check_dense_packing_2d(const std::string& shape, PairContact contact, After after) {
  using namespace dem;
  for (double aspect : {1.5, 3.0}) {
    Run<2> r = cloud_2d(shape, aspect, 80, 0.7, 300, "cloud_" + shape);
    const std::vector<double> angle0 = r.sys.angle;
    std::size_t contacts = 0;
    for (int k = 0; k < 300; ++k) {
      REQUIRE_NOTHROW(r.sys.step());
      contacts = std::max(contacts, r.sys.n_contacts);
    }
    double turned = 0;
    for (std::size_t i = 0; i < angle0.size(); ++i)
      turned = std::max(turned, std::abs(r.sys.angle[i] - angle0[i]));
    CAPTURE(shape, aspect, contacts, turned);
    CHECK(contacts > 20);
    CHECK(turned > 1e-3);
    for (std::size_t i = 0; i < r.sys.size(); ++i)
      for (auto k = static_cast<std::size_t>(r.sys.list.row[i]);
           k < static_cast<std::size_t>(r.sys.list.row[i + 1]); ++k) {
        const Entry<2>& en = r.sys.list.entries[k];
        const auto c = contact(r.sys, i, static_cast<std::size_t>(en.j), Vec<2>(r.sys.H * en.image()));
        // the history is from the last force evaluation, before the last drift: compare the
        // overlap sign away from grazing contacts only
        if (std::abs(c.overlap) > 1e-3) CHECK((en.h.touching != 0) == (c.overlap > 0));
      }
    after(r, aspect);
  }
}

}  // namespace dem_test
