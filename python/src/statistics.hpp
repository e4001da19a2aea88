#pragma once
// rollkin.statistics and rollkin.table: the example driver's statistics and paper-style table
// (examples/dem: measure.hpp, analysis.hpp, table.hpp, as rollkin-analyze uses them) over numpy
// arrays of one snapshot's rates (or one increment).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "analysis.hpp"  // examples/dem
#include "arrays.hpp"

namespace rollkin_py {
namespace py = pybind11;

template <int D>
dem::StateSummary statistics(const py::handle& x_obj, const py::handle& v_obj, const py::handle& w_obj,
                             const py::handle& r_obj, const py::handle& contacts_obj, const py::object& images_obj,
                             const py::object& box_obj, const py::object& box_rate_obj, double strain_rate,
                             double mean_diameter, const std::string& label) {
  const char* shape = D == 3 ? "(N, 3)" : "(N, 2)";
  const auto x = float_input<double>(x_obj, "positions", -1, {D}, shape);
  const py::ssize_t n = x.shape(0);
  const auto v = float_input<double>(v_obj, "velocities", n, {D}, shape);
  const auto w = D == 3 ? float_input<double>(w_obj, "spins", n, {3}, "(N, 3)")
                        : float_input<double>(w_obj, "spins", n, {0}, "(N,) in 2D");
  const auto r = float_input<double>(r_obj, "radii", n, {0}, "(N,)");
  const auto pq = integer_input(contacts_obj, "contacts", -1, 2);
  const py::ssize_t m = pq.shape(0);
  if (!(std::isfinite(strain_rate) && strain_rate != 0))
    throw py::value_error("strain_rate: must be finite and non-zero (it normalises the rates)");
  if (!(mean_diameter >= 0) || !std::isfinite(mean_diameter))
    throw py::value_error("mean_diameter: must be finite and > 0 (0: the particles' mean diameter)");

  dem::StateIncrement<D> s;
  s.label = label.c_str();
  s.d_eps = strain_rate;
  s.strain = s.q_over_p0 = s.void_ratio = std::nan("");
  double dsum = 0;
  for (py::ssize_t i = 0; i < n; ++i) {
    dem::Vec<D> xi, vi;
    for (int c = 0; c < D; ++c) xi(c) = x.data()[i * D + c], vi(c) = v.data()[i * D + c];
    dem::Rot<D> wi;
    for (int c = 0; c < rollkin::rot_dim(D); ++c) wi(c) = w.data()[i * rollkin::rot_dim(D) + c];
    s.x.push_back(xi);
    s.du.push_back(vi);
    s.dtheta.push_back(wi);
    s.radius.push_back(r.data()[i]);
    dsum += 2 * r.data()[i];
  }
  s.mean_diameter = mean_diameter > 0 ? mean_diameter : (n > 0 ? dsum / static_cast<double>(n) : 1.0);
  if (!box_obj.is_none()) {
    const std::vector<double> h = small_matrix(box_obj, "box", D);
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) s.cell(i, j) = h[static_cast<std::size_t>(i * D + j)];
  }
  if (!box_rate_obj.is_none()) {
    if (images_obj.is_none()) throw py::value_error("box_rate given without images: it moves the periodic images only");
    const std::vector<double> h = small_matrix(box_rate_obj, "box_rate", D);
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) s.d_cell(i, j) = h[static_cast<std::size_t>(i * D + j)];
  }
  if (!images_obj.is_none() && box_obj.is_none())
    throw py::value_error("images given without box: the cell H is needed to place q's image at x[q] + H·image");
  const bool has_images = !images_obj.is_none();
  py::array_t<std::int64_t> img;
  if (has_images) img = integer_input(images_obj, "images", m, D);
  for (py::ssize_t k = 0; k < m; ++k) {
    dem::ContactRecord<D> c;
    const std::int64_t p = pq.data()[2 * k], q = pq.data()[2 * k + 1];
    for (const std::int64_t id : {p, q})
      if (id < 0 || id >= n)
        throw py::value_error("contacts[" + std::to_string(k) + "]: particle id " + std::to_string(id) +
                              " out of range [0, " + std::to_string(n) + ")");
    c.i = static_cast<std::int32_t>(p);
    c.j = static_cast<std::int32_t>(q);
    if (has_images)
      for (int a = 0; a < D; ++a) c.image(a) = static_cast<int>(img.data()[k * D + a]);
    s.contacts.push_back(c);
  }
  py::gil_scoped_release release;
  std::vector<dem::ContactMeasures<D>> ms;
  ms.reserve(s.contacts.size());
  for (const dem::ContactRecord<D>& c : s.contacts) ms.push_back(dem::measure_contact(dem::contact_input(s, c)));
  return dem::summarise(s, ms);
}

/// The rows of the Python table: the driver's outside-driver rows, and no void ratio (no volume).
inline dem::TableOptions table_options(bool increments) {
  dem::TableOptions t;
  dem::outside_driver_rows(t, increments);
  t.omit.push_back("void_ratio");
  return t;
}

inline py::dict summary_dict(const dem::StateSummary& s) {
  const dem::TableOptions t = table_options(false);
  py::dict d;
  for (const dem::detail::TableRow& r : dem::detail::table_rows())
    if ((r.dims == 0 || r.dims == s.dim) && std::find(t.omit.begin(), t.omit.end(), r.key) == t.omit.end())
      d[r.key] = r.get(s);
  return d;
}

/// The table of several summaries (printed text), written to out_dir/table.csv and table.md.
inline std::string table(const std::vector<dem::StateSummary>& rows, const std::string& out_dir,
                         const std::string& title, bool increments) {
  if (rows.empty()) throw py::value_error("table: no summaries");
  dem::TableOptions t = table_options(increments);
  t.title = title;
  t.subtitle = increments ? ": increments normalised by D̄·dε and dε" : ": rates normalised by D̄·ε̇ and ε̇";
  t.paper = false;
  t.digits = 17;
  t.notes = "Statistics over the contacts; std is the population standard deviation.\n";
  std::ostringstream os;
  dem::write_tables(rows, rows.front().dim, out_dir, os, t);
  return os.str();
}

inline void bind_statistics(py::module_& m) {
  py::class_<dem::StateSummary>(m, "Summary",
                                "The statistics of one state (rollkin.statistics): as_dict() gives the rows of "
                                "the paper-style table by key; rollkin.table prints several side by side.")
      .def_readonly("label", &dem::StateSummary::label)
      .def_readonly("dim", &dem::StateSummary::dim)
      .def("as_dict", &summary_dict)
      .def("__repr__", [](const dem::StateSummary& s) {
        return "<rollkin.Summary '" + s.label + "', " + std::to_string(s.dim) + "D>";
      });
  m.def(
      "statistics",
      [](const py::handle& x, const py::handle& v, const py::handle& w, const py::handle& r, const py::handle& c,
         const py::object& images, const py::object& box, const py::object& box_rate, double strain_rate,
         double mean_diameter, const std::string& label) {
        const py::array xa = as_ndarray(x, "positions");
        if (xa.ndim() == 2 && xa.shape(1) == 2)
          return statistics<2>(x, v, w, r, c, images, box, box_rate, strain_rate, mean_diameter, label);
        return statistics<3>(x, v, w, r, c, images, box, box_rate, strain_rate, mean_diameter, label);
      },
      py::arg("positions"), py::arg("velocities"), py::arg("spins"), py::arg("radii"), py::arg("contacts"),
      py::arg("images") = py::none(), py::arg("box") = py::none(), py::arg("box_rate") = py::none(),
      py::arg("strain_rate") = 1.0, py::arg("mean_diameter") = 0.0, py::arg("label") = "state",
      "statistics(positions, velocities, spins, radii, contacts, images=None, box=None, box_rate=None,\n"
      "           strain_rate=1.0, mean_diameter=0, label='state') -> Summary\n\n"
      "The statistics of rollkin-analyze and the example driver over the contacts (float64 arrays as\n"
      "for rollkin.measures): fabric counts, Types 3 and 2 normalised by D-bar * strain_rate, twist and\n"
      "Type 1 by strain_rate (mean vector, mean and std of the magnitudes, fast/slow fractions).\n"
      "Contacts whose gap exceeds 1e-3 (r_p + r_q) are left out (status 'geometry:separated').\n"
      "mean_diameter 0: the particles' mean diameter.");
  m.def("table", &table, py::arg("summaries"), py::arg("out"), py::arg("title") = "rollkin",
        py::arg("increments") = false,
        "The paper-style table of the summaries (returned as text) and out/table.csv (17 digits), table.md.");
}

}  // namespace rollkin_py
