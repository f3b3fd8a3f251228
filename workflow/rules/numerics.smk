# Numerics: the work-precision study of one representative scene per chapter. Per
# scene: a dataset of error against CPU time for every method and the chapter's
# default, and a figure; over all scenes: the cheapest method per accuracy target and
# the fitted orders of the fixed-step methods. Besides them (issue 24): the default's
# speed-up over scipy and LAMMPS at equal error against chain length, on the Hertz
# scene scaled to `ratio_vs_n.counts` particles (a dataset, a figure and a table).
from granular.studies import numerics as _num

check_target("numerics", _num)

_NUM = config["numerics"]
# what every scene's study takes besides its entry: timing and the scipy budget
_TIMING = {k: _NUM[k] for k in ("repeat", "long_call") if k in _NUM}


def _scene(name):
    # the scene's entry with the chapter blocks it runs filled in from the chapter's
    # own config (a hollow-cylinder scene: ch4_hc's `chain`; a kirigami scene:
    # ch4_kirigami's `model`; a Chapter 5 map batch: ch5's `chain`), so that the scene
    # is the chapter's model and editing it reruns the scene; its sweeps (its own or
    # the shared ones), the reference, the timing repeats and the CPU budget of a scipy
    # point (its own or the shared one)
    own = _NUM["scenes"][name]
    entry = _num.filled_entry({k: v for k, v in own.items() if k != "budget"}, config)
    cal = entry["hollow"]["calibration"] if "hollow" in entry else None
    budget = own.get("budget", _NUM.get("budget"))
    return Study({"name": name, "entry": entry, "methods": own.get("methods", _NUM["methods"]),
                  "reference": _NUM["reference"], **_TIMING,
                  **({"budget": budget} if budget is not None else {})},
                 func="granular.studies.numerics:work_precision",
                 inputs=[f"contact_laws/{cal}"] if cal else [],
                 materials=materials_of(entry))


def _ratio():
    r = _NUM["ratio_vs_n"]
    entry = _NUM["scenes"][r["scene"]]
    cfg = {"entry": {k: v for k, v in entry.items() if k != "budget"},
           "counts": r["counts"], "scipy": r["scipy"], "reference": _NUM["reference"],
           **_TIMING, **({"budget": r["budget"]} if "budget" in r else {})}
    return Study(cfg, func="granular.studies.numerics:ratio_vs_n",
                 materials=materials_of(entry))


target(
    "numerics",
    title="Numerics",
    studies={**{s: _scene(s) for s in _NUM["scenes"]}, "ratio_vs_n": _ratio()},
    figures={**{s: Figure([s], {"scene": s, "kind": "numerics"}, func="figure",
                          caption="work_precision", subcategory="Work-precision")
                for s in _NUM["scenes"]},
             "ratio_vs_n": Figure(["ratio_vs_n"], {"scene": "ratio_vs_n", "kind": "numerics"},
                                  func="ratio_vs_n", caption="ratio_vs_n",
                                  subcategory="Work-precision")},
    tables={"cheapest": Table(list(_NUM["scenes"])), "orders": Table(list(_NUM["scenes"])),
            "ratio_vs_n": Table(["ratio_vs_n"], func="ratio_table")},
)
