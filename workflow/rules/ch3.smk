# Chapter 3 (Zhang sec. 3.1-3.2, App. D-F): equivalent systems of Hertzian sphere
# chains: Tables 3-5, Figs. 16, 18, 20, 22, 56, 57, 59, 60, and the equivalence errors.
from granular.studies import ch3 as _ch3

check_target("ch3", _ch3)


def _fig(inputs, label, kind="R", **kw):
    return Figure(inputs, {"figure": label, "kind": kind}, **kw)


target(
    "ch3",
    title="Chapter 3",
    studies={"sensor": Study(), "groups": Study(), "decay": Study()},
    figures={
        "fig16": _fig(["sensor"], "Fig. 16", "S", paper=True),
        "fig18": _fig(["groups", "sensor"], "Fig. 18"),
        "fig20": _fig(["groups"], "Fig. 20"),
        "fig22": _fig(["groups"], "Fig. 22"),
        "fig56": _fig(["sensor"], "Fig. 56"),
        "fig57": _fig(["decay"], "Fig. 57"),
        "fig59": _fig(["decay"], "Fig. 59"),
        "fig60": _fig(["groups"], "Fig. 60"),
    },
    # the dissertation's numbers enter here, beside the DEM's (never in a study)
    tables={"table3": Table(["sensor"], paper=True), "table4": Table(["sensor"], paper=True),
            "table5": Table(["sensor"], paper=True),
            "groups": Table(["groups"], func="table_groups")},
    values=Values(["sensor", "groups", "decay"]),
    paper=paper_values_of("ch3"),
)
