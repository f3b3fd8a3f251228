# Issue 22, phase 2: the elastodynamic FE model (granular.fe_dynamics) against the
# pipeline's point-mass routes on Chapter 4.1's tube chain (Zhang sec. 4.1.1.2). One
# study (FE, and the DEM chain of ch4_hc on the tube calibration as tabulated and as
# its power fit, each struck by a tube and by the PTFE sphere), one figure (model error
# against CPU time) and one table, in the report beside the work-precision study.
# `fe_dynamics.set` picks the chain and cases (config/fe_dynamics.yaml): the reduced set
# by default, `--config 'fe_dynamics={set: full}'` the text's 20 tubes at four speeds.
from granular.studies import fe_dynamics as _fe
from granular.studies import fe_ch2 as _fe_ch2
from granular.studies import fe_ch5 as _fe_ch5
from granular.studies import fe_spheres as _fe_spheres

check_target("fe_dynamics", _fe)
check_target("fe_dynamics", _fe_spheres)
check_target("fe_dynamics", _fe_ch5)
check_target("fe_dynamics", _fe_ch2)

_FE = config["fe_dynamics"]
# the studies see the chosen set only (editing the other set reruns nothing), and each
# study the keys it reads (editing the thickness study's block does not rerun the
# chain's hours of FE)
_FE_CFG = {"set": _FE["set"], "chain": _FE["chain"], **_FE["sets"][_FE["set"]]}


# the blocks of the studies beside the chain: no other study reads them
_OWN = ("spheres", "table10", "core_shell")


def _cfg_without(*keys):
    return {k: v for k, v in _FE_CFG.items() if k not in keys + _OWN}


# a set with `chunks` n runs its chain study as n jobs, each a share of the cases (one
# velocity's two FE runs take about half an hour in the full set), merged in order
_CHUNKS = int(_FE_CFG.get("chunks", 1))
_SWITCH_KEYS = ("switches", "switch_impactor", "switch_velocities")
_CHAIN_CFG = _cfg_without("chunks", "thickness", *_SWITCH_KEYS)
if _CHUNKS > 1:
    _CHAIN = Study([{**_CHAIN_CFG, "chunk": k, "chunks": _CHUNKS} for k in range(_CHUNKS)],
                   inputs=["contact_laws/tubes_al6061"], chunks=_CHUNKS,
                   merge="granular.studies.fe_dynamics:merge_chain")
else:
    _CHAIN = Study(_CHAIN_CFG, inputs=["contact_laws/tubes_al6061"])

# mu(16) (Zhang sec. 4.1.3.1) and the paper rows @fe where the set probes tube 16
_MU16 = int(_FE_CFG["probe"]) == 16

# the ingredient switches (large rotations, guides, bulk viscosity) where the set names
# any: the full set; the reduced one leaves them out for its CPU budget. One job per
# velocity of `switch_velocities` (every case's without it), merged in order.
_SWITCHES = bool(_FE_CFG["switches"])
if _SWITCHES:
    _SW_CFG = _cfg_without("chunks", "thickness")
    _SW_N = len(_FE_CFG.get("switch_velocities") or _FE_CFG["cases"])
    _SW_STUDY = (Study([{**_SW_CFG, "chunk": k, "chunks": _SW_N} for k in range(_SW_N)],
                       inputs=["chain"], chunks=_SW_N,
                       merge="granular.studies.fe_dynamics:merge_switches")
                 if _SW_N > 1 else Study(_SW_CFG, inputs=["chain"]))

# Table 7 in FE (study `thickness`: mu(16) at other wall thicknesses, the PTFE sphere)
# where the set names its R/t: the full set; its table takes R/t = 20 from the chain
_THICK = bool(_FE_CFG.get("thickness"))
_TABLE7 = ["chain", "thickness"] if _THICK else ["chain"]

# Table 3's numerical speeds in FE (study `spheres`, an axisymmetric chain of spheres)
# where the set names its block: the full set. Its cases are Chapter 3's sensor cases
# that the text ran in FE (config/ch3.yaml, those naming V_fe), so the set-up has one
# place; editing them reruns this study.
_SPHERES = bool(_FE_CFG.get("spheres"))
if _SPHERES:
    _CH3 = config["ch3"]["sensor"]
    _SPHERES_CFG = {
        "set": _FE["set"], "spheres": _FE_CFG["spheres"],
        "sensor": {k: _CH3[k] for k in ("sensors", "hump_fraction", "base")},
        "cases": [{k: c[k] for k in ("id", "material", "diameter", "velocity")}
                  for c in _CH3["cases"] if "V_fe" in (c.get("paper") or {})]}
    # the paper ids each of those cases names (the renderers' only, as paper values are)
    _T3_REFS = {c["id"]: c["paper"] for c in _CH3["cases"]
                if "V_fe" in (c.get("paper") or {})}

# Table 10's simulated ratio in FE (study `table10`, plane-strain cylinders) where the
# set names its block: the full set. Its chains are config/ch5.yaml's experiments.
_TABLE10 = bool(_FE_CFG.get("table10"))
if _TABLE10:
    _CH5 = config["ch5"]
    _TABLE10_CFG = {
        "set": _FE["set"], "table10": _FE_CFG["table10"],
        "chain": {k: _CH5["chain"][k]
                  for k in ("a", "length", "hump_threshold", "record_interval")},
        "striker": _CH5["experiments"]["striker"],
        "configurations": {str(n): _CH5["experiments"]["configurations"][str(n)]
                           for n in _FE_CFG["table10"]["configurations"]}}

# Fig. 7's core-shell chains in FE (study `core_shell`, plane-strain composite cylinders)
# where the set names its block: the full set. The chain, striker and zeta are
# config/ch2.yaml's (its `chain` block and `maps.zeta`); the point-mass route on the FE
# calibration reads contact_laws' core-shell family.
_CORE_SHELL = bool(_FE_CFG.get("core_shell"))
if _CORE_SHELL:
    _CORE_SHELL_CFG = {"set": _FE["set"], "core_shell": _FE_CFG["core_shell"],
                       "chain": config["ch2"]["chain"], "zeta": config["ch2"]["maps"]["zeta"]}
_VALUES = (_TABLE7 + (["spheres"] if _SPHERES else [])
           + (["table10"] if _TABLE10 else []) + (["core_shell"] if _CORE_SHELL else []))
# the renderer's first-hump reading beside the others: ch4_hc's threshold
_HUMP = [float(config["ch4_hc"]["chain"]["hump_threshold"])]

target(
    "fe_dynamics",
    title="FE dynamics",
    # one job of most of a minute: after the calibrations and the kernel's warm-up (its
    # point-mass routes use the kernel), before the many short chain studies
    priority=10,
    studies={"chain": _CHAIN,
             **({"switches": _SW_STUDY} if _SWITCHES else {}),
             **({"thickness": Study(_cfg_without("chunks", "cases", *_SWITCH_KEYS),
                                    inputs=["contact_laws/tubes_al6061"])}
                if _THICK else {}),
             **({"spheres": Study(_SPHERES_CFG, func="granular.studies.fe_spheres:spheres")}
                if _SPHERES else {}),
             # its configurations name their materials per part (as in ch5.smk)
             **({"table10": Study(_TABLE10_CFG, func="granular.studies.fe_ch5:table10",
                                  materials={**materials_of(_TABLE10_CFG), **materials_of(
                                      [{"material": c[k]}
                                       for c in _TABLE10_CFG["configurations"].values()
                                       for k in ("launching", "tuning")])})}
                if _TABLE10 else {}),
             **({"core_shell": Study(_CORE_SHELL_CFG,
                                     func="granular.studies.fe_ch2:core_shell",
                                     inputs=["contact_laws/core_shell_ch2"])}
                if _CORE_SHELL else {})},
    figures={"model_error": Figure(["chain"], {"scene": "fe_dynamics", "kind": "numerics"},
                                   subcategory="FE against DEM"),
             # the text's mu(16) where the set is its chain (the full set: 20 tubes)
             **({"mu16": Figure(["chain"], {"scene": "fe_dynamics", "kind": "numerics"},
                                paper=True, subcategory="FE against DEM")} if _MU16 else {}),
             # Table 7's records, tube 16's run maximum and incident peak marked
             **({"thickness": Figure(_TABLE7, {"scene": "fe_dynamics", "kind": "numerics"},
                                     paper=True, args=_HUMP, subcategory="FE against DEM")}
                if _THICK else {}),
             # Table 3's sensor records and the speed against the contact mesh
             **({"spheres": Figure(["spheres"], {"scene": "fe_dynamics", "kind": "numerics"},
                                   paper=True, args=[_T3_REFS], subcategory="FE against DEM")}
                if _SPHERES else {}),
             # Table 10's film-sensor records and the ratio against the contact mesh
             **({"table10": Figure(["table10"], {"scene": "fe_dynamics", "kind": "numerics"},
                                   paper=True, subcategory="FE against DEM")}
                if _TABLE10 else {}),
             # Fig. 7's contact forces and F_m, L_s against the contact mesh
             **({"core_shell": Figure(["core_shell"], {"scene": "fe_dynamics",
                                                       "kind": "numerics"},
                                      paper=True, subcategory="FE against DEM")}
                if _CORE_SHELL else {})},
    tables={"model_error": Table(["chain"], func="model_error_table"),
            **({"switches": Table(["switches"], func="switches_table")} if _SWITCHES
               else {}),
            **({"thickness": Table(_TABLE7, func="thickness_table", paper=True, args=_HUMP)}
               if _THICK else {}),
            **({"spheres": Table(["spheres"], func="spheres_table", paper=True,
                                 args=[_T3_REFS])}
               if _SPHERES else {}),
            **({"table10": Table(["table10"], func="table10_table", paper=True)}
               if _TABLE10 else {}),
            **({"core_shell": Table(["core_shell"], func="core_shell_table", paper=True)}
               if _CORE_SHELL else {})},
    values=(Values(_VALUES, kwargs={"t3": _T3_REFS} if _SPHERES else {})
            if _MU16 or _SPHERES or _TABLE10 or _CORE_SHELL else None),
    paper=(paper_values_of("ch4_hc", "ch3", "ch5", "ch2")
           if _MU16 or _SPHERES or _TABLE10 or _CORE_SHELL else None),
)
