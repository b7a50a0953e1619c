#include "predictor/synthetic.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <stdexcept>

namespace dsim::predictor {
namespace {

constexpr double kPi = 3.14159265358979323846;

double SmoothStep(double u) { return u * u * (3 - 2 * u); }

// A drummer: strokes from the top of a swing down to a drum head and back. A hit rebounds off
// the head (z = h + A |cos(pi u)|: the velocity reverses at impact, as a stick's does); a feint
// stops just above it (z = h + d + (A - d) cos^2(pi u): zero velocity at the bottom). The
// upswing rises to the next stroke's height, so the motion is continuous. Between strokes the
// hand moves from one drum to the next.
void Drum(const SyntheticOptions& o, std::mt19937_64& rng, SyntheticTrace* out) {
  const double drums[4][2] = {{0.0, 0.0}, {0.35, 0.1}, {-0.3, 0.15}, {0.1, 0.4}};
  std::uniform_real_distribution<double> amp(0.12, 0.3), dur(0.22, 0.45), feint_depth(0.01, 0.03),
      unit(0, 1);
  std::uniform_int_distribution<int> pick(0, 3);
  double t0 = 0;
  int from = 0;
  const double period = 1.0 / o.rate_hz;
  double next_sample = 0;
  double A = amp(rng);  // the height this stroke starts from
  while (t0 < o.duration_s) {
    const double T = dur(rng), A_next = amp(rng);  // the upswing rises to the next stroke's start
    const bool feint = unit(rng) < 0.15;
    const double d = feint ? feint_depth(rng) : 0.0;
    const int to = unit(rng) < 0.5 ? from : pick(rng);
    if (!feint && t0 + 0.5 * T < o.duration_s) out->hit_times.push_back(t0 + 0.5 * T);
    for (; next_sample < t0 + T && next_sample < o.duration_s; next_sample += period) {
      const double u = (next_sample - t0) / T;
      const double a = u < 0.5 ? A : A_next;
      const double z = feint ? o.drum_height + d + (a - d) * std::pow(std::cos(kPi * u), 2)
                             : o.drum_height + a * std::abs(std::cos(kPi * u));
      const double s =
          SmoothStep(std::min(1.0, std::max(0.0, (u - 0.5) * 2)));  // move after the bottom
      TraceSample p;
      p.t = next_sample;
      p.position = {drums[from][0] + s * (drums[to][0] - drums[from][0]),
                    drums[from][1] + s * (drums[to][1] - drums[from][1]), z};
      out->truth.samples.push_back(p);
    }
    t0 += T;
    from = to;
    A = A_next;
  }
}

void Circle(const SyntheticOptions& o, SyntheticTrace* out) {
  const double r = 0.2, f = 1.0;  // m, Hz
  for (int k = 0; k / o.rate_hz < o.duration_s; ++k) {
    TraceSample p;
    p.t = k / o.rate_hz;
    const double w = 2 * kPi * f * p.t;
    p.position = {r * std::cos(w), r * std::sin(w), 1.0 + 0.05 * std::sin(0.5 * w)};
    // The sensor turns about its z axis with the motion, and slowly tilts.
    p.orientation = Eigen::AngleAxisd(w, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(0.3 * std::sin(0.25 * w), Eigen::Vector3d::UnitX());
    out->truth.samples.push_back(p);
  }
  out->truth.has_orientation = true;
}

// Constant acceleration driven by white jerk of density q, sampled exactly (the discretised
// process of the constant-acceleration Kalman filter): the case the filter is optimal for.
void RandomJerk(const SyntheticOptions& o, std::mt19937_64& rng, SyntheticTrace* out) {
  const double dt = 1.0 / o.rate_hz, q = o.jerk_q;
  Eigen::Matrix3d Q;
  Q << std::pow(dt, 5) / 20, std::pow(dt, 4) / 8, std::pow(dt, 3) / 6, std::pow(dt, 4) / 8,
      std::pow(dt, 3) / 3, dt * dt / 2, std::pow(dt, 3) / 6, dt * dt / 2, dt;
  Q *= q;
  const Eigen::Matrix3d L = Q.llt().matrixL();
  Eigen::Matrix3d F;
  F << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  std::normal_distribution<double> n01(0, 1);
  Eigen::Matrix3d x = Eigen::Matrix3d::Zero();  // columns: axes; rows: p, v, a
  x(0, 2) = 1.0;
  for (int k = 0; k / o.rate_hz < o.duration_s; ++k) {
    TraceSample p;
    p.t = k * dt;
    p.position = x.row(0).transpose();
    out->truth.samples.push_back(p);
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d w(n01(rng), n01(rng), n01(rng));
      x.col(a) = F * x.col(a) + L * w;
    }
  }
}

}  // namespace

SyntheticTrace MakeSynthetic(const SyntheticOptions& o) {
  if (!(o.duration_s > 0) || !(o.rate_hz > 0) || !(o.noise_m >= 0) ||
      !std::isfinite(o.duration_s) || !std::isfinite(o.rate_hz))
    throw std::invalid_argument("synthetic trace: duration and rate must be > 0, noise >= 0");
  SyntheticTrace out;
  std::mt19937_64 rng(o.seed);
  if (o.name == "drum") {
    Drum(o, rng, &out);
  } else if (o.name == "circle") {
    Circle(o, &out);
  } else if (o.name == "random_jerk") {
    if (!(o.jerk_q > 0)) throw std::invalid_argument("random_jerk needs jerk_q > 0");
    RandomJerk(o, rng, &out);
  } else {
    throw std::invalid_argument("unknown synthetic motion '" + o.name +
                                "' (drum, circle, random_jerk)");
  }
  out.truth.source = "synthetic " + o.name + " seed " + std::to_string(o.seed);
  out.trace = out.truth;
  std::normal_distribution<double> noise(0, o.noise_m);
  if (o.noise_m > 0) {
    for (auto& s : out.trace.samples)
      s.position += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  return out;
}

}  // namespace dsim::predictor
