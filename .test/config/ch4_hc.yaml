# CI configuration of Chapter 4.1 (see ch1.yaml): the R/t of the CI calibration
# (.test/config/contact_laws.yaml), fewer cases, N = 30 for the long chain.
ch4_hc:
  velocity:
    velocities: [0.1, 1.0, 10.0]
  mass_ratio:
    mass_ratios: [0.5, 2, 10]
  thickness:
    r_over_t: [2, 20]
  length:
    count_long: 30
    velocities: [0.1, 1.0]
    mass_ratios: [0.5, 5]
  text_exponent:
    cases: [[20, 0.1]]
  readings:
    velocities: [0.1, 1.0, 10.0]
    mass_ratios: [0.5, 2, 10]
    thickness_ratios: [2, 20]
    optimum_mass_ratios: [0.5, 5]
    variants:
      ptfe_sphere: {}
      ptfe_sphere_no_ring: {ring: false}
      steel_sphere: {material: steel_ch2}
      tube_impactor: {shape: tube}
      boxed: {calibration: boxed}
    routes: [steel_sphere, tube_impactor, boxed]
