$schema: "https://json-schema.org/draft/2020-12/schema"
description: Chapter 1 section (config/ch1.yaml).
type: object
definitions:
  scene: {type: object, description: "a scene mapping (docs/scenes.md, Scene format)"}
properties:
  solitary:
    type: object
    properties:
      probes: {type: array, items: {type: integer, minimum: 1}, minItems: 2}
      scene: {$ref: "#/definitions/scene"}
    required: [probes, scene]
    additionalProperties: false
  speed_sweep:
    type: object
    properties:
      exponents: {type: array, items: {type: number, exclusiveMinimum: 1}, minItems: 1}
      striker_velocities: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2}
      probes: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      reference_overlap: {type: number, exclusiveMinimum: 0}
      duration_factor: {type: number, minimum: 1}
      base: {$ref: "#/definitions/scene"}
    required: [exponents, striker_velocities, probes, reference_overlap, base]
    additionalProperties: false
  shock:
    type: object
    properties:
      probe: {type: integer, minimum: 1}
      probe_upstream: {type: integer, minimum: 1}
      etas: {type: array, items: {type: number, minimum: 0}, minItems: 1}
      overshoot_threshold: {type: number, exclusiveMinimum: 0}
      bisection:
        type: object
        properties:
          lo: {type: number, exclusiveMinimum: 0}
          hi: {type: number, exclusiveMinimum: 0}
          tol: {type: number, exclusiveMinimum: 0}
        required: [lo, hi, tol]
        additionalProperties: false
      base: {$ref: "#/definitions/scene"}
    required: [probe, probe_upstream, etas, overshoot_threshold, bisection, base]
    additionalProperties: false
required: [solitary, speed_sweep, shock]
additionalProperties: false
