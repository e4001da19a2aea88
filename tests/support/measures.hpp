#pragma once
// The one table of the measures under test: name, measure, relabel sign, objective?, reference-
// point independent?. The property files loop over it: unit/test_objectivity.cpp (the objective
// ones; the non-objective ones have their predicted changes there, theory §3.8),
// unit/test_relabel.cpp (those with a sign, theory §7) and unit/test_reference_points.cpp (all:
// independent or dependent, theory §2, §3.7, §5). A new measure is one row here.

#include <rollkin/rollkin.hpp>

namespace rollkin_test_measures {

namespace rk = rollkin;

/// A row's properties, at compile time (so that a file instantiates only the checks a measure
/// gets). `Relabel`: f(swapped) = Relabel · f, or 0 when the relabelled value is not ± f (a swap
/// of parts, a change of basis: tested apart in test_relabel.cpp).
template <int Relabel, bool Objective, bool ReferencePointIndependent>
struct Row {
  const char* name;
  static constexpr int relabel = Relabel;
  static constexpr bool objective = Objective;
  static constexpr bool reference_point_independent = ReferencePointIndependent;
};

template <class S, int D>
Eigen::Matrix<S, rk::core_dim(D), 1> stacked(const rk::RigidMotion<S, D>& r) {
  Eigen::Matrix<S, rk::core_dim(D), 1> v;
  v << r.dw_c, r.dOmega;
  return v;
}

/// Calls `visit(row, measure)` for every row (generic lambdas: a file compiles only the measures it
/// calls). `t` is a unit tangent and `w` any unit direction
/// away from the branch vector (the fixed directions of Type 2 and of eq. (7)).
template <class S, int D, class Visit>
void for_each_measure(const rk::Vec<S, D>& t, const rk::Vec<S, D>& w, Visit&& visit) {
  using V2 = Eigen::Matrix<S, 2 * D, 1>;
  // ---- objective, reference-point independent (theory §2, §3.1–§3.6)
  visit(Row<-1, true, true>{"deformation"}, [](const auto& c, const auto& m) { return rk::deformation(c, m); });
  visit(Row<1, true, true>{"normal_deformation"}, [](const auto& c, const auto& m) { return rk::normal_deformation(c, m); });
  visit(Row<-1, true, true>{"tangential_deformation"}, [](const auto& c, const auto& m) { return rk::tangential_deformation(c, m); });
  visit(Row<-1, true, true>{"relative_rotation"}, [](const auto& c, const auto& m) { return rk::relative_rotation(c, m); });
  visit(Row<-1, true, true>{"objective_core"}, [](const auto& c, const auto& m) {
    const auto core = rk::objective_core(c, m);
    Eigen::Matrix<S, rk::core_dim(D), 1> v;
    v << core.du_def, core.dth_rel;
    return v;
  });
  visit(Row<-1, true, true>{"rolling_type1"}, [](const auto& c, const auto& m) { return rk::rolling_type1(c, m); });
  visit(Row<1, true, true>{"rolling_type1_cross_n"}, [](const auto& c, const auto& m) { return rk::rolling_type1_cross_n(c, m); });
  if constexpr (D == 3) {
    visit(Row<1, true, true>{"twist"}, [](const auto& c, const auto& m) { return rk::twist(c, m); });
    visit(Row<-1, true, true>{"twist_vector"}, [](const auto& c, const auto& m) { return rk::twist_vector(c, m); });
  }
  visit(Row<1, true, true>{"rolling_type3"}, [](const auto& c, const auto& m) { return rk::rolling_type3(c, m); });
  visit(Row<0, true, true>{"contact_travel"}, [](const auto& c, const auto& m) {  // relabel: δr^p <-> δr^q
    const auto tr = rk::contact_travel(c, m).value_or_fallback();
    V2 v;
    v << tr.dr_p, tr.dr_q;
    return v;
  });
  visit(Row<0, true, true>{"overlap_travel(0.03)"}, [](const auto& c, const auto& m) {  // relabel: swap
    const auto tr = rk::overlap_travel(c, m, S(0.03)).value_or_fallback();
    V2 v;
    v << tr.dr_p, tr.dr_q;
    return v;
  });
  visit(Row<1, true, true>{"rolling_velocity_luding"}, [](const auto& c, const auto& m) {
    return rk::rolling_velocity_luding(c, m, S(0.75));
  });
  visit(Row<0, true, true>{"decompose(type3, C).objective"}, [](const auto& c, const auto& m) {
    return rk::decompose(c, m).value_or_fallback().objective();
  });
  visit(Row<0, true, true>{"decompose(type1, B).objective"}, [](const auto& c, const auto& m) {
    rk::DecompositionOptions o;
    o.rolling = rk::RollingCoordinates::type1;
    o.rigid = rk::RigidCoordinates::branch;
    return rk::decompose(c, m, o).value_or_fallback().objective();
  });
  // ---- objective, depend on the reference points (theory §3.7)
  visit(Row<1, true, false>{"rolling_type2(t tangent)"}, [t](const auto& c, const auto& m) { return rk::rolling_type2(c, m, t); });
  visit(Row<1, true, false>{"rolling_type2(w any direction)"}, [w](const auto& c, const auto& m) { return rk::rolling_type2(c, m, w); });
  visit(Row<1, true, false>{"rolling_type2_vector"}, [](const auto& c, const auto& m) { return rk::rolling_type2_vector(c, m); });
  // ---- not objective (theory §3.8, §5)
  visit(Row<1, false, true>{"tangential_average (eq. 7)"}, [t](const auto& c, const auto& m) {
    return rk::tangential_average(c, m, t);
  });
  visit(Row<1, false, false>{"iwashita_oda_rolling"}, [](const auto& c, const auto& m) { return rk::iwashita_oda_rolling(c, m); });
  visit(Row<0, false, true>{"contact velocities dv^p, dv^q"}, [](const auto& c, const auto& m) {  // relabel: swapped
    V2 v;
    v << rk::contact_velocity_p(c, m), rk::contact_velocity_q(c, m);
    return v;
  });
  visit(Row<1, false, true>{"rigid_coordinates(C)"}, [](const auto& c, const auto& m) {
    return stacked(rk::rigid_coordinates(c, m, rk::RigidCoordinates::contact_mean));
  });
  visit(Row<1, false, false>{"rigid_coordinates(B)"}, [](const auto& c, const auto& m) {
    return stacked(rk::rigid_coordinates(c, m, rk::RigidCoordinates::branch));
  });
  visit(Row<0, false, true>{"decompose(type3, C).y"}, [](const auto& c, const auto& m) {
    return rk::decompose(c, m).value_or_fallback().y;
  });
  visit(Row<0, false, true>{"decompose(type1, C).y"}, [](const auto& c, const auto& m) {
    rk::DecompositionOptions o;
    o.rolling = rk::RollingCoordinates::type1;
    return rk::decompose(c, m, o).value_or_fallback().y;
  });
  visit(Row<0, false, false>{"decompose(type3, B).y"}, [](const auto& c, const auto& m) {
    rk::DecompositionOptions o;
    o.rigid = rk::RigidCoordinates::branch;
    return rk::decompose(c, m, o).value_or_fallback().y;
  });
}

}  // namespace rollkin_test_measures
