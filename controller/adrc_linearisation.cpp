#include "controller/adrc_linearisation.hpp"

#include <cmath>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

double falSlope(double alpha, double delta) { return 1.0 / std::pow(delta, 1.0 - alpha); }

DiscreteWheelSlipPlant discretise(const WheelSlipPlant& plant, double h) {
  const int np = static_cast<int>(plant.A.rows());
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(np + 1, np + 1);
  M.topLeftCorner(np, np) = plant.A * h;
  M.topRightCorner(np, 1) = plant.B * h;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(np, np), E.topRightCorner(np, 1)};
}

LinearisedLoop loopFromMap(int n, double h, const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& step) {
  LinearisedLoop out;
  out.A.resize(n, n);
  for (int j = 0; j < n; ++j) out.A.col(j) = step(Eigen::VectorXd::Unit(n, j));
  const Eigen::VectorXcd eigenvalues = balancedEigenvalues(out.A);
  for (int i = 0; i < eigenvalues.size(); ++i) {
    const std::complex<double> z = eigenvalues(i);
    if (std::abs(z) <= out.spectral_radius) continue;
    out.spectral_radius = std::abs(z);
    out.dominant_frequency_Hz = std::abs(std::arg(z)) / (2.0 * M_PI * h);
  }
  return out;
}

WheelSlipPlant wheelSlipPlant(const SlipLoopPoint& p) {
  const bool relax = p.relaxation;
  const bool transducer = p.transducer_lag_s > 0.0;
  const int n = 2 + (relax ? 1 : 0) + (transducer ? 1 : 0);
  const int iw = 0, ik = 1, ip = relax ? 2 : 1, im = ip + 1;
  WheelSlipPlant m{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n)};
  const double J = p.inertia_kgm2, r = p.radius_m, v = p.speed_mps;
  const double dmu = p.tire.dMuDSlip(p.slip);
  const double Kb = p.valve.torque_gain_Nm_per_Pa;
  // Wheel (Eq. 4): J omega_dot = mu(s_f) Fz r - Bw omega - Kb (P - P0).
  m.A(iw, iw) = -p.bearing_damping_Nms / J;
  m.A(iw, ip) = -Kb / J;
  if (relax) {
    // (sigma + tau_c v) kappa_dot = v - omega r - v kappa (M3c; spec 2's M3 at tau_c = 0; v > 1 m/s, so the speed
    // floor is not active), and the force is taken at kappa + tau_c kappa_dot (docs/model.md 3.4).
    const double lag_length = p.relaxation_length_m + p.carcass_damping_time_s * v;
    m.A(ik, iw) = -r / lag_length;
    m.A(ik, ik) = -v / lag_length;
    const double force_gain = dmu * p.load_N * r / J;
    m.A(iw, ik) = force_gain * (1.0 + p.carcass_damping_time_s * m.A(ik, ik));
    m.A(iw, iw) += force_gain * p.carcass_damping_time_s * m.A(ik, iw);
  } else {
    m.A(iw, iw) += dmu * p.load_N * r * (-r / v) / J;  // d(lambda) = -r d(omega) / v
  }
  m.A(ip, ip) = -1.0 / p.valve.lag_s;
  m.B(ip) = 1.0 / p.valve.lag_s;
  if (transducer) {
    m.A(im, ip) = 1.0 / p.transducer_lag_s;
    m.A(im, im) = -1.0 / p.transducer_lag_s;
  }
  return m;
}

Eigen::Matrix2d linearisedTrackingDifferentiator(double h, double h0) {
  // v1' = v1 + h v2; v2' = v2 + h fh, fh = -(v1 + 2 h0 v2) / h0^2 (fhan near the origin).
  Eigen::Matrix2d T;
  T << 1.0, h, -h / (h0 * h0), 1.0 - 2.0 * h / h0;
  return T;
}

Eigen::VectorXcd balancedEigenvalues(const Eigen::MatrixXd& matrix) {
  Eigen::MatrixXd A = matrix;
  const int n = static_cast<int>(A.rows());
  // Scale row i down and column i up by a power of 2 f until their off-diagonal norms are within a factor 2 of
  // each other (the similarity keeps the eigenvalues; 2 keeps the scaling exact in floating point).
  for (bool converged = false; !converged;) {
    converged = true;
    for (int i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(A(j, i));
        r += std::abs(A(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      for (double g = r / 2.0; c < g; c *= 4.0) f *= 2.0;
      for (double g = r * 2.0; c > g; c /= 4.0) f /= 2.0;
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        A.row(i) /= f;
        A.col(i) *= f;
      }
    }
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, /*computeEigenvectors=*/false).eigenvalues();
}

double spectralRadius(const Eigen::MatrixXd& A) {
  double rho = 0.0;
  for (const std::complex<double>& z : balancedEigenvalues(A)) rho = std::max(rho, std::abs(z));
  return rho;
}

LoopPlant loopPlant(const SlipLoopPoint& p, EsoFeed feed, double h) {
  if (!(p.speed_mps > 1.0)) throw InputError("stability: the linearisation needs a speed above 1 m/s");
  SlipLoopPoint plant_point = p;
  if (feed != EsoFeed::MeasuredPressure) plant_point.transducer_lag_s = 0.0;
  const WheelSlipPlant plant = wheelSlipPlant(plant_point);
  LoopPlant out;
  out.discrete = discretise(plant, h);
  out.states = static_cast<int>(plant.A.rows());
  out.pressure = p.relaxation ? 2 : 1;
  out.read_pressure = (feed == EsoFeed::MeasuredPressure && p.transducer_lag_s > 0.0) ? out.pressure + 1 : out.pressure;
  return out;
}

LinearisedLoop linearisedAdrcLoop(const AdrcParams& g, const ControllerContext& ctx, const SlipLoopPoint& p) {
  const double h = ctx.sample_time_s;
  const EsoFeed feed = g.eso_feed;
  const LoopPlant plant = loopPlant(p, feed, h);
  const int np = plant.states;
  const int im = plant.read_pressure;  // Pm (or P itself)
  const Eigen::MatrixXd& Phi = plant.discrete.Phi;
  const Eigen::VectorXd& Gamma = plant.discrete.Gamma;

  const int nd = static_cast<int>(std::lround(p.valve.delay_s / h));       // plant delay states
  const int nc = static_cast<int>(std::lround(ctx.brake.delay_s / h));     // the valve copy's delay states
  const bool copy = feed == EsoFeed::ValveModel;
  // Layout: plant | delay line (newest first) | v1 v2 | z1 z2 z3 | Tc | fed rate (a, b) or Pm before (c) |
  //         copy pressure and its delay line (b) |
  //         the measurement TD's w1 w2 (measurement_td_h0_s > 0).
  const bool filter = g.measurement_td_h0_s > 0.0;
  const int o_d = np, o_td = o_d + nd, o_z = o_td + 2, o_tc = o_z + 3, o_r = o_tc + 1, o_c = o_r + 1;
  const int o_w = o_c + (copy ? 1 + nc : 0);
  const SlipMeasurementDelay latency{o_w + (filter ? 2 : 0), latencySamples(p.sensor_latency_s, h)};
  const int n = latency.offset + latency.samples;

  const double r = ctx.wheel_radius_m, v = p.speed_mps;
  const double measurement_radius = p.measurement_radius_m > 0.0 ? p.measurement_radius_m : p.radius_m;
  const double b0 = g.b0_mode == AdrcB0Mode::Scheduled ? r / (ctx.wheel_inertia_kgm2 * v)
                                                       : r / (ctx.wheel_inertia_kgm2 * g.b0_speed_mps);
  const double Kb_nominal = ctx.brake.torque_gain_Nm_per_Pa;
  const Eigen::Matrix2d TD = linearisedTrackingDifferentiator(h, g.h0_s);
  const double beta02 = g.beta02 * falSlope(0.5, g.delta), beta03 = g.beta03 * falSlope(0.25, g.delta);
  const double k1 = g.k1 * falSlope(g.alpha1, g.delta), k2 = g.k2 * falSlope(g.alpha2, g.delta);
  const double copy_phi = valveCopyLagFactor(ctx.brake, h);  // the copy's lag over one sample, as it integrates it

  auto step = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
    // Measurement: the kinematic slip, as old as the sensor's latency.
    const double slip_now = -measurement_radius / v * x(0);
    latency.shift(x, slip_now, y);
    double slip = latency.measured(x, slip_now);
    if (filter) {
      // The measurement TD (Eq. 17 toward the measured slip) in fhan's linear zone; the ESO sees its new v1.
      const double h0 = g.measurementFilterTime(v, h);
      y(o_w) = x(o_w) + h * x(o_w + 1);
      y(o_w + 1) = x(o_w + 1) + h * (-(x(o_w) - slip + 2.0 * h0 * x(o_w + 1)) / (h0 * h0));
      slip = y(o_w);
    }
    // What the ESO is fed over the last sample (spec 10 (a), (b); (c) the measured pressure's torque rate).
    const double fed = feed == EsoFeed::MeasuredPressure ? Kb_nominal * (x(im) - x(o_r)) / h : x(o_r);
    // ESO (Eq. 18), explicit Euler from the old values.
    const double e = x(o_z) - slip;
    const double z1 = x(o_z) + h * (x(o_z + 1) - g.beta01 * e);
    const double z2 = x(o_z + 1) + h * (x(o_z + 2) - beta02 * e + b0 * fed);
    const double z3 = x(o_z + 2) + h * (-beta03 * e);
    // TD (Eq. 17), toward the fixed reference (a deviation of 0).
    const Eigen::Vector2d vtd = TD * Eigen::Vector2d(x(o_td), x(o_td + 1));
    // NLSEF (Eq. 19) and compensation (Eq. 20).
    const double u0 = k1 * (vtd(0) - z1) + k2 * (vtd(1) - z2);
    const double u = g.compensation == AdrcCompensation::Canonical ? (u0 - z3) / b0 : u0 - z3 / b0;
    const double Tc = x(o_tc) + h * u;
    const double Pc = Tc / Kb_nominal;  // Pc = Tc / Kb + P0: the offset drops out of the deviation
    // Plant over [t_k, t_k + h) with the delayed command.
    const double at_valve = nd == 0 ? Pc : x(o_d + nd - 1);
    y.head(np) = Phi * x.head(np) + Gamma * at_valve;
    if (nd > 0) {
      y(o_d) = Pc;
      for (int j = 1; j < nd; ++j) y(o_d + j) = x(o_d + j - 1);
    }
    y(o_td) = vtd(0);
    y(o_td + 1) = vtd(1);
    y(o_z) = z1;
    y(o_z + 1) = z2;
    y(o_z + 2) = z3;
    y(o_tc) = Tc;
    if (feed == EsoFeed::SaturatedRate) {
      y(o_r) = u;  // (sat(Tc + h u) - Tc) / h, unsaturated
    } else if (feed == EsoFeed::MeasuredPressure) {
      y(o_r) = x(im);  // the measured pressure, for the next sample's rate
    } else {
      // (b): the copy's pressure over the sample, driven by its own delay line; the rate of its torque.
      const double copy_at_valve = nc == 0 ? Pc : x(o_c + nc);
      const double P_next = copy_phi * x(o_c) + (1.0 - copy_phi) * copy_at_valve;
      y(o_c) = P_next;
      y(o_r) = Kb_nominal * (P_next - x(o_c)) / h;
      if (nc > 0) {
        y(o_c + 1) = Pc;
        for (int j = 2; j <= nc; ++j) y(o_c + j) = x(o_c + j - 1);
      }
    }
    return y;
  };

  LinearisedLoop out = loopFromMap(n, h, step);
  out.delay_samples = nd;
  return out;
}

}  // namespace lgsim
