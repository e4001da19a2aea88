// The Python module rollkin._rollkin (python/rollkin/__init__.py re-exports it): the spheres/disks
// batch over numpy arrays (batch.hpp here), the general path for single contacts, the
// instantaneous objectivity checks of testing.hpp on Python functions, and the example driver's
// statistics and table (statistics.hpp here). A consumer of the public API in include/ and of
// examples/dem's measuring half: nothing here computes a measure itself.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <utility>

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "arrays.hpp"
#include "batch.hpp"
#include "statistics.hpp"

namespace rollkin_py {
namespace py = pybind11;
using rollkin::Status;

/// rollkin.StatusError (a ValueError): args = (message, status name).
py::object& status_error() {
  static py::object e;
  return e;
}
[[noreturn]] void raise_status(Status s, const std::string& what) {
  const std::string msg = what + ": " + rollkin::status_name(s) + " (" + rollkin::describe(s) + ")";
  PyErr_SetObject(status_error().ptr(), py::make_tuple(msg, rollkin::status_name(s)).ptr());
  throw py::error_already_set();
}

/// The value of a checked result: raises StatusError (strict) or returns (value, status name).
template <class T, class F>
py::object checked(const rollkin::Checked<T>& c, bool strict, const char* what, F&& to_py) {
  if (strict) {
    if (!c.ok()) raise_status(c.status(), what);
    return to_py(c.value_or_fallback());
  }
  return py::make_tuple(to_py(c.value_or_fallback()), rollkin::status_name(c.status()));
}

/// A measure's value of any type as a float64 vector (for the checks of a Python measure).
inline Eigen::VectorXd as_vector(const py::object& r) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
  if (!a) throw py::type_error("the measure must return a number or an array of numbers, got " + type_name(r));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
}

template <int D>
void bind_dim(py::module_& m) {
  using S = double;
  using C = rollkin::Contact<S, D>;
  using M = rollkin::PairMotion<S, D>;
  using V = rollkin::Vec<S, D>;
  using Mat = rollkin::Mat<S, D>;
  using Rot = rollkin::Rot<S, D>;
  const std::string dim = D == 3 ? "3D" : "2D";

  py::class_<C>(m, ("Contact" + dim).c_str(),
                "A contact of two bodies on the general path (theory §1): reference points x_p, x_q, contact "
                "point x_c, unit normal n out of p, curvature tensors K_p, K_q. Made by make_contact or "
                "sphere_contact; read-only.")
      .def_property_readonly("x_p", [](const C& c) { return V(c.x_p()); })
      .def_property_readonly("x_q", [](const C& c) { return V(c.x_q()); })
      .def_property_readonly("x_c", [](const C& c) { return V(c.x_c()); })
      .def_property_readonly("n", [](const C& c) { return V(c.n()); })
      .def_property_readonly("K_p", [](const C& c) { return Mat(c.K_p()); })
      .def_property_readonly("K_q", [](const C& c) { return Mat(c.K_q()); })
      .def_property_readonly("l", [](const C& c) { return V(c.l()); }, "branch vector x_q - x_p")
      .def("__repr__", [dim](const C& c) {
        return "<rollkin.Contact" + dim + " x_c=" + std::string(py::str(py::repr(py::cast(V(c.x_c()))))) + ">";
      });

  py::class_<M>(m, ("Motion" + dim).c_str(),
                "The incremental motion (or velocities) of a pair: du_p, du_q (translations of the reference "
                "points), dth_p, dth_q (rotations; in 2D arrays of one value, about z). Made by motion().")
      .def_readonly("du_p", &M::du_p)
      .def_readonly("du_q", &M::du_q)
      .def_readonly("dth_p", &M::dth_p)
      .def_readonly("dth_q", &M::dth_q)
      .def("vector", &M::vector, "the stacked [du_p, du_q, dth_p, dth_q] (12 values in 3D, 6 in 2D)");

  m.def(
      "make_contact",
      [](const V& x_p, const V& x_q, const V& x_c, const V& n, const Mat& K_p, const Mat& K_q) {
        const auto c = rollkin::make_contact(x_p, x_q, x_c, n, K_p, K_q);
        if (!c.ok()) raise_status(c.status(), "make_contact");
        return c.value_or_fallback();
      },
      py::arg("x_p"), py::arg("x_q"), py::arg("x_c"), py::arg("n"), py::arg("K_p"), py::arg("K_q"),
      "make_contact(x_p, x_q, x_c, n, K_p, K_q) -> Contact3D or Contact2D\n\n"
      "The general path (theory §1): reference points, contact point, unit normal out of p and the\n"
      "curvature tensors (negative for convex bodies, e.g. sphere_curvature(radius, n)). Raises\n"
      "StatusError (non_unit_normal, coincident_reference_points, curvature_not_tangent, ...).");
  m.def(
      "sphere_contact",
      [](const V& x_p, const V& x_q, S r_p, S r_q) {
        const auto c = rollkin::make_sphere_contact(x_p, x_q, r_p, r_q);
        if (!c.ok()) raise_status(c.status(), "sphere_contact");
        return c.value_or_fallback().contact();
      },
      py::arg("x_p"), py::arg("x_q"), py::arg("r_p"), py::arg("r_q"),
      "sphere_contact(x_p, x_q, r_p, r_q) -> Contact\n\nTwo spheres (disks) by centres and radii, as a "
      "general contact: n = (x_q - x_p)/|x_q - x_p|, contact point mid-way in the overlap.");
  m.def(
      "sphere_curvature", [](S radius, const V& n) { return Mat(rollkin::sphere_curvature(radius, n)); },
      py::arg("radius"), py::arg("n"), "-(I - n n^T)/radius: the curvature tensor of a sphere (disk) at normal n");
  if constexpr (D == 3) {
    m.def(
        "motion",
        [](const V& du_p, const V& du_q, const Rot& dth_p, const Rot& dth_q) {
          const auto mm = rollkin::make_motion(du_p, du_q, dth_p, dth_q);
          if (!mm.ok()) raise_status(mm.status(), "motion");
          return mm.value_or_fallback();
        },
        py::arg("du_p"), py::arg("du_q"), py::arg("dth_p"), py::arg("dth_q"),
        "motion(du_p, du_q, dth_p, dth_q) -> Motion3D or Motion2D\n\nTranslations of the reference points "
        "and rotations (3 values each in 3D; in 2D the rotations are numbers, about z). Velocities work\n"
        "the same (everything is linear). Raises StatusError(non_finite_input) on NaN or Inf.");
  } else {
    m.def(
        "motion",
        [](const V& du_p, const V& du_q, S dth_p, S dth_q) {
          const auto mm = rollkin::make_motion(du_p, du_q, dth_p, dth_q);
          if (!mm.ok()) raise_status(mm.status(), "motion");
          return mm.value_or_fallback();
        },
        py::arg("du_p"), py::arg("du_q"), py::arg("dth_p"), py::arg("dth_q"));
  }

  // The measures of one contact (deformation.hpp, rolling.hpp, rolling_type2.hpp, rigid.hpp).
  m.def("deformation", [](const C& c, const M& mm) { return V(rollkin::deformation(c, mm)); },
        py::arg("contact"), py::arg("motion"), "du^def = dv^q - dv^p at the contact point (eq. 1)");
  m.def("normal_deformation", [](const C& c, const M& mm) { return rollkin::normal_deformation(c, mm); },
        py::arg("contact"), py::arg("motion"), "n . du^def");
  m.def("tangential_deformation", [](const C& c, const M& mm) { return V(rollkin::tangential_deformation(c, mm)); },
        py::arg("contact"), py::arg("motion"), "sliding P du^def");
  m.def("relative_rotation", [](const C& c, const M& mm) { return Rot(rollkin::relative_rotation(c, mm)); },
        py::arg("contact"), py::arg("motion"), "dth^rel = dth^q - dth^p (eq. 2)");
  m.def("rolling_type1_cross_n", [](const C& c, const M& mm) { return V(rollkin::rolling_type1_cross_n(c, mm)); },
        py::arg("contact"), py::arg("motion"), "Type 1 rolling dth^rel x n (eq. 5)");
  if constexpr (D == 3)
    m.def("twist", [](const C& c, const M& mm) { return rollkin::twist(c, mm); }, py::arg("contact"),
          py::arg("motion"), "twist dth^rel . n (eq. 6), 3D only");
  m.def(
      "rolling_type3",
      [](const C& c, const M& mm, bool strict) {
        return checked(rollkin::rolling_type3(c, mm), strict, "rolling_type3", [](const V& v) { return py::cast(v); });
      },
      py::arg("contact"), py::arg("motion"), py::arg("strict") = true,
      "Type 3 rolling (eq. 11). strict=False returns (value, status name) instead of raising StatusError\n"
      "(singular_curvature_sum: the pseudo-inverse fallback).");
  m.def(
      "rolling_type2_vector",
      [](const C& c, const M& mm, bool strict) {
        return checked(rollkin::rolling_type2_vector(c, mm), strict, "rolling_type2_vector",
                       [](const V& v) { return py::cast(v); });
      },
      py::arg("contact"), py::arg("motion"), py::arg("strict") = true, "Type 2 rolling vector (eqs. 8-10)");
  m.def(
      "rigid_coordinates",
      [](const C& c, const M& mm, const std::string& rigid) {
        const auto r = rollkin::rigid_coordinates(c, mm, decomposition_options("type3", rigid).rigid);
        Eigen::Matrix<S, D + rollkin::rot_dim(D), 1> y;
        y << r.dw_c, r.dOmega;
        return y;
      },
      py::arg("contact"), py::arg("motion"), py::arg("rigid") = "contact_mean",
      "[dw_c, dOmega]: the rigid coordinates (theory §5), Option C ('contact_mean') or B ('branch')");
  m.def(
      "decompose",
      [](const C& c, const M& mm, const std::string& rolling, const std::string& rigid, bool strict) {
        const auto modes = rollkin::decompose(c, mm, decomposition_options(rolling, rigid));
        return checked(modes, strict, "decompose", [](const rollkin::Modes<S, D>& y) { return py::cast(y.y); });
      },
      py::arg("contact"), py::arg("motion"), py::arg("rolling") = "type3", py::arg("rigid") = "contact_mean",
      py::arg("strict") = true,
      "decompose(contact, motion, rolling='type3', rigid='contact_mean', strict=True) -> ndarray\n\n"
      "The 12 (2D: 6) mode coordinates y = T m (theory §6) on the basis tangent_basis(n):\n"
      "3D: normal, slide_1, slide_2, roll_1, roll_2, twist, wc_x, wc_y, wc_z, omega_x, omega_y, omega_z;\n"
      "2D: normal, slide, roll, wc_x, wc_y, omega (rollkin.MODE_NAMES). rolling='type1' uses Type 1 x n,\n"
      "rigid='branch' Option B. strict=False returns (y, status name) instead of raising StatusError.");
  m.def(
      "tangent_basis",
      [](const C& c) { return Eigen::Matrix<S, D, Eigen::Dynamic>(rollkin::tangent_basis(c.n()).matrix); },
      py::arg("contact"), "the basis of decompose's tangential coordinates: a (D, D-1) array, columns t1 (and t2 in 3D)");

  using Report = rollkin::check::DefectReport<S, D>;
  py::class_<Report>(m, ("DefectReport" + dim).c_str(),
                     "The worst case of objectivity_defect / reference_point_defect: ok (also bool(report)), "
                     "relative_defect, max_defect, tolerance, trials, seed, worst_trial, worst_draw, message().")
      .def_readonly("ok", &Report::ok)
      .def_readonly("relative_defect", &Report::relative_defect)
      .def_readonly("max_defect", &Report::max_defect)
      .def_readonly("tolerance", &Report::tolerance)
      .def_readonly("trials", &Report::trials)
      .def_readonly("seed", &Report::seed)
      .def_readonly("worst_trial", &Report::worst_trial)
      .def_property_readonly("worst_draw", [](const Report& r) { return std::string(r.worst_draw); })
      .def("message", &Report::message)
      .def("__bool__", [](const Report& r) { return r.ok; })
      .def("__repr__", &Report::message);

  // The checks of testing.hpp on a Python measure: `check(measure, c, m, options)`.
  const auto def_check = [&m](const char* name, auto check, const char* doc) {
    m.def(
        name,
        [check](const py::function& f, const C& c, const M& mm, int trials, std::uint64_t seed, double tolerance) {
          if (trials < 1) throw py::value_error("trials: must be at least 1");
          if (!(tolerance >= 0)) throw py::value_error("tolerance: must be >= 0 (0: the default for float64)");
          rollkin::check::CheckOptions o;
          o.trials = trials;
          o.seed = seed;
          o.tolerance = tolerance;
          const auto measure = [&f](const C& cc, const M& m2) { return as_vector(f(cc, m2)); };
          return check(measure, c, mm, o);
        },
        py::arg("measure"), py::arg("contact"), py::arg("motion"), py::arg("trials") = 64,
        py::arg("seed") = 20261212, py::arg("tolerance") = 0.0, doc);
  };
  def_check(
      "objectivity_defect",
      [](const auto& f, const C& c, const M& mm, const rollkin::check::CheckOptions& o) {
        return rollkin::check::objectivity_defect(f, c, mm, o);
      },
      "objectivity_defect(measure, contact, motion, trials=64, seed=20261212, tolerance=0) -> DefectReport\n\n"
      "Worst change of measure(contact, motion) (a Python function returning a number or an array)\n"
      "under seeded random superposed rigid motions, plus a pure spin about n and a pure translation\n"
      "(theory §2). report.ok: relative defect <= tolerance; report.message() names the worst draw.");
  def_check(
      "reference_point_defect",
      [](const auto& f, const C& c, const M& mm, const rollkin::check::CheckOptions& o) {
        return rollkin::check::reference_point_defect(f, c, mm, o);
      },
      "reference_point_defect(measure, contact, motion, trials=64, seed=20261212, tolerance=0) -> DefectReport\n\n"
      "Worst change of measure(contact, motion) when both reference points move by up to l/2 (seeded).");
}

}  // namespace rollkin_py

PYBIND11_MODULE(_rollkin, m) {
  namespace py = pybind11;
  m.doc() = "rollkin's C++ core (see help(rollkin))";
  rollkin_py::status_error() = py::reinterpret_borrow<py::object>(
      PyErr_NewExceptionWithDoc("rollkin.StatusError",
                                "A rollkin::Status other than ok: args = (message, status name).",
                                PyExc_ValueError, nullptr));
  m.attr("StatusError") = rollkin_py::status_error();
  py::list names;
  for (const rollkin::Status s : rollkin::all_statuses) names.append(rollkin::status_name(s));
  m.attr("STATUS_NAMES") = names;
  py::list descriptions;
  for (const rollkin::Status s : rollkin::all_statuses) descriptions.append(rollkin::describe(s));
  m.attr("STATUS_DESCRIPTIONS") = descriptions;
  py::dict mode_names;  // rollkin.MODE_NAMES: the library's names of decompose's coordinates
  const auto as_tuple = [](const auto& a) {
    py::list l;
    for (const char* name : a) l.append(name);
    return py::tuple(l);
  };
  mode_names[py::int_(3)] = as_tuple(rollkin::mode_names<3>());
  mode_names[py::int_(2)] = as_tuple(rollkin::mode_names<2>());
  m.attr("MODE_NAMES") = mode_names;
  m.attr("__version__") = ROLLKIN_VERSION_STRING;
  rollkin_py::bind_dim<3>(m);
  rollkin_py::bind_dim<2>(m);
  rollkin_py::bind_statistics(m);
  m.def("measures", &rollkin_py::measures_any, py::arg("positions"), py::arg("velocities"), py::arg("spins"),
        py::arg("radii"), py::arg("contacts"), py::arg("images") = py::none(), py::arg("box") = py::none(),
        py::arg("box_rate") = py::none(), py::arg("rolling") = "type3", py::arg("rigid") = "contact_mean",
        "The batch kernel behind rollkin.measures (returns a dict); use rollkin.measures.");
}
