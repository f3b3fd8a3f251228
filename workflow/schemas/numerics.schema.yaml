$schema: "https://json-schema.org/draft/2020-12/schema"
description: Numerics section (config/numerics.yaml), the work-precision study.
type: object
definitions:
  scene: {type: object, description: "a scene mapping (docs/scenes.md, Scene format)"}
  tolerances:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  methods:
    type: object
    properties:
      verlet:
        type: object
        properties:
          safety: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 1}}
        additionalProperties: false
      yoshida4:
        type: object
        properties:
          safety: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 1}}
        additionalProperties: false
      scipy:
        type: object
        propertyNames: {enum: [DOP853, LSODA, Radau, RK45, BDF]}
        additionalProperties:
          type: object
          properties:
            rtol: {$ref: "#/definitions/tolerances"}
          required: [rtol]
          additionalProperties: false
    additionalProperties: false
  contacts:
    type: array
    items: {type: integer, minimum: 0}
  pair:
    type: array
    items: {type: integer, minimum: 0}
    minItems: 2
    maxItems: 2
  chain2:
    type: object
    description: "the chain block of config/ch2.yaml (a, length, strong, weak, striker, ...)"
    required: [a, length, strong, weak, striker]
properties:
  repeat:
    type: integer
    minimum: 1
    maximum: 50
    description: "timings of a point at most (best kept), while its calls are shorter than long_call"
  long_call:
    type: number
    exclusiveMinimum: 0
    description: "s: a point whose call takes longer is timed once"
  budget:
    type: number
    exclusiveMinimum: 0
    description: "s of CPU one scipy point may take (a scene may give its own)"
  ratio_vs_n:
    type: object
    description: "the default's speed-up at equal error against chain length"
    properties:
      scene: {type: string, pattern: "^[a-z0-9_]+$", description: "a scene of the plain scene form"}
      counts:
        type: array
        minItems: 1
        items: {type: integer, minimum: 4, maximum: 100000}
      scipy:
        type: object
        propertyNames: {enum: [DOP853, LSODA, Radau, RK45, BDF]}
        additionalProperties:
          type: object
          properties:
            rtol: {$ref: "#/definitions/tolerances"}
          required: [rtol]
          additionalProperties: false
      budget: {type: number, exclusiveMinimum: 0}
    required: [scene, counts, scipy]
    additionalProperties: false
  reference:
    type: object
    properties:
      rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      check_rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      max_check: {type: number, exclusiveMinimum: 0}
      verlet_safety:
        type: number
        exclusiveMinimum: 1
        description: "reference of scenes with state-carrying links (Verlet at this safety)"
      verlet_check_safety: {type: number, exclusiveMinimum: 1}
    required: [rtol, check_rtol, max_check]
    additionalProperties: false
  methods: {$ref: "#/definitions/methods"}
  scenes:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z0-9_]+$"}
    additionalProperties:
      type: object
      properties:
        chapter: {type: string}
        model: {type: string}
        methods: {$ref: "#/definitions/methods"}
        budget: {type: number, exclusiveMinimum: 0, description: "the scene's own budget (s)"}
        observables:
          type: object
          properties:
            contacts: {$ref: "#/definitions/contacts"}
            speed: {$ref: "#/definitions/pair"}
            ratio: {$ref: "#/definitions/pair"}
          additionalProperties: false
        scene: {$ref: "#/definitions/scene"}
        composite:
          type: object
          properties:
            configuration: {enum: [S, W, S-W, W-S, S-W-S, W-S-W]}
            zeta: {type: number, exclusiveMinimum: 0}
            count: {type: integer, minimum: 2}
            chain: {$ref: "#/definitions/chain2"}
          required: [configuration, zeta, count, chain]
          additionalProperties: false
        layered:
          type: object
          properties:
            configuration: {enum: [S-W, W-S, S-W-S, W-S-W]}
            zeta: {type: number, exclusiveMinimum: 0}
            count: {type: integer, minimum: 2}
            F_ref: {type: number, exclusiveMinimum: 0}
            duration: {type: number, exclusiveMinimum: 0}
            chain: {$ref: "#/definitions/chain2"}
          required: [configuration, zeta, count, F_ref, duration, chain]
          additionalProperties: false
        batch:
          type: object
          properties:
            base: {$ref: "#/definitions/scene"}
            striker_velocities:
              type: array
              minItems: 1
              items: {type: number, exclusiveMinimum: 0}
            vary:
              type: object
              description: "a numeric key of the base scene (e.g. particles[1].material.E) and its values"
              properties:
                key: {type: string}
                values: {type: array, minItems: 1, items: {type: number}}
              required: [key, values]
              additionalProperties: false
          required: [base]
          oneOf:
            - {required: [striker_velocities]}
            - {required: [vary]}
          additionalProperties: false
        hollow:
          type: object
          description: "a Chapter 4.1 chain (ch4_hc chain_scene); chain: ch4_hc's, filled in by the rule"
          properties:
            calibration: {type: string, pattern: "^[a-z0-9_]+$"}
            r_over_t: {type: number, exclusiveMinimum: 0}
            count: {type: integer, minimum: 2}
            velocity: {type: number, exclusiveMinimum: 0}
            mass_ratio: {type: number, exclusiveMinimum: 0}
            form: {enum: [tabulated, power]}
            duration: {type: number, exclusiveMinimum: 0}
            chain: {type: object}
          required: [calibration, r_over_t, count, velocity, duration]
          additionalProperties: false
        kirigami:
          type: object
          description: "the Chapter 4.2 lantern chain; model: ch4_kirigami's, filled in by the rule"
          properties:
            energy: {type: number, exclusiveMinimum: 0}
            duration: {type: number, exclusiveMinimum: 0}
            model: {type: object}
          required: [energy]
          additionalProperties: false
        ch5_map:
          type: object
          description: "members of a Chapter 5 map (solid chains); chain: ch5's, filled in by the rule"
          properties:
            map:
              type: object
              properties:
                layers: {enum: [1, 2]}
                mass: {type: array, minItems: 1, items: {type: number, minimum: 0.01}}
                modulus: {type: array, minItems: 1, items: {type: number, minimum: 0.01}}
              required: [layers]
              additionalProperties: false
            chain: {type: object}
          required: [map]
          additionalProperties: false
      required: [model, observables]
      oneOf:
        - {required: [scene]}
        - {required: [composite]}
        - {required: [layered]}
        - {required: [batch]}
        - {required: [hollow]}
        - {required: [kirigami]}
        - {required: [ch5_map]}
      additionalProperties: false
required: [repeat, reference, methods, scenes]
additionalProperties: false
