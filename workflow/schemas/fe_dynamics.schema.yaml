$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  FE-vs-DEM section (config/fe_dynamics.yaml). Cross-field rules (the set exists, the
  probe lies in its chain, distinct velocities, known materials) are checked by
  granular.studies.fe_dynamics.check_config.
type: object
definitions:
  set:
    type: object
    properties:
      count: {type: integer, minimum: 2, maximum: 60}
      probe: {type: integer, minimum: 2, maximum: 60}
      duration: {type: number, exclusiveMinimum: 0, maximum: 0.02}
      cases:
        type: array
        minItems: 1
        items:
          type: object
          properties:
            velocity: {type: number, exclusiveMinimum: 0, maximum: 19.8}
            n_through: {type: integer, minimum: 1, maximum: 6}
          required: [velocity, n_through]
          additionalProperties: false
      chunks: {type: integer, minimum: 1, maximum: 16}
      # Table 7 in FE (study `thickness`): mu(16) at these R/t, one velocity
      thickness:
        type: object
        properties:
          r_over_t:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 1.5, maximum: 100}
          velocity: {type: number, exclusiveMinimum: 0, maximum: 19.8}
          n_through: {type: integer, minimum: 1, maximum: 6}
        required: [r_over_t, velocity, n_through]
        additionalProperties: false
      # Table 3's numerical speeds in FE (study `spheres`, module fe_spheres): the
      # ch3 sensor cases that name V_fe, on a chain of `count` spheres
      spheres:
        type: object
        properties:
          count: {type: integer, minimum: 2, maximum: 60}
          transits: {type: number, exclusiveMinimum: 0, maximum: 100}
          record_interval: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4}
          lowpass: {type: number, exclusiveMinimum: 0}
          meshes:
            type: array
            minItems: 1
            items:
              type: object
              properties:
                per_radius: {type: number, minimum: 1, maximum: 64}
                grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              required: [per_radius, grading]
              additionalProperties: false
        required: [count, transits, record_interval, lowpass, meshes]
        additionalProperties: false
      # Table 10 in FE (study `table10`, module fe_ch5): ch5's solid configurations
      table10:
        type: object
        properties:
          configurations:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: string}
          duration: {type: number, exclusiveMinimum: 0, maximum: 0.01}
          lowpass: {type: number, exclusiveMinimum: 0}
          meshes:
            type: array
            minItems: 1
            items:
              type: object
              properties:
                h_contact: {type: number, exclusiveMinimum: 0, maximum: 0.01}
                grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              required: [h_contact, grading]
              additionalProperties: false
        required: [configurations, duration, lowpass, meshes]
        additionalProperties: false
      # Fig. 7's core-shell chains in FE (study `core_shell`, module fe_ch2): ch2's chain
      # at its maps.zeta; the region's bounds against the count are check_config's
      core_shell:
        type: object
        properties:
          durations:
            type: object
            properties:
              S-W: {type: number, exclusiveMinimum: 0, maximum: 0.01}
              W-S: {type: number, exclusiveMinimum: 0, maximum: 0.01}
            minProperties: 1
            additionalProperties: false
          count: {type: integer, minimum: 8, maximum: 60}
          region:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: integer, minimum: 1, maximum: 54}
          lowpass: {type: number, exclusiveMinimum: 0}
          meshes:
            type: array
            minItems: 1
            items:
              type: object
              properties:
                h_contact: {type: number, exclusiveMinimum: 0, maximum: 0.01}
                grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              required: [h_contact, grading]
              additionalProperties: false
        required: [durations, count, region, lowpass, meshes]
        additionalProperties: false
      switches:
        type: array
        uniqueItems: true
        items: {enum: [small_strain, guide_19.10mm, guide_19.50mm, bulk_viscosity]}
      # the switches' base run: its impactor, and the velocities (of the cases) it runs
      switch_impactor: {enum: [tube, sphere]}
      switch_velocities:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 19.8}
    required: [count, probe, duration, cases, switches]
    additionalProperties: false
properties:
  set: {type: string}
  chain:
    type: object
    properties:
      material: {type: string}
      a: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      length: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      r_over_t: {type: number, minimum: 1.5, maximum: 100}
      mass_ratio: {type: number, exclusiveMinimum: 0, maximum: 100}
      lowpass: {type: number, exclusiveMinimum: 0}
      arrival_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      record_interval: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4}
      sphere:
        type: object
        properties:
          material: {type: string}
          diameter: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          hertz: {enum: [equivalent, elliptical]}
          patch_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.01}
        required: [material, diameter, hertz, patch_min]
        additionalProperties: false
      mesh:
        type: object
        properties:
          h_contact: {type: number, exclusiveMinimum: 0, maximum: 0.005}
          grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        required: [h_contact, grading]
        additionalProperties: false
    required: [material, a, length, r_over_t, mass_ratio, lowpass, arrival_fraction,
               record_interval, sphere, mesh]
    additionalProperties: false
  sets:
    type: object
    additionalProperties: {$ref: "#/definitions/set"}
    minProperties: 1
required: [set, chain, sets]
additionalProperties: false
