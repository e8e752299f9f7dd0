// Simulation of a command sequence with forward sensitivities: each RK4
// step is differentiated by forward-mode AD with respect to its start state,
// the (at most two) commands its stages use and the step size, and the
// sensitivity matrix S = dX/dx is carried along, S <- A S + B. Cost and path
// constraints take their gradients from the rows of S. Allocation happens
// once per evaluation, not per step.
#include "transition_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>

#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/units.hpp"

namespace tailsweep::engine::internal {
namespace {

using model::kQ;
using model::kTheta;
using model::kU;
using model::kW;
using model::kZ;

/// Rates of the extended state: the body state, plus realised thrust and
/// elevon in `lag` mode (NX = 8). `thrust_c`, `elevon_c`: what drives the
/// actuators (lag) or acts directly (ideal, delay).
template <int NX, class S>
std::array<S, NX> extended_rates(const model::Vehicle& v, const std::array<S, NX>& x, const S& elevon_c,
                                 const S& thrust_c) {
  model::State<S> body;
  for (int i = 0; i < model::kStateSize; ++i) body[i] = x[i];
  std::array<S, NX> d;
  model::State<S> r;
  if constexpr (NX == 8) {
    r = model::state_rates(v, body, x[6], x[7]);
    d[6] = v.w_T * (thrust_c - x[6]);
    d[7] = v.w_de * (elevon_c - x[7]);
  } else {
    r = model::state_rates(v, body, thrust_c, elevon_c);
  }
  for (int i = 0; i < model::kStateSize; ++i) d[i] = r[i];
  return d;
}

/// Where each of the four RK4 stages takes its command from: the start
/// actuators (-1) or interval j.
struct StageSources {
  std::array<int, 4> interval{};
  int a = -1, b = -1;  ///< the distinct intervals used (b = -1 if one)
};

/// Stage times t, t + h/2, t + h/2, t + h; `delay` shifts them back by tau.
StageSources stage_sources(const Problem& p, int step, double h, double tf) {
  StageSources s;
  const Layout& L = p.layout;
  if (p.options.actuator != model::ActuatorMode::kDelay) {
    s.interval.fill(step / L.substeps);
  } else {
    const double t = step * h;
    const double offsets[4] = {0.0, 0.5 * h, 0.5 * h, h};
    const double interval_length = tf / L.n;
    for (int k = 0; k < 4; ++k) {
      const double td = t + offsets[k] - p.vehicle->tau;
      s.interval[k] = td < 0 ? -1 : std::min(static_cast<int>(td / interval_length), L.n - 1);
    }
  }
  for (int j : s.interval) {
    if (j < 0 || j == s.a || j == s.b) continue;
    (s.a < 0 ? s.a : s.b) = j;
  }
  return s;
}

/// Per-evaluation workspace and the integration loop, for NX states.
template <int NX>
class Simulator {
 public:
  static constexpr int kAd = NX + 5;  // state, command a (de, T), command b, step size
  using D = model::Dual<kAd>;
  using Vec = std::array<double, NX>;

  Simulator(const Problem& p, const std::vector<double>& x) : p_(p), x_(x), L_(p.layout) {
    tf_ = x[2 * L_.n];
    h_ = tf_ / L_.steps();
  }

  double elevon(int j) const { return j < 0 ? p_.setup.elevon0 : x_[j] * L_.elevon_scale; }
  double thrust(int j) const { return j < 0 ? p_.setup.thrust0 : x_[L_.n + j] * L_.thrust_scale; }

  Vec initial() const {
    Vec s{};
    for (int i = 0; i < model::kStateSize; ++i) s[i] = p_.options.initial[i];
    if constexpr (NX == 8) {
      s[6] = p_.setup.thrust0;
      s[7] = p_.setup.elevon0;
    }
    return s;
  }

  /// One RK4 step in double.
  Vec step(const Vec& s, const StageSources& src) const {
    std::array<Vec, 4> k;
    Vec y = s;
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int st = 0; st < 4; ++st) {
      if (st > 0)
        for (int i = 0; i < NX; ++i) y[i] = s[i] + c[st] * h_ * k[st - 1][i];
      k[st] = extended_rates<NX>(*p_.vehicle, y, elevon(src.interval[st]), thrust(src.interval[st]));
    }
    Vec out;
    for (int i = 0; i < NX; ++i) out[i] = s[i] + h_ / 6.0 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    return out;
  }

  /// One RK4 step with its Jacobian: A = d out / d s, Ba, Bb = d out /
  /// d (de, T) of commands a and b, Bh = d out / d h.
  Vec step_jacobian(const Vec& s, const StageSources& src, Eigen::Matrix<double, NX, NX>& A,
                    Eigen::Matrix<double, NX, 2>& Ba, Eigen::Matrix<double, NX, 2>& Bb,
                    Eigen::Matrix<double, NX, 1>& Bh) const {
    std::array<D, NX> y0;
    for (int i = 0; i < NX; ++i) y0[i] = D(s[i], kAd, i);
    const D de_a(elevon(src.a), kAd, NX), T_a(thrust(src.a), kAd, NX + 1);
    const D de_b(elevon(src.b), kAd, NX + 2), T_b(thrust(src.b), kAd, NX + 3);
    const D h(h_, kAd, NX + 4);
    const auto command = [&](int j, D& de, D& T) {
      if (j < 0) {
        de = D(p_.setup.elevon0);
        T = D(p_.setup.thrust0);
      } else if (j == src.a) {
        de = de_a;
        T = T_a;
      } else {
        de = de_b;
        T = T_b;
      }
    };
    std::array<std::array<D, NX>, 4> k;
    std::array<D, NX> y = y0;
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int st = 0; st < 4; ++st) {
      if (st > 0)
        for (int i = 0; i < NX; ++i) y[i] = y0[i] + (c[st] * h) * k[st - 1][i];
      D de, T;
      command(src.interval[st], de, T);
      k[st] = extended_rates<NX>(*p_.vehicle, y, de, T);
    }
    Vec out;
    for (int i = 0; i < NX; ++i) {
      const D r = y0[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
      out[i] = r.value();
      const auto& g = r.derivatives();
      for (int j = 0; j < NX; ++j) A(i, j) = g[j];
      Ba(i, 0) = g[NX];
      Ba(i, 1) = g[NX + 1];
      Bb(i, 0) = g[NX + 2];
      Bb(i, 1) = g[NX + 3];
      Bh(i) = g[NX + 4];
    }
    return out;
  }

  void evaluate(bool grad, Evaluation& e) {
    const int n = L_.n, N = L_.steps(), nv = L_.size();
    const Problem& p = p_;
    const ObjectiveWeights& w = p.weights;
    const double z0 = p.options.initial[kZ];
    e.cost = 0;
    e.constraints.assign(p.constraint_count(), 0.0);
    if (grad) {
      e.cost_grad.assign(nv, 0.0);
      e.constraint_jac.assign(static_cast<std::size_t>(p.constraint_count()) * nv, 0.0);
    }
    Eigen::Matrix<double, NX, Eigen::Dynamic> S = Eigen::Matrix<double, NX, Eigen::Dynamic>::Zero(NX, nv);
    Eigen::Matrix<double, NX, NX> A;
    Eigen::Matrix<double, NX, 2> Ba, Bb;
    Eigen::Matrix<double, NX, 1> Bh;
    const double dh_dtf = 1.0 / N;
    Vec s = initial();
    for (int i = 0; i < N; ++i) {
      const StageSources src = stage_sources(p, i, h_, tf_);
      // Thrust limit at the step start, for the command acting then.
      {
        const int j = src.interval[0];
        model::Dual<1> ua(-s[kW], 1, 0);
        const model::Dual<1> lim = model::thrust_limit(*p.vehicle, ua);
        double* c = &e.constraints[3 * i + 2];
        *c = thrust(j) - lim.value();
        if (grad) {
          double* row = &e.constraint_jac[static_cast<std::size_t>(3 * i + 2) * nv];
          if (j >= 0) row[n + j] += L_.thrust_scale;
          const double dlim_dw = -lim.derivatives()[0];
          for (int c2 = 0; c2 < nv; ++c2) row[c2] -= dlim_dw * S(kW, c2);
        }
      }
      if (grad) {
        s = step_jacobian(s, src, A, Ba, Bb, Bh);
        S = A * S;
        if (src.a >= 0) {
          S.col(src.a) += Ba.col(0) * L_.elevon_scale;
          S.col(n + src.a) += Ba.col(1) * L_.thrust_scale;
        }
        if (src.b >= 0) {
          S.col(src.b) += Bb.col(0) * L_.elevon_scale;
          S.col(n + src.b) += Bb.col(1) * L_.thrust_scale;
        }
        S.col(2 * n) += Bh * dh_dtf;
      } else {
        s = step(s, src);
      }
      for (double v : s)
        if (!std::isfinite(v)) {
          e.finite = false;
          return;
        }
      // Pitch path bounds after the step.
      e.constraints[3 * i] = s[kTheta] - p.pitch_hi;
      e.constraints[3 * i + 1] = p.pitch_lo - s[kTheta];
      // Altitude-change integral.
      const double dz = s[kZ] - z0;
      e.cost += w.altitude * dz * dz * h_;
      if (grad) {
        double* r0 = &e.constraint_jac[static_cast<std::size_t>(3 * i) * nv];
        double* r1 = &e.constraint_jac[static_cast<std::size_t>(3 * i + 1) * nv];
        for (int c = 0; c < nv; ++c) {
          r0[c] = S(kTheta, c);
          r1[c] = -S(kTheta, c);
        }
        if (w.altitude > 0) {
          for (int c = 0; c < nv; ++c) e.cost_grad[c] += w.altitude * 2 * dz * h_ * S(kZ, c);
          e.cost_grad[2 * n] += w.altitude * dz * dz * dh_dtf;
        }
      }
    }
    // Terminal state error.
    for (int j = 0; j < model::kStateSize; ++j) {
      if (w.terminal[j] == 0) continue;
      const double err = s[j] - p.setup.target[j];
      e.cost += w.terminal[j] * err * err;
      if (grad)
        for (int c = 0; c < nv; ++c) e.cost_grad[c] += w.terminal[j] * 2 * err * S(j, c);
    }
    // Time, smoothness and effort act on the decision vector directly.
    e.cost += w.time * tf_;
    if (grad) e.cost_grad[2 * n] += w.time;
    for (int k = 0; k + 1 < n; ++k) {
      for (int off : {0, n}) {
        const double d = x_[off + k + 1] - x_[off + k];
        e.cost += w.smoothness * d * d;
        if (grad) {
          e.cost_grad[off + k + 1] += 2 * w.smoothness * d;
          e.cost_grad[off + k] -= 2 * w.smoothness * d;
        }
      }
    }
    const double weight_n = p.vehicle->m * model::kGravity;
    for (int k = 0; k < n; ++k) {
      const double t = thrust(k) / weight_n;
      e.cost += w.effort * t * t / n;
      if (grad) e.cost_grad[n + k] += 2 * w.effort * t / n * L_.thrust_scale / weight_n;
    }
  }

  Trajectory record() const {
    const int N = L_.steps();
    Trajectory tr;
    Vec s = initial();
    const auto push = [&](int step_index, const Vec& state, int source) {
      tr.time.push_back(step_index * h_);
      model::State<double> b;
      for (int i = 0; i < model::kStateSize; ++i) b[i] = state[i];
      tr.state.push_back(b);
      const double lim = model::thrust_limit(*p_.vehicle, -b[kW]);
      tr.thrust_limit.push_back(lim);
      tr.thrust_cmd.push_back(thrust(source));
      tr.elevon_cmd.push_back(elevon(source));
      double T_real = thrust(source), de_real = elevon(source);
      if constexpr (NX == 8) {
        T_real = state[6];
        de_real = state[7];
      }
      const double T_act = model::acting_thrust(T_real, lim);
      tr.thrust.push_back(T_act);
      tr.elevon.push_back(de_real);
      const model::AeroLoads<double> a = model::aero_loads(*p_.vehicle, b[kU], b[kW], b[kQ], T_act, de_real);
      tr.alpha_in.push_back(a.in.alpha);
      tr.alpha_out.push_back(a.out.alpha);
      tr.airspeed.push_back(a.out.speed);
    };
    // Commands shown at a sample are those acting from it on (the last
    // sample repeats the last command).
    const auto source_at = [&](int i) {
      const StageSources src = stage_sources(p_, std::min(i, N - 1), h_, tf_);
      if (p_.options.actuator == model::ActuatorMode::kDelay) return src.interval[0];
      return std::min(i, N - 1) / L_.substeps;
    };
    push(0, s, source_at(0));
    for (int i = 0; i < N; ++i) {
      s = step(s, stage_sources(p_, i, h_, tf_));
      push(i + 1, s, source_at(i + 1));
    }
    return tr;
  }

 private:
  const Problem& p_;
  const std::vector<double>& x_;
  Layout L_;
  double tf_ = 0, h_ = 0;
};

}  // namespace

Problem::Problem(const model::Vehicle& v, const TransitionOptions& o)
    : vehicle(&v), options(o), weights(o.weights.value_or(default_weights(o.objective))),
      setup(transition_setup(v, o)) {
  layout.n = o.intervals;
  layout.substeps = o.substeps;
  layout.elevon_scale = model::deg_to_rad(25.0);
  layout.thrust_scale = 2.0 * std::min(v.T_cap, v.T_static);
  pitch_lo = o.pitch_min;
  pitch_hi = o.pitch_max;
  if (o.objective == Objective::kHoverClimb) {
    pitch_lo = std::max(pitch_lo, -o.hover_pitch_limit);
    pitch_hi = std::min(pitch_hi, o.hover_pitch_limit);
  }
}

std::vector<double> Problem::lower_bounds() const {
  std::vector<double> lb(layout.size());
  for (int k = 0; k < layout.n; ++k) {
    lb[k] = -1.0;
    lb[layout.n + k] = 0.0;
  }
  lb[2 * layout.n] = options.min_final_time;
  return lb;
}

std::vector<double> Problem::upper_bounds() const {
  std::vector<double> ub(layout.size());
  for (int k = 0; k < layout.n; ++k) {
    ub[k] = 1.0;
    ub[layout.n + k] = 1.0;
  }
  ub[2 * layout.n] = options.max_final_time;
  return ub;
}

std::vector<double> Problem::pack(const Commands& c) const {
  std::vector<double> x(layout.size());
  for (int k = 0; k < layout.n; ++k) {
    x[k] = std::clamp(c.elevon.at(k) / layout.elevon_scale, -1.0, 1.0);
    x[layout.n + k] = std::clamp(c.thrust.at(k) / layout.thrust_scale, 0.0, 1.0);
  }
  x[2 * layout.n] = std::clamp(c.final_time, options.min_final_time, options.max_final_time);
  return x;
}

Commands Problem::unpack(const std::vector<double>& x) const {
  Commands c;
  for (int k = 0; k < layout.n; ++k) {
    c.elevon.push_back(x[k] * layout.elevon_scale);
    c.thrust.push_back(x[layout.n + k] * layout.thrust_scale);
  }
  c.final_time = x[2 * layout.n];
  return c;
}

void evaluate(const Problem& p, const std::vector<double>& x, bool with_gradients, Evaluation& out) {
  out.finite = true;
  if (p.options.actuator == model::ActuatorMode::kLag)
    Simulator<8>(p, x).evaluate(with_gradients, out);
  else
    Simulator<6>(p, x).evaluate(with_gradients, out);
}

Trajectory simulate(const Problem& p, const std::vector<double>& x) {
  if (p.options.actuator == model::ActuatorMode::kLag) return Simulator<8>(p, x).record();
  return Simulator<6>(p, x).record();
}

}  // namespace tailsweep::engine::internal
