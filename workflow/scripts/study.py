"""Run one study function of the package and write its dataset (thin glue).

The study gets its config slice (``params.cfg``) and the constants of the materials it
uses (``params.materials``, from config/materials.yaml via the rule), so a job's
inputs are all in its params: nothing reaches it through the environment. The datasets
it builds on are checked before it reads them (``params.expect``), and the dataset it
writes names its study and the digests of its config and code, which its readers check.
"""

from granular.io.timing import JobClock

clock = JobClock()

with clock.imports():
    import importlib
    import logging
    import sys
    import time

    from granular.base.errors import GranularError
    from granular.base.materials import Material
    from granular.io.dataset import open_study, write_netcdf
    from granular.io.provenance import job_provenance

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(message)s")
t0 = time.perf_counter()
module, func = snakemake.params.func.split(":")
table = {name: Material(name, float(m["E"]), float(m["rho"]), float(m["nu"]))
         for name, m in snakemake.params.materials.items()}
logging.info("start %s with materials %s", snakemake.params.func, sorted(table))
kwargs = {"materials": table}
try:
    for path in snakemake.input:  # datasets the study builds on: the ones it expects
        open_study(path, snakemake.params.expect.get(str(path)))
    if len(snakemake.input):
        kwargs["inputs"] = [str(p) for p in snakemake.input]
    with clock.compiling():
        with clock.imports():
            fn = getattr(importlib.import_module(module), func)
        ds = fn(snakemake.params.cfg, **kwargs)
    ds.attrs.update(job_provenance(snakemake.params.cfg, snakemake.params.materials,
                                   snakemake.params.code))
    ds.attrs["study"] = snakemake.params.study
    write_netcdf(ds, snakemake.output[0])
except (GranularError, OSError) as exc:
    # a refused run, a foreign input, a full disk: one line, and no output (the dataset
    # is written atomically, so none is left half-written)
    logging.error("%s", exc)
    sys.exit(f"granular: {exc}")
summary = f"{snakemake.output[0]}: {int(ds.attrs.get('n_runs', 1))} runs in " \
    f"{time.perf_counter() - t0:.1f} s"
if "energy_error" in ds.attrs:  # dynamic runs; the FE calibrations have none
    summary += (f", energy error {ds.attrs['energy_error']:.2e}, "
                f"stability margin {ds.attrs['stability_margin']:.0f}")
summary += f" (numba compiling {clock.compile_s:.1f} s)" if clock.compile_s >= 0.1 else ""
logging.info(summary)
print(summary, flush=True)  # one line per job on the terminal
clock.write(snakemake.params.get("benchmark"))
