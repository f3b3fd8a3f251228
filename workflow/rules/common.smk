# Shared helpers: config validation, material tracking, and the chapter registry.
from pathlib import Path

import yaml

from snakemake.utils import validate

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.io.digest import code_digest
from granular.scene import build_scene
from granular.studies.checks import check_indices

validate(config, "../schemas/config.schema.yaml")
for _chapter in CHAPTERS:
    if _chapter not in config:
        raise WorkflowError(f"config/{_chapter}.yaml: no top-level key {_chapter!r}")
    validate(config[_chapter], f"../schemas/{_chapter}.schema.yaml")

# The material table named by the config. Studies get the constants of the materials
# they use through their params (materials_of), never through the environment.
MATERIALS = load_materials(config["materials"])


def _scenes(node, path):
    """Yield (key path, scene mapping) for every scene in a config slice."""
    if isinstance(node, dict):
        for key, val in node.items():
            if key in ("scene", "base") and isinstance(val, dict):
                yield f"{path}.{key}", val
            else:
                yield from _scenes(val, f"{path}.{key}")
    elif isinstance(node, list):
        for i, val in enumerate(node):
            yield from _scenes(val, f"{path}[{i}]")


def check_scenes(chapter):
    """Validate every scene of a chapter at parse time: a bad entry stops the workflow
    before any job runs, with the key and the allowed range."""
    for path, scene in _scenes(config[chapter], chapter):
        try:
            build_scene(scene, MATERIALS)
        except SceneError as exc:
            raise WorkflowError(f"config {path}: {exc}") from None
    # indices (probes, sensors, recorded contacts) against the chain they index
    check_indices(chapter, config[chapter], WorkflowError)


def materials_of(node):
    """Constants of the named materials a config slice uses, for ``params``: editing a
    material reruns exactly the rules whose scenes use it."""
    used = {}

    def walk(x):
        if isinstance(x, dict):
            for k, v in x.items():
                if k == "material" and isinstance(v, str) and v in MATERIALS:
                    m = MATERIALS[v]
                    used[v] = {"E": m.E, "rho": m.rho, "nu": m.nu}
                else:
                    walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(node)
    return dict(sorted(used.items()))


# The software environment of every rule (pip dependencies of the package), for
# `--software-deployment-method conda`; paths in rules are relative to their .smk file.
ENV = "../envs/granular.yaml"
SCRIPTS = Path(workflow.basedir) / "workflow" / "scripts"


def code(func, script):
    """Digest of the package code a rule runs, for ``params``.

    ``func`` is the ``module:function`` the rule calls, ``script`` the glue script of
    workflow/scripts/ that calls it (its own package imports count too). The digest
    covers the module and what it imports from the package, transitively
    (granular.io.digest): editing figures/ch2.py reruns the Chapter 2 renderers only,
    editing the kernel every study. Snakemake itself tracks the glue script.
    """
    return code_digest(func, scripts=(SCRIPTS / f"{script}.py",))


def merged_cfg(chapter, shared, study):
    """A study's params: the chapter's ``shared`` block merged with the study's own."""
    return {shared: config[chapter][shared], **config[chapter][study]}


def paper_values_of(chapter):
    """``{id: {value, pm}}`` of one chapter's entries of config/paper_values.yaml, for
    the rules that set the dissertation's numbers beside the pipeline's (tables,
    figure annotations). Studies never receive them: editing a dissertation number
    reruns no simulation."""
    with open(config["paper_values"]) as fh:
        entries = yaml.safe_load(fh).get(chapter, [])
    return {e["id"]: {"value": e.get("value"), "pm": e.get("pm")} for e in entries}


# Filled by the chapters: every values file (for the paper-vs-pipeline table), every
# study dataset (for the report's numerics page) and every table "chN/<name>" of
# results/tables/ that the report shows (rule report_table, workflow/rules/report.smk).
CHAPTER_VALUES = []
STUDY_DATASETS = []
REPORT_TABLES = []
# report category of each target not named chN (its figures' and tables' section)
TARGET_TITLES = {}
