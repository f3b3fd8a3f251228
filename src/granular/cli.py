"""Command line: ``granular run SCENE.yaml -o OUT.nc`` and ``granular check SCENE.yaml``.

Exit codes: 0 success; 2 invalid scene or arguments (one line naming the key and the
allowed range); 3 the run was refused (unstable or inaccurate). Nothing is written
unless the run succeeds.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granular.core.errors import GranularError, RunRefused, SceneError

__all__ = ["main"]


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="granular", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="integrate a scene and write a netCDF dataset")
    r.add_argument("scene", type=Path)
    r.add_argument("-o", "--output", type=Path, required=True, help="output .nc file")
    r.add_argument("--materials", type=Path, default=None, help="material table (YAML)")
    c = sub.add_parser("check", help="validate a scene and print its time step")
    c.add_argument("scene", type=Path)
    c.add_argument("--materials", type=Path, default=None)
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        from granular.core.materials import load_materials
        from granular.io.dataset import to_dataset, write_netcdf
        from granular.numerics.integrate import choose_dt, run
        from granular.scene import load_scene

        mats = load_materials(args.materials) if args.materials else None
        scene = load_scene(args.scene, mats)
        if args.cmd == "check":
            dt, dt_crit = choose_dt(scene.system, scene.duration, scene.numerics)
            print(f"{scene.name}: {scene.n_particles} particles, {scene.system.n_links} "
                  f"contacts, dt = {dt:.3e} s (limit {dt_crit:.3e} s), "
                  f"{int(scene.duration / dt) + 1} steps")
            return 0
        if args.output.suffix != ".nc":
            raise SceneError("output", f"must end in .nc, got {str(args.output)!r}")
        if args.output.is_dir():
            raise SceneError("output", f"{str(args.output)!r} is a directory")
        res = run(scene.system, scene.duration, scene.record, scene.numerics)
        write_netcdf(to_dataset(res, scene.hash, scene.name), args.output)
        print(f"{args.output}: {res.nsteps} steps of {res.dt:.3e} s, energy error "
              f"{res.energy_error:.1e}, stability margin {res.stability_margin:.0f}, "
              f"{res.wall_time:.2f} s")
        return 0
    except SceneError as exc:
        print(f"granular: error: {exc}", file=sys.stderr)
        return 2
    except RunRefused as exc:
        print(f"granular: refused: {exc}", file=sys.stderr)
        return 3
    except GranularError as exc:  # pragma: no cover - other package errors
        print(f"granular: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
