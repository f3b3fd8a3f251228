# CI configuration of Chapter 3 (see ch1.yaml): four sensor cases (one per Table 3-5
# material), fewer stored samples; all eight groups (Figs. 20, 22, 60 need them).
ch3:
  sensor:
    samples: 500
    cases:
      - id: steel_0.3
        material: steel_t2
        diameter: 0.020
        velocity: 0.3
        paper: {V_theory: ch3.t3.theory.steel, V_fe: ch3.t3.num.steel,
                V_exp: [ch3.t3.exp.steel, ch3.t5.steel.0.3], v_m_exp: ch3.t4.steel.0.3.vm,
                dT_exp: ch3.t4.steel.0.3.dT}
      - id: nylon_1.654
        material: nylon_t2
        diameter: 0.015875
        velocity: 1.654
        paper: {V_theory: ch3.t3.theory.nylon, V_fe: ch3.t3.num.nylon,
                V_exp: ch3.t3.exp.nylon}
      - id: brass_0.3
        material: brass_t2
        diameter: 0.015
        velocity: 0.3
        paper: {v_m_exp: ch3.t4.brass.0.3.vm, dT_exp: ch3.t4.brass.0.3.dT}
      - id: aluminum_0.3
        material: aluminum_t2
        diameter: 0.020
        velocity: 0.3
        paper: {V_exp: ch3.t5.al.0.3}
  groups:
    samples: 400
  decay:
    samples: 500
