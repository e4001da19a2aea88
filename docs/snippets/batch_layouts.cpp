// docs/api.md "Batched": the batched kernels on the layouts DEM codes use, without a copy:
// AoS `double x[N][3]`, SoA (one array per component), a contact list stored as (i, j) pairs,
// and LAMMPS's double** per-atom arrays; one pass for several measures (batch::measures) with n
// and the tangent basis. Every layout gives the same bits; the program checks it, and checks the
// batch against the per-contact path.
#include <rollkin/rollkin.hpp>

#include <cstdio>
#include <cstring>

int main() {
  using Eigen::Map;
  using Eigen::Dynamic;
  constexpr int N = 4;  // particles
  // AoS: x[i] is particle i's centre (likewise v, omega).
  double x[N][3] = {{0, 0, 0}, {1.1, 0.6, 0.2}, {-0.4, 1.1, 0.4}, {0.9, 1.4, -0.3}};
  double v[N][3] = {{0.01, -0.02, 0.005}, {-0.03, 0.01, 0.02}, {0, 0.015, -0.01}, {0.02, 0, 0.01}};
  double omega[N][3] = {{0.2, -0.1, 0.3}, {-0.05, 0.4, 0.1}, {0.1, 0, -0.2}, {0, 0.3, 0.1}};
  double radius[N] = {0.65, 0.7, 0.6, 0.75};
  int pairs[][2] = {{0, 1}, {0, 2}, {1, 3}, {2, 3}};  // contact k between p = pairs[k][0], q = pairs[k][1]
  constexpr int nc = 4;

  // 1. AoS particle arrays (3 × N column-major maps) and the (i, j) pair list (stride 2).
  using MapX = Map<const Eigen::Matrix<double, 3, Dynamic>>;
  using Pairs = Map<const Eigen::VectorXi, 0, Eigen::InnerStride<2>>;
  const auto aos = rollkin::sphere_batch(MapX(&x[0][0], 3, N), MapX(&v[0][0], 3, N), MapX(&omega[0][0], 3, N),
                                         Map<const Eigen::VectorXd>(radius, N), Pairs(&pairs[0][0], nc),
                                         Pairs(&pairs[0][1], nc));
  // Outputs: W values per contact, W × nc (AoS: a contact's W values contiguous).
  double y[12 * nc];
  rollkin::Status status[nc];
  // The generic vector path, for the bitwise checks below (the default, SimdPath::automatic, runs
  // the CPU's widest: AVX2 or AVX-512, equal to the per-contact path to rounding; docs/api.md).
  const rollkin::Execution generic{1, rollkin::SimdPath::generic};
  rollkin::batch::decompose(aos, Map<Eigen::Matrix<double, 12, Dynamic>>(y, 12, nc), status, {}, generic);

  // 2. SoA particle arrays (x_s[c][i]: component c of particle i) and separate p, q arrays.
  double xs[3][N], vs[3][N], ws[3][N];
  for (int i = 0; i < N; ++i)
    for (int c = 0; c < 3; ++c) xs[c][i] = x[i][c], vs[c][i] = v[i][c], ws[c][i] = omega[i][c];
  int p[nc], q[nc];
  for (int k = 0; k < nc; ++k) p[k] = pairs[k][0], q[k] = pairs[k][1];
  using MapS = Map<const Eigen::Matrix<double, 3, Dynamic, Eigen::RowMajor>>;
  const auto soa = rollkin::sphere_batch(MapS(&xs[0][0], 3, N), MapS(&vs[0][0], 3, N), MapS(&ws[0][0], 3, N),
                                         Map<const Eigen::VectorXd>(radius, N), Map<const Eigen::VectorXi>(p, nc),
                                         Map<const Eigen::VectorXi>(q, nc));
  // SoA output: y_s[w][k], one array per mode coordinate.
  double y_soa[12 * nc];
  rollkin::batch::decompose(soa, Map<Eigen::Matrix<double, 12, Dynamic, Eigen::RowMajor>>(y_soa, 12, nc), nullptr, {},
                            generic);

  // 3. LAMMPS: atom->x, atom->v, atom->omega are double** over one contiguous block (x[0]).
  double* lx[N] = {x[0], x[1], x[2], x[3]};
  double* lv[N] = {v[0], v[1], v[2], v[3]};
  double* lw[N] = {omega[0], omega[1], omega[2], omega[3]};
  double** atom_x = lx;
  double** atom_v = lv;
  double** atom_omega = lw;
  const auto lmp = rollkin::sphere_batch(MapX(atom_x[0], 3, N), MapX(atom_v[0], 3, N), MapX(atom_omega[0], 3, N),
                                         Map<const Eigen::VectorXd>(radius, N), Map<const Eigen::VectorXi>(p, nc),
                                         Map<const Eigen::VectorXi>(q, nc));

  // 4. One pass, several measures: the 12 modes with n and the tangent basis (t1, t2) they are
  // expressed in, and Type 3 with the sliding velocity. Outputs left empty are not computed.
  Eigen::Matrix<double, 12, Dynamic> modes(12, nc);
  Eigen::Matrix<double, 3, Dynamic> n(3, nc), type3(3, nc), sliding(3, nc);
  Eigen::Matrix<double, 6, Dynamic> basis(6, nc);
  rollkin::batch::Outputs<double, 3> out;
  out.modes = modes;  // any writable 12 × nc map or matrix; another row count does not compile
  out.normal = n;
  out.basis = basis;
  out.rolling_type3 = type3;
  out.tangential_deformation = sliding;
  rollkin::batch::measures(lmp, out, status, generic);

  // Checks: the same bits from every layout and from the one-pass call, and the per-contact path.
  bool same = std::memcmp(modes.data(), y, sizeof y) == 0;
  int bad = 0;
  for (int k = 0; k < nc; ++k) {
    for (int w = 0; w < 12; ++w) same = same && y_soa[w * nc + k] == y[12 * k + w];
    const int a = p[k], b = q[k];
    using M3 = Map<const Eigen::Vector3d>;
    const auto c = rollkin::make_sphere_contact(M3(x[a]), M3(x[b]), radius[a], radius[b]);
    const rollkin::PairMotion<double, 3> m{M3(v[a]), M3(v[b]), M3(omega[a]), M3(omega[b])};
    const auto ref = rollkin::decompose(c.value(), m).value();
    bad += status[k] != rollkin::Status::ok;
    bad += !(modes.col(k) == ref.y) || !(n.col(k) == c.value().n());
    bad += !(basis.col(k).head<3>() == ref.basis.t1()) || !(basis.col(k).tail<3>() == ref.basis.t2());
    bad += !(type3.col(k) == rollkin::rolling_type3(c.value(), m).value());
    bad += !(sliding.col(k) == rollkin::tangential_deformation(c.value(), m));
  }
  std::printf("contact 0: n = (%.4f %.4f %.4f), Type 3 = (%.4e %.4e %.4e)\n", n(0, 0), n(1, 0), n(2, 0),
              type3(0, 0), type3(1, 0), type3(2, 0));
  std::printf("layouts agree bitwise: %s; differences from the per-contact path: %d\n", same ? "yes" : "no", bad);
  return same && bad == 0 ? 0 : 1;
}
