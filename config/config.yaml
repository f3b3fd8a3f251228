# Pipeline configuration, global part. SI units throughout.
# Each chapter's scenes and sweeps are in config/<chapter>.yaml (loaded by the
# Snakefile); each rule receives only its own slice as params, so editing one entry
# reruns only what depends on it. Scenes use the scene-file format of docs/scenes.md.

materials: config/materials.yaml
paper_values: config/paper_values.yaml
