# The R = 300 m curve of metro_curve_r300.yaml (cant 100 mm, 60 km/h, braking −6 kN·m on every axle)
# run by a whole motor bogie: both wheelsets of the quasi-static bogie curving solution in one pass,
# coupled through the rails and the frame. The leading wheelset flanges on the high (left) rail, the
# trailing one runs on its treads; both wear both rails (passes_per_update counts bogie passages).
# The curving takes the bogie's wheelbase and primary suspension (docs/theory/curving.md §3).
name: bogie_curve_r300
description: "R = 300 m curve, motor bogie (leading and trailing wheelsets), braking; left = high rail"
wheelset: {path: ../configs/wheelsets/standard_passenger.yaml, set: {mesh.max_element_size_m: 0.04, modes.max_frequency_hz: 1200}}
track: {path: ../configs/tracks/metro.yaml, set: {bays: 40, modal_cutoff_hz: 1500}}
contact: ../configs/contact/pass_she.yaml
wear: ../configs/wear/jendel_archard.yaml
vehicle: ../configs/vehicles/bogie_motor_passenger.yaml
operating: {speed_m_s: 16.667, traction_torque_nm: -6000.0}
pass: {dt_s: 2.0e-5, duration_s: 0.25, sample_every: 2}
roughness: {kind: iso3095, ds_m: 1.0e-3, seed: 5}
growth: {updates: 2, passes_per_update: 1.0e4}
curve:
  radius_m: 300.0
  cant_m: 0.10
  profiles: {wheel: S1002, rail: "60E1", inclination: 1/40, gauge_m: 1.435, back_to_back_m: 1.360, nominal_radius_m: 0.46}
  running_gear: {wheelsets: 2, wheelset_mass_kg: 1500.0, cg_height_m: 1.2}
  creep_law: she
