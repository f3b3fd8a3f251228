# Chapter 4.2 (Zhang sec. 4.2, App. L): the kirigami lantern chain, reduced model:
# Figs. 33(c), 34(b, c), 35-38, 39(d), 40, 66; the sensitivity of the transmission to
# the measurement choices; the numerical checks.
from granular.studies import ch4_kirigami as _ch4k

check_target("ch4_kirigami", _ch4k)

_CH4K = ["energy", "cells", "petals", "hinges", "repeat", "sensitivity"]


def _fig(inputs, label):
    return Figure(inputs, {"figure": label, "kind": "R*"})


target(
    "ch4_kirigami",
    title="Chapter 4.2",
    studies={s: Study(merged_cfg("ch4_kirigami", "model", s),
                      materials=materials_of(config["ch4_kirigami"]["model"]))
             for s in _CH4K},
    figures={
        "fig33c": _fig(["energy"], "Fig. 33(c)"), "fig34": _fig(["energy"], "Fig. 34(b, c)"),
        "fig35": _fig(["energy"], "Fig. 35"), "fig36": _fig(["energy"], "Fig. 36"),
        "fig37": _fig(["cells"], "Fig. 37"), "fig38": _fig(["petals"], "Fig. 38"),
        "fig39d": _fig(["hinges"], "Fig. 39(d)"), "fig40": _fig(["hinges"], "Fig. 40"),
        "fig66": _fig(["repeat"], "Fig. 66"),
    },
    tables={"sensitivity": Table(["sensitivity"], func="table_sensitivity"),
            "checks": Table(_CH4K, func="table_checks")},
    values=Values(_CH4K),
)
