# Chapter 5 (Zhang ch. 5, SPEC sec. 5): mismatch and multilayer chains of brass
# cylinders. Parts of ten; a brass sphere at 0.1 m/s; a rigid wall. Maps are batches
# (granular.numerics.batch.run_batch), each split into `chunks` jobs. Axes: `mass` =
# m1,3/m2, `modulus` = E1,3/E2, `r_over_t` = R/t of the tuning part's tubes (hollow
# chains; t1,3 = 3.175 mm is R/t = 3, so t1,3/t2 = (R/t)/3); the R/t values must be
# calibrated (config/contact_laws.yaml, tubes_brass). The `chain` block is shared: the
# pipeline merges it into every study's params.
ch5:
  ashby_classes: config/ashby_classes.yaml  # material classes of Fig. 52, sourced per row
  chain:
    material: brass_ch5
    a: 0.01905              # Hc = 2Rc, sec. 5.1.3
    length: 0.01905
    part: 10                # particles per part
    thickness: 3.175e-3     # t1,3 of the hollow chains, sec. 5.1.2
    striker: {material: brass_ch5, diameter: 0.01905, velocity: 0.1, law: elliptical}
    record_interval: 5.0e-7 # s, the observed contacts' records
    hump_threshold: 0.2     # first hump: samples above this fraction of the maximum
    duration_per_part: 2.5e-4  # s of run time per part; doubled for a member whose
                            # receiving-part pulse has not passed (see studies/ch5.py)
    chunks: 1               # jobs per map: the 16 maps already fill two cores, and a
                            # chunk job costs ~1 s of start-up; a cluster may split

  # Each map: `layers` and its axes; `chunks` overrides the chain's.
  maps:
    # Figs. 44(b), 45(b), 46(b): single strategies over the text's ranges
    mass: {layers: 1, mass: [1, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 10, 12, 15, 18, 20, 25, 30]}
    modulus: {layers: 1, modulus: [1, 1.5, 2, 3, 4, 5, 7, 10, 15, 20, 30, 40, 50, 60, 70,
                                   80, 90, 100, 120]}
    thickness: {layers: 1, r_over_t: [3, 4, 5, 6, 8, 12, 16]}
    # Fig. 47: Type I couplings over 1-15 (mass), 1-30 (modulus), 1-2 (thickness)
    mass_modulus: {layers: 1, mass: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],
                   modulus: [1, 2, 3, 4, 5, 7.5, 10, 12.5, 15, 17.5, 20, 22.5, 25, 27.5,
                             30]}
    mass_thickness: {layers: 1, mass: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],
                     r_over_t: [3, 4, 5, 6]}
    modulus_thickness: {layers: 1, modulus: [1, 2, 3, 4, 5, 7.5, 10, 12.5, 15, 17.5, 20,
                                             22.5, 25, 27.5, 30],
                        r_over_t: [3, 4, 5, 6]}
    # Fig. 48(b): Type II, all three (holds the text's m 10, E 20, t 2 = R/t 6)
    type2: {layers: 1, mass: [1, 2, 4, 6, 8, 10, 12, 15], modulus: [1, 2, 5, 10, 15, 20,
                                                                   25, 30],
            r_over_t: [3, 4, 5, 6]}
    # The other reading of the outer parts (studies/ch5.py): solid brass (t1,3 = R), the
    # tuning part's R/t = the thickness ratio itself; Fig. 46(b) over the text's
    # 1.33-5.33 and Fig. 48(b) at ratios 1.33, 1.67, 2 (calibrated in
    # tubes_brass_solid_outer and tubes_brass)
    thickness_solid: {layers: 1, outer: solid, r_over_t: [1.33, 1.67, 2, 2.67, 4, 5.33]}
    type2_solid: {layers: 1, outer: solid, mass: [1, 2, 4, 6, 8, 10, 12, 15],
                  modulus: [1, 2, 5, 10, 15, 20, 25, 30], r_over_t: [1.33, 1.67, 2]}
    # Fig. 50: two-layer chains, single strategies
    two_mass: {layers: 2, mass: [1, 2, 3, 4, 5, 6, 8, 10, 12, 15]}
    two_modulus: {layers: 2, modulus: [1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 90]}
    two_thickness: {layers: 2, r_over_t: [3, 4, 5, 6, 8, 12, 16]}
    # Fig. 51: two-layer chains, Type I couplings
    two_mass_modulus: {layers: 2, mass: [1, 3, 5, 7, 9, 11, 13, 15],
                       modulus: [1, 5, 10, 15, 20, 25, 30]}
    two_mass_thickness: {layers: 2, mass: [1, 3, 5, 7, 9, 11, 13, 15], r_over_t: [3, 4, 5, 6]}
    two_modulus_thickness: {layers: 2, modulus: [1, 5, 10, 15, 20, 25, 30],
                            r_over_t: [3, 4, 5, 6]}
    # Fig. 52: the Ashby map, solid tuning cylinders of any (E2, rho2): mass ratio =
    # rho_b/rho2, modulus ratio = E_b/E2, log-spaced over E2/E_b = 1e-3..10 and
    # rho2/rho_b = 0.05..2.5 (the classes below E2/E_b = 1e-3, elastomers and foams,
    # would need runs of seconds of wave time: drawn, not computed)
    ashby: {layers: 1,
            mass: [20.0, 15.0, 11.2, 8.41, 6.30, 4.73, 3.55, 2.66, 2.0, 1.5, 1.12, 0.841,
                   0.630, 0.473, 0.4],
            modulus: [1000.0, 631.0, 398.0, 251.0, 158.0, 100.0, 63.1, 39.8, 25.1, 15.8,
                      10.0, 6.31, 3.98, 2.51, 1.58, 1.0, 0.631, 0.398, 0.251, 0.158, 0.1]}

  # Figs. 44(a), 45(a), 46(a), 48(a), 49(b-e): force maps of single chains
  examples:
    speed_probes: {launching: [2, 8], receiving: [22, 28]}
    cases:
      mass4: {mass: 4}
      modulus10: {modulus: 10}
      thickness2.67: {r_over_t: 8}
      type2: {mass: 2, modulus: 5, r_over_t: 4}
      # the same two in the solid reading of the outer parts (t1,3 = R)
      thickness2.67_solid: {r_over_t: 2.67, outer: solid}
      type2_solid: {mass: 2, modulus: 5, r_over_t: 1.33, outer: solid}
      two_mass5: {layers: 2, mass: 5}
      two_modulus10: {layers: 2, modulus: 10}
      two_thickness1.33: {layers: 2, r_over_t: 4}
      two_thickness2.67: {layers: 2, r_over_t: 8}

  # alpha_c of the text's headline cases under each striker law
  striker:
    laws: [elliptical, equivalent, palmgren]
    speed_probes: {launching: [2, 8], receiving: [22, 28]}
    cases:
      mass15: {mass: 15}
      modulus90: {modulus: 90}
      thickness2.67: {r_over_t: 8}
      type2_10_20_2: {mass: 10, modulus: 20, r_over_t: 6}
      type2_2_5_1.33: {mass: 2, modulus: 5, r_over_t: 4}

  # Table 9 / Fig. 43 / Table 10: the experiments' chains (sec. 5.1.4)
  experiments:
    striker: {material: steel_ch5, diameter: 0.01905, velocity: 0.53, law: elliptical}
    thickness: 3.175e-3     # t1,3 of the hollow configurations; not stated, the FE's
    outer: [tube, solid]    # readings of the hollow outer parts: t1,3 above, or solid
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
