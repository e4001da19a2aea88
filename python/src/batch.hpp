#pragma once
// rollkin.measures: the spheres/disks batch (batch_measures.hpp) over numpy arrays, zero-copy
// for C-contiguous inputs of one float dtype, the GIL released around the kernel.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include <rollkin/batch.hpp>

#include "arrays.hpp"

namespace rollkin_py {
namespace py = pybind11;

/// The coordinates of `decompose` from their Python names.
inline rollkin::DecompositionOptions decomposition_options(const std::string& rolling, const std::string& rigid) {
  rollkin::DecompositionOptions o;
  if (rolling == "type3") o.rolling = rollkin::RollingCoordinates::type3;
  else if (rolling == "type1") o.rolling = rollkin::RollingCoordinates::type1;
  else throw py::value_error("rolling: '" + rolling + "', expected 'type3' or 'type1'");
  if (rigid == "contact_mean") o.rigid = rollkin::RigidCoordinates::contact_mean;
  else if (rigid == "branch") o.rigid = rollkin::RigidCoordinates::branch;
  else throw py::value_error("rigid: '" + rigid + "', expected 'contact_mean' (Option C) or 'branch' (Option B)");
  return o;
}

/// A fresh output array of W values per contact ((M,) for W = 1, else (M, W)) and its span.
template <class S, int W>
rollkin::ArraySpan<S, W> output(py::dict& out, const char* key, py::ssize_t m) {
  py::array_t<S> a = W == 1 ? py::array_t<S>(std::vector<py::ssize_t>{m})
                              : py::array_t<S>(std::vector<py::ssize_t>{m, py::ssize_t(W)});
  out[key] = a;
  return rollkin::ArraySpan<S, W>(a.mutable_data(), W, 1);
}

template <class S, int D>
py::dict measures(const py::array& x_obj, const py::handle& v_obj, const py::handle& w_obj, const py::handle& r_obj,
                  const py::handle& contacts_obj, const py::object& images_obj, const py::object& box_obj,
                  const py::object& box_rate_obj, const rollkin::DecompositionOptions& options) {
  constexpr int R = rollkin::rot_dim(D);
  const auto x = float_input<S>(x_obj, "positions", -1, {D}, D == 3 ? "(N, 3)" : "(N, 2)");
  const py::ssize_t n = x.shape(0);
  const auto v = float_input<S>(v_obj, "velocities", n, {D}, D == 3 ? "(N, 3)" : "(N, 2)");
  const auto w = D == 3 ? float_input<S>(w_obj, "spins", n, {3}, "(N, 3)")
                        : float_input<S>(w_obj, "spins", n, {0, 1, 3}, "(N,), (N, 1) or (N, 3) in 2D");
  const auto r = float_input<S>(r_obj, "radii", n, {0}, "(N,)");
  const auto pq = integer_input(contacts_obj, "contacts", -1, 2);
  const py::ssize_t m = pq.shape(0);
  const std::int64_t* ids = pq.data();
  for (py::ssize_t k = 0; k < 2 * m; ++k)
    if (ids[k] < 0 || ids[k] >= n)
      throw py::value_error("contacts[" + std::to_string(k / 2) + ", " + std::to_string(k % 2) + "] = " +
                            std::to_string(ids[k]) + ": particle id out of range [0, " + std::to_string(n) + ")");

  rollkin::SphereBatch<S, D, std::int64_t> in;
  in.x = rollkin::aos<D>(x.data());
  in.v = rollkin::aos<D>(v.data());
  const bool spins3 = D == 2 && w.ndim() == 2 && w.shape(1) == 3;
  if (spins3) {  // 2D with LAMMPS-style (N, 3) spins: ω_z, strided, after checking ω_x = ω_y = 0
    for (py::ssize_t i = 0; i < n; ++i)
      if (w.data()[3 * i] != S(0) || w.data()[3 * i + 1] != S(0))
        throw py::value_error("spins: row " + std::to_string(i) +
                              " has a non-zero x or y component; a 2D (disk) spin is about z only");
    in.omega = rollkin::ArrayView<S, R>{w.data() + 2, 3, 1};
  } else {
    in.omega = rollkin::aos<R>(w.data());
  }
  in.radius = rollkin::aos<1>(r.data());
  in.p = rollkin::ArrayView<std::int64_t, 1>{ids, 2, 0};
  in.q = rollkin::ArrayView<std::int64_t, 1>{ids + 1, 2, 0};
  in.count = m;

  // Periodic images: q is taken at x[q] + H·image, moving at v[q] + Ḣ·image.
  std::vector<S> shift_x, shift_v;
  if (!images_obj.is_none()) {
    if (box_obj.is_none())
      throw py::value_error("images given without box: the cell H is needed to place q's image at x[q] + H·image");
    const auto img = integer_input(images_obj, "images", m, D);
    const std::vector<double> h = small_matrix(box_obj, "box", D);
    const std::vector<double> hr = box_rate_obj.is_none() ? std::vector<double>()
                                                          : small_matrix(box_rate_obj, "box_rate", D);
    shift_x.assign(static_cast<std::size_t>(m * D), S(0));
    if (!hr.empty()) shift_v.assign(static_cast<std::size_t>(m * D), S(0));
    for (py::ssize_t k = 0; k < m; ++k)
      for (int i = 0; i < D; ++i) {
        double sx = 0, sv = 0;
        for (int j = 0; j < D; ++j) {
          const auto mj = static_cast<double>(img.data()[k * D + j]);
          sx += h[static_cast<std::size_t>(i * D + j)] * mj;
          if (!hr.empty()) sv += hr[static_cast<std::size_t>(i * D + j)] * mj;
        }
        shift_x[static_cast<std::size_t>(k * D + i)] = static_cast<S>(sx);
        if (!hr.empty()) shift_v[static_cast<std::size_t>(k * D + i)] = static_cast<S>(sv);
      }
    in.shift_x = rollkin::aos<D>(shift_x.data());
    if (!hr.empty()) in.shift_v = rollkin::aos<D>(shift_v.data());
  } else if (!box_rate_obj.is_none()) {
    throw py::value_error("box_rate given without images: it moves the periodic images only");
  }

  py::dict out;
  rollkin::batch::Outputs<S, D> o;
  o.options = options;
  o.normal = output<S, D>(out, "normal", m);
  o.basis = output<S, D*(D - 1)>(out, "basis", m);
  o.modes = output<S, rollkin::motion_dim(D)>(out, "modes", m);
  o.deformation = output<S, D>(out, "deformation", m);
  o.normal_deformation = output<S, 1>(out, "normal_deformation", m);
  o.tangential_deformation = output<S, D>(out, "tangential_deformation", m);
  o.relative_rotation = output<S, R>(out, "relative_rotation", m);
  o.rolling_type1_cross_n = output<S, D>(out, "rolling_type1_cross_n", m);
  if constexpr (D == 3) o.twist = output<S, 1>(out, "twist", m);
  o.rolling_type3 = output<S, D>(out, "rolling_type3", m);
  o.rolling_type2_vector = output<S, D>(out, "rolling_type2_vector", m);
  o.contact_travel = output<S, 2 * D>(out, "contact_travel", m);
  o.rigid_coordinates = output<S, D + R>(out, "rigid_coordinates", m);
  std::vector<rollkin::Status> status(static_cast<std::size_t>(m), rollkin::Status::ok);
  {
    py::gil_scoped_release release;
    rollkin::batch::measures(in, o, status.data());
  }
  py::array_t<std::int32_t> st(std::vector<py::ssize_t>{m});
  for (py::ssize_t k = 0; k < m; ++k) st.mutable_data()[k] = static_cast<std::int32_t>(status[static_cast<std::size_t>(k)]);
  out["status"] = st;
  return out;
}

/// Dispatch on the positions' dtype and dimension.
inline py::dict measures_any(const py::handle& x_obj, const py::handle& v, const py::handle& w, const py::handle& r,
                             const py::handle& contacts, const py::object& images, const py::object& box,
                             const py::object& box_rate, const std::string& rolling, const std::string& rigid) {
  const py::array x = as_ndarray(x_obj, "positions");
  const rollkin::DecompositionOptions o = decomposition_options(rolling, rigid);
  if (x.ndim() != 2 || (x.shape(1) != 2 && x.shape(1) != 3))
    throw py::value_error("positions: shape " + shape_of(x) + ", expected (N, 3) (spheres) or (N, 2) (disks)");
  const bool d3 = x.shape(1) == 3;
  if (py::isinstance<py::array_t<double>>(x))
    return d3 ? measures<double, 3>(x, v, w, r, contacts, images, box, box_rate, o)
              : measures<double, 2>(x, v, w, r, contacts, images, box, box_rate, o);
  if (py::isinstance<py::array_t<float>>(x))
    return d3 ? measures<float, 3>(x, v, w, r, contacts, images, box, box_rate, o)
              : measures<float, 2>(x, v, w, r, contacts, images, box, box_rate, o);
  throw py::type_error("positions: dtype " + dtype_of(x) + ", expected float64 or float32");
}

}  // namespace rollkin_py
