# dsim predictor noise model: per axis x, y, z, q is the spectral density of the white noise
# on the model's highest derivative and r the variance of one position (or rotation) sample.
# The shipped default: `dsim calibrate` on the TUM VI room2 hand-held trace from t = 36 s to its
# end (the full recording of test/data/README.md minus the 0-36 s excerpt that test/data ships and
# that predict-eval scores), so no shipped trace is scored with a model fitted to it.
fitted_on: "TUM VI room2 hand-held, t >= 36 s"
constant_acceleration:
  q: [12.6017, 7.42522, 18.9896]   # m^2/s^5 (jerk)
  r: [1.2538e-07, 9.50816e-08, 1.99437e-07]   # m^2
constant_velocity:
  q: [0.0609675, 0.0411394, 0.0904635]   # m^2/s^3 (acceleration)
  r: [9.88372e-08, 7.91852e-08, 1.6903e-07]   # m^2
constant_position:
  q: [0.00643333, 0.00323213, 0.000467779]   # m^2/s (velocity)
  r: [1.51706e-13, 4.4549e-14, 1.15807e-15]   # m^2
orientation:
  q: [509.73, 602.24, 515.752]   # rad^2/s^5 (angular jerk)
  r: [1.2654e-05, 1.02992e-05, 7.14598e-06]   # rad^2
