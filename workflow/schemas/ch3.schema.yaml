$schema: "https://json-schema.org/draft/2020-12/schema"
description: Chapter 3 section (config/ch3.yaml).
type: object
definitions:
  scene: {type: object, description: "a scene mapping (docs/scenes.md, Scene format)"}
  material:
    description: "a material name of config/materials.yaml or inline {E, rho, nu}"
    oneOf:
      - {type: string}
      - {type: object, required: [E, rho, nu]}
  system:
    type: object
    properties:
      material: {$ref: "#/definitions/material"}
      diameter: {type: number, exclusiveMinimum: 0}
    required: [material, diameter]
    additionalProperties: false
  pair:
    type: object
    properties:
      a: {$ref: "#/definitions/system"}
      b: {$ref: "#/definitions/system"}
    required: [a, b]
    additionalProperties: false
  paper_id:
    oneOf:
      - {type: string, pattern: "^ch3\\."}
      - {type: array, items: {type: string, pattern: "^ch3\\."}, minItems: 1}
properties:
  sensor:
    type: object
    properties:
      sensors: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      duration_transits: {type: number, exclusiveMinimum: 0}
      hump_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      samples: {type: integer, minimum: 10}
      base: {$ref: "#/definitions/scene"}
      cases:
        type: array
        minItems: 1
        items:
          type: object
          properties:
            id: {type: string}
            material: {$ref: "#/definitions/material"}
            diameter: {type: number, exclusiveMinimum: 0}
            velocity: {type: number, exclusiveMinimum: 0}
            paper:
              type: object
              properties:
                V_theory: {$ref: "#/definitions/paper_id"}
                V_fe: {$ref: "#/definitions/paper_id"}
                V_exp: {$ref: "#/definitions/paper_id"}
                v_m_exp: {$ref: "#/definitions/paper_id"}
                dT_exp: {$ref: "#/definitions/paper_id"}
              additionalProperties: false
          required: [id, material, diameter, velocity]
          additionalProperties: false
    required: [sensors, base, cases]
    additionalProperties: false
  groups:
    type: object
    properties:
      velocity: {type: number, exclusiveMinimum: 0}
      duration_transits: {type: number, exclusiveMinimum: 0}
      wave_probes: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      hump_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      samples: {type: integer, minimum: 10}
      unit_time: {type: number, exclusiveMinimum: 0}
      base: {$ref: "#/definitions/scene"}
      generalized: {type: array, items: {$ref: "#/definitions/pair"}}
      restricted: {type: array, items: {$ref: "#/definitions/pair"}}
    required: [velocity, wave_probes, base, generalized, restricted]
    additionalProperties: false
  decay:
    type: object
    properties:
      contacts: {type: array, items: {type: integer, minimum: 1}, minItems: 1}
      hump_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      samples: {type: integer, minimum: 10}
      gap:
        type: object
        properties:
          after: {type: integer, minimum: 1}
          size: {type: number, exclusiveMinimum: 0}
        required: [after, size]
        additionalProperties: false
      friction:
        type: object
        properties:
          coefficient: {type: number, minimum: 0, maximum: 1}
          g: {type: number, exclusiveMinimum: 0}
        required: [coefficient]
        additionalProperties: false
      base: {$ref: "#/definitions/scene"}
    required: [contacts, gap, friction, base]
    additionalProperties: false
required: [sensor, groups, decay]
additionalProperties: false
