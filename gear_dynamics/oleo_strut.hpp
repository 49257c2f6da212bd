// Oleo-pneumatic shock strut: the force along the strut as a function of stroke and stroke rate.
// Reference: spec section 1 (oleo force law, gear table) and section 10 (end stops, the gear only pushes).
// A pure law: tests call it without building a Simbody system; the Simbody element
// (models/multibody/force_elements.hpp) applies it along the strut's slider.
#pragma once

namespace lgsim {

/// The parameters of one (possibly lumped) strut, in the units the law uses.
struct OleoStrutParams {
  double gas_preload_Pa = 0.0;         ///< p0: gas pressure at full extension [Pa], > 0
  double piston_area_m2 = 0.0;         ///< A: gas piston area [m^2], > 0
  double gas_volume_m3 = 0.0;          ///< V0: gas volume at full extension [m^3], > A * stroke_max
  double polytropic_exponent = 1.1;    ///< n_poly [-], in [1, 1.4] (isothermal to adiabatic)
  double orifice_compression_N_per_mps2 = 0.0;  ///< c_q for s_dot > 0 [N/(m/s)^2], >= 0
  double orifice_rebound_N_per_mps2 = 0.0;      ///< c_q for s_dot < 0 [N/(m/s)^2], >= 0
  double linear_damping_Nspm = 0.0;    ///< c_lin [N s/m], >= 0
  double stroke_max_m = 0.0;           ///< stroke at full compression [m], > 0
  double end_stop_stiffness_Npm = 5e7; ///< k_stop: end-stop penalty spring [N/m], > 0
  double end_stop_damping_Nspm = 5e4;  ///< c_stop: end-stop penalty damping [N s/m], >= 0

  /// Throws FieldRangeError naming the field (spec 1 gear table, spec 10 end stops).
  void validate() const;

  /// The strut of `legs` identical legs in parallel (the planar model's lumped main leg): the force is
  /// `legs` times one leg's at the same stroke, so area, gas volume (the ratio V0 / (V0 - A s) is unchanged),
  /// damping and end-stop coefficients scale; preload pressure, exponent and stroke do not.
  [[nodiscard]] OleoStrutParams lumped(double legs) const;
};

/// The parts of the strut force at one state [N]; positive pushes the wheel away from the fuselage.
struct OleoStrutForce {
  double gas_N = 0.0;        ///< polytropic gas spring p0 A (V0 / (V0 - A s))^n
  double damping_N = 0.0;    ///< orifice (quadratic, by sign of s_dot) plus linear damping
  double fluid_N = 0.0;      ///< gas + damping, clamped >= 0: the fluid cannot pull
  double end_stop_N = 0.0;   ///< penalty beyond 0 and the stroke (only pushes at the compression stop,
                             ///< only pulls at the extension stop)
  double total_N = 0.0;      ///< fluid + end stop
  double dissipated_W = 0.0; ///< power the strut takes out of the motion beyond its potential energy, >= 0
};

/// Gas pressure times area at stroke s [N] (s clamped into the gas law's domain).
[[nodiscard]] double oleoGasForce(const OleoStrutParams& p, double stroke_m);

/// The strut force at stroke s (0 at full extension, positive compressing) and stroke rate s_dot.
/// The total force is >= 0 except at the extension stop, where the stop holds the hanging wheel
/// (a strut beyond full extension must be pulled back: a >= 0 clamp there would let the wheel fall off).
[[nodiscard]] OleoStrutForce calcOleoStrutForce(const OleoStrutParams& p, double stroke_m, double stroke_rate_mps);

/// Potential energy of the conservative parts (gas spring and end-stop springs) relative to s = 0 [J]:
/// integral of the gas force, p0 V0^n / (n - 1) ((V0 - A s)^(1-n) - V0^(1-n)), plus 1/2 k_stop d^2 beyond the stops.
[[nodiscard]] double oleoStrutPotentialEnergy(const OleoStrutParams& p, double stroke_m);

/// The stroke at which the gas spring alone carries `force_N` (static equilibrium): the inverse gas law
/// s = (V0 / A) (1 - (p0 A / F)^(1/n)); 0 when F <= p0 A (the strut stays fully extended).
[[nodiscard]] double oleoStaticStroke(const OleoStrutParams& p, double force_N);

/// The stroke of a strut that carries no load (a leg hanging in the air before touchdown, spec 10): the
/// extension stop's spring balances the gas preload, s = -p0 A / k_stop (< 0, beyond full extension). The
/// unsprung weight is left out: in free fall it loads neither. The same for a lumped strut (both scale by n).
[[nodiscard]] double oleoHangingStroke(const OleoStrutParams& p);

}  // namespace lgsim
