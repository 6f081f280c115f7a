# Every parameter of the paper's experiments, with units. Runtime options (cores,
# rerun behaviour) are Snakemake command-line flags, not config.

# Root seed of every random draw; each job's seed is SeedSequence([seed, crc32(job labels)]).
seed: 20240601

uav:
  # Planar nonholonomic aircraft in wind (paper Sec. 3 and 6.1).
  airspeed: 10.0          # V, flow-relative airspeed [m/s] (not stated in the paper; docs/studies/uav.md)
  eps: 1.0e-3             # ε, perturbation of each state of interest [rad for θ, m/s for W_x, W_y] (not stated; docs/studies/uav.md)
  dt: 0.01                # Δt, output sample interval and Gramian quadrature step [s] (not stated; docs/studies/uav.md)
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
  compiled: true          # step the model with its numba kernel (stochgram.compiled): the same Gramians bit for bit, faster [-]
  noise_levels: [0.05, 0.1, 0.2, 0.5, 1.0]   # q in Q = q I₂, Wiener covariance rate on x_E, y_N [m²/s]
  w_nu: [0.0, 5.0e+8]     # weights w_ν of ν in j = κ + w_ν ν [units of W]
  paper:                  # the paper's Table 1 and Sec. 6.1, for the comparison in summary.json
    noise_levels: [0.05, 0.1, 0.2, 0.5, 1.0]           # the q these values belong to [m²/s]
    kappa_mean: [17.24, 16.34, 17.40, 15.69, 15.63]    # J̄ at w_ν = 0, per noise level [-]
    cost_weighted: [24.12, 19.66, 19.00, 16.36, 15.96] # J̄ at w_ν = 5e8, per noise level [-]
    corr_nu_invdet: 0.87                               # pooled Pearson ρ(ν, 1/det^(1/n)) [-]

wing:
  # Flapping hawkmoth-like wing (paper Sec. 4 and 6.2): FE plate + neural encoder.
  plate:
    span: 0.05              # L, root at x = 0, tip at x = -L [m]
    chord: 0.025            # c, y in [-c/2, c/2] [m]
    thickness: 12.7e-6      # h [m]
    youngs_modulus: 0.3e+9  # E [Pa]
    poisson: 0.35           # ν [-]
    density: 1180.0         # ρ [kg/m³]
    alpha: 500.0            # Rayleigh mass damping α [1/s]
    beta: 0.0               # Rayleigh stiffness damping β [s]
  mesh: graded              # the mesh of every result: a name from `meshes`
  meshes:                   # elements_span, elements_chord: uniform elements [-]; root_zone: root-side elements halved along the span [-]; root_refinement: further bisections of the root element [-]
    paper: {elements_span: 50, elements_chord: 25, root_refinement: 0, root_zone: 0, edge_zone: 0}   # the paper's 25 x 50 mesh (1 mm elements)
    graded: {elements_span: 75, elements_chord: 25, root_refinement: 3, root_zone: 5, edge_zone: 2}  # 0.67 x 1 mm elements, halved in the 3.3 mm at the root (down to 42 µm at it) and the 2 mm at each free edge (docs/studies/wing.md: mesh)
  basis:                    # Ritz reduction basis (docs/studies/wing.md: reduction basis, full-order check)
    modes_per_level: 160    # stressed modes per tension level [-]
    tension_fractions: [0.0, 0.01, 0.03, 0.1, 0.3, 1.0]  # levels σ, as fractions of the peak nominal φ̇² [-]
    static_vectors: true    # static responses to the transverse loads at each level
    krylov_order: 1         # orders of load-dependent Ritz vectors A⁻¹ K_G v per level [-]
  strain: total             # output strain: total (membrane + bending) | bending (the bending part only)
  loads: first_order        # in-plane loads: first_order (those of the undeformed plate plus the Coriolis, Euler and centripetal loads linear in the deflection) | undeformed (the undeformed plate's only, as 0.4)
  nonlinear: second_order   # linear (linear theory, as 0.5) | second_order: the tension of the deflection's in-plane loads and the shortening of the deflected plate with its loads and inertia (docs/studies/wing.md: how far linear theory holds)
  second_order:             # sizes of the second-order terms (results/wing/nonlinearity.json)
    pod_modes: 14           # POD vectors r of the deflection: r (r + 1) / 2 shortening fields [-]
    stress_tolerance: 1.0e-4  # share of the snapshot stresses' squared norm each group may leave out [-]
  stiffness: uniform        # uniform | graded: E falls from the root's leading edge (y = +c/2) to the tip's trailing edge, mean E kept (Weber et al. 2023)
  stiffness_gradient:       # the graded profile E ∝ 10^(-orders ((1 - chord_share) s + chord_share t)), s: 0 root..1 tip, t: 0 leading..1 trailing edge
    orders: 2.0             # log10(E_max / E_min) [-] (Weber et al.'s cases: 0 and 2)
    chord_share: 0.5        # share of the decay along the chord [-]
  kinematics:
    amplitude: 0.5235987755982988  # π/6 [rad]
    f1: 25.0                # first harmonic [Hz]
    f2: 50.0                # second harmonic [Hz]
    harmonic_ratio: 0.2     # amplitude of the 2nd harmonic relative to the 1st [-]
    omega: 0.02             # body rotation rate after the ramp [rad/s]
    ramp_start: 0.04        # φ̇, ω zero before [s]
    ramp_end: 0.08          # full amplitude after [s]
  simulation:
    dt: 5.0e-4              # output interval Δt [s]
    substeps: 2             # RK4 steps per Δt, raised automatically for stability [-]
    t_end: 0.2              # simulated time [s]
    t0: 0.16                # perturbation time [s]
    t1: 0.04                # Gramian horizon [s]
    eps: 0.01               # perturbation ε of φ̇ and ω [rad/s]
    Q: [[1.0, 0.0], [0.0, 1.0e-4]]  # noise on (φ̇, ω): the paper's diag(1, 1e-4) [(rad/s)²], read as Q_units says
    Q_units: rate           # rate: Q is the Wiener covariance rate [(rad/s)²/s] | per_step: the variance of one Δt step [(rad/s)²]
    noise: independent      # independent (the paper's 2n-simulation method) | common (one noise path per build)
    noise_start: perturbation       # perturbation (noise from t0) | zero (from t = 0)
    builds: 40              # K [-]
    chunks: 2               # jobs the K builds are split into; the test ensemble uses chunks of the same size [-]
    # (20 builds per job: a job's start-up, about 2 s of imports and model set-up, was half the cost of a 10-build chunk)
  encoder:
    a: 0.005                # STA delay [s]
    b: 0.004                # STA width [s]
    omega_sta: 1000.0       # STA angular frequency [rad/s]
    c: 10.0                 # sigmoid slope [-]
    d: 0.5                  # sigmoid half-maximum [-]
    N: 0.04                 # filter length [s]
    C_xi: auto              # scale of ξ [strain s]: auto = largest chord mean of the nominal filtered strain after the ramp
  full_order:               # full-order reference of the reduced model (results/wing/full_order.json)
    builds: 2               # noisy builds simulated at full order (builds 0.. of the ensemble) [-]
    substeps: 8             # BDF2 steps per Δt [-]
  stiffness_study:          # uniform against graded stiffness (results/wing/stiffness.json)
    builds: 8               # training builds per profile (builds 0.. of the ensemble's streams) [-]
    r: 12                   # sensors of the layouts compared [-]
  nonlinearity:             # nonlinear against linear theory on the wing's beam (results/wing/nonlinearity.json)
    elements: 160           # beam elements, graded towards the root [-] (80, 320 change the median difference < 1 %)
    substeps: 4             # BDF2 steps per output interval Δt [-]
    window: 0.08            # compared over the last two wingbeats of the nominal run [s]
    delta: 0.02             # drive of the ±delta runs whose central difference is linear theory [-]
    ladder_elements: 60     # Hermite elements of the second-order strip whose terms are added one by one [-]
  pod_study:                # POD size of the second-order terms (results/wing/pod_convergence.json; not run with nonlinear: linear)
    pod_modes: [10, 20]     # r compared with the workflow's second_order.pod_modes on its mesh, each against the largest [-]
    builds: 8               # K per r, the same noise for every r [-]
  mesh_study:               # mesh convergence (results/wing/mesh_convergence.json)
    meshes: [paper, graded] # named meshes studied (the workflow's mesh always is) [-]
    builds: 8               # K per mesh, the same noise on every mesh [-]
    refine: 2               # each named mesh against the one with refine x its elements [-]

placement:
  # Optimal sensor placement on the wing (paper Sec. 5 and 6.2).
  sensors: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]  # r [-]
  w_nu: [0.0, 0.1]          # weights of ν in j = κ + w_ν ν [units of W]
  d_allowed: 1.0e-3         # smallest sensor spacing [m]
  sensor_size: 2.0e-3       # side of a sensor's square footprint, which it reads the mean strain of; 0: point sensors [m]
  # (2 mm: the smallest of 1 and 2 mm at which the r = 12 costs of both weights change < 2 % from the graded mesh to its refinement,
  #  results/wing/mesh_convergence.json; 1 mm moved the w_nu = 0.1 cost 3.9 %, point sensors 10.9 %. Footprints may overlap: d_allowed stays the paper's 1 mm)
  penalty: .inf             # σ, cost of a layout that violates d_allowed [-]: .inf = feasibility first (the paper's 1e5 is below the w_ν = 0.1 costs of patch sensors, up to 1e6, so its optimum violated d_allowed; a finite σ must exceed every feasible cost, and a result that violates d_allowed is refused)
  layout_r: 12              # r of the layout figure (paper Fig. 5 bottom) [-]
  test_builds: 100          # held-out wing builds (own seed) that score every layout and nothing else [-]
  pso:
    runs: 1                 # PSO runs per case; run 1 is seeded with the grid and the best random layout, more runs start from random swarms [-]
    # (python benchmarks/pso_convergence.py: unseeded runs never beat the seeded one, e.g. r = 12: 5.70, 4.66 vs 4.636 at w_nu = 0; 2039, 2212 vs 969 at w_nu = 0.1)
    particles: 40           # swarm size [-]
    iterations: 100         # iterations per run [-]
    inertia: 0.7298         # Clerc-Kennedy constriction [-]
    c1: 1.49618             # cognitive coefficient [-]
    c2: 1.49618             # social coefficient [-]
    vmax: 0.2               # velocity limit, fraction of the wing size [-]
    patience: null          # stop a run after this many iterations without a lower best cost; null: never [-]
    # (30 would stop the w_nu = 0.1 runs, whose seeded run rarely improves, after 30 iterations, but cut off late improvements of 1e-5..1e-3 after plateaus of up to 99 iterations; pso_convergence.py)
    seed_with_grid: true    # run 1's swarm contains the discrete-form (grid) layout [-]
    seed_with_random: true  # and the best random layout (seeded with the grid alone, r = 1 missed a better tip position) [-]
  refine:
    maxiter: 100            # trust-constr iterations [-]
  baselines:
    random_layouts: 1000    # feasible random layouts drawn [-]
    qr_modes: 20            # SVD modes of the PySensors QR baseline [-]

noise_study:
  # Information, not noise: the Gramian variants side by side (results/noise_study/).
  uav:
    heading_noise: 1.0e-3   # heading noise rate of the 'heading' scenario, added to the position noise [rad²/s]
    sigma_position: 0.5     # position measurement noise of the Fisher information [m]

estimation:
  # Does a better Gramian measure give a better estimator? (issue 5, part 2)
  wing:
    sigma_y: 0.01           # measurement noise on every P_fire sample [-]
    delta: [0.01, 0.01]     # true perturbation of (φ̇, ω) [rad/s]
    realisations: 200       # simulated measurements (true δ at t0, own process noise) [-]
  placement:
    # Placement for estimation (issue 26): layouts chosen by the Fisher information of the
    # measurement noise (A: tr F^-1, D: -log det F, E: 1/lambda_min F), judged with the
    # paper's layouts and random ones on held-out simulated data (results/estimation/).
    horizons: [0.04, 0.08, 0.2, 0.4]  # estimation windows after t0: 1, 2, 5 and 10 wingbeats of 40 ms [s]
    sigma_y: [0.01, 0.001]  # Gaussian measurement noise on every P_fire sample [-]
    delta: [1.0, 0.1]       # true perturbation of (φ̇, ω) at t0; large enough to be resolved, and for the linear sensitivity to bias least squares [rad/s]
    realisations: 64        # held-out realisations (own seed label and process noise); the MSE's relative SE is about sqrt(2/64) = 18 %, paired differences far less [-]
    model_range: [2.0, 0.2]  # steps of the noise-free runs that give the ML estimators' second-order stimulus model: the range of δ a user expects [rad/s]
    process_builds: 40      # unperturbed noisy realisations (own seed label) from which the process-aware design P estimates the process-noise covariance of the outputs [-]
    output_models: [probability, spikes]  # probability: P_fire + Gaussian noise; spikes: Bernoulli spikes per bin [-]
    spike_bin: 1.0e-3       # spike bin width, a multiple of wing.simulation.dt: 1 kHz, the strain sampling of Mohren et al. 2018 and about a refractory period [s]
    random_layouts: 10      # random layouts per r and population (uniform, root-biased) [-]
    root_scale: 5.0e-3      # mean distance from the root of the root-biased random sensors [m]
    certify: [A, D]         # objectives whose convex-relaxation bound and gap are computed [-]
  uav:
    sigma_position: 0.5     # position measurement noise [m]
    dt: 0.1                 # measurement and filter step [s]
    t1: 150.0               # horizon [s]
    runs: 20                # Monte Carlo runs per noise level [-]
    wind_std: 0.5           # prior standard deviation of each wind component [m/s]
    heading_std: 0.3        # prior standard deviation of the heading [rad]

literature:
  # Checks against other groups' published results (issue 28).
  mohren2018:
    # Rotation classification of Mohren, Daniel, Brunton & Brunton 2018 (PNAS 115:10564) on
    # this wing: flapping only against flapping with a body rotation, per-sample LDA on the
    # encoded (or raw) strain of r sensors (results/literature/mohren2018.csv).
    rotation: 10.0          # body rotation added in the second class [rad/s] (Mohren: 10)
    disturbance: [0.312, 0.1]  # expected std of the band-limited disturbance on (φ̇, ω) [rad/s] (Mohren's)
    disturbance_band: [1.0, 10.0]  # frequencies of the disturbance's sines [Hz] (Mohren's)
    disturbance_frequencies: 15  # sines per disturbance [-] (Mohren's)
    trials: 20              # trials per class, each its own disturbance [-]
    settle: 0.04            # discarded after t0, at least the encoder's filter length [s]
    window: 0.2             # recorded per trial: 5 wingbeats (Mohren: 3 s of one trial) [s]
    sample_dt: 1.0e-3       # sample interval of the classified readings: 1 kHz, Mohren's [s]
    folds: 10               # cross-validation folds by trial: 90 % of the trials train, as Mohren's split [-]
    pca_modes: 30           # SSPOC's PCA modes (Mohren: 30) [-]
    max_sensors: 30         # r = 1 .. max_sensors for SSPOC and random layouts [-]
    random_layouts: 10      # random layouts per r, the same in every fold [-]
    designs: [A, D]         # information designs (results/estimation/layouts.json) also judged [-]
    design_output_model: probability  # ... of this output model [-]
    design_horizon: 0.2     # ... and horizon [s]
  weber:
    # Claims of Weber et al. 2021 (PLoS Comput Biol) and 2023 (J R Soc Interface) on the
    # uniform and the graded wing (wing.stiffness_gradient), judged on held-out estimation
    # (estimation.placement's delta, model_range, spike_bin) and on the mohren2018 trials,
    # folds and PCA modes (results/literature/weber.json).
    r: [1, 3, 5, 10]        # sensors of the placement-sensitivity and accuracy claims [-]
    spike_r: 5              # where the optimal spiking sensors sit: A designs r = 1..spike_r [-]
    horizon: 0.08           # estimation window after t0: two wingbeats [s]
    realisations: 32        # held-out estimation realisations per profile (own seed label) [-]
    sigma_y: 0.001          # Gaussian measurement noise on every P_fire sample [-]: at 0.01 the A designs' SNR stayed below 0.5 at every r (uniform wing, two wingbeats); at 0.001 it exceeds 1 for φ̇ from r = 1 and for ω from r = 5 (weber.json snr_A_design)
    random_layouts: 20      # random layouts per r, the same on both profiles [-]
    bootstrap: 2000         # resamples of realisations or folds behind the SEs of ratios [-]
  veins:
    # Sensors constrained to veins (the seed paper's future work): the r = placement.layout_r
    # layouts with every sensor on a vein against the free wing's (results/literature/veins.json).
    venation: "illustrative: a leading-edge vein and radial veins fanning from one point at the root; not measured on any insect"
    curves:                 # named polylines [[x, y], ...] in the wing frame [m]: x from 0 (root) to -span (tip), y from -chord/2 (trailing) to +chord/2 (leading); every point where a sensor's patch fits (sensor_size/2 inside the edges). A list, so that a config file of your own replaces it whole
      - {name: leading_edge, points: [[-0.001, 0.0115], [-0.049, 0.0115]]}
      - {name: radial_1, points: [[-0.001, 0.009], [-0.049, 0.006]]}
      - {name: radial_2, points: [[-0.001, 0.009], [-0.049, -0.003]]}
      - {name: radial_3, points: [[-0.001, 0.009], [-0.042, -0.0115]]}
      - {name: radial_4, points: [[-0.001, 0.009], [-0.022, -0.0115]]}
    arc_step: 5.0e-4        # arc-length step between the node designs' candidate points along every vein (each vein cut into equal arcs of at most this; not the sensors' spacing d_allowed) [m]
    design: A               # information design compared (A, D or E) [-]
    horizon: 0.2            # its window, one of estimation.placement.horizons [s]
    sigma_y: 0.001          # measurement noise of its held-out judge [-]: where the free A design resolves both states (SNR in veins.json)
