#pragma once
/// Classical fourth-order Runge-Kutta step with the input held over the step
/// (zero-order hold):
///   k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1), k3 = f(t + h/2, x + h/2 k2),
///   k4 = f(t + h, x + h k3),  x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4).
/// `f(t, x)` is any callable; no allocation for fixed-size Eigen states.
namespace vt {

/// The four evaluations of a step, for an f that needs to know which one it
/// is (inputs sampled per stage) without comparing stage times.
enum class Rk4Stage : int { kStart, kMid1, kMid2, kEnd };

/// The step with `f(stage, t, x)`.
template <typename State, typename F>
State Rk4StepByStage(const F& f, double t, const State& x, double h) {
  const State k1 = f(Rk4Stage::kStart, t, x);
  const State k2 = f(Rk4Stage::kMid1, t + 0.5 * h, State(x + (0.5 * h) * k1));
  const State k3 = f(Rk4Stage::kMid2, t + 0.5 * h, State(x + (0.5 * h) * k2));
  const State k4 = f(Rk4Stage::kEnd, t + h, State(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

template <typename State, typename F>
State Rk4Step(const F& f, double t, const State& x, double h) {
  return Rk4StepByStage([&f](Rk4Stage, double ts, const State& xs) { return f(ts, xs); }, t, x, h);
}

}  // namespace vt
