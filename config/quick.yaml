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

wing:
  plate:
    span: 0.05
    chord: 0.025
    thickness: 12.7e-6
    youngs_modulus: 0.3e+9
    poisson: 0.35
    density: 1180.0
    alpha: 500.0
    beta: 0.0
  mesh: small
  meshes:
    small: {elements_span: 20, elements_chord: 10, root_refinement: 0, root_zone: 0, edge_zone: 0}
  basis:
    modes_per_level: 10
    tension_fractions: [0.0, 0.1, 1.0]
    static_vectors: true
    krylov_order: 1
  strain: total
  loads: first_order
  nonlinear: second_order
  second_order: {pod_modes: 6, stress_tolerance: 1.0e-4}
  stiffness: uniform
  stiffness_gradient: {orders: 2.0, chord_share: 0.5}
  kinematics:
    amplitude: 0.5235987755982988
    f1: 25.0
    f2: 50.0
    harmonic_ratio: 0.2
    omega: 0.02
    ramp_start: 0.04
    ramp_end: 0.08
  simulation:
    dt: 5.0e-4
    substeps: 2
    t_end: 0.12
    t0: 0.1
    t1: 0.02
    eps: 0.01
    Q: [[1.0, 0.0], [0.0, 1.0e-4]]
    Q_units: rate
    noise: independent
    noise_start: perturbation
    builds: 4
    chunks: 2
  encoder:
    a: 0.005
    b: 0.004
    omega_sta: 1000.0
    c: 10.0
    d: 0.5
    N: 0.04
    C_xi: auto
  full_order:
    builds: 1
    substeps: 2
  stiffness_study: {builds: 2, r: 2}
  nonlinearity: {elements: 40, substeps: 2, window: 0.02, delta: 0.02, ladder_elements: 20}
  pod_study: {pod_modes: [4, 8], builds: 2}
  mesh_study:
    meshes: [small]
    builds: 2
    refine: 2

placement:
  sensors: [1, 3]
  w_nu: [0.0, 0.1]
  d_allowed: 1.0e-3
  sensor_size: 1.0e-3
  penalty: .inf
  layout_r: 3
  test_builds: 3
  pso:
    runs: 2
    particles: 8
    iterations: 5
    inertia: 0.7298
    c1: 1.49618
    c2: 1.49618
    vmax: 0.2
    seed_with_grid: true
    seed_with_random: true
  refine:
    maxiter: 5
  baselines:
    random_layouts: 50
    qr_modes: 5

noise_study:
  uav:
    heading_noise: 1.0e-3
    sigma_position: 0.5

estimation:
  wing:
    sigma_y: 0.01
    delta: [0.01, 0.01]
    realisations: 8
  placement:
    horizons: [0.01, 0.02]
    sigma_y: [0.01, 0.001]
    delta: [1.0, 0.1]
    realisations: 6
    process_builds: 4
    model_range: [2.0, 0.2]
    output_models: [probability, spikes]
    spike_bin: 1.0e-3
    random_layouts: 2
    root_scale: 5.0e-3
    certify: [A, D]
  uav:
    sigma_position: 0.5
    dt: 0.5
    t1: 20.0
    runs: 2
    wind_std: 0.5
    heading_std: 0.3

literature:
  mohren2018:
    rotation: 10.0
    disturbance: [0.312, 0.1]
    disturbance_band: [1.0, 10.0]
    disturbance_frequencies: 15
    trials: 4
    settle: 0.04
    window: 0.02
    sample_dt: 1.0e-3
    folds: 2
    pca_modes: 4
    max_sensors: 3
    random_layouts: 2
    designs: [A, D]
    design_output_model: probability
    design_horizon: 0.02
  weber:
    r: [1, 3]
    spike_r: 2
    horizon: 0.02
    realisations: 4
    sigma_y: 0.01
    random_layouts: 3
    bootstrap: 200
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
    arc_step: 2.0e-3        # arc-length step between the node designs' candidate points along every vein (each vein cut into equal arcs of at most this; not the sensors' spacing d_allowed) [m]
    design: A               # information design compared (A, D or E) [-]
    horizon: 0.02           # its window, one of estimation.placement.horizons [s]
    sigma_y: 0.01           # measurement noise of its held-out judge [-]
