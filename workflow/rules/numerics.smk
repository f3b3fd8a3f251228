# Numerics: the work-precision study of one representative scene per chapter. Per
# scene: a dataset of error against CPU time for every method and the chapter's
# default, and a figure; over all scenes: the cheapest method per accuracy target and
# the fitted orders of the fixed-step methods.
from granular.studies import numerics as _num

check_target("numerics", _num)

_NUM = config["numerics"]


def _scene(name):
    # the scene's entry with the chapter blocks it runs filled in from the chapter's
    # own config (a hollow-cylinder scene: ch4_hc's `chain`; a kirigami scene:
    # ch4_kirigami's `model`; a Chapter 5 map batch: ch5's `chain`), so that the scene
    # is the chapter's model and editing it reruns the scene; its sweeps (its own or
    # the shared ones), the reference and the timing repeats
    entry = _num.filled_entry(_NUM["scenes"][name], config)
    cal = entry["hollow"]["calibration"] if "hollow" in entry else None
    return Study({"name": name, "entry": entry,
                  "methods": _NUM["scenes"][name].get("methods", _NUM["methods"]),
                  "reference": _NUM["reference"], "repeat": _NUM["repeat"]},
                 func="granular.studies.numerics:work_precision",
                 inputs=[f"contact_laws/{cal}"] if cal else [],
                 materials=materials_of(entry))


target(
    "numerics",
    title="Numerics",
    studies={s: _scene(s) for s in _NUM["scenes"]},
    figures={s: Figure([s], {"scene": s, "kind": "numerics"}, func="figure",
                       caption="work_precision", subcategory="Work-precision")
             for s in _NUM["scenes"]},
    tables={"cheapest": Table(list(_NUM["scenes"])), "orders": Table(list(_NUM["scenes"]))},
)
