"""The kernel's law dispatch and per-kind link loops, generated from the law registry.

The kernel never names a kind (except the all-Hertz plain chain, whose loop is written
out in :mod:`granular.numerics.kernel`). It calls functions generated here from the
registered kinds (:mod:`granular.laws.registry`), once per process:

* the dispatch of every per-kind function of :data:`granular.laws.base.FUNCTIONS`,
  ``force(kind, P, S, l, d)`` ..., an if-chain over the kind codes, and ``bonded(kind)``,
  ``n_state(kind)``;
* the link loops of the hot paths. The links are cut into segments of consecutive
  links of one kind (``seg[g]`` to ``seg[g+1]``, kind ``seg_kind[g]``: one segment for a
  uniform chain or a batch of them, two for a striker on a chain of cylinders). Each
  segment is one loop, compiled as a function of its own, that calls its kind's
  function directly and inlined: a per-link dispatch compiles poorly once it spans
  more than a few kinds, and the loops read slices of the arrays (``F[lo:hi]``...)
  rather than indices from a run-time ``lo``. Topologies whose kinds interleave
  (layered particles) are visited kind by kind through an index instead
  (``each_force_scatter_idx``), and the state commit at full steps of the stateful
  kinds the same way (``each_commit``; the energies for the dissipation books are
  formed only where a link's state moved).

Each generated function is one template below, filled in per kind; :func:`source`
returns the whole generated module for review (``tests/unit/test_laws.py`` writes it
to ``test-artifacts/``).
"""

from __future__ import annotations

import hashlib
import inspect
import string
import types
from types import SimpleNamespace
from typing import Any

import numba as nb
from llvmlite import ir
from numba.core import types as nbtypes
from numba.extending import intrinsic

from granular.laws import registry
from granular.laws.base import FUNCTIONS, LawKind

__all__ = ["dispatch", "source", "fingerprint", "nonneg", "LOOPS"]


@intrinsic
def nonneg(typingctx, i):  # noqa: ARG001 - numba's intrinsic signature
    """The int64 ``i``, with the promise to LLVM that it is >= 0 (``llvm.assume``).

    numba supports negative indices (from the end), so every ``a[i]`` with an ``i`` that
    LLVM cannot prove non-negative costs a compare and a select, and an index loop with
    them does not vectorize (measured: a by-index bond loop 2.5 against 1.05 ns per
    link). Only for indices that cannot be negative (link and body indices, which
    :class:`~granular.core.system.System` checks, and the kernel's own offsets): a
    negative one would be undefined behaviour.
    """
    if not isinstance(i, nbtypes.Integer) or not i.signed or i.bitwidth != 64:
        return None

    def codegen(context, builder, sig, args):  # noqa: ARG001
        x = args[0]
        assume = builder.module.declare_intrinsic(
            "llvm.assume", fnty=ir.FunctionType(ir.VoidType(), [ir.IntType(1)]))
        builder.call(assume, [builder.icmp_signed(">=", x, ir.Constant(x.type, 0))])
        return x

    return nbtypes.int64(nbtypes.int64), codegen

#: The generated loop functions the kernel calls, by name.
LOOPS = ("each_force_chain", "each_force_scatter", "each_force_scatter_idx",
         "each_force_chain_idx", "each_energy", "each_energy_sum", "each_commit")

# ------------------------------------------------------------------------- templates
# ${k}: the kind's code; ${name}: its name; ${gap}: " - gg[j]" (or " - gap[l]") for a
# contact, "" for a bond, which ignores the gap. nonneg(i) tells LLVM that an index is
# >= 0 (all link and body indices are: System checks them): numba's support of
# negative indices otherwise costs a compare and a select per array access.

_DISPATCH_BRANCH = """\
    ${kw} kind == ${k}:
        return k${k}_${fn}(${args})
"""

_FORCE_CHAIN = """\
def each_force_chain__k${k}(u, P, S, gap, lo, hi, F, dmax, track):  # ${name}
    uu = u[lo:hi + 1]
    FF = F[lo:hi]
    gg = gap[lo:hi]
    if track:
        dm = dmax[lo:hi]
        for j in range(FF.size):
            d = uu[j] - uu[j + 1]${gap}
            FF[j] = k${k}_force_simd_inl(P, S, lo + j, d)
            dm[j] = max(dm[j], d)
    else:
        for j in range(FF.size):
            FF[j] = k${k}_force_simd_inl(P, S, lo + j, uu[j] - uu[j + 1]${gap})
"""

_FORCE_SCATTER = """\
def each_force_scatter__k${k}(u, left, right, P, S, gap, lo, hi, F, f, dmax, track):  # ${name}
    ll = left[lo:hi]
    rr = right[lo:hi]
    FF = F[lo:hi]
    gg = gap[lo:hi]
    dm = dmax[lo:hi]
    for j in range(FF.size):
        a = nonneg(ll[j])
        b = nonneg(rr[j])
        d = u[a] - u[b]${gap}
        Fl = k${k}_force_inl(P, S, nonneg(lo + j), d)
        FF[j] = Fl
        f[a] -= Fl
        f[b] += Fl
        if track:
            dm[j] = max(dm[j], d)
"""

_ENERGY = """\
def each_energy__k${k}(u, left, right, P, S, gap, lo, hi, member_l, pe):  # ${name}
    ll = left[lo:hi]
    rr = right[lo:hi]
    gg = gap[lo:hi]
    mm = member_l[lo:hi]
    for j in range(ll.size):
        pe[mm[j]] += k${k}_energy_inl(P, S, nonneg(lo + j),
                                      u[nonneg(ll[j])] - u[nonneg(rr[j])]${gap})
"""

_ENERGY_SUM = """\
def each_energy_sum__k${k}(u, left, right, P, S, gap, lo, hi):  # ${name}
    ll = left[lo:hi]
    rr = right[lo:hi]
    gg = gap[lo:hi]
    pe = 0.0
    for j in range(ll.size):
        pe += k${k}_energy_inl(P, S, nonneg(lo + j), u[nonneg(ll[j])] - u[nonneg(rr[j])]${gap})
    return pe
"""

_FORCE_SCATTER_IDX = """\
def each_force_scatter_idx__k${k}(u, left, right, P, S, gap, order, lo, hi, F, f, dmax,
                                  track):  # ${name}
    for q in range(lo, hi):
        l = nonneg(order[nonneg(q)])
        a = nonneg(left[l])
        b = nonneg(right[l])
        d = u[a] - u[b]${gap}
        Fl = k${k}_force_inl(P, S, l, d)
        F[l] = Fl
        f[a] -= Fl
        f[b] += Fl
        if track:
            dmax[l] = max(dmax[l], d)
"""

# a plain chain whose kinds interleave (layered particles): link l joins bodies l and
# l + 1, so the link forces alone are formed kind by kind and the body forces gathered
# from them afterwards (the gather's sums are the scatter's: see kernel.advance)
_FORCE_CHAIN_IDX = """\
def each_force_chain_idx__k${k}(u, P, S, gap, order, lo, hi, F, dmax, track):  # ${name}
    for q in range(lo, hi):
        l = nonneg(order[nonneg(q)])
        d = u[l] - u[l + 1]${gap}
        F[l] = k${k}_force_inl(P, S, l, d)
        if track:
            dmax[l] = max(dmax[l], d)
"""

# the state commit of one stateful kind: update, then the energy drop at the same
# approach where the state moved (e0 - e1 is exactly 0 elsewhere); ${save}, ${moved},
# ${new}, ${restore}, ${commit}: the kind's state columns j, as
#   o_j = S[l, j];  S[l, j] != o_j or ...;  n_j = S[l, j];  S[l, j] = o_j;  S[l, j] = n_j
_COMMIT = """\
def each_commit__k${k}(u, left, right, P, S, gap_eff, order, lo, hi, acc, ml):  # ${name}
    for q in range(lo, hi):
        l = nonneg(order[nonneg(q)])
        d = u[nonneg(left[l])] - u[nonneg(right[l])] - gap_eff[l]
${save}
        k${k}_update_inl(P, S, l, d)
        if ${moved}:
${new}
${restore}
            e0 = k${k}_energy_inl(P, S, l, d)
${commit}
            acc[nonneg(ml[l]), 0] += e0 - k${k}_energy_inl(P, S, l, d)
"""

# a dispatch over the kinds present (kstart[k] < kstart[k + 1]) for the by-index loops
_BY_INDEX_HEAD = "def ${fn}(${args}):\n"
_BY_INDEX_BRANCH = """\
    if kstart[${k}] < kstart[${k1}]:  # ${name}
        ${fn}__k${k}(${call})
"""

# a dispatch over the segments of one kind for the by-segment loops
_BY_SEGMENT = """\
def ${fn}(${args}):
${init}    for g in range(seg_kind.size):
        k = seg_kind[g]
${branches}    return ${ret}
"""
_SEGMENT_BRANCH = """\
        ${kw} k == ${k}:  # ${name}
            ${acc}${fn}__k${k}(${call})
"""

# the by-segment loops: (name, arguments with "lo, hi" standing for the segment's
# bounds, whether the segment results are summed)
_SEGMENT_LOOPS = (
    ("each_force_chain", "u, P, S, gap, lo, hi, F, dmax, track", False),
    ("each_force_scatter", "u, left, right, P, S, gap, lo, hi, F, f, dmax, track", False),
    ("each_energy", "u, left, right, P, S, gap, lo, hi, member_l, pe", False),
    ("each_energy_sum", "u, left, right, P, S, gap, lo, hi", True),
)


def _fill(template: str, **values: Any) -> str:
    return string.Template(template).substitute({k: str(v) for k, v in values.items()})


def _default(fn: str) -> str:
    # an unknown code cannot come from a System (it checks codes on construction)
    return "None" if fn == "update" else ("False" if fn == "softening" else "0.0")


def _dispatch_source(ks: tuple[LawKind, ...]) -> str:
    out = []
    for fn, args in FUNCTIONS.items():
        out.append(f"def {fn}(kind, {args}):\n")
        out += [_fill(_DISPATCH_BRANCH, kw="if" if i == 0 else "elif", k=i, fn=fn, args=args)
                for i in range(len(ks))]
        out.append(f"    return {_default(fn)}\n\n")
    for attr, default in (("bonded", "False"), ("n_state", "0")):
        out.append(f"def {attr}(kind):\n")
        for i, k in enumerate(ks):
            out.append(f"    {'if' if i == 0 else 'elif'} kind == {i}:\n"
                       f"        return {getattr(k, attr)}\n")
        out.append(f"    return {default}\n\n")
    return "".join(out)


def _state_lines(kd: LawKind, pattern: str, indent: int) -> str:
    return "\n".join(" " * indent + pattern.format(j=j) for j in range(kd.n_state))


def _loops_source(ks: tuple[LawKind, ...]) -> str:
    out = []
    for i, kd in enumerate(ks):
        gap = "" if kd.bonded else " - gg[j]"
        for tpl in (_FORCE_CHAIN, _FORCE_SCATTER, _ENERGY, _ENERGY_SUM):
            out.append(_fill(tpl, k=i, name=kd.name, gap=gap) + "\n")
    for i, kd in enumerate(ks):
        for tpl in (_FORCE_SCATTER_IDX, _FORCE_CHAIN_IDX):
            out.append(_fill(tpl, k=i, name=kd.name,
                             gap="" if kd.bonded else " - gap[l]") + "\n")
    for i, kd in enumerate(ks):
        if kd.n_state:
            out.append(_fill(
                _COMMIT, k=i, name=kd.name,
                save=_state_lines(kd, "o{j} = S[l, {j}]", 8),
                moved=" or ".join(f"S[l, {j}] != o{j}" for j in range(kd.n_state)),
                new=_state_lines(kd, "n{j} = S[l, {j}]", 12),
                restore=_state_lines(kd, "S[l, {j}] = o{j}", 12),
                commit=_state_lines(kd, "S[l, {j}] = n{j}", 12)) + "\n")
    by_index = (
        ("each_commit", "u, left, right, P, S, gap_eff, order, kstart, acc, ml",
         "u, left, right, P, S, gap_eff, order, kstart[{k}], kstart[{k1}], acc, ml", True),
        ("each_force_scatter_idx", "u, left, right, P, S, gap, order, kstart, F, f, dmax, "
         "track", "u, left, right, P, S, gap, order, kstart[{k}], kstart[{k1}], F, f, dmax, "
         "track", False),
        ("each_force_chain_idx", "u, P, S, gap, order, kstart, F, dmax, track",
         "u, P, S, gap, order, kstart[{k}], kstart[{k1}], F, dmax, track", False))
    for fn, args, call, stateful_only in by_index:
        out.append(_fill(_BY_INDEX_HEAD, fn=fn, args=args))
        for i, kd in enumerate(ks):
            if stateful_only and not kd.n_state:
                continue
            out.append(_fill(_BY_INDEX_BRANCH, fn=fn, k=i, k1=i + 1, name=kd.name,
                             call=call.format(k=i, k1=i + 1)))
        out.append("    return None\n\n")
    for fn, args, total in _SEGMENT_LOOPS:
        call = args.replace("lo, hi", "seg[g], seg[g + 1]")
        branches = "".join(_fill(_SEGMENT_BRANCH, kw="if" if i == 0 else "elif", k=i,
                                 name=kd.name, fn=fn, call=call, acc="pe += " if total else "")
                           for i, kd in enumerate(ks))
        out.append(_fill(_BY_SEGMENT, fn=fn, args=args.replace("lo, hi", "seg, seg_kind"),
                         init="    pe = 0.0\n" if total else "", branches=branches,
                         ret="pe" if total else "None") + "\n")
    return "".join(out)


def source(ks: tuple[LawKind, ...] | None = None) -> str:
    """The generated module for the registered kinds (or ``ks``), as Python source."""
    ks = registry.kinds() if ks is None else ks
    return _dispatch_source(ks) + "\n" + _loops_source(ks)


def fingerprint() -> str:
    """SHA-256 of the registry's kinds and of this generator: what the kernel's numba
    cache was compiled from (:func:`granular.laws.registry.fingerprint` covers the
    kinds)."""
    h = hashlib.sha256(registry.fingerprint().encode())
    h.update(inspect.getsource(inspect.getmodule(fingerprint)).encode())
    return h.hexdigest()


_BUILT: list[SimpleNamespace] = []

#: The numba options of a function that an inlined copy may take over: a copy is
#: compiled with the options of the function it is inlined into (the kernel's loops:
#: numba's defaults), so a function with other options (fastmath, error_model, as
#: :mod:`granular.laws.fastpow` has) stays a call and keeps its own.
_DEFAULT_OPTIONS = {"nopython": True, "boundscheck": None}


def _inlined(fn: Any, memo: dict[int, Any]) -> Any:
    """A copy of the numba function ``fn`` inlined where it is called (numba IR
    inlining), whose numba callees, named as globals or held in its closure, are such
    copies in turn, down the whole call tree.

    Why: a call from one compiled numba function to another passes every array with a
    reference count, an atomic increment and decrement of its meminfo per array and
    call (``lock``-prefixed instructions, which also stop the pipeline). A kind's
    ``force`` calls its helpers (the lantern's ``lantern_force`` calls ``lantern_map``),
    each a call that counts ``P``; in the link loops that was most of a lantern link's
    time (measured: force and commit of a lantern link 107 ns with the helpers called,
    30 ns inlined in a loop without reference counts, same numbers; benchmarks/
    kernel_speed.md). Functions whose options differ from numba's defaults, and
    everything that is not a numba function, are kept as they are (see
    :data:`_DEFAULT_OPTIONS`); ``memo`` maps ``id(original)`` to its copy.
    """
    key = id(fn)
    if key in memo:
        return memo[key]
    opts = {k: v for k, v in fn.targetoptions.items() if k != "inline"}
    if opts != _DEFAULT_OPTIONS:
        memo[key] = fn
        return fn
    py = fn.py_func
    glb = dict(py.__globals__)
    for name in py.__code__.co_names:
        obj = py.__globals__.get(name)
        if hasattr(obj, "py_func") and hasattr(obj, "targetoptions"):
            glb[name] = _inlined(obj, memo)
    cells = None
    if py.__closure__ is not None:
        cells = tuple(
            types.CellType(_inlined(c.cell_contents, memo)
                           if hasattr(c.cell_contents, "py_func") else c.cell_contents)
            for c in py.__closure__)
    copy = types.FunctionType(py.__code__, glb, py.__name__, py.__defaults__, cells)
    copy.__qualname__ = py.__qualname__
    copy.__module__ = py.__module__
    out = nb.njit(inline="always")(copy)
    memo[key] = out
    return out


def dispatch() -> SimpleNamespace:
    """The numba dispatch functions and link loops over all registered kinds (built once;
    freezes the registry). Attributes: the names of :data:`~granular.laws.base.
    FUNCTIONS`, ``bonded(kind)``, ``n_state(kind)``, the loops of :data:`LOOPS`, ``codes``
    (name -> code) and ``source`` (the generated code)."""
    if _BUILT:
        return _BUILT[0]
    registry.freeze()
    ks = registry.kinds()
    src = source(ks)
    ns: dict[str, Any] = {"nonneg": nonneg}
    memo: dict[int, Any] = {}
    for i, k in enumerate(ks):
        for fn in FUNCTIONS:
            ns[f"k{i}_{fn}"] = getattr(k, fn)
        # inlined copies, with their whole call trees, for the by-kind loops (one kind
        # per loop: inlining there is what makes them as fast as a hand-written loop)
        inl = (lambda f: _inlined(f, memo)) if k.inline else (lambda f: f)
        for fn in ("force", "energy", "update"):
            ns[f"k{i}_{fn}_inl"] = inl(getattr(k, fn))
        simd = k.force_simd if k.force_simd is not None else k.force
        ns[f"k{i}_force_simd_inl"] = inl(simd)
    exec(compile(src, "<granular.numerics.links>", "exec"), ns)  # noqa: S102
    # the per-kind loops are numba functions before the dispatches that call them are
    # compiled (numba resolves a function's globals when it compiles it). The loops and
    # their dispatches allocate nothing, so they are compiled without numba's reference
    # counting (_nrt=False): with it, every call counted each of its ten-odd array
    # arguments and every slice in and out (two atomic instructions each), per segment
    # and per kind, every step (benchmarks/kernel_speed.md).
    for key in [k for k in ns if "__k" in k and callable(ns[k])]:
        ns[key] = nb.njit(_nrt=False)(ns[key])
    out = SimpleNamespace(source=src, codes={k.name: i for i, k in enumerate(ks)})
    for fn in [*FUNCTIONS, "bonded", "n_state"]:
        setattr(out, fn, nb.njit(ns[fn]))
    for fn in LOOPS:
        setattr(out, fn, nb.njit(_nrt=False)(ns[fn]))
    _BUILT.append(out)
    return out
