$schema: "https://json-schema.org/draft/2020-12/schema"
description: Chapter 4.1 section (config/ch4_hc.yaml). Indices are checked against the
  chains by granular.studies.ch4_hc.check_config.
type: object
definitions:
  positive: {type: number, exclusiveMinimum: 0}
  poslist: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
  velocity: {type: number, exclusiveMinimum: 0, maximum: 10000}
properties:
  chain:
    type: object
    properties:
      material: {type: string}
      a: {$ref: "#/definitions/positive"}
      length: {$ref: "#/definitions/positive"}
      record_interval: {$ref: "#/definitions/positive"}
      duration_per_particle: {$ref: "#/definitions/positive"}
      hump_threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      impactor:
        type: object
        description: checked by granular.studies.ch4_hc.impactor_of
        properties:
          shape: {enum: [sphere, tube]}
          material: {type: string}
          diameter: {$ref: "#/definitions/positive"}
          hertz: {enum: [equivalent, elliptical]}
          ring: {type: boolean}
        additionalProperties: false
    required: [material, a, length, record_interval, duration_per_particle, hump_threshold]
    additionalProperties: false
  velocity:
    type: object
    properties:
      r_over_t: {type: number, minimum: 1}
      mass_ratio: {$ref: "#/definitions/positive"}
      count: {type: integer}
      velocities: {type: array, items: {$ref: "#/definitions/velocity"}, minItems: 2}
      speed_spread_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
    required: [r_over_t, mass_ratio, count, velocities, speed_spread_max]
    additionalProperties: false
  mass_ratio:
    type: object
    properties:
      r_over_t: {type: number, minimum: 1}
      velocity: {$ref: "#/definitions/velocity"}
      count: {type: integer}
      mass_ratios: {$ref: "#/definitions/poslist"}
      probes: {type: array, items: {type: integer}, minItems: 1}
    required: [r_over_t, velocity, count, mass_ratios, probes]
    additionalProperties: false
  thickness:
    type: object
    properties:
      r_over_t: {type: array, items: {type: number, minimum: 1}, minItems: 2}
      velocity: {$ref: "#/definitions/velocity"}
      mass_ratio: {$ref: "#/definitions/positive"}
      count: {type: integer}
    required: [r_over_t, velocity, mass_ratio, count]
    additionalProperties: false
  length:
    type: object
    properties:
      r_over_t: {type: number, minimum: 1}
      velocity: {$ref: "#/definitions/velocity"}
      count_long: {type: integer}
      count: {type: integer}
      velocities: {type: array, items: {$ref: "#/definitions/velocity"}, minItems: 1}
      mass_ratios: {$ref: "#/definitions/poslist"}
    required: [r_over_t, velocity, count_long, count, velocities, mass_ratios]
    additionalProperties: false
  text_exponent:
    type: object
    properties:
      n: {type: number, exclusiveMinimum: 0, maximum: 10}
      count: {type: integer}
      cases:
        type: array
        items: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
        minItems: 1
    required: [n, count, cases]
    additionalProperties: false
  readings:
    type: object
    properties:
      r_over_t: {type: number, minimum: 1}
      count: {type: integer}
      velocities: {type: array, items: {$ref: "#/definitions/velocity"}, minItems: 1}
      mass_ratio_velocity: {$ref: "#/definitions/velocity"}
      mass_ratios: {$ref: "#/definitions/poslist"}
      thickness_velocity: {$ref: "#/definitions/velocity"}
      thickness_ratios: {type: array, items: {type: number, minimum: 1}, minItems: 1}
      optimum_mass_ratios: {$ref: "#/definitions/poslist"}
      variants:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          properties:
            shape: {enum: [sphere, tube]}
            material: {type: string}
            diameter: {$ref: "#/definitions/positive"}
            hertz: {enum: [equivalent, elliptical]}
            ring: {type: boolean}
            calibration: {enum: [free, boxed]}
          additionalProperties: false
      routes: {type: array, items: {type: string}}
    required: [r_over_t, count, velocities, mass_ratio_velocity, mass_ratios,
               thickness_velocity, thickness_ratios, optimum_mass_ratios, variants, routes]
    additionalProperties: false
  validation:
    type: object
    properties:
      r_over_t: {type: number, minimum: 1}
      count: {type: integer}
      particle_mass: {$ref: "#/definitions/positive"}
      striker:
        type: object
        properties:
          material: {type: string}
          diameter: {$ref: "#/definitions/positive"}
          mass: {$ref: "#/definitions/positive"}
          velocity: {$ref: "#/definitions/velocity"}
          hertz: {enum: [equivalent, elliptical]}
        required: [material, diameter, mass, velocity]
        additionalProperties: false
      sensors: {type: array, items: {type: integer, minimum: 1}, minItems: 1}
      duration: {$ref: "#/definitions/positive"}
    required: [r_over_t, count, particle_mass, striker, sensors, duration]
    additionalProperties: false
  stress:
    type: object
    properties:
      count: {type: integer}
      yield_stress: {$ref: "#/definitions/positive"}
      cases:
        type: array
        items: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 3, maxItems: 3}
        minItems: 1
    required: [count, yield_stress, cases]
    additionalProperties: false
  gravity:
    type: object
    properties:
      r_over_t: {type: number, minimum: 1}
      velocity: {$ref: "#/definitions/velocity"}
      count: {type: integer}
      g: {type: number, exclusiveMinimum: 0, maximum: 1000}
    required: [r_over_t, velocity, count, g]
    additionalProperties: false
required: [chain, velocity, mass_ratio, thickness, length, text_exponent, readings,
           validation, stress, gravity]
additionalProperties: false
