#pragma once
// One model type for every audited update: `audit::erase(model)` wraps a model of the trajectory
// checker (rollkin/testing/trajectory.hpp) behind std::function, so that the checker is
// instantiated once for all the audit's models instead of once per model (compile time of the
// audit program and of tests/unit/test_trajectory_peers.cpp). The wrapped model's state lives on
// the heap; each start() makes a fresh one, as the checker's two observers need.
#include <rollkin/testing/trajectory.hpp>

#include <functional>
#include <memory>

namespace audit {

struct AnyModel {
  using Scalar = double;
  static constexpr int Dim = 3;
  using C3 = rollkin::Contact<double, 3>;
  using PM3 = rollkin::PairMotion<double, 3>;
  using Response = rollkin::check::ContactResponse<double, 3>;
  using State = std::shared_ptr<void>;
  std::function<State(const C3&)> start_;
  std::function<Response(State&, const C3&, const PM3&, double)> step_;
  State start(const C3& c) const { return start_(c); }
  Response step(State& s, const C3& c, const PM3& m, double dt) const { return step_(s, c, m, dt); }
};

template <class M>
AnyModel erase(const M& model) {
  using S = typename M::State;
  AnyModel a;
  a.start_ = [model](const AnyModel::C3& c) { return AnyModel::State(std::make_shared<S>(model.start(c))); };
  a.step_ = [model](AnyModel::State& s, const AnyModel::C3& c, const AnyModel::PM3& m, double dt) {
    return model.step(*static_cast<S*>(s.get()), c, m, dt);
  };
  return a;
}

}  // namespace audit
