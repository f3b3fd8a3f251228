# Contact laws from plane-strain mechanics (granular.mechanics): one dataset per family
# of config/contact_laws.yaml (hollow tubes, core-shell, sandwich), an input of the
# chain studies that use it; Figs. 24(a), 28 and a Fig. 54 analogue; the fitted laws
# and the mesh study as tables.
from granular.studies import contact_laws as _cl

check_target("contact_laws", _cl)

_CL = config["contact_laws"]
_FUNC = {"tube": "tubes", "core_shell": "composites", "sandwich": "composites"}


def _family(f):
    # a family's config: its block with the shared mesh settings; a tube family with
    # `chunks` runs as that many jobs, each a share of its R/t values, then merged
    cfg = {**_CL["families"][f], "mesh": _CL["mesh"]}
    func = f"granular.studies.contact_laws:{_FUNC[cfg['kind']]}"
    n = int(cfg.pop("chunks", 1))
    if n == 1:
        return Study(cfg, func=func)
    return Study([{**cfg, "chunk": k, "chunks": n} for k in range(n)], func=func, chunks=n,
                 merge="granular.studies.contact_laws:merge_tubes")


def _fig(inputs, name):
    return Figure(inputs, {"figure": name, "kind": "R"}, paper=True)


target(
    "contact_laws",
    title="Contact laws",
    # the FE calibrations: they run while the kernel is compiled for the others
    kernel=False,
    studies={**{f: _family(f) for f in _CL["families"]},
             "mesh_study": Study({**_CL["mesh_study"], "mesh": _CL["mesh"]})},
    figures={"fig24a": _fig(["tubes_al6061", "tubes_al6061_boxed"], "fig24a"),
             "fig28": _fig(["tubes_al6061"], "fig28"),
             "fig54m": _fig(["core_shell_ch2"], "fig54m")},
    tables={
        **{f: Table([f], func="table_tubes" if _CL["families"][f]["kind"] == "tube"
                    else "table_composites") for f in _CL["families"]},
        "mesh_study": Table(["mesh_study"], func="table_mesh"),
        "box": Table(["tubes_al6061_boxed", "tubes_al6061"], func="table_box", paper=True),
    },
    values=Values(["tubes_al6061", "core_shell_ch2", "tubes_al6061_boxed"]),
    paper=paper_values_of("ch4_hc", "ch2"),
)
