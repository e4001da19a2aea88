#pragma once
// What a measured state takes from the system: its touching pairs as contact records, its
// geometry (cell, positions, radii, contacts, the shapes) as the start of a StateIncrement
// (snapshot.hpp), and the snapshot of a candidate measured state (Snap).
#include "snapshot.hpp"
#include "system.hpp"

#include <cstdint>
#include <vector>

namespace dem {

/// The touching pairs of a system as contact records (force on j split along the normal).
template <int Dim>
std::vector<ContactRecord<Dim>> contact_records(const System<Dim>& s) {
  std::vector<ContactRecord<Dim>> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (auto k = static_cast<std::size_t>(s.list.row[i]);
         k < static_cast<std::size_t>(s.list.row[i + 1]); ++k) {
      const Entry<Dim>& e = s.list.entries[k];
      if (!e.h.touching) continue;
      ContactRecord<Dim> c;
      c.i = static_cast<std::int32_t>(i);
      c.j = e.j;
      c.image = e.image().template cast<int>();
      const Vec<Dim> l = s.x[static_cast<std::size_t>(e.j)] + s.H * e.image() - s.x[i];
      const Vec<Dim> nn = law_normal(s, e, l);
      const Vec<Dim>& fj = s.list.jside[static_cast<std::size_t>(e.slot)].f;
      c.force_n = fj.dot(nn) * nn;
      c.force_t = fj - c.force_n;
      c.sliding = e.h.sliding != 0;
      out.push_back(c);
    }
  return out;
}

/// The geometry of a measured state from the system: cell, positions, radii, the touching pairs
/// (contact_records) and, for shapes, each particle's semi-axes and orientation (and oval and its angle).
template <int Dim>
void set_state_geometry(StateIncrement<Dim>& s, const System<Dim>& sys) {
  s.cell = sys.H;
  s.x = sys.x;
  s.radius = sys.rad;
  s.contacts = contact_records(sys);
  if (sys.ellipses)  // the shapes: the analysis takes each contact from the solver
    for (std::size_t i = 0; i < sys.size(); ++i) {
      const shapes::Ellipsoid<Dim> e = sys.body(i);
      s.semi_axes.push_back(e.semi_axes);
      s.orientation.push_back(e.R);
      if (sys.ovals) {
        const shapes::OvalBody o = sys.oval_body(i, sys.x[i]);
        s.ovals.push_back(o.shape);
        s.oval_angle.push_back(o.angle);
      }
    }
}

/// Snapshot of the system at a candidate measured state.
template <int Dim>
struct Snap {
  bool valid = false;
  std::int64_t step = 0;
  double strain = 0, q = 0;
  double servo_int[3] = {0, 0, 0};
  System<Dim> sys;
};

}  // namespace dem
