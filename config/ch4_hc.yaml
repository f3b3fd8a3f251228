# Chapter 4.1 (Zhang sec. 4.1, App. I-K): chains of hollow 6061-T6 cylinders. The links
# follow the plane-strain FE calibration results/contact_laws/tubes_al6061.nc (target
# contact_laws): every study runs the FE curve itself (tabulated) and its fitted power
# law. The `chain` block is shared: the pipeline merges it into every study's params.
ch4_hc:
  chain:
    material: al6061_ch4
    a: 0.01905              # 2R, sec. 4.1.1.1
    length: 0.01905         # not stated; our choice (as the calibration's)
    record_interval: 2.0e-6 # s
    duration_per_particle: 2.5e-4  # s of run time per particle of the chain: the
                            # first hump of particle N - 4 passes, also at M/m = 10
    hump_threshold: 0.2     # first hump: samples above this fraction of the maximum
    # The impactor of every study but the validation. The text's FE model strikes the
    # chain with a sphere (sec. 4.1.1.2) whose density sets M/m (sec. 4.1.3); its size
    # and material are not stated for the parametric studies. Our reading: the
    # experiment's PTFE ball (sec. 4.1.1.1), the one sphere of the chapter whose size
    # and material are given, with which the FE chain was validated (Fig. 24(b)); the
    # study `readings` runs the others (metal spheres of the same size, the ring term
    # left out, a tube of the chain's geometry). Its contact: Hertz on the tube's side
    # in series with the struck tube's half ring compression (`ring`).
    impactor:
      shape: sphere         # sphere, or tube (the chain's tube through the tube-tube law)
      material: ptfe_ch4    # its E and nu; the density follows from M/m
      diameter: 0.01588     # m, the experiment's ball
      hertz: equivalent     # equivalent radius (as the validation) or elliptical
      ring: true            # the struck tube's ring compression in series

  # Figs. 24(c, d), 25, 26, 65 (sec. 4.1.3.1, App. K).
  velocity:
    r_over_t: 20
    mass_ratio: 1
    count: 20
    velocities: [0.1, 0.5, 1.0, 10.0]
    speed_spread_max: 0.05  # "speed independent of the impact velocity": spread below

  # Fig. 27, Table 6 (sec. 4.1.3.2).
  mass_ratio:
    r_over_t: 20
    velocity: 0.1
    count: 20
    mass_ratios: [0.2, 0.5, 1, 2, 3, 4, 5, 10]
    probes: [3, 6, 9, 12]

  # Figs. 29, 30, Table 7 (sec. 4.1.3.3).
  thickness:
    r_over_t: [2, 4, 16, 20]
    velocity: 1.0
    mass_ratio: 1
    count: 20

  # Fig. 31, Table 8 (sec. 4.1.3.4).
  length:
    r_over_t: 20
    velocity: 0.1
    count_long: 50
    count: 20
    velocities: [0.1, 0.5, 1.0]
    mass_ratios: [0.1, 0.5, 1, 5]

  # The text's exponent (0.985, given for R/t = 5.77 only) in place of the FE curve.
  text_exponent:
    n: 0.985
    count: 20
    cases: [[20, 0.1], [20, 1.0], [16, 1.0]]

  # The headline numbers (mu(16) at four velocities, Tables 6, 7 and 8) under each
  # reading of the set-up: each variant's entries replace the chain's impactor's
  # (`calibration: boxed`: the tube law compressed in the text's box, sec. 4.1.1.1).
  readings:
    r_over_t: 20
    count: 20
    velocities: [0.1, 0.5, 1.0, 10.0]      # mu(16), M/m = 1
    mass_ratio_velocity: 0.1
    mass_ratios: [0.2, 0.5, 1, 2, 3, 4, 5, 10]  # Table 6
    thickness_velocity: 1.0
    thickness_ratios: [2, 4, 16, 20]       # Table 7, M/m = 1
    optimum_mass_ratios: [0.1, 0.5, 1, 5]  # Table 8 (with the velocities)
    variants:
      ptfe_sphere: {}
      ptfe_sphere_no_ring: {ring: false}
      al_sphere: {material: al6061_ch4}
      al_sphere_no_ring: {material: al6061_ch4, ring: false}
      steel_sphere: {material: steel_ch2}
      steel_sphere_no_ring: {material: steel_ch2, ring: false}
      tube_impactor: {shape: tube}
      boxed: {calibration: boxed}
    # the variants that are readings of the text (routes of the paper table beside the
    # chain's default); the ones without the ring term are a model sensitivity only
    routes: [al_sphere, steel_sphere, tube_impactor, boxed]

  # Fig. 24(b), simulation half: the experiment's chain (sec. 4.1.1.1).
  validation:
    r_over_t: 5.77
    count: 20
    particle_mass: 5.00e-3  # kg, the text's measured mass
    # the ball's Hertz contact with the first tube's half ring compression in series
    # (the run without the ring term is stored beside it)
    striker: {material: ptfe_ch4, diameter: 0.01588, mass: 4.50e-3, velocity: 0.30,
              hertz: equivalent}
    sensors: [1, 3, 6, 8]   # film sensors between particles 1-2, 3-4, 6-7, 8-9
    duration: 4.0e-3

  # App. J, Fig. 64(b) analogue: the worst cases (R/t, velocity m/s, M/m) of App. J and
  # the 10 m/s case of App. K.
  stress:
    count: 20
    yield_stress: 2.70e+8   # Pa, App. J
    cases: [[20, 0.1, 10], [20, 1.0, 10], [20, 10.0, 1]]

  # Fig. 63 (App. I): the vertical baseline chain, gravity off and on (relaxed first).
  gravity:
    r_over_t: 20
    velocity: 0.1
    count: 20
    g: 9.81
