# CI configuration of Chapter 5: the default chain and studies on coarse maps (one job
# each, one map in two chunks), the headline cases kept (the CI gate's golden numbers come from
# this).
ch5:
  ashby_classes: config/ashby_classes.yaml
  chain:
    material: brass_ch5
    a: 0.01905
    length: 0.01905
    part: 10
    thickness: 3.175e-3
    striker: {material: brass_ch5, diameter: 0.01905, velocity: 0.1, law: elliptical}
    record_interval: 5.0e-7
    hump_threshold: 0.2
    duration_per_part: 2.5e-4
    chunks: 1               # one job per map; mass_modulus runs as two chunks
  maps:
    mass: {layers: 1, mass: [1, 4, 15]}
    modulus: {layers: 1, modulus: [1, 10, 90]}
    thickness: {layers: 1, r_over_t: [3, 6, 8]}
    mass_modulus: {layers: 1, mass: [1, 5, 15], modulus: [1, 10, 30], chunks: 2}
    mass_thickness: {layers: 1, mass: [1, 15], r_over_t: [3, 6]}
    modulus_thickness: {layers: 1, modulus: [1, 30], r_over_t: [3, 6]}
    type2: {layers: 1, mass: [2, 10], modulus: [5, 20], r_over_t: [4, 6]}
    thickness_solid: {layers: 1, outer: solid, r_over_t: [1.33, 2.67]}
    type2_solid: {layers: 1, outer: solid, mass: [2, 10], modulus: [5, 20], r_over_t: [1.33, 2]}
    two_mass: {layers: 2, mass: [1, 5]}
    two_modulus: {layers: 2, modulus: [1, 10, 30]}
    two_thickness: {layers: 2, r_over_t: [3, 6]}
    two_mass_modulus: {layers: 2, mass: [1, 15], modulus: [1, 30]}
    two_mass_thickness: {layers: 2, mass: [1, 15], r_over_t: [3, 6]}
    two_modulus_thickness: {layers: 2, modulus: [1, 30], r_over_t: [3, 6]}
    ashby: {layers: 1, mass: [20.0, 1.0, 0.4], modulus: [1000.0, 10.0, 1.0, 0.1]}
  examples:
    speed_probes: {launching: [2, 8], receiving: [22, 28]}
    cases:
      mass4: {mass: 4}
      type2: {mass: 2, modulus: 5, r_over_t: 4}
      type2_solid: {mass: 2, modulus: 5, r_over_t: 1.33, outer: solid}
      two_thickness2.67: {layers: 2, r_over_t: 8}
  striker:
    laws: [elliptical, equivalent, palmgren]
    speed_probes: {launching: [2, 8], receiving: [22, 28]}
    cases:
      mass15: {mass: 15}
      type2_10_20_2: {mass: 10, modulus: 20, r_over_t: 6}
  experiments:
    striker: {material: steel_ch5, diameter: 0.01905, velocity: 0.53, law: elliptical}
    thickness: 3.175e-3
    outer: [tube, solid]
    duration: 1.2e-3
    configurations:
      "1": {launching: steel_ch5, tuning: al_ch5, counts: [6, 6, 5], friction: 0.05}
      "2": {launching: steel_ch5, tuning: nylon_ch5, counts: [6, 6, 5], friction: 0.01}
      "3": {launching: steel_ch5, tuning: al_ch5, counts: [6, 6, 5], friction: 0.02,
            hollow: true, mass_ratio: 2.88, thickness_ratio: 0.96}
      "4": {launching: steel_ch5, tuning: al_ch5, counts: [6, 6, 5], friction: 0.02,
            hollow: true, mass_ratio: 5.11, thickness_ratio: 1.85}
      "5": {launching: steel_ch5, tuning: al_ch5, counts: [6, 6, 5], friction: 0.02,
            hollow: true, mass_ratio: 6.57, thickness_ratio: 2.45}
