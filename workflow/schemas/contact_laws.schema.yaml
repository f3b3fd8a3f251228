$schema: "https://json-schema.org/draft/2020-12/schema"
description: Contact-law calibration section (config/contact_laws.yaml).
type: object
definitions:
  mesh:
    type: object
    properties:
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      n_through: {type: integer, minimum: 1, maximum: 20}
    additionalProperties: false
  positive: {type: number, exclusiveMinimum: 0}
  range:
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 2
    maxItems: 2
  tube:
    type: object
    properties:
      kind: {const: tube}
      material: {type: string}
      a: {$ref: "#/definitions/positive"}
      length: {$ref: "#/definitions/positive"}
      r_over_t: {type: array, items: {type: number, minimum: 1, maximum: 100}, minItems: 1}
      setup_range: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      force_range: {$ref: "#/definitions/range"}
      points: {type: integer, minimum: 3, maximum: 200}
      nonlinear: {type: boolean}
      yield_stress: {$ref: "#/definitions/positive"}
      chunks: {type: integer, minimum: 1, maximum: 100,
               description: jobs the R/t values are shared among (back and forth, studies/contact_laws.py)}
      box:
        type: object
        description: the set-up's box (rigid frictionless side walls); inner widths [m]
        properties:
          inner: {$ref: "#/definitions/positive"}
          guide: {$ref: "#/definitions/positive"}
        required: [inner]
        additionalProperties: false
    required: [kind, material, a, length, r_over_t, points, yield_stress]
    oneOf:
      - {required: [setup_range]}
      - {required: [force_range]}
    additionalProperties: false
  composite:
    type: object
    properties:
      kind: {enum: [core_shell, sandwich]}
      configurations: {type: array, items: {enum: [S, W, S-W, W-S, S-W-S, W-S-W]}, minItems: 1}
      strong: {type: object, properties: {material: {type: string}}, required: [material]}
      weak: {type: object, properties: {material: {type: string}}, required: [material]}
      a: {$ref: "#/definitions/positive"}
      length: {$ref: "#/definitions/positive"}
      zeta: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 50}, minItems: 1}
      zeta_star: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 50}, minItems: 1}
      force_range: {$ref: "#/definitions/range"}
      fit_range: {$ref: "#/definitions/range"}
      points: {type: integer, minimum: 5, maximum: 400}
    required: [kind, configurations, strong, weak, a, length, force_range, fit_range, points]
    additionalProperties: false
properties:
  mesh: {$ref: "#/definitions/mesh"}
  families:
    type: object
    additionalProperties:
      oneOf:
        - {$ref: "#/definitions/tube"}
        - {$ref: "#/definitions/composite"}
  mesh_study:
    type: object
    properties:
      material: {type: string}
      a: {$ref: "#/definitions/positive"}
      length: {$ref: "#/definitions/positive"}
      r_over_t: {type: array, items: {type: number, minimum: 1}, minItems: 1}
      setup_range: {$ref: "#/definitions/positive"}
      points: {type: integer, minimum: 3}
      nonlinear: {type: boolean}
      grading: {type: array, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, minItems: 1}
      n_through: {type: array, items: {type: integer, minimum: 1}, minItems: 1}
    required: [material, a, length, r_over_t, setup_range, points, grading, n_through]
    additionalProperties: false
required: [mesh, families, mesh_study]
additionalProperties: false
