# CI configuration of the contact-law calibration: the default families on fewer
# geometries and points (the CI gate's golden numbers come from this).
contact_laws:
  mesh: {grading: 0.2, n_through: 3}
  families:
    tubes_al6061:
      kind: tube
      material: al6061_ch4
      a: 0.01905
      length: 0.01905
      r_over_t: [1, 2, 4, 5.77, 16, 20]
      setup_range: 3.0e-4
      points: 6
      nonlinear: true
      yield_stress: 2.70e+8
    tubes_al6061_boxed:
      kind: tube
      material: al6061_ch4
      a: 0.01905
      length: 0.01905
      r_over_t: [2, 5.77, 20]
      setup_range: 3.0e-4
      points: 6
      nonlinear: true
      yield_stress: 2.70e+8
      box: {inner: 0.01910, guide: 0.01950}
      chunks: 1             # whole (the full configuration splits it in two): the
                            # reproducibility test reruns one job of each rule
    tubes_brass:
      kind: tube
      material: brass_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [3, 4, 6]
      force_range: [0.01, 3000.0]
      points: 14
      nonlinear: true
      yield_stress: 3.0e+8
    tubes_brass_thin:
      kind: tube
      material: brass_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [8]
      force_range: [0.01, 300.0]
      points: 12
      nonlinear: true
      yield_stress: 3.0e+8
    tubes_brass_solid_outer:
      kind: tube
      material: brass_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [1.33, 2, 2.67]
      force_range: [0.01, 3000.0]
      points: 14
      nonlinear: true
      yield_stress: 3.0e+8
    tubes_steel_ch5:
      kind: tube
      material: steel_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [3]
      force_range: [0.01, 2000.0]
      points: 12
      nonlinear: true
      yield_stress: 2.05e+8
    tubes_al_ch5:
      kind: tube
      material: al_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [2.88, 5.55, 7.35]
      force_range: [0.01, 1000.0]
      points: 12
      nonlinear: true
      yield_stress: 2.70e+8
    tubes_al_ch5_solid_outer:
      kind: tube
      material: al_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [1.85, 2.45]
      force_range: [0.01, 1000.0]
      points: 12
      nonlinear: true
      yield_stress: 2.70e+8
    core_shell_ch2:
      kind: core_shell
      configurations: [S, W, S-W, W-S]
      strong: {material: steel_ch2}
      weak: {material: nylon_ch2}
      a: 0.01905
      length: 0.01905
      zeta: [0.1, 0.55, 0.57, 1.0, 5.0]
      force_range: [0.05, 3000.0]
      fit_range: [5.0, 500.0]
      points: 16
    sandwich_ch2:
      kind: sandwich
      configurations: [S-W-S, W-S-W]
      strong: {material: steel_ch2}
      weak: {material: nylon_ch2}
      a: 0.01905
      length: 0.01905
      zeta_star: [0.1, 1.0]
      force_range: [0.05, 3000.0]
      fit_range: [5.0, 500.0]
      points: 16
  mesh_study:
    material: al6061_ch4
    a: 0.01905
    length: 0.01905
    r_over_t: [5.77]
    setup_range: 3.0e-4
    points: 4
    nonlinear: true
    grading: [0.3, 0.2]
    n_through: [2, 3]
