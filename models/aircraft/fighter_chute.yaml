# fighter_chute: the project's reference aircraft (spec section 1).
# A fighter-class aircraft with a drag chute landing at 72 m/s. The paper (Xu et al. 2022) publishes
# no numeric aircraft data; these values are the project's and every test and benchmark uses them.
# Keys not in SI say their unit in their name.
name: fighter_chute
mass_kg: 15000                 # m
gravity_mps2: 9.81             # g
air_density_kgpm3: 1.225       # rho
braked_wheels: 2               # n: one braked wheel per main leg
aero:
  reference_area_m2: 33        # S: drag and lift
  drag_coefficient: 0.12       # Cx, ground roll
  lift_coefficient: 0.25       # Cy, ground roll
chute:
  drag_coefficient: 0.55       # Csx
  area_m2: 16                  # Ssx
thrust:                        # residual thrust T0 = T0_ini + Kt v
  at_rest_N: 4000              # T0_ini
  slope_N_per_mps: -25         # Kt
geometry:
  main_gear_aft_m: 0.6         # a: main-gear contact aft of the CG
  nose_gear_ahead_m: 3.9       # b: nose-gear contact ahead of the CG
  cg_height_m: 1.6             # hc: CG above the runway
  chute_line_above_cg_m: 0.4   # hs
  thrust_line_above_cg_m: 0.1  # ht
  main_gear_track_m: 2.4       # t: left to right main leg (3D model only, spec 12)
pitch_inertia_kgm2: 1.2e5      # Iyy (multibody only)
roll_inertia_kgm2: 2.0e4       # Ixx (3D model only, spec 12)
yaw_inertia_kgm2: 1.4e5        # Izz (3D model only, spec 12)
brake:                         # hydraulic actuator, per braked wheel (spec 4)
  delay_s: 0.005
  lag_s: 0.015
  rate_limit_MPa_per_s: 400
  pressure_max_MPa: 10
  return_pressure_MPa: 0.3     # P0
  torque_gain_Nm_per_MPa: 2000 # Kb
gear:                          # per leg: strut, tire and wheel (spec section 1 gear table)
  main:                        # one main leg; its wheel and tire are the braked wheel of both models
    strut:
      gas_preload_MPa: 2.5
      piston_area_m2: 0.010
      gas_volume_L: 3.0
      polytropic_exponent: 1.1
      orifice_compression_N_per_mps2: 8000   # N/(m/s)^2
      orifice_rebound_N_per_mps2: 16000
      linear_damping_Nspm: 30000
      stroke_max_m: 0.25
    tire:
      free_radius_m: 0.38
      stiffness_Npm: 2.0e6
      damping_Nspm: 3000
      relaxation_length_m: 0.25  # sigma (spec 2)
    wheel:
      rolling_radius_m: 0.35     # r: the reduced model's radius and the anti-skid's nominal radius
      spin_inertia_kgm2: 3.6     # Jw: wheel, tire, rotors
      bearing_damping_Nms: 1.0   # Bw
    strut_mass_kg: 40            # unsprung masses (multibody only)
    wheel_mass_kg: 120
  nose:
    strut:
      gas_preload_MPa: 1.5
      piston_area_m2: 0.006
      gas_volume_L: 2.0
      polytropic_exponent: 1.1
      orifice_compression_N_per_mps2: 3000
      orifice_rebound_N_per_mps2: 6000
      linear_damping_Nspm: 15000
      stroke_max_m: 0.30
    tire:
      free_radius_m: 0.30
      stiffness_Npm: 1.0e6
      damping_Nspm: 1500
      relaxation_length_m: 0.20
    wheel:
      rolling_radius_m: 0.30     # the nose-wheel ground-speed reference of the reduced model (free radius)
      spin_inertia_kgm2: 0.5
      bearing_damping_Nms: 0.2   # spec 10
    strut_mass_kg: 20
    wheel_mass_kg: 40
