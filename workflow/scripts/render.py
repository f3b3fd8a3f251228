"""Render every figure, table and table page of one target, and its values (thin glue).

``params.make`` lists what to make, each ``{kind, func, inputs, outputs, args, paper,
kwargs}`` (rules/targets.smk): a figure function gets ``*args``, its datasets in order
and the output stem (and ``paper=`` the target's paper values where it takes them); a
table function the same and writes ``<stem>.csv`` and ``<stem>.md``, whose page of the
report is written from the Markdown; the values function gets the datasets and
``**kwargs`` and returns ``{id: {value, note}}``. Each dataset is read once, after
checking it is the one its study wrote (``params.expect``).
"""

from granular.io.timing import JobClock

clock = JobClock()

with clock.imports():
    import importlib
    import logging
    import sys
    from pathlib import Path

    import yaml

    from granular.base.errors import GranularError
    from granular.io import report
    from granular.io.dataset import open_study

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(message)s")
loaded = {}


def dataset(path):
    if path not in loaded:
        loaded[path] = open_study(path, snakemake.params.expect.get(path))
    return loaded[path]


def function(name):
    module, func = name.split(":")
    with clock.imports():
        mod = importlib.import_module(module)
    return getattr(mod, func)


item = {"outputs": []}
try:
    with clock.compiling():
        for item in snakemake.params.make:
            fn = function(item["func"])
            data = [dataset(p) for p in item["inputs"]]
            kwargs = {"paper": snakemake.params.paper} if item.get("paper") else {}
            if item["kind"] == "values":
                vals = fn(*data, **dict(item.get("kwargs") or {}))
                with open(item["outputs"][0], "w") as fh:
                    yaml.safe_dump(vals, fh, sort_keys=True)
                logging.info("%s: %d values", item["outputs"][0], len(vals))
                continue
            stem = Path(item["outputs"][0]).with_suffix("")
            fn(*list(item.get("args") or []), *data, stem, **kwargs)
            if item["kind"] == "table":
                md = Path(item["outputs"][1])
                report.write(item["outputs"][2],
                             report.page(md.stem, report.markdown_to_html(md.read_text())))
            logging.info("%s: %s", item["func"], ", ".join(item["outputs"]))
except (GranularError, OSError) as exc:
    # a foreign or broken dataset, an unwritable or full results/: one line (Snakemake
    # removes the outputs of the failed job, so none is left half-written)
    if isinstance(exc, OSError):
        # a write error (a full disk) names no file: name what was being made
        where = exc.filename or " / ".join(item["outputs"][:2])
        what = f"{where}: {exc.strerror or exc}"
    else:
        what = str(exc)
    logging.error("%s", what)
    sys.exit(f"granular: {what}")
clock.write(snakemake.params.get("benchmark"))
