# Motor bogie of a passenger EMU: two driven axles. Primary suspension per axle box and the
# frame's mass and inertias after the Manchester benchmark vehicle 1 (Iwnicki 1998); the
# wheelbase 2.5 m and the 1500 kg wheelsets (vila2008-sized) are assumptions. The carbody
# share makes the 16 t axle load of passenger.yaml: 2 × 160 kN − (2615 + 2 × 1500) kg · g
# = 264.9 kN. Drives as passenger_motor.yaml (assumed typical EMU values). The secondary
# suspension (air springs, per side) is an assumed typical passenger value, used by a pass only.
name: bogie_motor_passenger
kind: bogie
source: "Iwnicki (1998) Manchester benchmark vehicle 1 (frame, primary suspension); drives assumed"
frame:
  mass_kg: 2615
  inertia_kg_m2: {roll: 1722, pitch: 1476, yaw: 3067}
  height_m: 0.6
axles:
  - x_m: 1.25
    wheelset_mass_kg: 1500
    drivetrain: {motor_inertia_kg_m2: 10.0, gear_ratio: 4.0, coupling_stiffness_nm_rad: 1.0e6, coupling_damping_nms_rad: 500.0}
  - x_m: -1.25
    wheelset_mass_kg: 1500
    drivetrain: {motor_inertia_kg_m2: 10.0, gear_ratio: 4.0, coupling_stiffness_nm_rad: 1.0e6, coupling_damping_nms_rad: 500.0}
primary_suspension:
  vertical: {stiffness_n_m: 1.22e6, damping_ns_m: 4.0e3}
  lateral: {stiffness_n_m: 3.69e6, damping_ns_m: 4.0e3}
  longitudinal: {stiffness_n_m: 3.139e7, damping_ns_m: 4.0e3}
box_half_span_m: 1.0
wheel_half_span_m: 0.75
carbody_load_n: 264916
pivot_height_m: 0.9
secondary_suspension:
  vertical: {stiffness_n_m: 4.0e5, damping_ns_m: 2.0e4}
  lateral: {stiffness_n_m: 1.5e5, damping_ns_m: 2.0e4}
  longitudinal: {stiffness_n_m: 1.5e5, damping_ns_m: 2.0e4}
  half_span_m: 1.0
  height_m: 0.9
