// Simulation of a command sequence with forward sensitivities: each RK4
// step is differentiated by forward-mode AD with respect to its start state,
// its command and its step size, and the
// sensitivity matrix S = dX/dx is carried along, S <- A S + B. Cost and path
// constraints take their gradients from the rows of S. The thrust limit is
// not a constraint: the thrust command is clipped to the current limit
// before it drives the lag (no wind-up, docs/model.md eq. 4.3), and the
// acting thrust is clipped to it (eq. 4.2), so a command above the limit acts
// as the limit. Allocation happens once per evaluation, not per step.
#include "transition_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Dense>

#include "tailsweep/model/autodiff.hpp"
#include "tailsweep/model/dynamics.hpp"
#include "tailsweep/model/propulsion.hpp"
#include "tailsweep/model/rates_jacobian.hpp"
#include "tailsweep/model/units.hpp"
#include "nnls.hpp"

namespace tailsweep::engine::internal {
namespace {

using model::kQ;
using model::kTheta;
using model::kU;
using model::kW;
using model::kZ;

/// The thrust limit thrust_limit(v, -w) of a state (N) and its derivative
/// in w (N per m/s), where a caller has it already (the path row of the
/// state a step starts from).
struct KnownLimit {
  double value = 0, dw = 0;
};

/// The thrust limit the rates of a state of heave velocity `w` (m/s) need
/// when no thrust they clip exceeds `reach` (N): thrust_limit(v, -w) and,
/// `with_slope`, its derivative in w; or, where `reach` lies below
/// thrust_limit_floor, the floor with zero slope. Below it the clip is not
/// reached and the limit's value never read, so the rates are the same
/// without the limit's power (in most stages of a transition).
KnownLimit rates_limit(const model::Vehicle& v, double w, double reach, bool with_slope) {
  const double floor = model::thrust_limit_floor(v, -w);
  if (reach < floor) return {floor, 0.0};
  if (!with_slope) return {model::thrust_limit(v, -w), 0.0};
  const model::Dual<1> ld = model::thrust_limit(v, model::Dual<1>(-model::Dual<1>(w, 1, 0)));
  return {ld.value(), ld.derivatives()[0]};
}

/// Rates of the extended state: the body state, plus realised thrust and
/// elevon in `lag` mode (NX = 8). `thrust_c`, `elevon_c`: what drives the
/// actuators (lag) or acts directly (ideal, delay). `known`: x's thrust
/// limit, if already computed.
template <int NX>
std::array<double, NX> extended_rates(const model::Vehicle& v, const std::array<double, NX>& x, double elevon_c,
                                      double thrust_c, const KnownLimit* known = nullptr) {
  model::State<double> body;
  for (int i = 0; i < model::kStateSize; ++i) body[i] = x[i];
  std::array<double, NX> d;
  model::State<double> r;
  const double reach = NX == 8 ? std::max(x[6], thrust_c) : thrust_c;
  const double limit = known ? known->value : rates_limit(v, x[kW], reach, false).value;
  if constexpr (NX == 8) {
    // The command is clipped to the current limit before the lag (eq. 4.3).
    r = model::state_rates(v, body, x[6], x[7], limit);
    const model::Actuators<double> lag =
        model::lag_rates(v, model::Actuators<double>{x[6], x[7]}, {model::acting_thrust(thrust_c, limit), elevon_c});
    d[6] = lag.thrust;
    d[7] = lag.elevon;
  } else {
    r = model::state_rates(v, body, thrust_c, elevon_c, limit);
  }
  for (int i = 0; i < model::kStateSize; ++i) d[i] = r[i];
  return d;
}

/// The same for AD scalars D (model::Dual): the rates' derivatives by hand
/// (rates_jacobian.hpp) at the values, chained onto the inputs'
/// derivatives. Forward-mode AD through the model gives the same numbers at
/// about twice the cost (docs/solvers.md, "The model's derivatives by hand").
template <int NX, class D>
  requires(!std::is_arithmetic_v<D>)
std::array<D, NX> extended_rates(const model::Vehicle& v, const std::array<D, NX>& x, const D& elevon_c,
                                 const D& thrust_c, const KnownLimit* known = nullptr) {
  model::State<double> body;
  for (int i = 0; i < model::kStateSize; ++i) body[i] = x[i].value();
  // The realised thrust and elevon: the lag states, or the commands.
  const D& thrust = NX == 8 ? x[6] : thrust_c;
  const D& elevon = NX == 8 ? x[7] : elevon_c;
  const KnownLimit lim =
      known ? *known : rates_limit(v, body[kW], std::max(thrust.value(), thrust_c.value()), true);
  const double limit = lim.value, dlimit_dw = lim.dw;
  const model::RatesJacobian r = model::state_rates_jacobian(v, body, thrust.value(), elevon.value(), limit, dlimit_dw);
  const auto& du = x[kU].derivatives();
  const auto& dw = x[kW].derivatives();
  const auto& dq = x[kQ].derivatives();
  const auto& dth = x[kTheta].derivatives();
  std::array<D, NX> out;
  for (int i = 0; i < 3; ++i) {  // u, w, q: every input
    const auto& j = r.d.row(i);
    out[i] = D(r.rates[i], j(model::kRatesU) * du + j(model::kRatesW) * dw + j(model::kRatesQ) * dq +
                               j(model::kRatesTheta) * dth + j(model::kRatesThrust) * thrust.derivatives() +
                               j(model::kRatesElevon) * elevon.derivatives());
  }
  for (const int i : {int(model::kX), int(kZ)}) {  // the kinematics: u, w and theta only
    const auto& j = r.d.row(i);
    out[i] = D(r.rates[i], j(model::kRatesU) * du + j(model::kRatesW) * dw + j(model::kRatesTheta) * dth);
  }
  out[kTheta] = x[kQ];
  if constexpr (NX == 8) {
    // The command clipped to the current limit before the lag (eq. 4.3).
    const model::ClippedThrust held = model::clipped_thrust(thrust_c.value(), limit, dlimit_dw);
    const model::Actuators<double> lag =
        model::lag_rates(v, model::Actuators<double>{thrust.value(), elevon.value()}, {held.value, elevon_c.value()});
    out[6] = D(lag.thrust, v.w_T * (held.by_thrust * thrust_c.derivatives() + held.by_w * dw - thrust.derivatives()));
    out[7] = D(lag.elevon, v.w_de * (elevon_c.derivatives() - elevon.derivatives()));
  }
  return out;
}

/// One RK4 step of the schedule: its size (s), how the size moves with t_f,
/// and where its command comes from (interval j, or -1: the actuators at t = 0).
struct Step {
  double h;
  double dh_dtf;
  int source;
};

/// Uniform steps aligned with the command intervals; in `delay` mode each
/// interval starts with one step of length tau still under the previous
/// command (or the start actuators), so that every switch of the delayed
/// command falls on a step boundary and the problem stays smooth in t_f.
std::vector<Step> step_schedule(const Problem& p, double tf) {
  const Layout& L = p.layout;
  std::vector<Step> out;
  out.reserve(L.steps);
  const bool delay = p.options.actuator == model::ActuatorMode::kDelay;
  const double tau = delay ? p.vehicle->tau : 0.0;
  const double h = (tf / L.n - tau) / L.substeps;
  const double dh_dtf = 1.0 / (L.n * L.substeps);
  for (int k = 0; k < L.n; ++k) {
    if (delay) out.push_back({tau, 0.0, k - 1});
    for (int i = 0; i < L.substeps; ++i) out.push_back({h, dh_dtf, k});
  }
  return out;
}

/// Per-evaluation workspace and the integration loop, for NX states.
template <int NX>
class Simulator {
 public:
  // AD seeds: the states the dynamics depend on (all but the positions x, z,
  // which only integrate), the command (de, T) and the step size.
  static constexpr int kDynamic = NX - 2;
  static constexpr int kAd = kDynamic + 3;
  using D = model::Dual<kAd>;
  using Vec = std::array<double, NX>;

  Simulator(const Problem& p, const std::vector<double>& x)
      : p_(p), x_(x), L_(p.layout), schedule_(step_schedule(p, x[2 * p.layout.n])) {}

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

  /// One RK4 step of size h under one command, in any scalar; `known`:
  /// the thrust limit of s, if already computed.
  template <class S>
  static std::array<S, NX> rk4(const model::Vehicle& v, const std::array<S, NX>& s, const S& de, const S& T,
                               const S& h, const KnownLimit* known = nullptr) {
    std::array<std::array<S, NX>, 4> k;
    std::array<S, NX> y = s;
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int st = 0; st < 4; ++st) {
      if (st > 0)
        for (int i = 0; i < NX; ++i) y[i] = s[i] + (c[st] * h) * k[st - 1][i];
      k[st] = extended_rates<NX>(v, y, de, T, st == 0 ? known : nullptr);
    }
    std::array<S, NX> out;
    for (int i = 0; i < NX; ++i) out[i] = s[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    return out;
  }

  Vec step(const Vec& s, const Step& st, const KnownLimit* known = nullptr) const {
    return rk4<double>(*p_.vehicle, s, elevon(st.source), thrust(st.source), st.h, known);
  }

  /// One RK4 step with its Jacobian: A = d out / d s, B = d out / d (de, T),
  /// Bh = d out / d h.
  Vec step_jacobian(const Vec& s, const Step& st, Eigen::Matrix<double, NX, NX>& A,
                    Eigen::Matrix<double, NX, 2>& B, Eigen::Matrix<double, NX, 1>& Bh,
                    const KnownLimit* known = nullptr) const {
    return step_jacobian(s, elevon(st.source), thrust(st.source), st.h, A, B, Bh, known);
  }

  /// The same for the command (de_c, T_c) and step size h_c given.
  Vec step_jacobian(const Vec& s, double de_c, double T_c, double h_c, Eigen::Matrix<double, NX, NX>& A,
                    Eigen::Matrix<double, NX, 2>& B, Eigen::Matrix<double, NX, 1>& Bh,
                    const KnownLimit* known = nullptr) const {
    std::array<D, NX> y;
    std::array<int, NX> seed{};  // AD slot of each state, -1 for x and z
    for (int i = 0, slot = 0; i < NX; ++i) {
      seed[i] = (i == model::kX || i == kZ) ? -1 : slot++;
      y[i] = seed[i] < 0 ? D(s[i]) : D(s[i], kAd, seed[i]);
    }
    const D de(de_c, kAd, kDynamic), T(T_c, kAd, kDynamic + 1), h(h_c, kAd, kDynamic + 2);
    const std::array<D, NX> r = rk4<D>(*p_.vehicle, y, de, T, h, known);
    Vec out;
    for (int i = 0; i < NX; ++i) {
      out[i] = r[i].value();
      const auto& g = r[i].derivatives();
      for (int j = 0; j < NX; ++j) A(i, j) = seed[j] < 0 ? (i == j ? 1.0 : 0.0) : g[seed[j]];
      B(i, 0) = g[kDynamic];
      B(i, 1) = g[kDynamic + 1];
      Bh(i) = g[kDynamic + 2];
    }
    return out;
  }

  /// Body accelerations (u_dot, w_dot, q_dot) in state s with the realised
  /// actuators of command `source`, and their Jacobians dA = d/d s and
  /// dB = d/d (de, T) of that command.
  std::array<double, 3> accelerations(const Vec& s, int source, Eigen::Matrix<double, 3, NX>& dA,
                                      Eigen::Matrix<double, 3, 2>& dB) const {
    return accelerations(s, elevon(source), thrust(source), dA, dB);
  }

  /// The same for the command (de_c, T_c) given.
  std::array<double, 3> accelerations(const Vec& s, double de_c, double T_c, Eigen::Matrix<double, 3, NX>& dA,
                                      Eigen::Matrix<double, 3, 2>& dB) const {
    std::array<D, NX> y;
    std::array<int, NX> seed{};
    for (int i = 0, slot = 0; i < NX; ++i) {
      seed[i] = (i == model::kX || i == kZ) ? -1 : slot++;
      y[i] = seed[i] < 0 ? D(s[i]) : D(s[i], kAd, seed[i]);
    }
    const D de(de_c, kAd, kDynamic), T(T_c, kAd, kDynamic + 1);
    const std::array<D, NX> r = extended_rates<NX>(*p_.vehicle, y, de, T);
    std::array<double, 3> out;
    constexpr std::array<int, 3> kRows{kU, kW, kQ};
    for (int a = 0; a < 3; ++a) {
      const D& v = r[kRows[a]];
      out[a] = v.value();
      const auto& g = v.derivatives();
      for (int j = 0; j < NX; ++j) dA(a, j) = seed[j] < 0 ? 0.0 : g[seed[j]];
      dB(a, 0) = g[kDynamic];
      dB(a, 1) = g[kDynamic + 1];
    }
    return out;
  }

  void evaluate(bool grad, bool resid, Evaluation& e) {
    const int n = L_.n, nv = L_.size();
    const Problem& p = p_;
    const ObjectiveWeights& w = p.weights;
    const double z0 = p.options.initial[kZ];
    const double tf = x_[2 * n];
    e.cost = 0;
    e.constraints.assign(p.constraint_count(), 0.0);
    if (grad) {
      e.cost_grad.assign(nv, 0.0);
      e.constraint_jac.assign(static_cast<std::size_t>(p.constraint_count()) * nv, 0.0);
    }
    // Residual rows: terminal errors, accelerations, altitude per sub-step,
    // smoothness, effort.
    const std::size_t nt = p.terminal_index.size();
    const std::size_t r_alt = nt + 3, r_smooth = r_alt + schedule_.size(), r_effort = r_smooth + 2 * (n - 1);
    const bool rjac = resid && grad;
    if (resid) {
      e.residuals.assign(r_effort + n, 0.0);
      e.residual_jac.assign(rjac ? e.residuals.size() * nv : 0, 0.0);
    }
    const auto rrow = [&](std::size_t r) { return &e.residual_jac[r * nv]; };
    // Sensitivities: columns of the commands of intervals not yet started
    // are zero, so each step propagates only the first `active` elevon and
    // thrust columns and the t_f column, through one preallocated workspace.
    Eigen::Matrix<double, NX, Eigen::Dynamic> S, work;
    if (grad) {
      S.setZero(NX, nv);
      work.resize(NX, nv);
    }
    Eigen::Matrix<double, NX, NX> A;
    Eigen::Matrix<double, NX, 2> B;
    Eigen::Matrix<double, NX, 1> Bh;
    int active = 0;
    Vec s = initial();
    KnownLimit limit;  // of s, from its path row (none before the first step)
    for (std::size_t i = 0; i < schedule_.size(); ++i) {
      const Step& st = schedule_[i];
      const KnownLimit* known = i > 0 ? &limit : nullptr;
      if (grad) {
        s = step_jacobian(s, st, A, B, Bh, known);
        if (active > 0) {
          work.leftCols(active).noalias() = A.lazyProduct(S.leftCols(active));
          S.leftCols(active) = work.leftCols(active);
          work.middleCols(n, active).noalias() = A.lazyProduct(S.middleCols(n, active));
          S.middleCols(n, active) = work.middleCols(n, active);
        }
        work.col(2 * n).noalias() = A * S.col(2 * n);
        S.col(2 * n) = work.col(2 * n);
        active = std::max(active, st.source + 1);
        if (st.source >= 0) {
          S.col(st.source) += B.col(0) * L_.elevon_scale;
          S.col(n + st.source) += B.col(1) * L_.thrust_scale;
        }
        S.col(2 * n) += Bh * st.dh_dtf;
      } else {
        s = step(s, st, known);
      }
      for (double v : s)
        if (!std::isfinite(v)) {
          e.finite = false;
          return;
        }
      // Pitch path bounds after the step, as one smooth constraint:
      // (theta - mid)^2 - half^2 <= 0 holds exactly where lo <= theta <= hi.
      const double mid = 0.5 * (p.pitch_lo + p.pitch_hi), half = 0.5 * (p.pitch_hi - p.pitch_lo);
      const double off = s[kTheta] - mid;
      e.constraints[i] = off * off - half * half;
      // Thrust command within the limit at the current inflow (no wind-up):
      // (T_cmd - T_max(-w)) / T_scale <= 0.
      double lim = 0, dlim_dw = 0;
      if (grad) {
        const model::Dual<1> ld = model::thrust_limit(*p.vehicle, model::Dual<1>(-model::Dual<1>(s[kW], 1, 0)));
        lim = ld.value();
        dlim_dw = ld.derivatives()[0];
      } else {
        lim = model::thrust_limit(*p.vehicle, -s[kW]);
      }
      limit = {lim, dlim_dw};
      const std::size_t ti = schedule_.size() + i;
      e.constraints[ti] = (thrust(st.source) - lim) / L_.thrust_scale;
      // Altitude-change integral.
      const double dz = s[kZ] - z0;
      e.cost += w.altitude * dz * dz * st.h;
      if (resid) {
        const double sw = std::sqrt(w.altitude * st.h);
        e.residuals[r_alt + i] = sw * dz;
        if (rjac && sw > 0) {
          double* row = rrow(r_alt + i);
          for (int c = 0; c < nv; ++c) row[c] = sw * S(kZ, c);
          row[2 * n] += 0.5 * sw / st.h * dz * st.dh_dtf;
        }
      }
      if (grad) {
        double* row = &e.constraint_jac[i * nv];
        for (int c = 0; c < nv; ++c) row[c] = 2 * off * S(kTheta, c);
        double* trow = &e.constraint_jac[ti * nv];
        for (int c = 0; c < nv; ++c) trow[c] = -dlim_dw * S(kW, c) / L_.thrust_scale;
        if (st.source >= 0) trow[n + st.source] += 1.0;
        if (w.altitude > 0) {
          for (int c = 0; c < nv; ++c) e.cost_grad[c] += w.altitude * 2 * dz * st.h * S(kZ, c);
          e.cost_grad[2 * n] += w.altitude * dz * dz * st.dh_dtf;
        }
      }
    }
    // Terminal state error: in the cost, and as the targets' residuals.
    e.terminal.assign(nt, 0.0);
    if (grad) e.terminal_jac.assign(nt * nv, 0.0);
    for (std::size_t t = 0; t < nt; ++t) {
      const int j = p.terminal_index[t];
      const double err = s[j] - p.setup.target[j];
      e.terminal[t] = err;
      e.cost += w.terminal[j] * err * err;
      const double sw = std::sqrt(w.terminal[j]);
      if (resid) e.residuals[t] = sw * err;
      if (grad)
        for (int c = 0; c < nv; ++c) {
          e.cost_grad[c] += w.terminal[j] * 2 * err * S(j, c);
          e.terminal_jac[t * nv + c] = S(j, c);
          if (rjac) rrow(t)[c] = sw * S(j, c);
        }
    }
    // Equilibrium on arrival: the body accelerations at t_f with the
    // realised actuators (after t_f the realised commands are held).
    {
      Eigen::Matrix<double, 3, NX> dA;
      Eigen::Matrix<double, 3, 2> dB;
      const int src = schedule_.back().source;
      const std::array<double, 3> acc = accelerations(s, src, dA, dB);
      const std::array<double, 3> wa{w.accel, w.accel, w.pitch_accel};
      e.terminal.resize(nt + 3);
      if (grad) e.terminal_jac.resize((nt + 3) * nv);
      for (int a = 0; a < 3; ++a) {
        e.terminal[nt + a] = acc[a];
        e.cost += wa[a] * acc[a] * acc[a];
        const double sw = std::sqrt(wa[a]);
        if (resid) e.residuals[nt + a] = sw * acc[a];
        if (!grad) continue;
        double* row = &e.terminal_jac[(nt + a) * nv];
        for (int c = 0; c < nv; ++c) row[c] = dA.row(a).dot(S.col(c));
        row[src] += dB(a, 0) * L_.elevon_scale;
        row[n + src] += dB(a, 1) * L_.thrust_scale;
        for (int c = 0; c < nv; ++c) e.cost_grad[c] += wa[a] * 2 * acc[a] * row[c];
        if (rjac)
          for (int c = 0; c < nv; ++c) rrow(nt + a)[c] = sw * row[c];
      }
    }
    // Time, smoothness and effort act on the decision vector directly.
    e.cost += w.time * tf;
    e.linear = w.time * tf;
    if (grad) e.cost_grad[2 * n] += w.time;
    const double sws = std::sqrt(w.smoothness);
    for (int k = 0; k + 1 < n; ++k) {
      for (int side = 0; side < 2; ++side) {
        const int off = side * n;
        const double d = x_[off + k + 1] - x_[off + k];
        e.cost += w.smoothness * d * d;
        if (grad) {
          e.cost_grad[off + k + 1] += 2 * w.smoothness * d;
          e.cost_grad[off + k] -= 2 * w.smoothness * d;
        }
        const std::size_t r = r_smooth + side * (n - 1) + k;
        if (resid) e.residuals[r] = sws * d;
        if (rjac) {
          rrow(r)[off + k + 1] = sws;
          rrow(r)[off + k] = -sws;
        }
      }
    }
    const double weight_n = p.vehicle->m * model::kGravity;
    const double swe = std::sqrt(w.effort / n);
    for (int k = 0; k < n; ++k) {
      const double t = thrust(k) / weight_n;
      e.cost += w.effort * t * t / n;
      if (grad) e.cost_grad[n + k] += 2 * w.effort * t / n * L_.thrust_scale / weight_n;
      if (resid) e.residuals[r_effort + k] = swe * t;
      if (rjac) rrow(r_effort + k)[n + k] = swe * L_.thrust_scale / weight_n;
    }
  }

  /// The Hessian of phi(x) = sum_r wr_r residual_r(x) + sum_j zc_j c_j(x)
  /// (residuals and path rows in Evaluation's order), by the second-order
  /// adjoint of the RK4 chain: with Z_i = d(s_i, de, T, h)/dx the
  /// sensitivity of step i's inputs and lambda_{i+1} = d phi / d s_{i+1},
  ///   M = sum_i Z_i^T d2(lambda_{i+1}^T Phi_i) Z_i
  /// plus the second derivatives of the explicit terms (pitch and thrust
  /// rows, the altitude residuals' dependence on h, the accelerations at
  /// t_f). The local Hessians d2(lambda^T Phi_i) and those of the
  /// accelerations are forward differences of their exact AD Jacobians.
  /// Z_i is nonzero only in t_f and the commands of the intervals begun, a
  /// prefix in time order (t_f, de_0, T_0, de_1, ...), so M is accumulated
  /// in that order and returned in the decision vector's.
  void curvature(const std::vector<double>& wr, const std::vector<double>& zc, Kink kink, Eigen::MatrixXd& M) const {
    const int nv = L_.size(), steps = static_cast<int>(schedule_.size());
    const Problem& p = p_;
    const ObjectiveWeights& w = p.weights;
    constexpr int nd = kDynamic;  // inputs of a step: the dynamic states, de, T, h
    using Local = Eigen::Matrix<double, nd + 3, 1>;
    const std::vector<int> decision = time_order(L_);
    const auto width = [](int source) { return 1 + 2 * (source + 1); };  // prefix reached by a step's inputs
    // Forward pass: start state, sensitivity (time order) and Jacobian of every step.
    std::vector<Vec> s(steps + 1);
    std::vector<Eigen::Matrix<double, NX, Eigen::Dynamic>> S(steps + 1, Eigen::Matrix<double, NX, Eigen::Dynamic>::Zero(NX, nv));
    std::vector<Eigen::Matrix<double, NX, NX>> A(steps);
    std::vector<Eigen::Matrix<double, NX, 3>> B(steps);  // d out / d (de, T, h)
    s[0] = initial();
    for (int i = 0; i < steps; ++i) {
      const Step& st = schedule_[i];
      Eigen::Matrix<double, NX, 2> Bc;
      Eigen::Matrix<double, NX, 1> Bh;
      s[i + 1] = step_jacobian(s[i], st, A[i], Bc, Bh);
      B[i] << Bc, Bh;
      S[i + 1].noalias() = A[i] * S[i];
      if (st.source >= 0) {
        S[i + 1].col(1 + 2 * st.source) += Bc.col(0) * L_.elevon_scale;
        S[i + 1].col(2 + 2 * st.source) += Bc.col(1) * L_.thrust_scale;
      }
      S[i + 1].col(0) += Bh * st.dh_dtf;
    }
    Eigen::MatrixXd Mt = Eigen::MatrixXd::Zero(nv, nv);  // time order
    std::array<int, nd> dyn{};
    for (int i = 0, slot = 0; i < NX; ++i)
      if (i != model::kX && i != kZ) dyn[slot++] = i;
    // Mt += Z^T W Z for inputs (dynamic states of state sensitivity Si,
    // de and T of `source`, h moving with t_f by dh_dtf), on their prefix.
    Eigen::Matrix<double, nd + 3, Eigen::Dynamic> Z(nd + 3, nv), WZ(nd + 3, nv);
    const auto add = [&](const Eigen::Matrix<double, NX, Eigen::Dynamic>& Si, int source, double dh_dtf,
                         const Eigen::Matrix<double, nd + 3, nd + 3>& W) {
      const int cols = width(source);
      Z.leftCols(cols).setZero();
      for (int k = 0; k < nd; ++k) Z.row(k).head(cols) = Si.row(dyn[k]).head(cols);
      if (source >= 0) {
        Z(nd, 1 + 2 * source) = L_.elevon_scale;
        Z(nd + 1, 2 + 2 * source) = L_.thrust_scale;
      }
      Z(nd + 2, 0) = dh_dtf;
      const Eigen::Matrix<double, nd + 3, nd + 3> Ws = 0.5 * (W + W.transpose());
      WZ.leftCols(cols).noalias() = Ws * Z.leftCols(cols);
      Mt.topLeftCorner(cols, cols).noalias() += Z.leftCols(cols).transpose() * WZ.leftCols(cols);
    };
    const auto step_of = [](double v) { return 1e-7 * std::max(1.0, std::abs(v)); };
    // Whether thrust command T lies within 1e-3 (scaled) of the limit in state sv.
    const auto near_clip = [&](const Vec& sv, double T) {
      return std::abs(T - model::thrust_limit(*p.vehicle, -sv[kW])) < 1e-3 * L_.thrust_scale;
    };
    // The local Hessian of a scalar whose exact gradient over the local
    // inputs (dynamic states, de, T, h) is grad(s, de, T, h), g0 at the base
    // point: forward differences over the first `count` inputs. A command at
    // the thrust limit sits on the kink of its clip, and a step across it
    // differences two branches (a jump over 1e-7: a stiff curvature of the
    // kink); with Kink::kFeasibleSide both sides are taken there and the
    // smaller kept, the side of the branch the exact Jacobian is on.
    const auto local_hessian = [&](const auto& grad, const Local& g0, const Vec& s0, double de0, double T0, double h0,
                                   int count, bool at_clip) {
      Eigen::Matrix<double, nd + 3, nd + 3> W = Eigen::Matrix<double, nd + 3, nd + 3>::Zero();
      for (int q = 0; q < count; ++q)
        for (const double side : {1.0, -1.0}) {
          if (side < 0 && !at_clip) break;
          Vec sv = s0;
          double de = de0, T = T0, h = h0, hq;
          if (q < nd) sv[dyn[q]] += (hq = side * step_of(sv[dyn[q]]));
          else if (q == nd) de += (hq = side * step_of(de));
          else if (q == nd + 1) T += (hq = side * step_of(T));
          else h += (hq = side * step_of(h));
          const Local c = (grad(sv, de, T, h) - g0) / hq;
          if (side > 0 || c.norm() < W.col(q).norm()) W.col(q) = c;
        }
      return W;
    };
    // Terminal terms: the final-state errors (linear in s_N) and the accelerations.
    Eigen::Matrix<double, NX, 1> lambda = Eigen::Matrix<double, NX, 1>::Zero();
    const std::size_t nt = p.terminal_index.size();
    for (std::size_t t = 0; t < nt; ++t) {
      const int j = p.terminal_index[t];
      lambda(j) += wr[t] * std::sqrt(w.terminal[j]);
    }
    {
      const int src = schedule_.back().source;
      const std::array<double, 3> wa{w.accel, w.accel, w.pitch_accel};
      std::array<double, 3> c{};
      for (int a = 0; a < 3; ++a) c[a] = wr[nt + a] * std::sqrt(wa[a]);
      // Gradient of sum_a c_a acc_a over (dynamic states, de, T) at an input point (0 for h).
      const auto grad_at = [&](const Vec& sv, double de, double T, double) {
        Eigen::Matrix<double, 3, NX> dA;
        Eigen::Matrix<double, 3, 2> dB;
        accelerations(sv, de, T, dA, dB);
        Local g = Local::Zero();
        for (int k = 0; k < nd; ++k) g(k) = c[0] * dA(0, dyn[k]) + c[1] * dA(1, dyn[k]) + c[2] * dA(2, dyn[k]);
        for (int q = 0; q < 2; ++q) g(nd + q) = c[0] * dB(0, q) + c[1] * dB(1, q) + c[2] * dB(2, q);
        return g;
      };
      const Vec& sN = s[steps];
      const double de0 = elevon(src), T0 = thrust(src);
      const Local g0 = grad_at(sN, de0, T0, 0.0);
      for (int k = 0; k < nd; ++k) lambda(dyn[k]) += g0(k);
      add(S[steps], src, 0.0,
          local_hessian(grad_at, g0, sN, de0, T0, 0.0, nd + 2, kink == Kink::kFeasibleSide && near_clip(sN, T0)));
    }
    const double mid = 0.5 * (p.pitch_lo + p.pitch_hi);
    const double z0 = p.options.initial[kZ];
    const std::size_t r_alt = nt + 3;
    for (int i = steps - 1; i >= 0; --i) {
      const Step& st = schedule_[i];
      const Vec& so = s[i + 1];
      const int cols = width(st.source);
      const auto So = S[i + 1].leftCols(cols);
      // Pitch row after the step: (theta - mid)^2 - half^2.
      if (const double z = zc[static_cast<std::size_t>(i)]; z != 0) {
        lambda(kTheta) += z * 2 * (so[kTheta] - mid);
        Mt.topLeftCorner(cols, cols).noalias() += (2 * z) * So.row(kTheta).transpose() * So.row(kTheta);
      }
      // Thrust row: (T_cmd - T_max(-w)) / T_scale.
      if (const double z = zc[schedule_.size() + static_cast<std::size_t>(i)]; z != 0) {
        const auto dlim = [&](double wv) {
          return model::thrust_limit(*p.vehicle, model::Dual<1>(-model::Dual<1>(wv, 1, 0))).derivatives()[0];
        };
        const double hw = step_of(so[kW]);
        const double d1 = dlim(so[kW]), d2 = (dlim(so[kW] + hw) - d1) / hw;
        lambda(kW) += -z * d1 / L_.thrust_scale;
        Mt.topLeftCorner(cols, cols).noalias() += (-z * d2 / L_.thrust_scale) * So.row(kW).transpose() * So.row(kW);
      }
      // Altitude residual sqrt(W_h h) (z - z0): linear in z, nonlinear in h.
      if (const double a = wr[r_alt + static_cast<std::size_t>(i)]; a != 0 && w.altitude > 0) {
        const double sq = std::sqrt(w.altitude), dz = so[kZ] - z0;
        lambda(kZ) += a * sq * std::sqrt(st.h);
        if (st.dh_dtf != 0) {
          const double cross = a * sq * 0.5 / std::sqrt(st.h) * st.dh_dtf;
          Mt.row(0).head(cols) += cross * So.row(kZ);
          Mt.col(0).head(cols) += cross * So.row(kZ).transpose();
          Mt(0, 0) += a * sq * -0.25 * std::pow(st.h, -1.5) * dz * st.dh_dtf * st.dh_dtf;
        }
      }
      // The step itself: d2 (lambda^T Phi_i) over (dynamic states, de, T, h).
      const double de0 = elevon(st.source), T0 = thrust(st.source);
      const auto project = [&](const Eigen::Matrix<double, NX, NX>& Ai, const Eigen::Matrix<double, NX, 3>& Bi) {
        Local g;
        for (int k = 0; k < nd; ++k) g(k) = lambda.dot(Ai.col(dyn[k]));
        g.tail(3) = Bi.transpose() * lambda;
        return g;
      };
      const Local g0 = project(A[i], B[i]);
      const auto grad_at = [&](const Vec& sv, double de, double T, double h) {
        Eigen::Matrix<double, NX, NX> Aq;
        Eigen::Matrix<double, NX, 2> Bq;
        Eigen::Matrix<double, NX, 1> Bhq;
        step_jacobian(sv, de, T, h, Aq, Bq, Bhq);
        Eigen::Matrix<double, NX, 3> Bfull;
        Bfull << Bq, Bhq;
        return project(Aq, Bfull);
      };
      const bool at_clip = kink == Kink::kFeasibleSide && (near_clip(s[i], T0) || near_clip(so, T0));
      const Eigen::Matrix<double, nd + 3, nd + 3> W = local_hessian(grad_at, g0, s[i], de0, T0, st.h, nd + 3, at_clip);
      add(S[i], st.source, st.dh_dtf, W);
      lambda = A[i].transpose() * lambda;
    }
    M.resize(nv, nv);
    for (int r = 0; r < nv; ++r)
      for (int c = 0; c < nv; ++c) M(decision[r], decision[c]) = Mt(r, c);
  }

  Trajectory record() const {
    Trajectory tr;
    Vec s = initial();
    double t = 0;
    const auto push = [&](const Vec& state, int source) {
      tr.time.push_back(t);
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
    // The command shown at a sample is the one acting from it on (the last
    // sample repeats the last command).
    push(s, schedule_.front().source);
    for (std::size_t i = 0; i < schedule_.size(); ++i) {
      s = step(s, schedule_[i]);
      t += schedule_[i].h;
      push(s, schedule_[std::min(i + 1, schedule_.size() - 1)].source);
    }
    return tr;
  }

 private:
  const Problem& p_;
  const std::vector<double>& x_;
  Layout L_;
  std::vector<Step> schedule_;
};

}  // namespace

Problem::Problem(const model::Vehicle& v, const TransitionOptions& o, TransitionSetup s)
    : vehicle(&v), options(o), weights(o.weights.value_or(default_weights(o.objective))), setup(std::move(s)) {
  layout.n = o.intervals;
  layout.substeps = o.substeps;
  const bool delay = o.actuator == model::ActuatorMode::kDelay;
  layout.steps = o.intervals * (o.substeps + (delay ? 1 : 0));
  layout.elevon_scale = o.trim.elevon_limit_rad;  // the trim engine's |de| bound
  layout.thrust_scale = model::static_thrust_limit(v);
  for (int j = 0; j < model::kStateSize; ++j)
    if (weights.terminal[j] > 0) terminal_index.push_back(j);
  pitch_lo = o.pitch_min;
  pitch_hi = o.pitch_max;
  if (objective_info(o.objective).hold_pitch) {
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
  // In `delay` mode every interval must outlast the delay.
  const double delay_floor = options.actuator == model::ActuatorMode::kDelay ? 1.01 * layout.n * vehicle->tau : 0.0;
  lb[2 * layout.n] = std::max(options.min_final_time, delay_floor);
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

std::vector<int> time_order(const Layout& L) {
  std::vector<int> o{2 * L.n};
  for (int k = 0; k < L.n; ++k) {
    o.push_back(k);
    o.push_back(L.n + k);
  }
  return o;
}

void curvature(const Problem& p, const std::vector<double>& x, const std::vector<double>& residual_weights,
               const std::vector<double>& multipliers, Kink kink, Eigen::MatrixXd& out) {
  if (p.options.actuator == model::ActuatorMode::kLag)
    Simulator<8>(p, x).curvature(residual_weights, multipliers, kink, out);
  else
    Simulator<6>(p, x).curvature(residual_weights, multipliers, kink, out);
}

void evaluate(const Problem& p, const std::vector<double>& x, bool with_gradients, Evaluation& out,
              bool with_residuals) {
  out.finite = true;
  if (p.options.actuator == model::ActuatorMode::kLag)
    Simulator<8>(p, x).evaluate(with_gradients, with_residuals, out);
  else
    Simulator<6>(p, x).evaluate(with_gradients, with_residuals, out);
}

Trajectory simulate(const Problem& p, const std::vector<double>& x) {
  if (p.options.actuator == model::ActuatorMode::kLag) return Simulator<8>(p, x).record();
  return Simulator<6>(p, x).record();
}

/// First-order optimality of x (docs/model.md section 6): the Lagrangian
/// gradient g + sum lambda_i grad c_i with the multipliers of the active
/// path constraints (lambda >= 0) and of the hard terminal equalities that
/// minimise it on the free variables (nonnegative least squares),
/// projected on the bounds (a variable at a bound keeps only the component
/// pointing into the box), infinity norm over the scaled
/// variables, relative to max(1, |J|). `grad`: the cost gradient handed to
/// the optimiser, unscaled. +inf if a constraint is violated.
double optimality_measure(const Problem& p, const std::vector<double>& x, const Evaluation& e,
                          const std::vector<double>& grad, double cost) {
  constexpr double kActive = 1e-4;      // rad^2: a path constraint counts as active above -kActive
  constexpr double kViolation = 1e-8;   // rad^2, SI: largest accepted violation
  // Scaled units: a variable this close to a bound sits on it. The QP's
  // interior-point steps leave a bound it holds active a few 1e-9 away
  // (forward J1, ideal: elevon 6 at 4.8e-9 below its bound, pushing into
  // it, held the measure at 4e-4 with 1e-9); the first-order gain of the
  // rest of the way is below 1e-11 of J.
  constexpr double kAtBound = 1e-8;
  const int nv = p.layout.size();
  const std::vector<double> lb = p.lower_bounds(), ub = p.upper_bounds();
  std::vector<int> rows;  // active constraint rows: path (>= 0) and terminal (encoded -1 - t)
  // With the barrier the pitch rows are in the cost; the thrust rows stay constraints.
  for (std::size_t i = p.options.barrier ? p.layout.steps : 0; i < e.constraints.size(); ++i) {
    if (e.constraints[i] > kViolation) return std::numeric_limits<double>::infinity();
    if (e.constraints[i] > -kActive) rows.push_back(static_cast<int>(i));
  }
  if (p.options.hard_terminal)
    for (std::size_t t = 0; t < e.terminal.size(); ++t) {
      if (std::abs(e.terminal[t]) > 1e-6) return std::numeric_limits<double>::infinity();
      rows.push_back(-1 - static_cast<int>(t));
    }
  const auto jac = [&](int row, int c) {
    return row >= 0 ? e.constraint_jac[static_cast<std::size_t>(row) * nv + c]
                    : e.terminal_jac[static_cast<std::size_t>(-1 - row) * nv + c];
  };
  std::vector<int> free;
  for (int c = 0; c < nv; ++c)
    if (x[c] - lb[c] > kAtBound && ub[c] - x[c] > kAtBound) free.push_back(c);
  Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(grad.data(), nv);
  // Multipliers >= 0 of the active path rows (a hard terminal equality as
  // a pair of opposite columns) that minimise the Lagrangian gradient on the
  // free variables: nonnegative least squares, so that nearly parallel rows
  // (neighbouring sub-steps on one bound) share a multiplier instead of
  // taking ones of both signs.
  if (!rows.empty() && !free.empty()) {
    std::vector<std::pair<int, double>> cols;  // (row, sign)
    for (int row : rows) {
      cols.emplace_back(row, 1.0);
      if (row < 0) cols.emplace_back(row, -1.0);
    }
    Eigen::MatrixXd G(free.size(), cols.size());
    Eigen::VectorXd g(free.size());
    for (std::size_t i = 0; i < free.size(); ++i) {
      g(i) = grad[free[i]];
      for (std::size_t k = 0; k < cols.size(); ++k) G(i, k) = cols[k].second * jac(cols[k].first, free[i]);
    }
    const Eigen::VectorXd lambda = nonnegative_least_squares(G, g, 3 * static_cast<int>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (lambda(k) > 0)
        for (int c = 0; c < nv; ++c) r(c) += lambda(k) * cols[k].second * jac(cols[k].first, c);
  }
  double worst = 0;
  for (int c = 0; c < nv; ++c) {
    double v = r(c);
    if (x[c] - lb[c] <= kAtBound) v = std::min(v, 0.0);       // may push into the lower bound
    else if (ub[c] - x[c] <= kAtBound) v = std::max(v, 0.0);  // may push into the upper bound
    worst = std::max(worst, std::abs(v));
  }
  return worst / std::max(1.0, std::abs(cost));
}

}  // namespace tailsweep::engine::internal
