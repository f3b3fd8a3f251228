# Shared helpers: config validation, material tracking, and the chapter registry.
import os
from pathlib import Path

from snakemake.utils import validate

from granular.core.errors import SceneError
from granular.core.materials import load_materials
from granular.scene import build_scene

validate(config, "../schemas/config.schema.yaml")
for _chapter in [k for k in config if k.startswith("ch")]:
    validate(config[_chapter], f"../schemas/{_chapter}.schema.yaml")

# The package reads the material table named by the config.
os.environ["GRANULAR_MATERIALS"] = str(Path(config["materials"]).resolve())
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
    __import__("granular.studies.checks", fromlist=["_"]).check_indices(chapter, config[chapter], WorkflowError)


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


# Every chapter's values file, for the paper-vs-pipeline table.
CHAPTER_VALUES = []
