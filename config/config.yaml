# Every parameter of the paper's experiments, with units. Runtime options (cores,
# rerun behaviour) are Snakemake command-line flags, not config.

# Root seed of every random draw; each job's seed is SeedSequence([seed, crc32(job labels)]).
seed: 20240601

uav:
  # Planar nonholonomic aircraft in wind (paper Sec. 3 and 6.1).
  airspeed: 10.0          # V, flow-relative airspeed [m/s] (not stated in the paper; see README)
  eps: 1.0e-3             # ε, perturbation of each state of interest [rad for θ, m/s for W_x, W_y] (not stated; see README)
  dt: 0.01                # Δt, output sample interval and Gramian quadrature step [s] (not stated; see README)
  substeps: 1             # Euler–Maruyama steps per Δt [-]
  t1: 150.0               # Gramian horizon [s]
  builds: 100             # K, stochastic Gramian builds per noise level [-]
  x0:                     # initial state
    x_E: 0.0              # [m]
    y_N: 0.0              # [m]
    theta: 0.5235987755982988   # π/6 [rad]
    W_x: 0.35             # [m/s]
    W_y: -0.15            # [m/s]
  states_of_interest: [theta, W_x, W_y]
  noise_levels: [0.05, 0.1, 0.2, 0.5, 1.0]   # q in Q = q I₂, Wiener covariance rate on x_E, y_N [m²/s]
  w_nu: [0.0, 5.0e+8]     # weights w_ν of ν in j = κ + w_ν ν [units of W]
  paper:                  # the paper's Table 1 and Sec. 6.1, for the comparison in summary.json
    noise_levels: [0.05, 0.1, 0.2, 0.5, 1.0]           # the q these values belong to [m²/s]
    kappa_mean: [17.24, 16.34, 17.40, 15.69, 15.63]    # J̄ at w_ν = 0, per noise level [-]
    cost_weighted: [24.12, 19.66, 19.00, 16.36, 15.96] # J̄ at w_ν = 5e8, per noise level [-]
    corr_nu_invdet: 0.87                               # pooled Pearson ρ(ν, 1/det^(1/n)) [-]
