#pragma once
// The system's checkpoint records: every field of a System (state, neighbour list with its
// contact history, contact law, parameters, diagnostics, the shapes' state) written and read
// one by one through checkpoint.hpp's Writer and Reader. Run's checkpoints (protocol.hpp) use it.
#include "checkpoint.hpp"
#include "system.hpp"

namespace dem {

/// Every field of a contact law, in the checkpoints' order (one by one: no padding on disk).
template <class Law, class F>
void law_fields(Law& law, F f) {
  f(law.kn); f(law.kt); f(law.mu); f(law.gamma_n); f(law.gamma_t);
  f(law.kr); f(law.gamma_r); f(law.mu_r); f(law.ktw); f(law.gamma_tw); f(law.mu_tw);
  f(law.transport); f(law.rolling); f(law.twist_arm);
}

/// Writes the whole system (state, list with history, parameters, diagnostics).
template <int Dim>
void save_system(Writer& w, const System<Dim>& s) {
  w.pod(s.H); w.pod(s.Hdot);
  w.vec(s.x); w.vec(s.v); w.vec(s.f); w.vec(s.w); w.vec(s.t);
  w.vec(s.rad); w.vec(s.mass); w.vec(s.inv_m); w.vec(s.inv_I);
  w.vec_fields(s.list.entries, [](auto& put, const Entry<Dim>& e) {
    put(e.j); put(e.slot); put(e.meff); put(e.code);
    put(e.h.s.tangential); put(e.h.s.rolling); put(e.h.s.twist); put(e.h.s.n);
    put(e.h.touching); put(e.h.sliding);
  });
  w.vec(s.list.row);
  w.vec_fields(s.list.jside, [](auto& put, const JSide<Dim>& e) { put(e.f); put(e.t); });
  w.vec(s.list.inc_row); w.vec(s.list.x_build); w.pod(s.list.H_build); w.pod(s.list.builds);
  law_fields(s.law, [&](const auto& v) { w.pod(v); });
  w.pod(s.dt); w.pod(s.skin); w.pod(s.drag);
  w.pod(s.stress); w.pod(s.n_contacts); w.pod(s.sum_fc); w.pod(s.sum_fi);
  if (s.ellipses && Dim == 2) w.vec(s.angle);  // disks, spheres: the file as before
  if (s.ellipses && Dim == 3) {
    w.vec(s.orient);
    w.vec(s.Lmom);
    w.vec(s.inertia);
  }
}
/// Reads what save_system wrote.
template <int Dim>
void load_system(Reader& r, System<Dim>& s) {
  r.pod(s.H); r.pod(s.Hdot);
  r.vec(s.x); r.vec(s.v); r.vec(s.f); r.vec(s.w); r.vec(s.t);
  r.vec(s.rad); r.vec(s.mass); r.vec(s.inv_m); r.vec(s.inv_I);
  r.vec(s.list.entries); r.vec(s.list.row); r.vec(s.list.jside); r.vec(s.list.inc_row);
  r.vec(s.list.x_build); r.pod(s.list.H_build); r.pod(s.list.builds);
  law_fields(s.law, [&](auto& v) { r.pod(v); });
  r.pod(s.dt); r.pod(s.skin); r.pod(s.drag);
  r.pod(s.stress); r.pod(s.n_contacts); r.pod(s.sum_fc); r.pod(s.sum_fi);
  if (s.ellipses && Dim == 2) r.vec(s.angle);  // s.ellipses set from the parameters (Run's constructor)
  if (s.ellipses && Dim == 3) {
    r.vec(s.orient);
    r.vec(s.Lmom);
    r.vec(s.inertia);
  }
}

}  // namespace dem
