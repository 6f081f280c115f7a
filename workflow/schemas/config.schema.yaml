$schema: https://json-schema.org/draft/2020-12/schema
description: Configuration of the stochastic-Gramian sensor-placement workflow.
type: object
additionalProperties: false
required:
- seed
properties:
  seed:
    type: integer
    minimum: 0
    description: Root seed of every random draw.
    default: 20240601
  uav:
    type: object
    additionalProperties: false
    properties:
      airspeed:
        type: number
        minimum: 0
        description: V [m/s]
        default: 10.0
      eps:
        type: number
        exclusiveMinimum: 0
        description: perturbation ε [state units]
        default: 0.001
      dt:
        type: number
        exclusiveMinimum: 0
        description: output interval Δt [s]
        default: 0.01
      substeps:
        type: integer
        minimum: 1
        description: steps per Δt
        default: 1
      t1:
        type: number
        exclusiveMinimum: 0
        description: horizon [s]
        default: 150.0
      builds:
        type: integer
        minimum: 1
        description: K builds per noise level
        default: 100
      x0:
        type: object
        additionalProperties: false
        properties:
          x_E:
            type: number
            default: 0.0
          y_N:
            type: number
            default: 0.0
          theta:
            type: number
            default: 0.5235987755982988
          W_x:
            type: number
            default: 0.35
          W_y:
            type: number
            default: -0.15
        default: {}
      compiled:
        type: boolean
        description: step the model with its numba kernel (stochgram.compiled); bit-identical Gramians
        default: true
      states_of_interest:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          enum:
          - x_E
          - y_N
          - theta
          - W_x
          - W_y
        default:
        - theta
        - W_x
        - W_y
      noise_levels:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          exclusiveMinimum: 0
        description: q of Q = q I2 [m^2/s]
        default:
        - 0.05
        - 0.1
        - 0.2
        - 0.5
        - 1.0
      w_nu:
        type: array
        minItems: 1
        items:
          type: number
          minimum: 0
        default:
        - 0.0
        - 500000000.0
      paper:
        type: object
        additionalProperties: false
        properties:
          noise_levels:
            type: array
            items:
              type: number
            default:
            - 0.05
            - 0.1
            - 0.2
            - 0.5
            - 1.0
          kappa_mean:
            type: array
            items:
              type: number
            default:
            - 17.24
            - 16.34
            - 17.4
            - 15.69
            - 15.63
          cost_weighted:
            type: array
            items:
              type: number
            default:
            - 24.12
            - 19.66
            - 19.0
            - 16.36
            - 15.96
          corr_nu_invdet:
            type: number
            default: 0.87
        default: {}
    default: {}
  wing:
    type: object
    additionalProperties: false
    properties:
      plate:
        type: object
        additionalProperties: false
        properties:
          span:
            type: number
            exclusiveMinimum: 0
            description: L [m]
            default: 0.05
          chord:
            type: number
            exclusiveMinimum: 0
            description: c [m]
            default: 0.025
          thickness:
            type: number
            exclusiveMinimum: 0
            description: h [m]
            default: 1.27e-05
          youngs_modulus:
            type: number
            exclusiveMinimum: 0
            description: E [Pa]
            default: 300000000.0
          poisson:
            type: number
            exclusiveMinimum: -1
            exclusiveMaximum: 0.5
            default: 0.35
          density:
            type: number
            exclusiveMinimum: 0
            description: rho [kg/m^3]
            default: 1180.0
          alpha:
            type: number
            minimum: 0
            description: '[1/s]'
            default: 500.0
          beta:
            type: number
            minimum: 0
            description: '[s]'
            default: 0.0
        default: {}
      mesh:
        type: string
        description: name of the mesh of the results, a key of meshes
        default: graded
      meshes:
        type: object
        minProperties: 1
        propertyNames:
          pattern: ^[A-Za-z0-9]+$
        additionalProperties:
          type: object
          additionalProperties: false
          required:
          - elements_span
          - elements_chord
          - root_refinement
          - root_zone
          - edge_zone
          properties:
            elements_span:
              type: integer
              minimum: 1
            elements_chord:
              type: integer
              minimum: 1
            root_refinement:
              type: integer
              minimum: 0
            root_zone:
              type: integer
              minimum: 0
            edge_zone:
              type: integer
              minimum: 0
        default:
          paper:
            elements_span: 50
            elements_chord: 25
            root_refinement: 0
            root_zone: 0
            edge_zone: 0
          graded:
            elements_span: 75
            elements_chord: 25
            root_refinement: 3
            root_zone: 5
            edge_zone: 2
      basis:
        type: object
        additionalProperties: false
        properties:
          modes_per_level:
            type: integer
            minimum: 1
            default: 160
          tension_fractions:
            type: array
            minItems: 1
            items:
              type: number
              minimum: 0
            default:
            - 0.0
            - 0.01
            - 0.03
            - 0.1
            - 0.3
            - 1.0
          static_vectors:
            type: boolean
            default: true
          krylov_order:
            type: integer
            minimum: 0
            default: 1
        default: {}
      strain:
        enum:
        - total
        - bending
        default: total
      loads:
        enum:
        - first_order
        - undeformed
        default: first_order
      nonlinear:
        enum:
        - linear
        - second_order
        default: second_order
      second_order:
        type: object
        additionalProperties: false
        properties:
          pod_modes:
            type: integer
            minimum: 1
            description: POD vectors of the deflection [-]
            default: 14
          stress_tolerance:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            description: share of the snapshot stresses each group may leave out [-]
            default: 1.0e-4
        default: {}
      stiffness:
        enum:
        - uniform
        - graded
        default: uniform
      stiffness_gradient:
        type: object
        additionalProperties: false
        properties:
          orders:
            type: number
            minimum: 0
            description: log10(E_max / E_min) [-]
            default: 2.0
          chord_share:
            type: number
            minimum: 0
            maximum: 1
            description: share of the decay along the chord [-]
            default: 0.5
        default: {}
      kinematics:
        type: object
        additionalProperties: false
        properties:
          amplitude:
            type: number
            description: '[rad]'
            default: 0.5235987755982988
          f1:
            type: number
            exclusiveMinimum: 0
            description: '[Hz]'
            default: 25.0
          f2:
            type: number
            exclusiveMinimum: 0
            description: '[Hz]'
            default: 50.0
          harmonic_ratio:
            type: number
            default: 0.2
          omega:
            type: number
            description: '[rad/s]'
            default: 0.02
          ramp_start:
            type: number
            minimum: 0
            description: '[s]'
            default: 0.04
          ramp_end:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.08
        default: {}
      simulation:
        type: object
        additionalProperties: false
        properties:
          dt:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.0005
          substeps:
            type: integer
            minimum: 1
            default: 2
          t_end:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.2
          t0:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.16
          t1:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.04
          eps:
            type: number
            exclusiveMinimum: 0
            description: '[rad/s]'
            default: 0.01
          Q:
            type: array
            minItems: 2
            maxItems: 2
            items:
              type: array
              minItems: 2
              maxItems: 2
              items:
                type: number
            description: '[(rad/s)^2/s], symmetric positive semi-definite'
            default:
            - - 1.0
              - 0.0
            - - 0.0
              - 0.0001
          noise_start:
            enum:
            - perturbation
            - zero
            default: perturbation
          Q_units:
            enum:
            - rate
            - per_step
            default: rate
          noise:
            enum:
            - independent
            - common
            default: independent
          builds:
            type: integer
            minimum: 1
            default: 40
          chunks:
            type: integer
            minimum: 1
            default: 2
        default: {}
      encoder:
        type: object
        additionalProperties: false
        properties:
          a:
            type: number
            description: '[s]'
            default: 0.005
          b:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.004
          omega_sta:
            type: number
            description: '[rad/s]'
            default: 1000.0
          c:
            type: number
            default: 10.0
          d:
            type: number
            default: 0.5
          N:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.04
          C_xi:
            oneOf:
            - const: auto
            - type: number
              exclusiveMinimum: 0
            default: auto
        default: {}
      full_order:
        type: object
        additionalProperties: false
        properties:
          builds:
            type: integer
            minimum: 1
            default: 2
          substeps:
            type: integer
            minimum: 1
            default: 8
        default: {}
      stiffness_study:
        type: object
        additionalProperties: false
        properties:
          builds:
            type: integer
            minimum: 1
            default: 8
          r:
            type: integer
            minimum: 1
            default: 12
        default: {}
      nonlinearity:
        type: object
        additionalProperties: false
        properties:
          elements:
            type: integer
            minimum: 2
            default: 160
          substeps:
            type: integer
            minimum: 1
            default: 4
          window:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.08
          delta:
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.02
          ladder_elements:
            type: integer
            minimum: 2
            description: Hermite elements of the second-order strip [-]
            default: 60
        default: {}
      pod_study:
        type: object
        additionalProperties: false
        properties:
          pod_modes:
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: integer
              minimum: 1
            description: POD sizes r compared with the workflow's [-]
            default:
            - 10
            - 20
          builds:
            type: integer
            minimum: 2
            description: builds K per r, the same noise for every r [-]
            default: 8
        default: {}
      mesh_study:
        type: object
        additionalProperties: false
        properties:
          meshes:
            type: array
            items:
              type: string
            uniqueItems: true
            default:
            - paper
            - graded
          builds:
            type: integer
            minimum: 1
            default: 8
          refine:
            type: integer
            minimum: 2
            default: 2
        default: {}
    default: {}
  placement:
    type: object
    additionalProperties: false
    properties:
      sensors:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: integer
          minimum: 1
        default:
        - 1
        - 2
        - 3
        - 4
        - 5
        - 6
        - 7
        - 8
        - 9
        - 10
        - 11
        - 12
        - 13
        - 14
        - 15
        - 16
        - 17
        - 18
        - 19
        - 20
      w_nu:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          minimum: 0
        default:
        - 0.0
        - 0.1
      d_allowed:
        type: number
        exclusiveMinimum: 0
        description: '[m]'
        default: 0.001
      sensor_size:
        type: number
        minimum: 0
        description: side of a sensor's square footprint, 0 for point sensors [m]
        default: 0.002
      penalty:
        type: number
        exclusiveMinimum: 0
        description: cost of a layout that violates d_allowed; .inf for feasibility first
        default: .inf
      layout_r:
        type: integer
        minimum: 1
        default: 12
      test_builds:
        type: integer
        minimum: 2
        description: held-out builds scoring the layouts
        default: 100
      pso:
        type: object
        additionalProperties: false
        properties:
          runs:
            type: integer
            minimum: 1
            description: PSO runs per case (the first seeded with the grid layout when seed_with_grid)
            default: 1
          particles:
            type: integer
            minimum: 2
            default: 40
          iterations:
            type: integer
            minimum: 1
            default: 100
          inertia:
            type: number
            minimum: 0
            default: 0.7298
          c1:
            type: number
            minimum: 0
            default: 1.49618
          c2:
            type: number
            minimum: 0
            default: 1.49618
          vmax:
            type: number
            exclusiveMinimum: 0
            default: 0.2
          patience:
            type: [integer, "null"]
            minimum: 1
            description: stop a PSO run after this many iterations without a lower best cost (null never)
            default: null
          seed_with_grid:
            type: boolean
            default: true
          seed_with_random:
            type: boolean
            description: run 1's swarm also holds the best of the random baseline's layouts
            default: true
        default: {}
      refine:
        type: object
        additionalProperties: false
        properties:
          maxiter:
            type: integer
            minimum: 1
            default: 100
        default: {}
      baselines:
        type: object
        additionalProperties: false
        properties:
          random_layouts:
            type: integer
            minimum: 1
            default: 1000
          qr_modes:
            type: integer
            minimum: 1
            default: 20
        default: {}
    default: {}
  noise_study:
    type: object
    additionalProperties: false
    properties:
      uav:
        type: object
        additionalProperties: false
        properties:
          heading_noise:
            type: number
            exclusiveMinimum: 0
            description: '[rad^2/s]'
            default: 0.001
          sigma_position:
            type: number
            exclusiveMinimum: 0
            description: '[m]'
            default: 0.5
        default: {}
    default: {}
  estimation:
    type: object
    additionalProperties: false
    properties:
      wing:
        type: object
        additionalProperties: false
        properties:
          sigma_y:
            type: number
            exclusiveMinimum: 0
            default: 0.01
          delta:
            type: array
            minItems: 2
            maxItems: 2
            items:
              type: number
            default:
            - 0.01
            - 0.01
          realisations:
            type: integer
            minimum: 3
            default: 200
        default: {}
      placement:
        type: object
        additionalProperties: false
        description: placement for estimation, judged on held-out simulated data
        properties:
          horizons:
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: number
              exclusiveMinimum: 0
            description: estimation windows after t0 [s]
            default: [0.04, 0.08, 0.2, 0.4]
          sigma_y:
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: number
              exclusiveMinimum: 0
            description: Gaussian measurement noise on every P_fire sample [-]
            default: [0.01, 0.001]
          delta:
            type: array
            minItems: 2
            maxItems: 2
            items:
              type: number
            description: true perturbation of (phidot, omega) at t0 [rad/s]
            default: [1.0, 0.1]
          realisations:
            type: integer
            minimum: 3
            default: 64
          model_range:
            type: array
            minItems: 2
            maxItems: 2
            items:
              type: number
              exclusiveMinimum: 0
            description: steps of the ML estimators' second-order stimulus model [rad/s]
            default: [2.0, 0.2]
          process_builds:
            type: integer
            minimum: 2
            description: unperturbed noisy realisations (own seed label) of the process-aware design [-]
            default: 40
          output_models:
            type: array
            minItems: 1
            uniqueItems: true
            items:
              enum: [probability, spikes]
            default: [probability, spikes]
          spike_bin:
            type: number
            exclusiveMinimum: 0
            description: spike bin width, a multiple of wing.simulation.dt [s]
            default: 0.001
          random_layouts:
            type: integer
            minimum: 0
            description: random layouts per r and population [-]
            default: 10
          root_scale:
            type: number
            exclusiveMinimum: 0
            description: mean distance from the root of the root-biased random sensors [m]
            default: 0.005
          certify:
            type: array
            uniqueItems: true
            items:
              enum: [A, D]
            default: [A, D]
        default: {}
      uav:
        type: object
        additionalProperties: false
        properties:
          sigma_position:
            type: number
            exclusiveMinimum: 0
            description: '[m]'
            default: 0.5
          dt:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.1
          t1:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 150.0
          runs:
            type: integer
            minimum: 1
            default: 20
          wind_std:
            type: number
            exclusiveMinimum: 0
            description: '[m/s]'
            default: 0.5
          heading_std:
            type: number
            exclusiveMinimum: 0
            description: '[rad]'
            default: 0.3
        default: {}
    default: {}
  literature:
    type: object
    additionalProperties: false
    properties:
      mohren2018:
        type: object
        additionalProperties: false
        description: Rotation classification of Mohren et al. 2018 on this wing.
        properties:
          rotation:
            type: number
            exclusiveMinimum: 0
            description: body rotation added in the second class [rad/s]
            default: 10.0
          disturbance:
            type: array
            items: {type: number, minimum: 0}
            minItems: 2
            maxItems: 2
            description: expected std of the disturbance on (phidot, omega) [rad/s]
            default: [0.312, 0.1]
          disturbance_band:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 2
            maxItems: 2
            description: frequency band of the disturbance [Hz]
            default: [1.0, 10.0]
          disturbance_frequencies:
            type: integer
            minimum: 1
            default: 15
          trials:
            type: integer
            minimum: 2
            description: trials per class [-]
            default: 20
          settle:
            type: number
            minimum: 0
            description: discarded after t0 [s]
            default: 0.04
          window:
            type: number
            exclusiveMinimum: 0
            description: recorded per trial [s]
            default: 0.2
          sample_dt:
            type: number
            exclusiveMinimum: 0
            description: sample interval [s]
            default: 0.001
          folds:
            type: integer
            minimum: 2
            default: 10
          pca_modes:
            type: integer
            minimum: 1
            default: 30
          max_sensors:
            type: integer
            minimum: 1
            default: 30
          random_layouts:
            type: integer
            minimum: 1
            default: 10
          designs:
            type: array
            items: {type: string}
            uniqueItems: true
            default: [A, D]
          design_output_model:
            type: string
            default: probability
          design_horizon:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.2
        default: {}
      weber:
        type: object
        additionalProperties: false
        description: Weber et al. 2021 and 2023's claims on the uniform and graded wing.
        properties:
          r:
            type: array
            items: {type: integer, minimum: 1}
            minItems: 1
            uniqueItems: true
            description: sensors of the sensitivity and accuracy claims [-]
            default: [1, 3, 5, 10]
          spike_r:
            type: integer
            minimum: 1
            description: spiking A designs r = 1..spike_r [-]
            default: 5
          horizon:
            type: number
            exclusiveMinimum: 0
            description: estimation window [s]
            default: 0.08
          realisations:
            type: integer
            minimum: 2
            default: 32
          sigma_y:
            type: number
            exclusiveMinimum: 0
            default: 0.001
          random_layouts:
            type: integer
            minimum: 1
            default: 20
          bootstrap:
            type: integer
            minimum: 100
            default: 2000
        default: {}
      veins:
        type: object
        additionalProperties: false
        description: Sensors constrained to veins against the free wing.
        properties:
          venation:
            type: string
            description: where the curves come from (illustrative or measured)
            default: "illustrative: a leading-edge vein and radial veins fanning from one point at the root; not measured on any insect"
          curves:
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [name, points]
              properties:
                name: {type: string}
                points:
                  type: array
                  items:
                    type: array
                    items: {type: number}
            description: named polylines [[x, y], ...] in the wing frame [m]
            default:
              - {name: leading_edge, points: [[-0.001, 0.0115], [-0.049, 0.0115]]}
              - {name: radial_1, points: [[-0.001, 0.009], [-0.049, 0.006]]}
              - {name: radial_2, points: [[-0.001, 0.009], [-0.049, -0.003]]}
              - {name: radial_3, points: [[-0.001, 0.009], [-0.042, -0.0115]]}
              - {name: radial_4, points: [[-0.001, 0.009], [-0.022, -0.0115]]}
          arc_step:
            type: number
            exclusiveMinimum: 0
            description: arc-length step between the node designs' candidate points along every vein [m]
            default: 0.0005
          design:
            type: string
            enum: [A, D, E]
            default: A
          horizon:
            type: number
            exclusiveMinimum: 0
            description: '[s]'
            default: 0.2
          sigma_y:
            type: number
            exclusiveMinimum: 0
            default: 0.001
        default: {}
    default: {}
