# A short four-car EMU (motor car, two trailers, motor car: eight bogies, sixteen wheelsets) at
# 30 m/s on the standard ballasted track, as bogie_tangent.yaml otherwise. Each bogie runs on its
# own track window over the same rail (docs/theory/vehicles.md); the two bogie types (motor,
# trailer) each run once per update and count as often as they occur. passes_per_update counts
# train passages.
name: train_tangent
description: "Four-car EMU (Mc-T-T-Mc), 16 flexible wheelsets, 30 m/s, Archard wear from every wheelset"
wheelset: {path: ../configs/wheelsets/vila2008.yaml, set: {mesh.max_element_size_m: 0.03}}
track: {path: ../configs/tracks/standard_ballasted.yaml, set: {bays: 46}}
contact: ../configs/contact/pass_she.yaml
wear: ../configs/wear/jendel_archard.yaml
vehicle: ../configs/vehicles/train_emu4.yaml
operating: {speed_m_s: 30.0, traction_torque_nm: 4000.0}
pass: {dt_s: 2.0e-5, duration_s: 0.2, sample_every: 2, wheelset_max_frequency_hz: 2000}
roughness: {kind: iso3095, ds_m: 5.0e-4, seed: 7}
growth: {updates: 8, passes_per_update: 6250}
