# A tiny variant for the workflow tests (seconds, not minutes). Same keys as config.yaml.
seed: 7

uav:
  airspeed: 10.0
  eps: 1.0e-3
  dt: 0.05
  substeps: 1
  t1: 20.0
  builds: 8
  x0: {x_E: 0.0, y_N: 0.0, theta: 0.5235987755982988, W_x: 0.35, W_y: -0.15}
  states_of_interest: [theta, W_x, W_y]
  noise_levels: [0.1, 1.0]
  w_nu: [0.0, 5.0e+8]
  paper:
    noise_levels: [0.05, 0.1, 0.2, 0.5, 1.0]
    kappa_mean: [17.24, 16.34, 17.40, 15.69, 15.63]
    cost_weighted: [24.12, 19.66, 19.00, 16.36, 15.96]
    corr_nu_invdet: 0.87
