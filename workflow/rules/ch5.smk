# Chapter 5 (Zhang ch. 5): mass, modulus and thickness mismatch, coupled strategies,
# two-layer chains and the Ashby map. Every map is a batch of small chains, split into
# chunk jobs where its config asks; the hollow chains read the brass tube calibrations
# of the contact_laws target.
import yaml

from granular.studies import ch5 as _ch5

check_target("ch5", _ch5)

_CH5 = config["ch5"]
_BRASS = ["contact_laws/tubes_brass", "contact_laws/tubes_brass_thin",
          "contact_laws/tubes_brass_solid_outer"]
_CHUNKS = {m: int(spec.get("chunks", _CH5["chain"]["chunks"]))
           for m, spec in _CH5["maps"].items()}


def _map(m):
    """A map's study: its chunks' configs (the chain, the map's axes, which share of the
    members each chunk runs), merged by ch5.merge where there is more than one."""
    chunks = [{"chain": _CH5["chain"], "name": m, "chunk": k, "chunks": _CHUNKS[m],
               **{key: v for key, v in _CH5["maps"][m].items() if key != "chunks"}}
              for k in range(_CHUNKS[m])]
    inputs = _BRASS if "r_over_t" in _CH5["maps"][m] else []
    if len(chunks) == 1:
        return Study(chunks[0], func="granular.studies.ch5:sweep", inputs=inputs,
                     materials=materials_of(_CH5["chain"]))
    return Study(chunks, func="granular.studies.ch5:sweep", inputs=inputs,
                 materials=materials_of(_CH5["chain"]), chunks=len(chunks),
                 merge="granular.studies.ch5:merge")


_EXP = merged_cfg("ch5", "chain", "experiments")
# the experiments name their materials per part
_EXP_MATS = {**materials_of(_EXP), **materials_of(
    [{"material": c[k]} for c in _CH5["experiments"]["configurations"].values()
     for k in ("launching", "tuning")])}
# material classes of the Ashby map (Fig. 52), each row with its source
with open(_CH5["ashby_classes"]) as _fh:
    _CLASSES = yaml.load(_fh, Loader=_YAML_LOADER)["ashby_classes"]


def _fig(inputs, number, kind="R", **kw):
    return Figure(inputs, {"figure": f"Fig. {number}", "kind": kind}, **kw)


target(
    "ch5",
    title="Chapter 5",
    studies={
        **{m: _map(m) for m in _CH5["maps"]},
        "examples": Study(merged_cfg("ch5", "chain", "examples"), inputs=_BRASS),
        "striker": Study(merged_cfg("ch5", "chain", "striker"), inputs=_BRASS),
        "experiments": Study(_EXP, inputs=["contact_laws/tubes_steel_ch5",
                                           "contact_laws/tubes_al_ch5",
                                           "contact_laws/tubes_al_ch5_solid_outer"],
                             materials=_EXP_MATS),
    },
    figures={
        "fig43": _fig(["experiments"], 43, "S"),
        "fig44": _fig(["examples", "mass"], 44, paper=True),
        "fig45": _fig(["examples", "modulus"], 45, paper=True),
        "fig46": _fig(["examples", "thickness", "thickness_solid", "mass"], 46, paper=True),
        "fig47": _fig(["mass_modulus", "mass_thickness", "modulus_thickness"], 47),
        "fig48": _fig(["examples", "type2", "type2_solid"], 48, paper=True),
        "fig49": _fig(["examples"], 49),
        "fig50": _fig(["two_mass", "two_modulus", "two_thickness"], 50),
        "fig51": _fig(["two_mass_modulus", "two_mass_thickness", "two_modulus_thickness"],
                      51, paper=True),
        "fig52": _fig(["ashby"], 52, args=[_CLASSES]),
    },
    tables={
        "table9": Table([], args=[_CH5["experiments"], _EXP_MATS]),
        "table10": Table(["experiments"], paper=True),
        "readings": Table(["examples", "thickness", "thickness_solid", "type2", "type2_solid",
                           "experiments"], func="table_readings", paper=True),
        "striker": Table(["striker"], func="table_striker", paper=True),
        "batches": Table(list(_CH5["maps"]), func="table_batches"),
        "summary": Table(["mass", "modulus", "thickness", "type2", "two_mass_modulus",
                          "two_mass_thickness", "two_modulus_thickness", "striker"],
                         func="table_summary", paper=True),
    },
    values=Values(["mass", "modulus", "thickness", "type2", "thickness_solid", "type2_solid",
                   "two_mass", "two_modulus",
                   "two_mass_modulus", "two_mass_thickness", "two_modulus_thickness", "ashby",
                   "examples", "striker", "experiments"], kwargs={"classes": _CLASSES}),
    paper=paper_values_of("ch5"),
)
