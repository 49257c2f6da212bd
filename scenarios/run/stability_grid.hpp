// `lgsim stability`: the linearised ADRC closed loop (controller/adrc_linearisation.hpp; the torque form's in
// controller/adrc_torque_linearisation.hpp) over a grid of speeds on
// each named runway (issue 10 item 5; spec 10, last bullet). At each point: the operating slip is the runway's
// peak slip lambda* (where the tire's slope is zero: the wheel has no stabilising tire stiffness left, the edge
// of the stable side), the load Fz is the quasi-static main-wheel load at that speed braking at mu = D with the
// scenario's chute (spec 3, Eqs. 2-3), the plant valve is the scenario's (its valve variation included), the
// controller's design model its nominal valve and wheel.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "controller/adrc.hpp"
#include "controller/adrc_linearisation.hpp"
#include "controller/adrc_torque.hpp"
#include "controller/controller_config.hpp"

namespace lgsim {

struct Scenario;

struct StabilityPoint {
  std::string runway;
  double speed_mps = 0.0;
  double load_N = 0.0;
  double slip = 0.0;
  double radius_relaxed = 0.0;        ///< |z|max with the relaxation-length tire
  double radius_instantaneous = 0.0;  ///< |z|max with instantaneous slip
  double frequency_relaxed_Hz = 0.0;  ///< the dominant mode's frequency, relaxation tire
};

struct StabilityReport {
  std::vector<StabilityPoint> points;
  int delay_samples = 0;     ///< the plant valve's delay as whole samples
  double worst_radius = 0.0; ///< the largest |z|max over the points (both tire laws)
  [[nodiscard]] bool stable() const { return worst_radius < 1.0; }
};

/// 72, 68, ..., 4 m/s.
[[nodiscard]] std::vector<double> stabilitySpeedGrid();

/// Where on the tire curve the loop is linearised.
enum class OperatingSlip {
  Peak,       ///< lambda* of the runway: mu' = 0, no tire stiffness (the default: the edge of the stable side)
  Reference,  ///< the controller's slip_ref, the equilibrium the loop holds (mu' > 0 there on every named runway)
};

/// One controller's linearised loop at a point (controller/adrc_linearisation.hpp, adrc_torque_linearisation.hpp).
using LoopLinearisation = std::function<LinearisedLoop(const ControllerContext&, const SlipLoopPoint&)>;

/// The loop of a controller that has a linearisation (adrc, adrc_torque), holding a copy of its parameters; an empty
/// function for any other type.
[[nodiscard]] LoopLinearisation loopLinearisationFor(const ControllerParams& params);

/// The grid for this controller's loop, with the scenario's aircraft, valves, sample time and sensors' nominal wheel.
[[nodiscard]] StabilityReport stabilityGrid(const Scenario& scenario, const LoopLinearisation& loop,
                                            const std::vector<double>& speeds_mps,
                                            OperatingSlip at = OperatingSlip::Peak);
/// A plant of spec 11's valve box for the linearisation (the rate limit is inactive for small deviations).
struct ValveCorner {
  double delay_s = 0.0;
  double lag_s = 0.0;
  double torque_gain_scale = 1.0;  ///< plant Kb / nominal Kb
  double sensor_latency_s = 0.0;   ///< the wheel-speed reading's age [s]
};
/// Spec 11's valve box (scenarios/run/robustness_set.hpp) at its edges: delay {3, 10} ms x lag {10, 20, 30} ms x Kb
/// {0.8, 1.2} of nominal, each with the sensor latency at the set's largest (2 ms): 12 plants. The lag's middle is
/// in it because the loop's radius is not monotone in the lag (a slower valve delays the tracking loop, but it also
/// slows the mismatch the valve copy sees).
[[nodiscard]] std::vector<ValveCorner> robustnessValveCorners();

/// The grid for the scenario's plant, then again with each corner's valve, Kb and latency in the plant (the
/// controller keeps its nominal models); `worst_radius` is the largest over all of them. `per_corner`, when given,
/// receives each corner's own worst radius, in robustnessValveCorners()' order.
[[nodiscard]] StabilityReport stabilityOverValveCorners(const Scenario& scenario, const LoopLinearisation& loop,
                                                        const std::vector<double>& speeds_mps, OperatingSlip at,
                                                        std::vector<double>* per_corner = nullptr);

/// The paper form's ADRC (adrc) with these gains.
[[nodiscard]] StabilityReport stabilityGrid(const Scenario& scenario, const AdrcParams& gains,
                                            const std::vector<double>& speeds_mps,
                                            OperatingSlip at = OperatingSlip::Peak);
/// The ADRC with the torque as its input (adrc_torque) with these gains.
[[nodiscard]] StabilityReport stabilityGrid(const Scenario& scenario, const AdrcTorqueParams& gains,
                                            const std::vector<double>& speeds_mps,
                                            OperatingSlip at = OperatingSlip::Peak);

}  // namespace lgsim
