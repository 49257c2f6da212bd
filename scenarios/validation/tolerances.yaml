# Tolerances of `lgsim validate` (README "Validating the multibody model"): how far the multibody model may differ
# from the reduced model (run with the relaxation-length tire) for each comparison, and the physical effect that
# allows it. Relative tolerances are fractions of the reduced model's value; RMS differences are absolute, in the
# key's unit. Every section and key is required; an unknown key is an error (exit 2, file, line and key).
stop_distance:
  relative_tolerance: 0.03
  reason: "braking attitude (the fuselage pitches about 2 deg nose down and the contacts move hc theta aft, so the main share drops) and the loaded radius (R = 0.348-0.355 m, not r = 0.35 m)"
stop_time:
  relative_tolerance: 0.03
  reason: "the same as the stop distance: braking attitude and loaded radius"
speed_rms:
  tolerance_mps: 1.0
  reason: "the speed histories drift apart by the stop-distance gap (braking attitude, loaded radius) as the roll goes on"
main_load_mean:
  relative_tolerance: 0.03
  reason: "braking attitude: the contacts move hc theta aft against the CG, so Eq. 2's main share b/(a + b + mu hc) is a few percent off"
main_load_peak:
  relative_tolerance: 0.03
  reason: "strut and pitch dynamics: the quasi-static Eq. 2 has no heave or pitch oscillation; the main gear's peak is at the start, before the pitch mode unloads it, so only the attitude's share remains"
nose_load_mean:
  relative_tolerance: 0.05
  reason: "braking attitude: the nose contact moves hc theta aft, toward the CG, taking a larger share than Eq. 3's"
nose_load_peak:
  relative_tolerance: 0.9
  reason: "strut and pitch dynamics: a sudden brake application drives the lightly damped pitch mode (about 1 Hz), the nose load overshoots Eq. 3's quasi-static value by up to 70 % (lgsim loads: dynamic factor)"
slip_rms:
  tolerance: 0.02
  reason: "tire relaxation and spin-up: the multibody wheel's slip sees the heave and pitch of the hub and the load oscillation at brake application and at friction changes"
bracketing:
  relative_tolerance: 0.01
  reason: "the reduced model with the measured loaded radius and braking attitude leaves only the pitch and strut dynamics and the attitude's change along the roll"
