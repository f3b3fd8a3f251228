$schema: "https://json-schema.org/draft/2020-12/schema"
description: Chapter 2 section (config/ch2.yaml).
type: object
definitions:
  matref:
    type: object
    properties: {material: {type: string}}
    required: [material]
    additionalProperties: false
  posnum: {type: number, exclusiveMinimum: 0}
  poslist: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2}
  layers:
    type: object
    properties:
      window: {$ref: "#/definitions/posnum"}
      samples: {type: integer, minimum: 10}
    required: [window, samples]
properties:
  chain:
    type: object
    properties:
      a: {$ref: "#/definitions/posnum"}
      length: {$ref: "#/definitions/posnum"}
      strong: {$ref: "#/definitions/matref"}
      weak: {$ref: "#/definitions/matref"}
      striker:
        type: object
        properties:
          material: {type: string}
          diameter: {$ref: "#/definitions/posnum"}
          velocity: {$ref: "#/definitions/posnum"}
        required: [material, diameter, velocity]
        additionalProperties: false
      count: {type: integer, minimum: 3}
      probes: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      record_interval: {$ref: "#/definitions/posnum"}
      duration_factor: {type: number, minimum: 1}
      hump_threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
    required: [a, length, strong, weak, striker, count, probes, record_interval,
               duration_factor, hump_threshold]
    additionalProperties: false
  references:
    type: object
    properties:
      speed_pairs:
        type: array
        items: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      text_speed_steel: {$ref: "#/definitions/posnum"}
    required: [speed_pairs, text_speed_steel]
    additionalProperties: false
  validation:
    type: object
    properties:
      velocity: {$ref: "#/definitions/posnum"}
      friction: {type: number, minimum: 0, maximum: 1}
      sensors: {type: array, items: {type: integer, minimum: 1}, minItems: 2}
      cover:
        type: object
        properties:
          material: {type: string}
          thickness: {$ref: "#/definitions/posnum"}
        required: [material, thickness]
        additionalProperties: false
      experiment_ratio: {$ref: "#/definitions/posnum"}
      table1:
        type: array
        minItems: 2
        items:
          type: object
          properties:
            configuration: {enum: [S-W, W-S]}
            shell: {type: string}
            core: {type: string}
            a: {$ref: "#/definitions/posnum"}
            zeta: {$ref: "#/definitions/posnum"}
            count: {type: integer, minimum: 8}
          required: [configuration, shell, core, a, zeta, count]
          additionalProperties: false
    required: [velocity, friction, sensors, cover, experiment_ratio, table1]
    additionalProperties: false
  maps:
    type: object
    properties:
      zeta: {$ref: "#/definitions/posnum"}
      region: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
    required: [zeta, region]
    additionalProperties: false
  mechanics:
    type: object
    properties:
      zeta: {$ref: "#/definitions/poslist"}
      shell_zeta: {type: number, exclusiveMinimum: 0}
    required: [zeta]
    additionalProperties: false
  core_shell_sweep:
    type: object
    properties: {zeta: {$ref: "#/definitions/poslist"}}
    required: [zeta]
    additionalProperties: false
  sandwich_sweep:
    type: object
    properties: {zeta_star: {$ref: "#/definitions/poslist"}}
    required: [zeta_star]
    additionalProperties: false
  core_shell_layers:
    allOf: [{$ref: "#/definitions/layers"}]
    properties: {zeta: {$ref: "#/definitions/poslist"}}
    required: [zeta]
  sandwich_layers:
    allOf: [{$ref: "#/definitions/layers"}]
    properties: {zeta_star: {$ref: "#/definitions/poslist"}}
    required: [zeta_star]
  static:
    type: object
    properties:
      configuration: {enum: [S-W, W-S]}
      zeta: {$ref: "#/definitions/posnum"}
      piston_velocity: {$ref: "#/definitions/posnum"}
      duration: {$ref: "#/definitions/posnum"}
      fit_range: {type: array, items: {$ref: "#/definitions/posnum"}, minItems: 2, maxItems: 2}
    required: [configuration, zeta, piston_velocity, duration, fit_range]
    additionalProperties: false
  statements:
    type: object
    properties:
      near_zero: {$ref: "#/definitions/posnum"}
      overlaps: {$ref: "#/definitions/posnum"}
      nonzero: {$ref: "#/definitions/posnum"}
      much_smaller: {$ref: "#/definitions/posnum"}
      about_equal: {$ref: "#/definitions/posnum"}
    required: [near_zero, overlaps, nonzero, much_smaller, about_equal]
    additionalProperties: false
required: [chain, references, validation, maps, core_shell_sweep, mechanics, sandwich_sweep,
           core_shell_layers, sandwich_layers, static, statements]
additionalProperties: false
