"""Reading untrusted input files within fixed resource bounds, and safe messages.

Scene and material files come from users. Before any of their content is interpreted,
:func:`read_text` bounds the file size and insists on UTF-8 text, and
:func:`load_yaml` bounds what the YAML may expand to: the number of nodes after alias
expansion (a 700-byte "billion laughs" document would otherwise expand to gigabytes),
the nesting depth, the length of each scalar and the digits of each integer. Every
refusal is a :class:`~granular.base.errors.SceneError` naming the input, the line and
the bound. :func:`escape` and :func:`show` make user text safe to print in a one-line
message (control characters escaped, length capped).

This module imports only the standard library and PyYAML, so bad input is refused
before the numerical core (numba) is loaded.
"""

from __future__ import annotations

import os
import stat
import unicodedata
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
import yaml.composer
import yaml.constructor
import yaml.parser
import yaml.reader
import yaml.resolver
import yaml.scanner

from granular.base.errors import SceneError

__all__ = ["Limits", "LIMITS", "escape", "show", "read_text", "load_yaml", "load_yaml_file"]


@dataclass(frozen=True)
class Limits:
    """Resource bounds for one input file.

    Attributes
    ----------
    max_bytes : int
        Largest file size [bytes].
    max_nodes : int
        Largest number of YAML nodes after alias expansion (every use of an alias counts
        the whole anchored subtree again).
    max_depth : int
        Deepest nesting of mappings and sequences, aliases expanded.
    max_scalar : int
        Longest scalar (string or number) [characters].
    max_int_digits : int
        Most digits of an integer literal.
    """

    max_bytes: int = 1 << 20
    max_nodes: int = 100_000
    max_depth: int = 32
    max_scalar: int = 10_000
    max_int_digits: int = 30


LIMITS = Limits()

# characters shown escaped in messages: controls, format characters (bidi overrides,
# zero-width), line and paragraph separators
_ESCAPED = {"Cc", "Cf", "Zl", "Zp", "Cs", "Co", "Cn"}


def escape(text: str, limit: int = 400) -> str:
    """``text`` with control and invisible characters escaped, at most ``limit`` long.

    Parameters
    ----------
    text : str
    limit : int
        Longer text is cut and ends in ``"..."``.

    Returns
    -------
    str
        Printable on one line: no newline, carriage return, escape sequence or
        bidirectional override survives.
    """
    out = []
    n = 0
    for ch in text:
        if unicodedata.category(ch) in _ESCAPED:
            o = ord(ch)
            piece = f"\\x{o:02x}" if o < 0x100 else (f"\\u{o:04x}" if o < 0x10000
                                                      else f"\\U{o:08x}")
        else:
            piece = ch
        n += len(piece)
        if n > limit:
            out.append("...")
            break
        out.append(piece)
    return "".join(out)


def show(value: Any, limit: int = 60) -> str:
    """A short, printable ``repr`` of a user value for an error message.

    Huge integers are described by their digit count; long reprs are cut.
    """
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 200:
        digits = len(str(abs(value))) if value.bit_length() < 14000 else "thousands of"
        return f"<an integer of {digits} digits>"
    try:
        r = repr(value)
    except (ValueError, RecursionError):  # int-to-str limit, self-containing lists
        r = f"<a {type(value).__name__}>"
    if len(r) > limit:
        r = r[: limit - 3] + "..."
    return escape(r, limit + 20)


def read_text(path: str | Path, key: str, limits: Limits = LIMITS) -> str:
    """Read a small UTF-8 text file, refusing anything else.

    Parameters
    ----------
    path : str or Path
    key : str
        Name of the input in messages (``"scene"``, ``"materials"``).
    limits : Limits

    Returns
    -------
    str

    Raises
    ------
    SceneError
        The file does not exist, is not a regular file (directory, FIFO, device),
        cannot be read, is larger than ``limits.max_bytes`` or is not UTF-8 text.
    """
    p = Path(path)
    where = escape(str(p), 200)
    try:
        st = os.stat(p)
    except FileNotFoundError:
        raise SceneError(key, f"file not found: {where}") from None
    except OSError as exc:
        raise SceneError(key, f"cannot read {where} ({exc.strerror})") from None
    if not stat.S_ISREG(st.st_mode):
        kind = "a directory" if stat.S_ISDIR(st.st_mode) else "not a regular file"
        raise SceneError(key, f"{where} is {kind}; give a YAML file")
    if st.st_size > limits.max_bytes:
        raise SceneError(key, f"{where} is {st.st_size} bytes; at most {limits.max_bytes}")
    try:
        with open(p, "rb") as fh:
            data = fh.read(limits.max_bytes + 1)
    except OSError as exc:
        raise SceneError(key, f"cannot read {where} ({exc.strerror})") from None
    if len(data) > limits.max_bytes:  # grew since stat
        raise SceneError(key, f"{where} is larger than {limits.max_bytes} bytes")
    if b"\x00" in data:
        raise SceneError(key, f"{where} is binary (NUL byte at offset {data.index(0)}), "
                              "not YAML text")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SceneError(key, f"{where} is not UTF-8 text (byte 0x{data[exc.start]:02x} at "
                              f"offset {exc.start})") from None


class _DuplicateKey(yaml.constructor.ConstructorError):
    """A mapping names one key twice."""


class _Constructor(yaml.constructor.SafeConstructor):
    """SafeConstructor whose integers are bounded in length (refused, not truncated)."""

    max_int_digits = LIMITS.max_int_digits

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        digits = len(str(node.value).lstrip("+-").replace("_", ""))
        if digits > self.max_int_digits:
            raise yaml.constructor.ConstructorError(
                None, None, f"an integer of {digits} digits; at most {self.max_int_digits}",
                node.start_mark)
        return super().construct_yaml_int(node)


    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        """A mapping whose keys are all different: a key given twice is refused (PyYAML
        keeps the last value silently, so a scene's second ``duration`` would win)."""
        if isinstance(node, yaml.MappingNode):
            self.flatten_mapping(node)
            seen: dict[Any, Any] = {}
            for key_node, _value in node.value:
                k = self.construct_object(key_node, deep=False)
                try:
                    first = seen.get(k)
                except TypeError:  # an unhashable key: SafeConstructor refuses it below
                    continue
                if first is not None:
                    raise _DuplicateKey(
                        None, None, f"the key {escape(str(k), 60)!r} is given twice (first "
                        f"at {_line(first)})", key_node.start_mark)
                seen[k] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


_Constructor.add_constructor("tag:yaml.org,2002:int", _Constructor.construct_yaml_int)


class _Loader(yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser,
              yaml.composer.Composer, _Constructor, yaml.resolver.Resolver):
    """PyYAML's SafeLoader with the bounded integer constructor."""

    def __init__(self, stream: str) -> None:
        yaml.reader.Reader.__init__(self, stream)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)
        yaml.composer.Composer.__init__(self)
        _Constructor.__init__(self)
        yaml.resolver.Resolver.__init__(self)


def _line(mark: Any) -> str:
    return f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else "?"


def _measure(text: str, key: str, limits: Limits) -> None:
    """Walk the event stream once (no recursion) and refuse what exceeds ``limits``.

    The expanded size and height of every anchored node are remembered, so an alias
    counts its whole subtree, nodes and depth; aliases to a node still open (recursive
    documents) are refused. Depth counts nested mappings and sequences (a flat mapping
    of scalars is 1 deep).
    """
    anchored: dict[str, tuple[int, int]] = {}  # anchor -> (expanded nodes, height)
    stack: list[list] = []  # open collections: [anchor, nodes, tallest child height]
    total = 0
    open_anchors: set[str] = set()

    def add(nodes: int, height: int, mark: Any) -> None:
        """Count a node (with ``nodes`` expanded, ``height`` collection levels)."""
        nonlocal total
        total += nodes
        if total > limits.max_nodes:
            raise SceneError(key, f"{_line(mark)}: the document expands to more than "
                                  f"{limits.max_nodes} YAML nodes (nested aliases?); "
                                  f"at most {limits.max_nodes}")
        if len(stack) + height > limits.max_depth:
            raise SceneError(key, f"{_line(mark)}: nested more than {limits.max_depth} "
                                  f"levels deep; at most {limits.max_depth}")
        if stack:
            stack[-1][1] += nodes
            stack[-1][2] = max(stack[-1][2], height)

    loader = yaml.SafeLoader(text)
    try:
        while loader.check_event():
            ev = loader.get_event()
            if isinstance(ev, yaml.ScalarEvent):
                if len(ev.value) > limits.max_scalar:
                    raise SceneError(key, f"{_line(ev.start_mark)}: a text of {len(ev.value)} "
                                          f"characters; at most {limits.max_scalar}")
                add(1, 0, ev.start_mark)
                if ev.anchor:
                    anchored[ev.anchor] = (1, 0)
            elif isinstance(ev, yaml.CollectionStartEvent):
                add(1, 1, ev.start_mark)  # the parent learns its full height at the end
                if ev.anchor:
                    open_anchors.add(ev.anchor)
                stack.append([ev.anchor, 1, 0])
            elif isinstance(ev, yaml.CollectionEndEvent):
                anchor, nodes, child = stack.pop()
                if stack:
                    stack[-1][1] += nodes - 1  # its start was counted already
                    stack[-1][2] = max(stack[-1][2], child + 1)
                if anchor:
                    open_anchors.discard(anchor)
                    anchored[anchor] = (nodes, child + 1)
            elif isinstance(ev, yaml.AliasEvent):
                name = escape(str(ev.anchor), 40)
                if ev.anchor in open_anchors:
                    raise SceneError(key, f"{_line(ev.start_mark)}: alias *{name} refers to a "
                                          "node that contains it (a recursive document); "
                                          "not allowed")
                if ev.anchor not in anchored:
                    raise SceneError(key, f"{_line(ev.start_mark)}: undefined alias *{name}")
                add(*anchored[ev.anchor], ev.start_mark)
    finally:
        loader.dispose()


def load_yaml(text: str, key: str, limits: Limits = LIMITS) -> Any:
    """Parse one YAML document with :func:`yaml.safe_load` semantics, within ``limits``.

    Parameters
    ----------
    text : str
    key : str
        Name of the input in messages, with its path (``"scene s.yaml"``).
    limits : Limits

    Raises
    ------
    SceneError
        Invalid YAML (with its line), more than one document, or a bound exceeded.
    """
    try:
        _measure(text, key, limits)
        loader = _Loader(text)
        loader.max_int_digits = limits.max_int_digits
        try:
            return loader.get_single_data()
        finally:
            loader.dispose()
    except _DuplicateKey as exc:
        raise SceneError(key, f"{_line(exc.problem_mark)}: {exc.problem}") from None
    except yaml.MarkedYAMLError as exc:
        what = exc.problem or exc.context or "invalid YAML"
        raise SceneError(key, f"{_line(exc.problem_mark)}: not valid YAML "
                              f"({escape(str(what), 120)})") from None
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0] if str(exc) else "invalid YAML"
        raise SceneError(key, f"not valid YAML ({escape(first, 120)})") from None
    except RecursionError:  # defensive: _measure bounds the depth first
        raise SceneError(key, f"nested too deeply; at most {limits.max_depth} levels") from None


def load_yaml_file(path: str | Path, key: str, limits: Limits = LIMITS) -> Any:
    """:func:`read_text` then :func:`load_yaml`; messages name ``key`` and the path."""
    text = read_text(path, key, limits)
    return load_yaml(text, f"{key} {escape(str(path), 200)}", limits)
