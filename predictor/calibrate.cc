#include "predictor/calibrate.h"

#include <ceres/autodiff_first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "predictor/predictors.h"

namespace dsim::predictor {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;

struct AxisData {
  std::vector<double> t, y;
  std::vector<double> target;  // y at t + lead (NaN where unknown); lead mode only
};

double Factorial(int n) { return n <= 1 ? 1.0 : n * Factorial(n - 1); }

// One axis of the order-N kinematic filter over the data, in the scalar type T (double or a
// Ceres Jet). Returns the mean cost per scored sample: the negative log-likelihood of the
// one-step innovations (lead == 0) or the squared error of predictions `lead` ahead.
template <int N, typename T>
T AxisCost(const AxisData& d, const CalibrationOptions& o, double lead, const T& q, const T& r) {
  using V = Eigen::Matrix<T, N, 1>;
  using M = Eigen::Matrix<T, N, N>;
  V x = V::Zero();
  M P = M::Zero();
  T cost(0.0);
  long long count = 0;
  int since = -1;
  double t_last = 0;
  for (size_t k = 0; k < d.t.size(); ++k) {
    if (since < 0 || d.t[k] - t_last > o.max_gap_s) {
      x.setZero();
      x(0) = T(d.y[k]);
      P.setZero();
      P(0, 0) = r;
      if (N > 1) P(1, 1) = T(9.0);
      if (N > 2) P(N - 1, N - 1) = T(900.0);
      since = 0;
    } else {
      const double dt = d.t[k] - t_last;
      Eigen::Matrix<double, N, N> F = Eigen::Matrix<double, N, N>::Zero(), Qu;
      for (int i = 0; i < N; ++i) {
        for (int j = i; j < N; ++j) F(i, j) = std::pow(dt, j - i) / Factorial(j - i);
        for (int j = 0; j < N; ++j) {
          const int p = 2 * N - 1 - i - j;
          Qu(i, j) = std::pow(dt, p) / (p * Factorial(N - 1 - i) * Factorial(N - 1 - j));
        }
      }
      const M Ft = F.template cast<T>();
      x = Ft * x;
      P = Ft * P * Ft.transpose() + Qu.template cast<T>() * q;
      const T S = P(0, 0) + r;
      const T g = T(d.y[k]) - x(0);
      if (lead == 0 && since >= o.burn_in) {
        cost += 0.5 * (log(S) + g * g / S + kLog2Pi);
        ++count;
      }
      const V K = P.col(0) / S;
      x += K * g;
      P = P - K * P.row(0);
      P = (0.5 * (P + P.transpose())).eval();
      ++since;
    }
    t_last = d.t[k];
    if (lead > 0 && since >= o.burn_in && std::isfinite(d.target[k])) {
      T pred(0.0);
      for (int i = 0; i < N; ++i) pred += x(i) * (std::pow(lead, i) / Factorial(i));
      const T e = pred - T(d.target[k]);
      cost += e * e;
      ++count;
    }
  }
  return count ? cost / static_cast<double>(count) : T(0.0);
}

template <int N>
struct LikelihoodObjective {
  const AxisData* d;
  const CalibrationOptions* o;
  template <typename T>
  bool operator()(const T* const p, T* cost) const {
    *cost = AxisCost<N, T>(*d, *o, 0.0, exp(p[0]), exp(p[1]));
    return true;
  }
};

template <int N>
struct LeadObjective {
  const AxisData* d;
  const CalibrationOptions* o;
  double r;
  template <typename T>
  bool operator()(const T* const p, T* cost) const {
    *cost = AxisCost<N, T>(*d, *o, o->lead_s, exp(p[0]), T(r));
    return true;
  }
};

template <class Functor, int NP>
ceres::GradientProblemSolver::Summary Minimise(Functor* f, double* params, int max_iterations) {
  ceres::GradientProblem problem(new ceres::AutoDiffFirstOrderFunction<Functor, NP>(f));
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = max_iterations;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-8;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, params, &summary);
  return summary;
}

template <int N>
AxisFit FitAxis(const AxisData& d, const CalibrationOptions& o, int axis, double q0, double r0) {
  AxisFit fit;
  fit.order = N;
  fit.axis = axis;
  double p[2] = {std::log(q0), std::log(r0)};
  const auto s =
      Minimise<LikelihoodObjective<N>, 2>(new LikelihoodObjective<N>{&d, &o}, p, o.max_iterations);
  fit.q = std::exp(p[0]);
  fit.r = std::exp(p[1]);
  fit.cost = s.final_cost;
  fit.iterations = static_cast<int>(s.iterations.size());
  fit.converged = s.termination_type == ceres::CONVERGENCE;
  if (o.lead_s > 0) {
    double pq[1] = {p[0]};
    const auto s2 =
        Minimise<LeadObjective<N>, 1>(new LeadObjective<N>{&d, &o, fit.r}, pq, o.max_iterations);
    fit.q = std::exp(pq[0]);
    fit.cost = s2.final_cost;
    fit.iterations += static_cast<int>(s2.iterations.size());
    fit.converged = fit.converged && s2.termination_type == ceres::CONVERGENCE;
  }
  return fit;
}

AxisData Axis(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& y, int a,
              double lead, double max_gap) {
  AxisData d;
  d.t = t;
  d.y.reserve(y.size());
  for (const auto& v : y) d.y.push_back(v(a));
  if (lead > 0) {
    d.target.assign(t.size(), std::numeric_limits<double>::quiet_NaN());
    size_t j = 0;
    for (size_t k = 0; k < t.size(); ++k) {
      const double tt = t[k] + lead;
      while (j + 1 < t.size() && t[j + 1] < tt) ++j;
      if (j + 1 < t.size() && t[j] <= tt && t[j + 1] >= tt && t[j + 1] - t[j] <= max_gap) {
        const double u = (tt - t[j]) / (t[j + 1] - t[j]);
        d.target[k] = (1 - u) * y[j](a) + u * y[j + 1](a);
      }
    }
  }
  return d;
}

// A rough start: the variance of the data's third (CA), second (CV) or first (CP) difference.
double StartQ(const AxisData& d, int order) {
  double sum = 0, dt_sum = 0;
  long long n = 0;
  for (size_t k = static_cast<size_t>(order); k < d.y.size(); ++k) {
    double diff = 0;
    static const double kBinomial[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
    for (int i = 0; i <= order; ++i)
      diff += (i % 2 ? -1.0 : 1.0) * kBinomial[order][i] * d.y[k - i];
    const double dt = (d.t[k] - d.t[k - order]) / order;
    sum += diff * diff;
    dt_sum += dt;
    ++n;
  }
  if (n == 0) return 1.0;
  const double dt = dt_sum / n;
  const double q = sum / n / std::pow(dt, 2 * order - 1);
  return std::isfinite(q) && q > 0 ? q : 1.0;
}

void FitSet(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& y,
            const CalibrationOptions& o, NoiseModel* model, std::vector<AxisFit>* fits,
            bool orientation) {
  for (int a = 0; a < 3; ++a) {
    const AxisData d = Axis(t, y, a, o.lead_s, o.max_gap_s);
    const double r0 = 1e-6;
    if (orientation) {
      const AxisFit f = FitAxis<3>(d, o, a, StartQ(d, 3), r0);
      model->orientation.q(a) = f.q;
      model->orientation.r(a) = f.r;
      fits->push_back(f);
      continue;
    }
    const AxisFit ca = FitAxis<3>(d, o, a, StartQ(d, 3), r0);
    const AxisFit cv = FitAxis<2>(d, o, a, StartQ(d, 2), r0);
    const AxisFit cp = FitAxis<1>(d, o, a, StartQ(d, 1), r0);
    model->constant_acceleration.q(a) = ca.q;
    model->constant_acceleration.r(a) = ca.r;
    model->constant_velocity.q(a) = cv.q;
    model->constant_velocity.r(a) = cv.r;
    model->constant_position.q(a) = cp.q;
    model->constant_position.r(a) = cp.r;
    fits->push_back(ca);
    fits->push_back(cv);
    fits->push_back(cp);
  }
}

}  // namespace

CalibrationResult Calibrate(const Trace& trace, const CalibrationOptions& o) {
  if (trace.samples.size() < 100)
    throw std::invalid_argument(trace.source + ": calibration needs at least 100 samples");
  if (!(o.lead_s >= 0) || !std::isfinite(o.lead_s))
    throw std::invalid_argument("calibration lead must be >= 0");
  CalibrationResult result;
  result.model = DefaultNoiseModel();
  result.model.source =
      trace.source +
      (o.lead_s > 0 ? " (q for the error at lead " + std::to_string(o.lead_s) + " s)" : "");
  std::vector<double> t;
  std::vector<Eigen::Vector3d> y;
  for (const auto& s : trace.samples) {
    t.push_back(s.t);
    y.push_back(s.position);
  }
  FitSet(t, y, o, &result.model, &result.fits, false);
  if (trace.has_orientation) {
    // The body-frame rotation path, unwrapped: theta_k = theta_{k-1} + log(q_{k-1}^-1 q_k).
    std::vector<Eigen::Vector3d> theta(1, Eigen::Vector3d::Zero());
    for (size_t k = 1; k < trace.samples.size(); ++k)
      theta.push_back(theta.back() + QuaternionLog(trace.samples[k - 1].orientation.conjugate() *
                                                   trace.samples[k].orientation));
    FitSet(t, theta, o, &result.model, &result.fits, true);
  }
  return result;
}

}  // namespace dsim::predictor
