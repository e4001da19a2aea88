#pragma once
// The driver's force loop (System<Dim>::compute_forces, declared in system.hpp): each sphere's
// step rotation computed once (fill_step_rotations), pass 1 over the list's rows
// (force_pass.hpp; its VEX and EVEX clones, force_pass_vex.hpp) in a fixed block partition,
// the contact law's and the shape solvers' refusals named, pass 2 gathering each particle's j
// sides; the stress and diagnostics. Compiled once for each Dim, in system_forces_2d.cpp and
// system_forces_3d.cpp (build time: the pass's clones and the law's lanes are the driver's
// heaviest code); every other file calls the compiled System<Dim>::compute_forces.
#include "force_pass_vex.hpp"
#include "system.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

template <int Dim>
void System<Dim>::compute_forces() {
  const std::size_t n = size();
  const M L = Hdot * H.inverse();
  const bool want_diag = diag;
  V shift[kImages<Dim>];  // H * image for every image code
  for (int c = 0; c < kImages<Dim>; ++c) shift[c] = H * image_of_code<Dim>(c);
  std::vector<typename RowsPass<Dim>::BlockSums> blk(kBlocks);
  const std::size_t ne = list.entries.size();
  const bool only_cand = !ellipses && cand.usable(H, list.builds, n, ne);  // ellipses: every entry
  if (!only_cand) {
    cand.skin = candidate_skin();
    cand.prepare_full(n, ne);
  }
  if (ovals) {  // the ovals' angles and shapes, once per particle
    ovals_.resize(n);
    for (std::size_t i = 0; i < n; ++i) ovals_[i] = oval_body(i, V::Zero());
  } else if (ellipses) {  // the shapes' orientations and semi-axes, once per particle
    bodies_.resize(n);
    for (std::size_t i = 0; i < n; ++i) bodies_[i] = body(i, V::Zero());
  }
  const rollkin::StepRotation<double, Dim>* rots = nullptr;
  if constexpr (Dim == 3)
    if (!ellipses) {
      fill_step_rotations();
      rots = rot_.data();
    }
  RowsPass<Dim> pass{x, v, w, rad, f, t, list, cand, law.spring(), dt,
                     ellipses && !ovals ? bodies_.data() : nullptr,
                     ovals ? ovals_.data() : nullptr, rots};
  std::vector<double> blk_fi(kBlocks, 0.0);
  const PassEncoding enc = pass_encoding();  // the VEX or EVEX clone? (force_pass_vex.hpp)
  // rolling and twisting off: the loop with their arithmetic compiled out (the same bits)
  const bool off = !(law.kr > 0) && !(law.ktw > 0);
  // pass 1: rows (entries owned by i), accumulating i's side directly
#pragma omp parallel for schedule(static) if (parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::size_t i0 = n * b / kBlocks, i1 = n * (b + 1) / kBlocks;
    if (ellipses) {
      if (want_diag)
        run_rows<true, false, true>(pass, enc, i0, i1, L, shift, blk[b]);
      else
        run_rows<false, false, true>(pass, enc, i0, i1, L, shift, blk[b]);
    } else if (only_cand) {
      if (want_diag)
        run_rows<true, true>(pass, enc, i0, i1, L, shift, blk[b]);
      else if (off)
        run_rows<false, true, false, true>(pass, enc, i0, i1, L, shift, blk[b]);
      else
        run_rows<false, true>(pass, enc, i0, i1, L, shift, blk[b]);
    } else {
      if (want_diag)
        run_rows<true, false>(pass, enc, i0, i1, L, shift, blk[b]);
      else if (off)
        run_rows<false, false, false, true>(pass, enc, i0, i1, L, shift, blk[b]);
      else
        run_rows<false, false>(pass, enc, i0, i1, L, shift, blk[b]);
    }
  }
  for (const auto& b : blk)  // the law refused a pair (bad input): stop, naming it
    if (b.status != rollkin::Status::ok)
      throw std::runtime_error("contact law: " + std::string(rollkin::describe(b.status)) +
                               " at the pair (" + std::to_string(b.bad_i) + ", " +
                               std::to_string(b.bad_j) + ")");
  for (const auto& b : blk)  // the ellipse contact solver failed: stop, naming the pair
    if (b.solver != shapes::ContactStatus::touching)
      throw std::runtime_error(std::string(ovals ? "oval" : Dim == 2 ? "ellipse" : "ellipsoid") +
                               " contact solver: " +
                               std::string(shapes::status_name(b.solver)) + " at the pair (" +
                               std::to_string(b.bad_i) + ", " + std::to_string(b.bad_j) + ")");
  if (only_cand) {
    ++cand.walks;
  } else {
    cand.recorded_at(H, max_radius(), list.builds, ne);
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      cand.collect_j_sides(list.inc_row.data(), n * b / kBlocks, n * (b + 1) / kBlocks);
    }
  }
  cand.evaluated_at(H);
  // pass 2: j sides, gathered in a fixed order
#pragma omp parallel for schedule(static) if (parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    blk_fi[b] = gather_j_sides(n * b / kBlocks, n * (b + 1) / kBlocks, want_diag);
  }
  M sig = M::Zero();
  if (want_diag) {
    sum_fc = 0;
    sum_fi = 0;
  }
  n_contacts = 0;
  for (std::size_t b = 0; b < kBlocks; ++b) {
    sig += blk[b].sig;
    if (want_diag) {
      sum_fc += blk[b].fc;
      sum_fi += blk_fi[b];
    }
    n_contacts += blk[b].nc;
  }
  stress = 0.5 * (sig + sig.transpose()) / volume();
}

template <int Dim>
void System<Dim>::fill_step_rotations() {
  const std::size_t n = size();
  if (law.transport == rollkin::HistoryTransport::project) {  // the law does not turn by them
    rot_.assign(n, rollkin::StepRotation<double, Dim>{});
    return;
  }
  rot_.resize(n);  // no allocation once sized
#pragma omp parallel for schedule(static) if (parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const R* const ws = w.data();  // locals, as in first_half()
    rollkin::StepRotation<double, Dim>* const rs = rot_.data();
    const double step = dt;
    const std::size_t i1 = n * (b + 1) / kBlocks;
    for (std::size_t i = n * b / kBlocks; i < i1; ++i) rs[i] = rollkin::step_rotation(ws[i] * step);
  }
}

template <int Dim>
DEM_INLINE double System<Dim>::gather_j_sides(std::size_t p0, std::size_t p1,
                                              bool want_diag) {
  double fi_sum = 0;
  V* const fs = f.data();  // locals, as in first_half()
  R* const ts = t.data();
  const std::int32_t* const inc = list.inc_row.data();
  const std::int32_t* const jend = cand.jend.data();
  const std::int32_t* const jk = cand.jk.data();
  const JSide<Dim>* const js = list.jside.data();
  for (std::size_t p = p0; p < p1; ++p) {
    V fp = fs[p];
    R tp = ts[p];
    const auto send = static_cast<std::size_t>(jend[p]);
    for (auto s = static_cast<std::size_t>(inc[p]); s < send; ++s) {  // the candidates'
      const JSide<Dim>& q = js[static_cast<std::size_t>(jk[s])];
      fp += q.f;  // zero for pairs not in contact
      tp += q.t;
    }
    fs[p] = fp;
    ts[p] = tp;
    if (want_diag) fi_sum += fp.norm();
  }
  return fi_sum;
}

}  // namespace dem
