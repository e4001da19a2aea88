// GoogleTest adapter of the objectivity toolkit (include/rollkin/testing/gtest.hpp):
// rollkin::check::gtest::IsNear / IsObjective / IsReferencePointIndependent return
// ::testing::AssertionResult with the toolkit's message, typed over float/double x 2D/3D.

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <rollkin/rollkin.hpp>
#include <rollkin/testing/gtest.hpp>

#include <cmath>
#include <string>

namespace {

namespace rk = rollkin;
namespace rt = rollkin::check;
namespace rg = rollkin::check::gtest;

template <class S_, int D_>
struct Cfg {
  using S = S_;
  static constexpr int D = D_;
};

using Configs = ::testing::Types<Cfg<float, 2>, Cfg<double, 3>>;  // each scalar and each dimension once

template <class T>
class GtestAdapter : public ::testing::Test {
 public:
  using ST = typename T::S;
  static constexpr int D = T::D;
  using VT = rk::Vec<ST, D>;
  using MT = rk::Mat<ST, D>;
  using RT = rk::Rot<ST, D>;
  using CT = rk::Contact<ST, D>;
  using PMT = rk::PairMotion<ST, D>;

  /// Spheres/disks ρp = 1, ρq = 2 with centre reference points, tilted normal.
  static CT contact() {
    using S = ST;
    using V = VT;
    using M = MT;
    V n;
    if constexpr (D == 2) {
      n << S(0.6), S(0.8);
    } else {
      n << S(3) / S(13), S(4) / S(13), S(12) / S(13);
    }
    const M P = M::Identity() - n * n.transpose();
    const V xc = V::Constant(S(0.25));
    return rk::make_contact(V(xc - n), V(xc + S(2) * n), xc, n, M(-P), M(-P / S(2))).value();
  }
  static PMT motion() {
    rt::Random rng(77);
    return PMT{rng.template vector<VT>(), rng.template vector<VT>(), rng.template vector<RT>(),
               rng.template vector<RT>()};
  }
};
TYPED_TEST_SUITE(GtestAdapter, Configs, );

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

TYPED_TEST(GtestAdapter, IsNearSucceedsAndFailsWithMessage) {
  using S = typename TestFixture::ST;
  using V = typename TestFixture::VT;
  const V a = V::Constant(S(2));
  const V b = (a + V::Constant(S(8) * Eigen::NumTraits<S>::epsilon())).eval();  // 4 ulp of 2
  const double tol = rt::default_tolerance<S>();
  EXPECT_TRUE(rg::IsNear(b, a, tol));
  const ::testing::AssertionResult bad = rg::IsNear(V(a + V::Constant(S(0.5))), a, tol);
  EXPECT_FALSE(bad);
  EXPECT_TRUE(contains(bad.message(), "NOT near")) << bad.message();
  EXPECT_TRUE(contains(bad.message(), "max error 0.5")) << bad.message();
  // absolute near zero, relative elsewhere
  EXPECT_TRUE(rg::IsNear(S(1e-9), S(0), 1e-12, 1e-8));
  EXPECT_FALSE(rg::IsNear(S(1e-9), S(0), 1e-12));
  // sizes differ
  const ::testing::AssertionResult sz = rg::IsNear(a, Eigen::Matrix<S, 4, 1>::Zero().eval(), 1.0, 1.0);
  EXPECT_FALSE(sz);
  EXPECT_TRUE(contains(sz.message(), "sizes differ")) << sz.message();
}

TYPED_TEST(GtestAdapter, IsObjectiveForObjectiveMeasures) {
  using C = typename TestFixture::CT;
  using PM = typename TestFixture::PMT;
  const C c = TestFixture::contact();
  const PM m = TestFixture::motion();
  EXPECT_TRUE(rg::IsObjective([](const C& cc, const PM& mm) { return rk::deformation(cc, mm); }, c, m));
  EXPECT_TRUE(rg::IsObjective([](const C& cc, const PM& mm) { return rk::rolling_type3(cc, mm); }, c, m));
  EXPECT_TRUE(rg::IsObjective([](const C& cc, const PM& mm) { return rk::rolling_type2_vector(cc, mm); }, c, m));
  const ::testing::AssertionResult ok =
      rg::IsObjective([](const C& cc, const PM& mm) { return rk::relative_rotation(cc, mm); }, c, m);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(contains(ok.message(), "objective: relative defect")) << ok.message();
}

TYPED_TEST(GtestAdapter, IsObjectiveFailsWithUsefulMessage) {
  using S = typename TestFixture::ST;
  using V = typename TestFixture::VT;
  using C = typename TestFixture::CT;
  using PM = typename TestFixture::PMT;
  const C c = TestFixture::contact();
  const PM m = TestFixture::motion();
  const V t = rk::tangent_basis(c.n()).t1();
  const auto bad = [t](const C&, const PM& mm) { return mm.du_q.dot(t); };
  const ::testing::AssertionResult r = rg::IsObjective(bad, c, m);
  EXPECT_FALSE(r);
  const std::string msg = r.message();
  EXPECT_TRUE(contains(msg, "NOT objective")) << msg;
  EXPECT_TRUE(contains(msg, "relative defect")) << msg;
  EXPECT_TRUE(contains(msg, "before = [")) << msg;
  EXPECT_TRUE(contains(msg, "after  = [")) << msg;
  EXPECT_TRUE(contains(msg, "66 trials")) << msg;
  // Iwashita–Oda with unequal radii and the tangential average (theory §3.8) fail too
  EXPECT_FALSE(rg::IsObjective([](const C& cc, const PM& mm) { return rk::iwashita_oda_rolling(cc, mm); }, c, m));
  EXPECT_FALSE(rg::IsObjective([t](const C& cc, const PM& mm) { return rk::tangential_average(cc, mm, t); }, c, m));
  // options are forwarded (a huge tolerance accepts it; the trial count is reported)
  rt::CheckOptions o;
  o.trials = 5;
  o.tolerance = 1e6;
  const ::testing::AssertionResult lax = rg::IsObjective(bad, c, m, o);
  EXPECT_TRUE(lax) << lax.message();
  EXPECT_TRUE(contains(lax.message(), "7 trials")) << lax.message();
  (void)S(0);
}

TYPED_TEST(GtestAdapter, ExpectTrueOnNonObjectiveMeasureReportsTheMessage) {
  using C = typename TestFixture::CT;
  using PM = typename TestFixture::PMT;
  const C c = TestFixture::contact();
  const PM m = TestFixture::motion();
  EXPECT_NONFATAL_FAILURE(
      EXPECT_TRUE(rg::IsObjective([](const C&, const PM& mm) { return mm.du_p; }, c, m)),
      "NOT objective: relative defect");
  EXPECT_NONFATAL_FAILURE(
      EXPECT_TRUE(rg::IsNear(1.0, 2.0, 1e-3)), "NOT near: max error 1");
}

TYPED_TEST(GtestAdapter, IsReferencePointIndependent) {
  using V = typename TestFixture::VT;
  using C = typename TestFixture::CT;
  using PM = typename TestFixture::PMT;
  const C c = TestFixture::contact();
  const PM m = TestFixture::motion();
  EXPECT_TRUE(rg::IsReferencePointIndependent([](const C& cc, const PM& mm) { return rk::rolling_type3(cc, mm); }, c, m));
  EXPECT_TRUE(rg::IsReferencePointIndependent([](const C& cc, const PM& mm) { return rk::deformation(cc, mm); }, c, m));
  const V t = rk::tangent_basis(c.n()).t1();
  const ::testing::AssertionResult r = rg::IsReferencePointIndependent(
      [t](const C& cc, const PM& mm) { return rk::rolling_type2(cc, mm, t); }, c, m);
  EXPECT_FALSE(r);
  EXPECT_TRUE(contains(r.message(), "relative defect")) << r.message();
  EXPECT_TRUE(contains(r.message(), "before = [")) << r.message();
  EXPECT_FALSE(rg::IsReferencePointIndependent([](const C& cc, const PM& mm) {
    const auto rc = rk::rigid_coordinates(cc, mm, rk::RigidCoordinates::branch);
    return rc.dOmega;
  }, c, m));
}
