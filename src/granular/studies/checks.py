"""Parse-time checks of the indices in a chapter's config against the chains they index.

A study's probes, sensors and recorded contacts are plain numbers in
``config/<chapter>.yaml``; a number beyond the chain would only fail after the study
has simulated (a ``KeyError`` in ``xarray.sel``). :func:`check_indices` checks them
against the chain size the config implies, before any job runs (called from
``check_scenes`` in ``workflow/rules/common.smk``). One function per chapter; each
raises :class:`~granular.base.errors.SceneError` naming the key and the allowed range.

Numbering (README): particles 1..N, contact k joins bodies k and k+1, contact 0 the
striker or piston, contact N the wall (when there is one).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from granular.base.errors import SceneError
from granular.base.safety import show

__all__ = ["check_indices", "check_ch1", "check_ch2", "check_ch3", "CHECKS"]


def _n_particles(scene: Any) -> int | None:
    """Particles of a scene mapping (None when it cannot tell: the scene checks report)."""
    try:
        return sum(int(g["count"]) for g in scene["particles"])
    except (KeyError, TypeError, ValueError):
        return None


def _study(cfg: dict, study: str, key: str) -> tuple[dict, dict, int | None]:
    """A study block, its ``base`` scene and the scene's particle count (None when the
    block has no ``key`` or the count cannot be told)."""
    block = cfg.get(study)
    if not isinstance(block, dict) or key not in block:
        return {}, {}, None
    base = block.get("base", {})
    return block, base, _n_particles(base)


def _n_contacts(scene: Any, n: int) -> int:
    end = scene.get("end") if isinstance(scene, dict) else None
    wall = isinstance(end, dict) and end.get("type") == "wall"
    return n + 1 if wall else n


def _ints(x: Any, key: str, count: int | None = None) -> list[int]:
    if not isinstance(x, list) or (count is not None and len(x) != count) or not x:
        what = f"a list of {count} integers" if count else "a non-empty list of integers"
        raise SceneError(key, f"must be {what}, got {show(x)}")
    out = []
    for k, v in enumerate(x):
        if isinstance(v, bool) or not isinstance(v, int):
            raise SceneError(f"{key}[{k}]", f"must be an integer, got {show(v)}")
        out.append(v)
    return out


def _int(x: Any, key: str) -> int:
    if isinstance(x, bool) or not isinstance(x, int):
        raise SceneError(key, f"must be an integer, got {show(x)}")
    return x


def _within(values: list[int], key: str, lo: int, hi: int, what: str,
            indexed: bool = True) -> None:
    for k, v in enumerate(values):
        if not lo <= v <= hi:
            raise SceneError(f"{key}[{k}]" if indexed else key,
                             f"must be in [{lo}, {hi}] ({what}), got {v}")


def _increasing(values: list[int], key: str) -> None:
    if any(b <= a for a, b in zip(values, values[1:], strict=False)):
        raise SceneError(key, f"must be increasing (i < j), got {values}")


def check_ch1(cfg: dict) -> None:
    """Chapter 1: ``solitary.probes`` (recorded particles), ``speed_sweep.probes``
    (particles i < j; contact j is recorded), ``shock.probe_upstream < shock.probe``
    (contacts)."""
    sol = cfg.get("solitary")
    if isinstance(sol, dict) and "probes" in sol:
        n = _n_particles(sol.get("scene", {}))
        if n is not None:
            probes = _ints(sol["probes"], "solitary.probes")
            if len(probes) < 2:
                raise SceneError("solitary.probes", "needs at least two particles (the speed "
                                                    f"is taken between the last two), got "
                                                    f"{probes}")
            _within(probes, "solitary.probes", 1, n, f"particles of the {n}-particle chain")
            rec = sol["scene"].get("record", {}) if isinstance(sol["scene"], dict) else {}
            recorded = rec.get("particles", "all") if isinstance(rec, dict) else "all"
            if isinstance(recorded, list):
                for k, p in enumerate(probes):
                    if p not in recorded:
                        raise SceneError(f"solitary.probes[{k}]", f"particle {p} is not in "
                                         f"scene.record.particles {show(recorded)}")
    sw, base, n = _study(cfg, "speed_sweep", "probes")
    if n is not None:
        probes = _ints(sw["probes"], "speed_sweep.probes", 2)
        _increasing(probes, "speed_sweep.probes")
        # particle j's contact (j, j+1) is recorded too
        _within(probes, "speed_sweep.probes", 1, _n_contacts(base, n) - 1,
                f"particles of the {n}-particle chain whose right contact exists")
    sh, base, n = _study(cfg, "shock", "probe")
    if n is not None:
        last = _n_contacts(base, n) - 1
        up = _int(sh.get("probe_upstream", 0), "shock.probe_upstream")
        probe = _int(sh["probe"], "shock.probe")
        what = f"contacts of the {n}-particle chain"
        _within([up], "shock.probe_upstream", 0, last, what, False)
        _within([probe], "shock.probe", 0, last, what, False)
        if not up < probe:
            raise SceneError("shock.probe_upstream", f"must be below shock.probe ({probe}),"
                                                     f" got {up}")


_CH2_PROBED = ("references", "maps", "core_shell_sweep", "sandwich_sweep",
               "core_shell_layers", "sandwich_layers")


def check_ch2(cfg: dict) -> None:
    """Chapter 2 (``chain`` merged into each study, wall at the end): ``probes``
    contacts i < j in [1, count]; ``references.speed_pairs`` likewise;
    ``validation.sensors`` contacts in [1, count] of every Table 1 row;
    ``maps.region`` in [1, count - 1]."""
    chain = cfg.get("chain", {}) if isinstance(cfg.get("chain"), dict) else {}
    for study in _CH2_PROBED:
        block = cfg.get(study)
        if not isinstance(block, dict):
            continue
        merged = {**chain, **block}
        try:
            count = int(merged["count"])
        except (KeyError, TypeError, ValueError):
            continue
        where = study if "probes" in block else "chain"
        if "probes" in merged:
            probes = _ints(merged["probes"], f"{where}.probes", 2)
            _increasing(probes, f"{where}.probes")
            _within(probes, f"{where}.probes", 1, count,
                    f"contacts of the {count}-particle chain")
        if study == "references" and "speed_pairs" in block:
            if not isinstance(block["speed_pairs"], list):
                raise SceneError("references.speed_pairs", "must be a list of [i, j] pairs")
            for k, pr in enumerate(block["speed_pairs"]):
                key = f"references.speed_pairs[{k}]"
                pair = _ints(pr, key, 2)
                _increasing(pair, key)
                _within(pair, key, 1, count, f"contacts of the {count}-particle chain")
        if study == "maps" and "region" in block:
            region = _ints(block["region"], "maps.region", 2)
            if region[0] > region[1]:
                raise SceneError("maps.region", f"must be [lo, hi] with lo <= hi, got {region}")
            _within(region, "maps.region", 1, count - 1,
                    f"contacts between particles of the {count}-particle chain")
    val = cfg.get("validation")
    if isinstance(val, dict) and "sensors" in val:
        sensors = _ints(val["sensors"], "validation.sensors")
        if len(sensors) < 2:
            raise SceneError("validation.sensors", "needs at least two contacts (the speed is "
                                                   f"taken between the first two), got {sensors}")
        if sensors[1] <= sensors[0]:
            raise SceneError("validation.sensors", f"the first two must be increasing, got "
                                                   f"{sensors}")
        rows = val.get("table1", [])
        for r, row in enumerate(rows if isinstance(rows, list) else []):
            try:
                count = int(row["count"])
            except (KeyError, TypeError, ValueError):
                continue
            _within(sensors, "validation.sensors", 1, count,
                    f"contacts of the {count}-particle chain of validation.table1[{r}]")


def check_ch3(cfg: dict) -> None:
    """Chapter 3: ``sensor.sensors`` particles in [1, N - 1] (both neighbouring contacts
    inside the chain), ``groups.wave_probes`` particles 1 <= i < j <= N,
    ``decay.contacts`` in [1, N], ``decay.gap.after`` in [1, N - 1]."""
    sen = cfg.get("sensor")
    if isinstance(sen, dict) and "sensors" in sen:
        n = _n_particles(sen.get("base", {}))
        if n is not None:
            sensors = _ints(sen["sensors"], "sensor.sensors", 2)
            _within(sensors, "sensor.sensors", 1, n - 1, f"particles of the {n}-particle chain "
                                                         "with both contacts in it")
    gr = cfg.get("groups")
    if isinstance(gr, dict) and "wave_probes" in gr:
        n = _n_particles(gr.get("base", {}))
        if n is not None:
            probes = _ints(gr["wave_probes"], "groups.wave_probes", 2)
            _increasing(probes, "groups.wave_probes")
            _within(probes, "groups.wave_probes", 1, n, f"particles of the {n}-particle chain")
    dec = cfg.get("decay")
    if isinstance(dec, dict):
        n = _n_particles(dec.get("base", {}))
        if n is not None:
            if "contacts" in dec:
                contacts = _ints(dec["contacts"], "decay.contacts")
                _within(contacts, "decay.contacts", 1, n, f"contacts of the {n}-particle chain")
            gap = dec.get("gap")
            if isinstance(gap, dict) and "after" in gap:
                after = _int(gap["after"], "decay.gap.after")
                _within([after], "decay.gap.after", 1, n - 1,
                        f"a particle of the {n}-particle chain with a right neighbour", False)


def check_ch4_hc(cfg: dict) -> None:
    """Chapter 4.1: every chain has at least 15 particles (the speed is taken between
    particles 6 and 11 and mu is reported up to N - 4, through particle 16 at N = 20);
    ``mass_ratio.probes`` particles in [1, N - 4]."""
    val = cfg.get("validation")
    if isinstance(val, dict) and "sensors" in val and "count" in val:
        n = int(val["count"])
        _within(_ints(val["sensors"], "validation.sensors"), "validation.sensors", 1, n - 1,
                f"contacts between particles of the {n}-particle chain")
    for study in ("velocity", "mass_ratio", "thickness", "length", "text_exponent",
                  "stress", "gravity"):
        block = cfg.get(study)
        if not isinstance(block, dict):
            continue
        for key in ("count", "count_long"):
            if key in block:
                n = _int(block[key], f"{study}.{key}")
                _within([n], f"{study}.{key}", 15, 10**5,
                        "particles (speed between 6 and 11, mu up to N - 4)", False)
        if study == "mass_ratio" and "probes" in block and "count" in block:
            n = int(block["count"])
            probes = _ints(block["probes"], "mass_ratio.probes")
            _within(probes, "mass_ratio.probes", 1, n - 4,
                    f"particles of the {n}-particle chain before the last four")


CHECKS: dict[str, Callable[[dict], None]] = {"ch1": check_ch1, "ch2": check_ch2,
                                             "ch3": check_ch3, "ch4_hc": check_ch4_hc}


def check_indices(chapter: str, cfg: Any, error: type[Exception] = SceneError) -> None:
    """Check a chapter's config indices; a chapter without checks passes.

    Parameters
    ----------
    chapter : str
        ``"ch1"``, ``"ch2"``, ...
    cfg : dict
        The chapter's config slice.
    error : exception class
        Raised as ``error("config <chapter>.<key>: <what is allowed>")``; Snakemake's
        ``WorkflowError`` in the workflow.

    Raises
    ------
    error
        The first index out of range.
    """
    check = CHECKS.get(chapter)
    if check is None or not isinstance(cfg, dict):
        return
    try:
        check(cfg)
    except SceneError as exc:
        if error is SceneError:
            raise SceneError(f"{chapter}.{exc.key}", exc.message) from None
        raise error(f"config {chapter}.{exc}") from None
