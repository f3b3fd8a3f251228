# Shared machinery: config validation, material tracking, code digests, and the table a
# target fills in (target(), Study, Figure, Table, Values). The rules of every target are
# made from its table by rules/targets.smk, so a target's own .smk file is its table.
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from snakemake.utils import validate

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.base.safety import load_yaml_file, show
from granular.io.digest import code_digest
from granular.io.provenance import config_digest
from granular.scene import build_scene


# ----------------------------------------------------------------------------- config
def _config_error(where, message):
    return WorkflowError(f"config {where}: {message}")


def _check_files_for_duplicate_keys():
    """Every config file as the package reads scenes: bounded, and a key given twice is
    refused (PyYAML, which Snakemake uses, would keep the last one silently)."""
    for path in [*workflow.configfiles]:
        try:
            load_yaml_file(path, "config file")
        except SceneError as exc:
            raise WorkflowError(str(exc)) from None


# YAML 1.1 reads 1.0e9 and 1e-3 as text (its floats need a dot and a signed exponent);
# scenes accept them as numbers, and so does the config
_FLOAT_TEXT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$")


#: the longest list a config may hold: the longest sweep of the full configuration has
#: 21 values (a Chapter 5 map's axis); a list of thousands is a typing slip or a study
#: of days, refused before it starts
MAX_LIST = 1000


def _numbers_and_finite(node, where):
    """The config with every number-like text as a number; refuses NaN and infinity
    (JSON-schema bounds let NaN through, and infinity passes a lower bound) and lists
    longer than MAX_LIST."""
    if isinstance(node, dict):
        return {k: _numbers_and_finite(v, f"{where}.{k}") for k, v in node.items()}
    if isinstance(node, list):
        if len(node) > MAX_LIST:
            raise _config_error(where, f"a list of {len(node)} values; at most {MAX_LIST}")
        return [_numbers_and_finite(v, f"{where}[{i}]") for i, v in enumerate(node)]
    if isinstance(node, str) and _FLOAT_TEXT.match(node.strip()):
        node = float(node)
    if isinstance(node, float) and not math.isfinite(node):
        raise _config_error(where, f"must be a finite number, got {show(node)}")
    return node


def _validate(section, schema, where):
    """JSON-schema validation with a short message (Snakemake's dumps the whole schema)."""
    try:
        validate(section, schema)
    except WorkflowError as exc:
        text = str(exc)
        m = re.search(r"ValidationError: (.*?)\n", text)
        path = re.search(r"On instance(\[.*?\])?:", text)
        key = where + (path.group(1).replace("']['", ".").replace("['", ".").strip("[]'")
                       if path and path.group(1) else "")
        raise _config_error(key, m.group(1) if m else text.splitlines()[0]) from None


_check_files_for_duplicate_keys()
for _key in list(config):
    config[_key] = _numbers_and_finite(config[_key], _key)
_validate(config, "../schemas/config.schema.yaml", "")
for _chapter in CHAPTERS:
    if _chapter not in config:
        raise WorkflowError(f"config/{_chapter}.yaml: no top-level key {_chapter!r}")
    _validate(config[_chapter], f"../schemas/{_chapter}.schema.yaml", _chapter)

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


def check_target(name, module=None):
    """Validate a target's config at parse time, so that a bad entry stops the workflow
    before any job runs, naming the key and its allowed range: every scene it holds,
    then its study module's own ``check_config(cfg, materials, config)`` (indices
    against the chains they index, sweep sizes, cross-field rules)."""
    for path, scene in _scenes(config[name], name):
        try:
            build_scene(scene, MATERIALS)
        except SceneError as exc:
            raise _config_error(path, str(exc)) from None
    check = getattr(module, "check_config", None) if module is not None else None
    if check is not None:
        try:
            check(config[name], MATERIALS, config)
        except SceneError as exc:
            raise _config_error(f"{name}.{exc.key}", exc.message) from None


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
SCRIPTS = Path(workflow.basedir) / "scripts"


def code(func, script):
    """Digest of the package code a rule runs, for ``params``.

    ``func`` is the module (or ``module:function``) the rule calls, ``script`` the glue
    script of workflow/scripts/ that calls it (its own package imports count too). The
    digest covers the module and what it imports from the package, transitively
    (granular.io.digest): editing figures/ch2.py reruns the Chapter 2 renderers only,
    editing the kernel every study. Snakemake itself tracks the glue script.
    """
    key = (func.split(":")[0], script)
    if key not in _DIGESTS:
        _DIGESTS[key] = code_digest(key[0], scripts=(SCRIPTS / f"{script}.py",))
    return _DIGESTS[key]


_DIGESTS = {}  # (module, script) -> digest: a parse asks for the same ones many times


def merged_cfg(chapter, shared, study):
    """A study's config: the chapter's ``shared`` block merged with the study's own."""
    return {shared: config[chapter][shared], **config[chapter][study]}


_PAPER_TABLES = {}  # path -> the parsed table: several targets ask for it
# libyaml's safe loader where PyYAML has it (the same documents, about 10 times faster)
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def paper_values_of(*chapters):
    """``{id: {value, pm}}`` of chapters' entries of config/paper_values.yaml, for the
    figures and tables that set the dissertation's numbers beside the pipeline's.
    Studies never receive them: editing a dissertation number reruns no simulation."""
    path = config["paper_values"]
    if path not in _PAPER_TABLES:
        with open(path) as fh:
            _PAPER_TABLES[path] = yaml.load(fh, Loader=_YAML_LOADER)
    table = _PAPER_TABLES[path]
    return {e["id"]: {"value": e.get("value"), "pm": e.get("pm")}
            for ch in chapters for e in table.get(ch, [])}


# ----------------------------------------------------------------------------- tables
@dataclass
class Study:
    """One dataset of a target, ``results/<target>/<name>.nc``.

    cfg: its config slice (the study function's first argument; default the target's
    block of that name); func: ``module:function`` (default
    ``granular.studies.<target>:<name>``); inputs: datasets it builds on ("study" of the
    same target or "target/study"); materials: the constants it receives (default those
    its cfg names); chunks: run as that many chunk jobs and merged by ``merge``
    (``module:function``) where > 1.
    """

    cfg: object = None
    func: str = ""
    inputs: list = field(default_factory=list)
    materials: dict | None = None
    chunks: int = 1
    merge: str = ""


@dataclass
class Figure:
    """One figure, ``results/figures/<target>/<name>.{png,pdf}``, drawn by ``func``
    (default ``granular.figures.<target>:<name>``) from ``inputs`` (datasets), after
    ``args`` (numbers of the config); ``paper``: it receives the target's paper values.
    ``labels`` of the report (figure, kind: R, R*, S as in INVENTORY.md); its caption
    is workflow/report/<target>/<caption or name>.rst."""

    inputs: list
    labels: dict
    func: str = ""
    paper: bool = False
    args: list = field(default_factory=list)
    caption: str = ""
    subcategory: str = "Figures"


@dataclass
class Table:
    """One table, ``results/tables/<target>/<name>.{csv,md}`` and its report page, made
    by ``func`` (default ``granular.figures.<target>:<name>``) from ``inputs`` after
    ``args``; caption workflow/report/<target>/tables/<name>.rst."""

    inputs: list
    func: str = ""
    paper: bool = False
    args: list = field(default_factory=list)


@dataclass
class Values:
    """The target's numbers for the paper table, ``results/<target>/values.yaml``, from
    ``inputs`` by ``func`` (default ``granular.figures.<target>:values``)."""

    inputs: list
    kwargs: dict = field(default_factory=dict)
    func: str = ""


@dataclass
class Target:
    name: str
    title: str
    studies: dict
    figures: dict
    tables: dict
    values: Values | None
    paper: dict
    #: its studies integrate chains with the kernel; False: they do not (the FE
    #: calibrations), and run first once rule numba_warmup has compiled the kernel
    kernel: bool = True
    #: its study jobs' priority (default 0, or 50 for kernel=False): a target of a few
    #: long jobs starts them before the short ones, so that none is left for the end
    priority: int | None = None

    def study_priority(self) -> int:
        if self.priority is not None:
            return self.priority
        return 0 if self.kernel else 50


#: the flag of the rule that fills numba's cache of the kernel (rules/warmup.smk)
WARMUP = "results/logs/numba_warmup.txt"


#: every target's table, filled by its .smk file through target()
TARGETS = {}


def target(name, *, title, studies, figures=None, tables=None, values=None, paper=None,
           kernel=True, priority=None):
    """Register a target's table (its rules are made by rules/targets.smk)."""
    studies = {k: (v if isinstance(v, Study) else Study(v)) for k, v in studies.items()}
    for s, st in studies.items():
        if st.cfg is None:
            st.cfg = config[name][s]
        st.func = _qualified(st.func or s, f"granular.studies.{name}")
        if st.materials is None:
            st.materials = materials_of(st.cfg)
    TARGETS[name] = Target(name, title, studies, figures or {}, tables or {}, values,
                           paper or {}, kernel, priority)
    # a bare function name is one of the target's figures module
    for items in (figures or {}, tables or {}):
        for k, item in items.items():
            item.func = _qualified(item.func or k, f"granular.figures.{name}")
    if values is not None:
        values.func = _qualified(values.func or "values", f"granular.figures.{name}")


def _qualified(func, module):
    return func if ":" in func else f"{module}:{func}"


def dataset(owner, ref):
    """Path of a dataset named in a table: "study" of ``owner`` or "target/study"."""
    t, _, s = ref.rpartition("/")
    return f"results/{t or owner}/{s}.nc"


# ----------------------------------------------------------------------------- rules
# what the rules of rules/targets.smk and rules/summary.smk ask of the tables
def _study_params(t, name):
    """What a study job receives, and what the datasets it writes must carry."""
    st = TARGETS[t].studies[name]
    return st.cfg, st.materials, code(st.func.split(":")[0], "study")


def expected(path):
    """``{study, config_digest, code_digest}`` a dataset written by a study rule carries
    (scripts/study.py writes them; readers check them, granular.io.dataset.open_study)."""
    t, name = Path(path).parent.name, Path(path).stem
    st = TARGETS[t].studies[name]
    if st.chunks > 1:
        cfg, mats, digest = ({"name": name, "chunks": st.chunks}, {},
                             code(st.merge.split(":")[0], "study"))
    else:
        cfg, mats, digest = _study_params(t, name)
    return {"study": f"{t}/{name}", "config_digest": config_digest(cfg, mats),
            "code_digest": digest}


# report() of Snakemake, under a name its parser does not take for the report: keyword
_report = report


def _inputs_of(t, refs):
    return [dataset(t, r) for r in refs]


def _producers():
    """Every job of a full build as ``{job: (benchmark file, [jobs it waits for])}``: the
    graph the timing page finds the critical path in."""
    jobs = {}

    def producer(path):
        t, name = Path(path).parent.name, Path(path).stem
        return f"{t}_merge/{name}" if TARGETS[t].studies[name].chunks > 1 else \
            f"{t}_study/{name}"

    jobs["numba_warmup/warmup"] = []
    for t in TARGETS.values():
        for s, st in t.studies.items():
            deps = [producer(p) for p in _inputs_of(t.name, st.inputs)]
            if st.chunks > 1:
                chunks = [f"{t.name}_chunk/{s}.{k}" for k in range(st.chunks)]
                for c in chunks:
                    jobs[c] = deps
                jobs[f"{t.name}_merge/{s}"] = chunks
            else:
                jobs[f"{t.name}_study/{s}"] = deps
        if rules_exist(f"{t.name}_render"):
            paths = sorted({p for r in (*t.figures.values(), *t.tables.values(),
                                        *([t.values] if t.values else []))
                            for p in _inputs_of(t.name, r.inputs)})
            jobs[f"{t.name}_render/render"] = [producer(p) for p in paths]
    jobs["summary/summary"] = [producer(p) for p in STUDY_DATASETS] + [
        f"{t.name}_render/render" for t in TARGETS.values() if t.values is not None]
    return {j: (f"results/benchmarks/{j}.tsv", deps) for j, deps in jobs.items()}


def rules_exist(name):
    return hasattr(rules, name)
