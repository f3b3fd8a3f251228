"""Digests of the package code a pipeline rule runs, for Snakemake ``params``.

Snakemake reruns a job when its params change. A rule that runs a package function
carries :func:`code_digest` of that function's module and of everything the module
imports from the package, transitively; so editing ``figures/ch2.py`` reruns the jobs
that run Chapter 2's renderers and nothing else, and editing the kernel reruns every
study (each study module imports the integrator, which imports the kernel).

Imports are found by parsing the source (:mod:`ast`), never by importing it, so a
digest is cheap enough to compute for every rule when the workflow is parsed. What a
parse found is kept on disk, keyed by the file's content (``__pycache__/`` of the
package, :data:`SCAN_CACHE`), so that each parse of the workflow (every ``snakemake``
call, dry runs included) parses only the files that changed. Both
``import granular.x`` / ``from granular.x import y`` and relative imports are
followed, including imports inside functions (deferred imports run the same code).
The parent packages' ``__init__`` modules are part of a module's closure, as Python
executes them on import.
"""

from __future__ import annotations

import ast
import contextlib
import hashlib
import inspect
import json
import os
import sys
import tempfile
from functools import lru_cache
from pathlib import Path

__all__ = ["PACKAGE", "SCAN_CACHE", "code_digest", "module_closure", "module_file"]

PACKAGE = "granular"
_ROOT = Path(__file__).resolve().parents[1]  # .../src/granular
#: The imports found in each scanned file, by a hash of the file's name and content
#: and of the scanner's own code: ``{key: [module, ...]}``. Only a cache: a missing,
#: unreadable or unwritable file means parsing again, never a different digest.
SCAN_CACHE = _ROOT / "__pycache__" / "granular-digest-imports.json"
#: entries kept in SCAN_CACHE (the package and the workflow's scripts are about 120
#: files; the entries written longest ago are dropped first)
_SCAN_CACHE_SIZE = 2000
_scans: dict[str, list[str]] | None = None
_new_scans = 0


def module_file(name: str, root: Path = _ROOT) -> Path | None:
    """Source file of a package module, or None when ``name`` is not a module of it.

    Parameters
    ----------
    name : str
        Dotted module name, e.g. ``granular.studies.ch1``.
    root : Path
        Directory of the package (``.../granular``).
    """
    parts = name.split(".")
    if parts[0] != PACKAGE:
        return None
    base = root.joinpath(*parts[1:])
    for cand in (base.with_suffix(".py"), base / "__init__.py"):
        if cand.is_file():
            return cand
    return None


def _parents(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts))]


def _imports(path: Path, name: str) -> frozenset[str]:
    """Package modules named by the import statements of one source file."""
    st = path.stat()
    return _parse_imports(str(path), name, st.st_mtime_ns, st.st_size)


def _scan_cache() -> dict[str, list[str]]:
    global _scans
    if _scans is None:
        try:
            data = json.loads(SCAN_CACHE.read_text())
            ok = isinstance(data, dict) and all(
                isinstance(v, list) and all(isinstance(m, str) for m in v)
                for v in data.values())
            _scans = data if ok else {}
        except (OSError, ValueError):
            _scans = {}
    return _scans


def _save_scans() -> None:
    """Write the scans made by this process into :data:`SCAN_CACHE` (atomically: a
    concurrent parse reads the old file or the new one; if two write, one's new
    entries are lost, and parsed again next time)."""
    global _new_scans
    if not _new_scans:
        return
    scans = _scan_cache()
    keep = dict(list(scans.items())[-_SCAN_CACHE_SIZE:])
    tmp = None
    try:
        SCAN_CACHE.parent.mkdir(exist_ok=True)
        # a unique name (parses on two hosts sharing the folder may have one pid)
        fd, tmp = tempfile.mkstemp(prefix=f".{SCAN_CACHE.name}.", suffix=".tmp",
                                   dir=SCAN_CACHE.parent)
        with os.fdopen(fd, "w") as fh:
            fh.write(json.dumps(keep, separators=(",", ":")))
        os.replace(tmp, SCAN_CACHE)
    except OSError:
        # a read-only install, a full disk: parse again next time
        if tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
    _new_scans = 0


@lru_cache(maxsize=1)
def _scanner() -> str:
    """Hash of the scanner's own code: a scan cached by another version of it is not
    used."""
    return hashlib.sha256((inspect.getsource(_scan) + PACKAGE).encode()).hexdigest()[:16]


@lru_cache(maxsize=1024)
def _parse_imports(path_str: str, name: str, _mtime: int, _size: int) -> frozenset[str]:
    # cached per file version: a workflow asks for the same modules many times
    global _new_scans
    path = Path(path_str)
    text = path.read_bytes()
    key = hashlib.sha256(f"{sys.version_info[:2]}\0{_scanner()}\0{name}\0{path.name}\0"
                         .encode() + text).hexdigest()
    scans = _scan_cache()
    if key in scans:
        return frozenset(scans[key])
    found = _scan(text, path_str, name, path.name == "__init__.py")
    scans[key] = sorted(found)
    _new_scans += 1
    return found


def _scan(text: bytes, filename: str, name: str, is_pkg: bool) -> frozenset[str]:
    """Package modules named by the import statements of one source text."""
    tree = ast.parse(text, filename=filename)
    here = name.split(".") if is_pkg else name.split(".")[:-1]
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                keep = len(here) - (node.level - 1)
                if keep <= 0:
                    continue
                base = ".".join(here[:keep] + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            found.add(base)
            # ``from pkg import sub`` names a submodule when pkg/sub exists
            found.update(f"{base}.{a.name}" for a in node.names if a.name != "*")
    return frozenset(m for m in found if m.split(".")[0] == PACKAGE)


def _closure(names: tuple[str, ...], root: Path) -> tuple[tuple[str, str], ...]:
    seen: dict[str, Path] = {}
    todo = list(names)
    while todo:
        mod = todo.pop()
        if mod in seen:
            continue
        path = module_file(mod, root)
        if path is None:
            continue  # an attribute (function, class), not a module
        seen[mod] = path
        todo.extend(_parents(mod))
        todo.extend(_imports(path, mod))
    return tuple(sorted((m, str(p)) for m, p in seen.items()))


def module_closure(*modules: str, scripts: tuple[str | Path, ...] = (),
                   root: Path = _ROOT) -> dict[str, Path]:
    """Every package module that running ``modules`` (and ``scripts``) executes.

    Parameters
    ----------
    *modules : str
        Dotted module names, or ``module:function`` (the function part is ignored).
    scripts : tuple of str or Path
        Files outside the package (e.g. the workflow's glue scripts) whose package
        imports are followed too; the scripts themselves are not part of the result.
    root : Path
        Directory of the package.

    Returns
    -------
    dict of str to Path
        Module name -> source file, sorted by name.

    Raises
    ------
    ValueError
        A named module is not part of the package.
    """
    names = [m.split(":")[0] for m in modules]
    for m in names:
        if module_file(m, root) is None:
            raise ValueError(f"{m!r} is not a module of the {PACKAGE} package under {root}")
    for s in scripts:
        names.extend(sorted(_imports(Path(s), "__script__")))
    closure = {m: Path(p) for m, p in _closure(tuple(sorted(set(names))), root)}
    _save_scans()
    return closure


def code_digest(*modules: str, scripts: tuple[str | Path, ...] = (),
                root: Path = _ROOT) -> str:
    """SHA-256 (first 16 hex digits) of the source of :func:`module_closure`.

    The digest covers module names and file contents (not paths or times), so it is
    the same in every clone of one commit and changes with any edit of a module the
    rule runs, comments included.
    """
    h = hashlib.sha256()
    for name, path in module_closure(*modules, scripts=scripts, root=root).items():
        h.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:16]
