# The rules of every target, made from its table (rules/<target>.smk, target()):
#   <t>_study    results/<t>/<study>.nc, one job per dataset (scripts/study.py)
#   <t>_chunk    results/<t>/chunks/<study>.<k>.nc, a share of a split study's members
#   <t>_merge    results/<t>/<study>.nc of a split study, from its chunks
#   <t>_render   every figure, table, table page and the values of the target in one
#                job (scripts/render.py): one process start and one import of the
#                plotting stack instead of one per figure
#   <t>          the target: its datasets and everything it renders
# Every job writes a benchmark file (results/benchmarks/<rule>/<name>.tsv: wall and CPU
# time, memory), which the timing page of the report joins (rules/summary.smk).


for _t in TARGETS.values():
    _single = [s for s, st in _t.studies.items() if st.chunks == 1]
    _split = [s for s, st in _t.studies.items() if st.chunks > 1]

    if _single:

        rule:
            name:
                f"{_t.name}_study"
            input:
                lambda w, t=_t: _inputs_of(t.name, t.studies[w.study].inputs),
            output:
                f"results/{_t.name}/{{study}}.nc",
            wildcard_constraints:
                study="|".join(_single),
            params:
                func=lambda w, t=_t: t.studies[w.study].func,
                cfg=lambda w, t=_t: t.studies[w.study].cfg,
                materials=lambda w, t=_t: t.studies[w.study].materials,
                code=lambda w, t=_t: _study_params(t.name, w.study)[2],
                study=lambda w, t=_t: f"{t.name}/{w.study}",
                expect=lambda w, t=_t: {p: expected(p) for p in _inputs_of(
                    t.name, t.studies[w.study].inputs)},
                benchmark=lambda w, t=_t: f"results/benchmarks/{t.name}_study/{w.study}.tsv",
            # the FE calibrations first (the other chapters read them), after the
            # kernel's warm-up (rules/warmup.smk)
            priority: _t.study_priority()
            log:
                f"results/logs/{_t.name}_{{study}}.log",
            benchmark:
                f"results/benchmarks/{_t.name}_study/{{study}}.tsv"
            conda:
                ENV
            script:
                "../scripts/study.py"

    if _split:

        rule:
            name:
                f"{_t.name}_chunk"
            input:
                lambda w, t=_t: _inputs_of(t.name, t.studies[w.study].inputs),
            output:
                f"results/{_t.name}/chunks/{{study}}.{{chunk}}.nc",
            wildcard_constraints:
                study="|".join(_split),
                chunk=r"\d+",
            params:
                func=lambda w, t=_t: t.studies[w.study].func,
                cfg=lambda w, t=_t: t.studies[w.study].cfg[int(w.chunk)],
                materials=lambda w, t=_t: t.studies[w.study].materials,
                code=lambda w, t=_t: code(t.studies[w.study].func.split(":")[0], "study"),
                study=lambda w, t=_t: f"{t.name}/{w.study}.{w.chunk}",
                expect=lambda w, t=_t: {p: expected(p) for p in _inputs_of(
                    t.name, t.studies[w.study].inputs)},
                benchmark=lambda w, t=_t: (f"results/benchmarks/{t.name}_chunk/"
                                           f"{w.study}.{w.chunk}.tsv"),
            priority: _t.study_priority()
            log:
                f"results/logs/{_t.name}_{{study}}.{{chunk}}.log",
            benchmark:
                f"results/benchmarks/{_t.name}_chunk/{{study}}.{{chunk}}.tsv"
            conda:
                ENV
            script:
                "../scripts/study.py"

        rule:
            name:
                f"{_t.name}_merge"
            input:
                lambda w, t=_t: expand(f"results/{t.name}/chunks/{w.study}.{{k}}.nc",
                                       k=range(t.studies[w.study].chunks)),
            output:
                f"results/{_t.name}/{{study}}.nc",
            wildcard_constraints:
                study="|".join(_split),
            params:
                func=lambda w, t=_t: t.studies[w.study].merge,
                cfg=lambda w, t=_t: {"name": w.study, "chunks": t.studies[w.study].chunks},
                materials={},
                code=lambda w, t=_t: code(t.studies[w.study].merge.split(":")[0], "study"),
                study=lambda w, t=_t: f"{t.name}/{w.study}",
                expect={},
                benchmark=lambda w, t=_t: f"results/benchmarks/{t.name}_merge/{w.study}.tsv",
            log:
                f"results/logs/{_t.name}_{{study}}_merge.log",
            benchmark:
                f"results/benchmarks/{_t.name}_merge/{{study}}.tsv"
            conda:
                ENV
            script:
                "../scripts/study.py"

    # ------------------------------------------------------------------ render
    _items, _outputs, _inputs, _paths = [], [], [], []

    def _take(refs, t=_t):
        paths = _inputs_of(t.name, refs)
        _inputs.extend(p for p in paths if p not in _inputs)
        return paths

    for _name, _f in _t.figures.items():
        _png = f"results/figures/{_t.name}/{_name}.png"
        _pdf = f"results/figures/{_t.name}/{_name}.pdf"
        _outputs += [_report(_png, caption=f"../report/{_t.name}/{_f.caption or _name}.rst",
                            category=_t.title, subcategory=_f.subcategory,
                            labels=_f.labels), _pdf]
        _items.append({"kind": "figure", "func": _f.func, "inputs": _take(_f.inputs),
                       "args": _f.args, "paper": _f.paper, "outputs": [_png, _pdf]})
    for _name, _tb in _t.tables.items():
        _stem = f"results/tables/{_t.name}/{_name}"
        _page = f"results/report/tables/{_t.name}/{_name}.html"
        _outputs += [f"{_stem}.csv", f"{_stem}.md",
                     _report(_page, caption=f"../report/{_t.name}/tables/{_name}.rst",
                            category=_t.title, subcategory="Tables",
                            labels={"table": _name})]
        _items.append({"kind": "table", "func": _tb.func, "inputs": _take(_tb.inputs),
                       "args": _tb.args, "paper": _tb.paper,
                       "outputs": [f"{_stem}.csv", f"{_stem}.md", _page]})
    if _t.values is not None:
        _outputs.append(f"results/{_t.name}/values.yaml")
        _items.append({"kind": "values", "func": _t.values.func,
                       "inputs": _take(_t.values.inputs), "kwargs": _t.values.kwargs,
                       "outputs": [f"results/{_t.name}/values.yaml"]})
    _modules = sorted({i["func"].split(":")[0] for i in _items})
    _paths = [str(o) for i in _items for o in i["outputs"]]

    if _items:

        rule:
            name:
                f"{_t.name}_render"
            input:
                _inputs,
            output:
                _outputs,
            params:
                make=_items,
                paper=_t.paper,
                expect={p: expected(p) for p in _inputs},
                code=[code(m, "render") for m in _modules],
                benchmark=f"results/benchmarks/{_t.name}_render/render.tsv",
            log:
                f"results/logs/{_t.name}_render.log",
            benchmark:
                f"results/benchmarks/{_t.name}_render/render.tsv"
            conda:
                ENV
            script:
                "../scripts/render.py"

    rule:
        name:
            _t.name
        input:
            [f"results/{_t.name}/{s}.nc" for s in _t.studies],
            _paths,
            [WARMUP] if _t.kernel else [],


#: every values file (for the paper-vs-pipeline table) and every study dataset (for the
#: report's numerics page)
CHAPTER_VALUES = [f"results/{t.name}/values.yaml" for t in TARGETS.values() if t.values]
STUDY_DATASETS = [f"results/{t.name}/{s}.nc" for t in TARGETS.values() for s in t.studies]
