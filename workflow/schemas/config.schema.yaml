$schema: "https://json-schema.org/draft/2020-12/schema"
description: Global part of the pipeline config (config/config.yaml). Scenes inside the
  chapter sections are validated by the package (granular.scene.build_scene), which
  names the offending key and its allowed range.
type: object
properties:
  materials: {type: string, description: path of the material table}
  paper_values: {type: string, description: path of the dissertation's numbers}
required: [materials, paper_values]
patternProperties:
  # one section per target of workflow/rules/ (Snakefile, CHAPTERS)
  "^(ch[0-9][a-z0-9_]*|contact_laws|fe_dynamics|numerics)$": {type: object}
additionalProperties: false
