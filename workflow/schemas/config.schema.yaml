$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the stochastic-Gramian sensor-placement workflow.
type: object
additionalProperties: false
required: [seed, uav, wing, placement, noise_study, estimation]
properties:
  seed:
    type: integer
    minimum: 0
    description: Root seed of every random draw.
  uav:
    type: object
    additionalProperties: false
    required: [airspeed, eps, dt, substeps, t1, builds, x0, states_of_interest, noise_levels, w_nu]
    properties:
      airspeed: {type: number, minimum: 0, description: "V [m/s]"}
      eps: {type: number, exclusiveMinimum: 0, description: "perturbation ε [state units]"}
      dt: {type: number, exclusiveMinimum: 0, description: "output interval Δt [s]"}
      substeps: {type: integer, minimum: 1, description: "steps per Δt"}
      t1: {type: number, exclusiveMinimum: 0, description: "horizon [s]"}
      builds: {type: integer, minimum: 1, description: "K builds per noise level"}
      x0:
        type: object
        additionalProperties: false
        required: [x_E, y_N, theta, W_x, W_y]
        properties:
          x_E: {type: number}
          y_N: {type: number}
          theta: {type: number}
          W_x: {type: number}
          W_y: {type: number}
      states_of_interest:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [x_E, y_N, theta, W_x, W_y]}
      noise_levels:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        description: "q of Q = q I2 [m^2/s]"
      w_nu:
        type: array
        minItems: 1
        items: {type: number, minimum: 0}
      paper:
        type: object
        additionalProperties: false
        required: [noise_levels, kappa_mean, cost_weighted, corr_nu_invdet]
        properties:
          noise_levels: {type: array, items: {type: number}}
          kappa_mean: {type: array, items: {type: number}}
          cost_weighted: {type: array, items: {type: number}}
          corr_nu_invdet: {type: number}
  wing:
    type: object
    additionalProperties: false
    required: [plate, mesh, meshes, basis, strain, kinematics, simulation, encoder, full_order,
               mesh_study]
    properties:
      plate:
        type: object
        additionalProperties: false
        required: [span, chord, thickness, youngs_modulus, poisson, density, alpha, beta]
        properties:
          span: {type: number, exclusiveMinimum: 0, description: "L [m]"}
          chord: {type: number, exclusiveMinimum: 0, description: "c [m]"}
          thickness: {type: number, exclusiveMinimum: 0, description: "h [m]"}
          youngs_modulus: {type: number, exclusiveMinimum: 0, description: "E [Pa]"}
          poisson: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
          density: {type: number, exclusiveMinimum: 0, description: "rho [kg/m^3]"}
          alpha: {type: number, minimum: 0, description: "[1/s]"}
          beta: {type: number, minimum: 0, description: "[s]"}
      mesh: {type: string, description: "name of the mesh of the results, a key of meshes"}
      meshes:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [elements_span, elements_chord, root_refinement, root_zone, edge_zone]
          properties:
            elements_span: {type: integer, minimum: 1}
            elements_chord: {type: integer, minimum: 1}
            root_refinement: {type: integer, minimum: 0}
            root_zone: {type: integer, minimum: 0}
            edge_zone: {type: integer, minimum: 0}
      basis:
        type: object
        additionalProperties: false
        required: [modes_per_level, tension_fractions, static_vectors, krylov_order]
        properties:
          modes_per_level: {type: integer, minimum: 1}
          tension_fractions:
            type: array
            minItems: 1
            items: {type: number, minimum: 0}
          static_vectors: {type: boolean}
          krylov_order: {type: integer, minimum: 0}
      strain: {enum: [total, bending]}
      kinematics:
        type: object
        additionalProperties: false
        required: [amplitude, f1, f2, harmonic_ratio, omega, ramp_start, ramp_end]
        properties:
          amplitude: {type: number, description: "[rad]"}
          f1: {type: number, exclusiveMinimum: 0, description: "[Hz]"}
          f2: {type: number, exclusiveMinimum: 0, description: "[Hz]"}
          harmonic_ratio: {type: number}
          omega: {type: number, description: "[rad/s]"}
          ramp_start: {type: number, minimum: 0, description: "[s]"}
          ramp_end: {type: number, exclusiveMinimum: 0, description: "[s]"}
      simulation:
        type: object
        additionalProperties: false
        required: [dt, substeps, t_end, t0, t1, eps, Q, Q_units, noise, noise_start, builds,
                   chunks]
        properties:
          dt: {type: number, exclusiveMinimum: 0, description: "[s]"}
          substeps: {type: integer, minimum: 1}
          t_end: {type: number, exclusiveMinimum: 0, description: "[s]"}
          t0: {type: number, exclusiveMinimum: 0, description: "[s]"}
          t1: {type: number, exclusiveMinimum: 0, description: "[s]"}
          eps: {type: number, exclusiveMinimum: 0, description: "[rad/s]"}
          Q:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
            description: "[(rad/s)^2/s], symmetric positive semi-definite"
          noise_start: {enum: [perturbation, zero]}
          Q_units: {enum: [rate, per_step]}
          noise: {enum: [independent, common]}
          builds: {type: integer, minimum: 1}
          chunks: {type: integer, minimum: 1}
      encoder:
        type: object
        additionalProperties: false
        required: [a, b, omega_sta, c, d, N, C_xi]
        properties:
          a: {type: number, description: "[s]"}
          b: {type: number, exclusiveMinimum: 0, description: "[s]"}
          omega_sta: {type: number, description: "[rad/s]"}
          c: {type: number}
          d: {type: number}
          N: {type: number, exclusiveMinimum: 0, description: "[s]"}
          C_xi:
            oneOf:
              - {const: auto}
              - {type: number, exclusiveMinimum: 0}
      full_order:
        type: object
        additionalProperties: false
        required: [builds, substeps]
        properties:
          builds: {type: integer, minimum: 1}
          substeps: {type: integer, minimum: 1}
      mesh_study:
        type: object
        additionalProperties: false
        required: [meshes, builds, refine]
        properties:
          meshes: {type: array, items: {type: string}, uniqueItems: true}
          builds: {type: integer, minimum: 1}
          refine: {type: integer, minimum: 2}
  placement:
    type: object
    additionalProperties: false
    required: [sensors, w_nu, d_allowed, penalty, layout_r, test_builds, pso, refine, baselines]
    properties:
      sensors:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 1}
      w_nu:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
      d_allowed: {type: number, exclusiveMinimum: 0, description: "[m]"}
      penalty: {type: number, exclusiveMinimum: 0}
      layout_r: {type: integer, minimum: 1}
      test_builds: {type: integer, minimum: 2, description: "held-out builds scoring the layouts"}
      pso:
        type: object
        additionalProperties: false
        required: [runs, particles, iterations, inertia, c1, c2, vmax, seed_with_grid]
        properties:
          runs: {type: integer, minimum: 1}
          particles: {type: integer, minimum: 2}
          iterations: {type: integer, minimum: 1}
          inertia: {type: number, minimum: 0}
          c1: {type: number, minimum: 0}
          c2: {type: number, minimum: 0}
          vmax: {type: number, exclusiveMinimum: 0}
          seed_with_grid: {type: boolean}
      refine:
        type: object
        additionalProperties: false
        required: [maxiter]
        properties:
          maxiter: {type: integer, minimum: 1}
      baselines:
        type: object
        additionalProperties: false
        required: [random_layouts, qr_modes]
        properties:
          random_layouts: {type: integer, minimum: 1}
          qr_modes: {type: integer, minimum: 1}
  noise_study:
    type: object
    additionalProperties: false
    required: [uav]
    properties:
      uav:
        type: object
        additionalProperties: false
        required: [heading_noise, sigma]
        properties:
          heading_noise: {type: number, exclusiveMinimum: 0, description: "[rad^2/s]"}
          sigma: {type: number, exclusiveMinimum: 0, description: "[m]"}
  estimation:
    type: object
    additionalProperties: false
    required: [wing, uav]
    properties:
      wing:
        type: object
        additionalProperties: false
        required: [sigma_y, delta, realisations]
        properties:
          sigma_y: {type: number, exclusiveMinimum: 0}
          delta: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
          realisations: {type: integer, minimum: 3}
      uav:
        type: object
        additionalProperties: false
        required: [sigma, dt, t1, runs, wind_std, heading_std]
        properties:
          sigma: {type: number, exclusiveMinimum: 0, description: "[m]"}
          dt: {type: number, exclusiveMinimum: 0, description: "[s]"}
          t1: {type: number, exclusiveMinimum: 0, description: "[s]"}
          runs: {type: integer, minimum: 1}
          wind_std: {type: number, exclusiveMinimum: 0, description: "[m/s]"}
          heading_std: {type: number, exclusiveMinimum: 0, description: "[rad]"}
