$schema: "https://json-schema.org/draft/2020-12/schema"
description: Chapter 5 section (config/ch5.yaml). R/t values, chunks and probes are
  checked against the calibrations and chains by granular.studies.ch5.check_config.
type: object
definitions:
  positive: {type: number, exclusiveMinimum: 0}
  ratios: {type: array, items: {type: number, minimum: 0.01, maximum: 1.0e+6}, minItems: 1}
  rts: {type: array, items: {type: number, minimum: 1, maximum: 100}, minItems: 1}
  map:
    type: object
    properties:
      layers: {enum: [1, 2]}
      mass: {$ref: "#/definitions/ratios"}
      modulus: {$ref: "#/definitions/ratios"}
      r_over_t: {$ref: "#/definitions/rts"}
      outer: {enum: [tube, solid]}
      chunks: {type: integer, minimum: 1, maximum: 1000}
    required: [layers]
    additionalProperties: false
  case:
    type: object
    properties:
      layers: {enum: [1, 2]}
      mass: {type: number, minimum: 0.01}
      modulus: {type: number, minimum: 0.01}
      r_over_t: {type: number, minimum: 1, maximum: 100}
      outer: {enum: [tube, solid]}
      duration: {$ref: "#/definitions/positive"}
    additionalProperties: false
  probes:
    type: object
    properties:
      launching: {type: array, items: {type: integer}, minItems: 2, maxItems: 2}
      receiving: {type: array, items: {type: integer}, minItems: 2, maxItems: 2}
    required: [launching, receiving]
    additionalProperties: false
  striker:
    type: object
    properties:
      material: {type: string}
      diameter: {$ref: "#/definitions/positive"}
      velocity: {type: number, exclusiveMinimum: 0, maximum: 1000}
      law: {enum: [elliptical, equivalent, palmgren]}
    required: [material, diameter, velocity]
    additionalProperties: false
properties:
  ashby_classes: {type: string}
  chain:
    type: object
    properties:
      material: {type: string}
      a: {$ref: "#/definitions/positive"}
      length: {$ref: "#/definitions/positive"}
      part: {type: integer, minimum: 2, maximum: 1000}
      thickness: {$ref: "#/definitions/positive"}
      striker: {$ref: "#/definitions/striker"}
      record_interval: {$ref: "#/definitions/positive"}
      hump_threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      duration_per_part: {$ref: "#/definitions/positive"}
      chunks: {type: integer, minimum: 1, maximum: 1000}
    required: [material, a, length, part, thickness, striker, record_interval,
               hump_threshold, duration_per_part, chunks]
    additionalProperties: false
  maps:
    type: object
    additionalProperties: {$ref: "#/definitions/map"}
    minProperties: 1
  examples:
    type: object
    properties:
      speed_probes: {$ref: "#/definitions/probes"}
      cases: {type: object, additionalProperties: {$ref: "#/definitions/case"}, minProperties: 1}
    required: [speed_probes, cases]
    additionalProperties: false
  striker:
    type: object
    properties:
      laws: {type: array, items: {enum: [elliptical, equivalent, palmgren]}, minItems: 1}
      speed_probes: {$ref: "#/definitions/probes"}
      cases: {type: object, additionalProperties: {$ref: "#/definitions/case"}, minProperties: 1}
    required: [laws, speed_probes, cases]
    additionalProperties: false
  experiments:
    type: object
    properties:
      striker: {$ref: "#/definitions/striker"}
      thickness: {$ref: "#/definitions/positive"}
      outer: {type: array, items: {enum: [tube, solid]}, minItems: 1, uniqueItems: true}
      duration: {$ref: "#/definitions/positive"}
      configurations:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          properties:
            launching: {type: string}
            tuning: {type: string}
            counts: {type: array, items: {type: integer, minimum: 2}, minItems: 3, maxItems: 3}
            friction: {type: number, minimum: 0, maximum: 1}
            hollow: {type: boolean}
            mass_ratio: {$ref: "#/definitions/positive"}
            thickness_ratio: {$ref: "#/definitions/positive"}
          required: [launching, tuning, counts, friction]
          additionalProperties: false
    required: [striker, thickness, duration, configurations]
    additionalProperties: false
required: [ashby_classes, chain, maps, examples, striker, experiments]
additionalProperties: false
