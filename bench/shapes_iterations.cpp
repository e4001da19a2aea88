// Newton iterations of the ellipse/ellipsoid contact solver (examples/dem/shapes/
// ellipsoid_contact.hpp) on 2000 seeded random contacts per aspect ratio (overlap up to 1e-3 of
// the semi-axis, random orientations): from the centre line and warm-started with a normal off
// by ~1e-3; "wrong": not touching, or a normal off the constructed one by > 1e-8. Counts only
// (no timings). Built and run by bench/shapes_iterations.sh; docs/shapes.md.
#include <Eigen/Geometry>
#include <cstdio>
#include <random>
#include <vector>

#include "shapes/ellipsoid_contact.hpp"
using namespace dem;
using namespace dem::shapes;
template <int Dim>
void run(double aspect) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Ellipsoid<Dim>> P, Q;
  std::vector<Vec<Dim>> N;
  for (int k = 0; k < 2000; ++k) {
    Ellipsoid<Dim> p, q;
    for (auto* e : {&p, &q}) {
      for (int i = 0; i < Dim; ++i) e->semi_axes(i) = 0.5;
      e->semi_axes(0) = 0.5 * aspect;
      if constexpr (Dim == 2) {
        double a = 6.3 * u(rng);
        e->R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
      } else
        e->R = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    }
    Vec<Dim> n;
    for (int i = 0; i < Dim; ++i) n(i) = g(rng);
    n.normalize();
    const double delta = 1e-3 * u(rng);
    q.centre = p.centre + support<Dim>(p.support_matrix(), n).offset - delta * n -
               support<Dim>(q.support_matrix(), Vec<Dim>(-n)).offset;
    P.push_back(p);
    Q.push_back(q);
    N.push_back(n);
  }
  for (int warm = 0; warm < 2; ++warm) {
    int maxit = 0;
    double sumit = 0;
    int bad = 0;
    for (size_t k = 0; k < P.size(); ++k) {
      Vec<Dim> w =
          warm ? Vec<Dim>((N[k] + 1e-3 * Vec<Dim>::Ones()).normalized()) : Vec<Dim>::Zero();
      const auto c = ellipsoid_contact(P[k], Q[k], w);
      if (!c.touching() || (c.n - N[k]).norm() > 1e-8) ++bad;
      maxit = std::max(maxit, c.iterations);
      sumit += c.iterations;
    }
    std::printf("Dim %d aspect %.2f %-27s mean iterations %.2f, max %d, wrong %d\n", Dim, aspect,
                warm ? "warm (normal off by ~1e-3):" : "cold (centre line):",
                sumit / double(P.size()), maxit, bad);
  }
}
int main() {
  for (double a : {1.25, 1.5, 2.0, 3.0, 5.0, 10.0}) {
    run<2>(a);
    run<3>(a);
  }
}
