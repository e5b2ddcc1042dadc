# A short four-car EMU: motor car, two trailers, motor car (Mc-T-T-Mc), 26 m cars with bogie
# centres 19 m apart (typical European EMU dimensions, assumed). Each car is two bogies; a pass
# runs every bogie on its own stretch of track (the rails couple the wheelsets of a bogie, not
# bogies 7 m or more apart: docs/theory/vehicles.md).
name: train_emu4
kind: train
source: "assumed typical EMU: 26 m cars, bogie centres 19 m"
vehicles:
  - {name: motor_car, bogies: [bogie_motor_passenger.yaml, bogie_motor_passenger.yaml], bogie_centre_distance_m: 19.0, length_m: 26.0}
  - {name: trailer_car, bogies: [bogie_trailer_passenger.yaml, bogie_trailer_passenger.yaml], bogie_centre_distance_m: 19.0, length_m: 26.0, count: 2}
  - {name: motor_car, bogies: [bogie_motor_passenger.yaml, bogie_motor_passenger.yaml], bogie_centre_distance_m: 19.0, length_m: 26.0}
