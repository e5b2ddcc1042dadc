# The `make run` default: the flexible rotating Vila (2008) wheelset, driven at 30 m/s over
# the standard ballasted track with an ISO 3095-limit initial roughness; 8 roughness updates
# of 5·10⁴ wheel passages each. About 13 s on an idle 2-core machine (measured 12.5 s).
name: quickstart
description: "Flexible rotating wheelset, standard ballasted track, 30 m/s, traction, Archard wear"
wheelset: {path: ../configs/wheelsets/vila2008.yaml, set: {mesh.max_element_size_m: 0.03}}
track: {path: ../configs/tracks/standard_ballasted.yaml, set: {bays: 40}}
contact: ../configs/contact/pass_she.yaml
wear: ../configs/wear/jendel_archard.yaml
vehicle: ../configs/vehicles/passenger.yaml
operating: {speed_m_s: 30.0, traction_torque_nm: 4000.0}
pass: {dt_s: 2.0e-5, duration_s: 0.2, sample_every: 2, wheelset_max_frequency_hz: 2000}
roughness: {kind: iso3095, ds_m: 5.0e-4, seed: 7}
growth: {updates: 8, passes_per_update: 5.0e4}
