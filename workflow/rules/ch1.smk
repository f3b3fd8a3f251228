# Chapter 1 (Zhang sec. 1): Nesterenko solitary waves (Fig. 1(b)), the DEM's speed and
# width against the long-wave theory for four contact exponents (added), and damped
# shock-like waves (Fig. 4(a)).
from granular.studies import ch1 as _ch1

check_target("ch1", _ch1)

target(
    "ch1",
    title="Chapter 1",
    studies={"solitary": Study(), "speed_sweep": Study(), "shock": Study()},
    figures={
        "fig1b": Figure(["solitary"], {"figure": "Fig. 01(b)", "kind": "R"}),
        "fig4a": Figure(["shock"], {"figure": "Fig. 04(a)", "kind": "R"}),
        "speed_width": Figure(["speed_sweep"], {"figure": "speed and width (added)",
                                                "kind": "R"}, func="fig_speed_width"),
    },
    tables={"speed_width": Table(["speed_sweep"], func="table_speed_width")},
    values=Values(["solitary", "speed_sweep", "shock"]),
)
