$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the stochastic-Gramian sensor-placement workflow.
type: object
additionalProperties: false
required: [seed, uav]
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
