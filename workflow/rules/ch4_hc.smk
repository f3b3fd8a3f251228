# Chapter 4.1 (Zhang sec. 4.1, App. I-K): hollow-cylinder chains. Every study reads the
# tube calibration of the contact_laws target and runs the FE curve and its power fit.
import math

from granular.studies import ch4_hc as _ch4_hc

check_target("ch4_hc", _ch4_hc)

_CH4 = ["velocity", "mass_ratio", "thickness", "length", "text_exponent", "readings",
        "validation", "stress", "gravity"]
_CH4_MAT = MATERIALS[config["ch4_hc"]["chain"]["material"]]


def _fig(inputs, label, kind="R", **kw):
    return Figure(inputs, {"figure": f"Fig. {label}", "kind": kind}, **kw)


target(
    "ch4_hc",
    title="Chapter 4.1",
    studies={s: Study(merged_cfg("ch4_hc", "chain", s), inputs=["contact_laws/tubes_al6061"]
                      + (["contact_laws/tubes_al6061_boxed"] if s == "readings" else []))
             for s in _CH4},
    figures={
        "fig24cd": _fig(["velocity"], "24cd"), "fig25b": _fig(["velocity"], "25b", paper=True),
        "fig26": _fig(["velocity"], "26"), "fig27": _fig(["mass_ratio"], "27"),
        "fig29": _fig(["thickness"], "29"), "fig30": _fig(["thickness"], "30"),
        "fig31": _fig(["length"], "31", paper=True), "fig65": _fig(["velocity"], "65"),
        "fig24b": _fig(["validation"], "24b", "S"),
        "fig64b": _fig(["stress"], "64b", paper=True), "fig63": _fig(["gravity"], "63"),
    },
    tables={
        "table6": Table(["mass_ratio", "readings"], paper=True),
        "table7": Table(["thickness", "readings"], paper=True),
        "table8": Table(["length", "readings"], paper=True),
        "mu16": Table(["velocity", "readings"], func="table_mu16", paper=True),
        "impactors": Table(["velocity", "mass_ratio", "thickness", "length", "readings"],
                           func="table_impactors", paper=True),
        "laws": Table(["velocity", "mass_ratio", "thickness", "text_exponent"],
                      func="table_laws"),
        "trends": Table(["velocity", "mass_ratio", "thickness", "length", "readings"],
                        func="table_trends"),
    },
    # every study with a paper id (gravity has none); V_Y = Y / sqrt(E rho) (sec.
    # 4.1.3.1) from the material and the calibration's yield stress
    values=Values(["velocity", "mass_ratio", "thickness", "length", "text_exponent",
                   "readings", "validation", "stress"], kwargs={
        "yield_velocity": float(config["contact_laws"]["families"]["tubes_al6061"][
            "yield_stress"]) / math.sqrt(_CH4_MAT.E * _CH4_MAT.rho),
        "spread_max": config["ch4_hc"]["velocity"]["speed_spread_max"]}),
    paper=paper_values_of("ch4_hc"),
)
