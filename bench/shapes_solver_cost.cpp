// Instructions per call of the ellipse/ellipsoid contact solver (examples/dem/shapes/
// ellipsoid_contact.hpp), cold (from the centre line) and warm-started (a normal off by ~1e-3,
// as from the last step), against the sphere/disk contact geometry of the same pairs (normal,
// overlap, contact point), in one binary. bench/shapes_solver_cost.sh counts each `run_*`
// function under callgrind; docs/shapes.md.
#include <Eigen/Geometry>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "shapes/ellipsoid_contact.hpp"

using namespace dem;
using namespace dem::shapes;

namespace {

template <int Dim>
struct Case {
  Ellipsoid<Dim> p, q;
  Vec<Dim> warm;
};

template <int Dim>
std::vector<Case<Dim>> cases(double aspect) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Case<Dim>> out;
  for (int k = 0; k < 2000; ++k) {
    Case<Dim> c;
    for (auto* e : {&c.p, &c.q}) {
      e->semi_axes = Vec<Dim>::Constant(0.5);
      e->semi_axes(0) = 0.5 * aspect;
      if constexpr (Dim == 2) {
        const double a = 6.3 * u(rng);
        e->R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
      } else {
        e->R = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
      }
    }
    Vec<Dim> n;
    for (int i = 0; i < Dim; ++i) n(i) = g(rng);
    n.normalize();
    const double delta = 1e-3 * u(rng);
    c.q.centre = c.p.centre + support<Dim>(c.p.support_matrix(), n).offset - delta * n -
                 support<Dim>(c.q.support_matrix(), Vec<Dim>(-n)).offset;
    c.warm = (n + 1e-3 * Vec<Dim>::Ones()).normalized();
    out.push_back(c);
  }
  return out;
}

double sink = 0;

template <int Dim>
__attribute__((noinline)) void run_sphere(const std::vector<Case<Dim>>& cs) {
  for (const auto& c : cs) {  // radii: the mean semi-axes
    const double rp = c.p.semi_axes.mean(), rq = c.q.semi_axes.mean();
    const Vec<Dim> d = c.q.centre - c.p.centre;
    const double r = d.norm();
    const Vec<Dim> n = d / r;
    const double delta = rp + rq - r;
    const Vec<Dim> x_c = c.p.centre + (rp - 0.5 * delta) * n;
    sink += delta + x_c.sum();
  }
}

template <int Dim>
__attribute__((noinline)) void run_cold(const std::vector<Case<Dim>>& cs) {
  for (const auto& c : cs) sink += ellipsoid_contact(c.p, c.q).overlap;
}

template <int Dim>
__attribute__((noinline)) void run_warm(const std::vector<Case<Dim>>& cs) {
  for (const auto& c : cs) sink += ellipsoid_contact(c.p, c.q, c.warm).overlap;
}

template <int Dim>
void run(const char* which) {
  const auto cs = cases<Dim>(1.5);
  if (!std::strcmp(which, "sphere")) run_sphere<Dim>(cs);
  if (!std::strcmp(which, "cold")) run_cold<Dim>(cs);
  if (!std::strcmp(which, "warm")) run_warm<Dim>(cs);
  std::printf("calls %zu\n", cs.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  if (argv[1][0] == '2')
    run<2>(argv[2]);
  else
    run<3>(argv[2]);
  return sink == 12345.0;  // keeps the results alive
}
