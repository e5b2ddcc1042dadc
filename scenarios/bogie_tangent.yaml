# One motor bogie (two driven flexible Vila (2008) wheelsets 2.5 m apart, frame on the primary
# suspension, carbody share through the secondary) at 30 m/s on the standard ballasted track,
# as quickstart.yaml otherwise: the same traction torque on each axle, the same roughness and
# wear, so the growth spectrum compares with the single wheelset (docs/validation/bogie.md).
# passes_per_update counts bogie passages (each wheelset wears the rail once per passage).
name: bogie_tangent
description: "Motor bogie, two driven flexible wheelsets coupled through the rails and the frame, 30 m/s"
wheelset: {path: ../configs/wheelsets/vila2008.yaml, set: {mesh.max_element_size_m: 0.03}}
track: {path: ../configs/tracks/standard_ballasted.yaml, set: {bays: 46}}
contact: ../configs/contact/pass_she.yaml
wear: ../configs/wear/jendel_archard.yaml
vehicle: ../configs/vehicles/bogie_motor_passenger.yaml
operating: {speed_m_s: 30.0, traction_torque_nm: 4000.0}
pass: {dt_s: 2.0e-5, duration_s: 0.2, sample_every: 2, wheelset_max_frequency_hz: 2000}
roughness: {kind: iso3095, ds_m: 5.0e-4, seed: 7}
growth: {updates: 8, passes_per_update: 2.5e4}
