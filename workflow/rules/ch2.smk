# Chapter 2 (Zhang sec. 2.1-2.3, App. A-B): composite (core-shell and sandwich)
# cylinders. Every study gets the shared `chain` block merged with its own block.
from granular.studies import ch2 as _ch2

check_target("ch2", _ch2)

_CH2 = ["references", "validation", "maps", "core_shell_sweep", "sandwich_sweep",
        "core_shell_layers", "sandwich_layers", "static"]


def _fig(inputs, number, kind, **kw):
    # zero-padded: the report sorts labels as text
    return Figure(inputs, {"figure": f"Fig. {number:02d}", "kind": kind}, **kw)


target(
    "ch2",
    title="Chapter 2",
    studies={
        **{s: Study(merged_cfg("ch2", "chain", s)) for s in _CH2},
        # Fig. 8 with the contact laws of the plane-strain FE calibration, and the
        # Table 1 pair
        # every number of the chapter with the contact laws of the plane-strain FE
        # calibrations (Fig. 8, Table 1, Fig. 7's chains, particle 1's compression,
        # Fig. 11)
        "mechanics": Study({**merged_cfg("ch2", "chain", "mechanics"),
                            "validation": config["ch2"]["validation"],
                            "maps": config["ch2"]["maps"],
                            "zeta_star": config["ch2"]["sandwich_sweep"]["zeta_star"]},
                           inputs=["contact_laws/core_shell_ch2",
                                   "contact_laws/sandwich_ch2"]),
    },
    figures={
        "fig6": _fig(["validation"], 6, "S"), "fig7": _fig(["maps"], 7, "R"),
        "fig8": _fig(["core_shell_sweep"], 8, "R"),
        "fig9": _fig(["core_shell_layers"], 9, "R*"),
        "fig10": _fig(["core_shell_layers"], 10, "R*"),
        "fig11": _fig(["sandwich_sweep"], 11, "R"),
        "fig12": _fig(["sandwich_layers"], 12, "R*"),
        "fig13": _fig(["sandwich_layers"], 13, "R*"),
        "fig53": _fig(["validation"], 53, "S"), "fig54": _fig(["static"], 54, "R"),
        "fig8m": Figure(["mechanics", "core_shell_sweep"], {"figure": "Fig. 08m", "kind": "R"}),
    },
    tables={
        "table1": Table([], args=[config["ch2"]["validation"]["table1"]]),
        "speed_definitions": Table(["references"], func="table_speed_definitions"),
    },
    values=Values(["references", "validation", "maps", "core_shell_sweep", "sandwich_sweep",
                   "core_shell_layers", "static", "mechanics"]),
)
