# Placeholder until calibrated (replaced by the output of dsim calibrate).
fitted_on: "not yet fitted"
constant_acceleration:
  q: [50, 50, 50]
  r: [1e-6, 1e-6, 1e-6]
constant_velocity:
  q: [5, 5, 5]
  r: [1e-6, 1e-6, 1e-6]
constant_position:
  q: [0.5, 0.5, 0.5]
  r: [1e-6, 1e-6, 1e-6]
orientation:
  q: [500, 500, 500]
  r: [1e-5, 1e-5, 1e-5]
