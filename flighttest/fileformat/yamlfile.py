"""Safe YAML loading with line numbers for validation errors.

Files are read with ``yaml.SafeLoader`` only: tags never construct Python objects. Duplicate keys,
which PyYAML silently merges, are reported. Pydantic validation errors are mapped back to the line
of the offending node by walking the composed node tree along the error's location. A file format
may refuse every explicit tag (:func:`tag_problems`) and hint at YAML 1.1's booleans
(:func:`yaml11_hint`), as the campaign file does.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from ..errors import InputError, Problem

__all__ = ["load_yaml", "line_of", "problems_from_validation", "validate", "tag_problems", "yaml11_hint",
           "MAX_FILE_BYTES", "MAX_NODES", "MAX_DEPTH"]

#: Largest input file read [bytes] (a 100,000-point campaign written point by point is ~10 MB).
MAX_FILE_BYTES = 64 * 2**20
#: Most YAML nodes a file may expand to once its aliases are followed (a "billion laughs" file
#: expands a few lines to ~10^9 nodes; a 100,000-point campaign has ~10^6).
MAX_NODES = 5_000_000
#: Deepest nesting of mappings and lists a file may have (a campaign file has 5 levels, an aircraft
#: file 4; deeper nesting would exhaust Python's recursion in the validation).
MAX_DEPTH = 50


def load_yaml(path: str | Path) -> tuple[Any, yaml.Node | None, str]:
    """Read a YAML file safely.

    Returns
    -------
    data, root_node, text
        The plain data (dicts, lists, strings, numbers), its node tree (for line numbers) and the
        raw text.

    Raises
    ------
    InputError
        If the file is missing, unreadable, not YAML, uses tags, has duplicate keys, or is empty.
    """
    try:
        return _load(path)
    except InputError as exc:  # a problem of the whole file is at its line 1
        raise InputError([dataclasses.replace(p, line=p.line or 1) for p in exc.problems]) from None


def _load(path: str | Path) -> tuple[Any, yaml.Node | None, str]:
    """:func:`load_yaml`, its problems possibly without a line."""
    file = str(path)
    text = _read_text(Path(path), file)
    try:
        root = _compose(text)
        size, depth = _expanded_size(root) if "&" in text else _plain_size(root)
        if size > MAX_NODES:
            raise InputError.single(file, f"the YAML aliases expand this file to more than {MAX_NODES:,} nodes or into itself "
                                    "(an alias bomb?); write the values out")
        if depth > MAX_DEPTH:
            raise InputError.single(file, f"not valid YAML for flighttest: nested too deeply (more than {MAX_DEPTH} levels)")
        data = yaml.SafeLoader("").construct_document(root) if root is not None else None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        line = mark.line + 1 if mark is not None else None
        reason = getattr(exc, "problem", None) or str(exc)
        if "could not determine a constructor" in str(exc):
            reason = "YAML tags are not allowed (" + str(reason).strip() + ")"
        elif "'\\t'" in str(reason):
            reason = f"{reason} (a tab: YAML indents and separates with spaces only)"
        raise InputError.single(file, f"not valid YAML: {reason}", line=line) from None
    except RecursionError:
        raise InputError.single(file, f"not valid YAML for flighttest: nested too deeply (more than {MAX_DEPTH} levels)") from None
    if data is None:
        raise InputError.single(file, "the file is empty")
    problems = list(_duplicate_keys(root, file))
    if problems:
        raise InputError(problems)
    return data, root, text


def _compose(text: str) -> yaml.Node | None:
    """The node tree of ``text``: by libyaml (6x faster) when it is installed and reads the text, else
    by PyYAML's own parser, whose messages the error path reports. A text with a tab goes to PyYAML,
    which refuses a tab after ``key:`` where libyaml accepts it: a file reads alike on every machine."""
    if _fast_loader(text) is not yaml.SafeLoader:
        try:
            return yaml.compose(text, Loader=_fast_loader(text))
        except yaml.YAMLError:
            pass
    return yaml.compose(text, Loader=yaml.SafeLoader)


def _fast_loader(text: str) -> type:
    """libyaml's safe loader if it is installed and ``text`` has no tab (see :func:`_compose`)."""
    fast = getattr(yaml, "CSafeLoader", None)
    return fast if fast is not None and "\t" not in text else yaml.SafeLoader


def _read_text(path: Path, file: str) -> str:
    """The UTF-8 text of a regular file of at most :data:`MAX_FILE_BYTES`."""
    try:
        if not path.exists():
            raise InputError.single(file, "file not found")
        if not path.is_file():
            raise InputError.single(file, "not a regular file (a folder, device or pipe); give a YAML file")
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise InputError.single(file, f"the file is {size / 2**20:.0f} MiB; flighttest reads files of at most "
                                    f"{MAX_FILE_BYTES // 2**20} MiB")
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError.single(file, f"cannot read the file: {exc.strerror or exc}") from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise InputError.single(file, f"byte 0x{raw[exc.start]:02x} is not UTF-8; save the file as UTF-8",
                                line=line) from None


def _plain_size(root: yaml.Node | None) -> tuple[int, int]:
    """Number of nodes and depth of a tree without aliases (a text without ``&`` has no anchor)."""
    count, deepest = 0, 0
    stack = [(root, 1)] if root is not None else []
    while stack:
        node, depth = stack.pop()
        count, deepest = count + 1, max(deepest, depth)
        if isinstance(node, yaml.MappingNode):
            stack.extend((n, depth + 1) for pair in node.value for n in pair)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((n, depth + 1) for n in node.value)
    return count, deepest


def _expanded_size(root: yaml.Node | None) -> tuple[int, int]:
    """Number of nodes and depth of the tree with every alias followed, found without expanding it
    (both capped just above :data:`MAX_NODES`; an alias into its own parent counts as too many)."""
    sizes: dict[int, tuple[int, int]] = {}
    entered: set[int] = set()
    stack = [(root, False)] if root is not None else []
    while stack:  # iterative post-order: shared (aliased) nodes are counted once each, then reused
        node, children_done = stack.pop()
        if id(node) in sizes:
            continue
        children = [n for pair in node.value for n in pair] if isinstance(node, yaml.MappingNode) else (
            node.value if isinstance(node, yaml.SequenceNode) else [])
        if children_done:
            below = [sizes[id(c)] for c in children]
            sizes[id(node)] = (min(1 + sum(n for n, _ in below), MAX_NODES + 1),
                               min(1 + max((d for _, d in below), default=0), MAX_NODES + 1))
        elif id(node) in entered:  # an alias to one of its own parents: infinite
            return MAX_NODES + 1, MAX_NODES + 1
        else:
            entered.add(id(node))
            stack.append((node, True))
            stack.extend((c, False) for c in children if id(c) not in sizes)
    return sizes.get(id(root), (0, 0))


def _duplicate_keys(node: yaml.Node | None, file: str, path: str = "", seen_nodes: set[int] | None = None):
    # An aliased node is the same object wherever it is used: check it once.
    seen_nodes = set() if seen_nodes is None else seen_nodes
    if id(node) in seen_nodes:
        return
    seen_nodes.add(id(node))
    if isinstance(node, yaml.MappingNode):
        seen: set[str] = set()
        for key, value in node.value:
            name = str(key.value)
            here = f"{path}.{name}" if path else name
            if name in seen:
                yield Problem(file, key.start_mark.line + 1, here, "duplicate key")
            seen.add(name)
            yield from _duplicate_keys(value, file, here, seen_nodes)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            yield from _duplicate_keys(item, file, f"{path}.{i}" if path else str(i), seen_nodes)


def line_of(root: yaml.Node | None, loc: tuple) -> int | None:
    """1-based line of the node at ``loc`` (keys and list indices), or of its nearest parent."""
    node, line = root, (root.start_mark.line + 1 if root is not None else None)
    for part in loc:
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if str(key.value) == str(part):
                    node, line = value, key.start_mark.line + 1
                    break
            else:
                return line
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
            line = node.start_mark.line + 1
        else:
            return line
    return line


#: A check of a whole model (a pydantic model validator) may name the field its message is about by
#: starting the message with the field's dotted path below that model: ``"engines.3.name: ..."``, or
#: with a key of that model the file gives: ``"speed: ..."``.
_FIELD_IN_MESSAGE = re.compile(r"([A-Za-z_]\w*(?:\.\w+)*): (.*)", re.S)


def _node_at(root: yaml.Node | None, loc: tuple) -> yaml.Node | None:
    """The node at ``loc`` (keys and list indices), or None when the file has none there."""
    node = root
    for part in loc:
        if isinstance(node, yaml.MappingNode):
            node = next((v for k, v in node.value if str(k.value) == str(part)), None)
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
        else:
            return None
    return node


def _without_tags(root: yaml.Node | None, loc: tuple, missing: bool) -> tuple:
    """``loc`` without the tags pydantic puts in it for a tagged union (``schedule``, ``by_altitude``):
    keys the file does not have at that place, but for the last key of a ``missing`` error."""
    node, kept = root, []
    for i, part in enumerate(loc):
        if node is None or isinstance(part, int):
            kept.append(part)
            node = node.value[part] if isinstance(node, yaml.SequenceNode) and isinstance(part, int) \
                and part < len(node.value) else None
            continue
        if isinstance(node, yaml.MappingNode):
            keys = {str(k.value): v for k, v in node.value}
            if str(part) in keys or "<<" in keys:  # a merge key: the file's keys are not all here
                kept.append(part)
                node = keys.get(str(part))
                continue
            if missing and i == len(loc) - 1:
                kept.append(part)
        # else: a scalar or a list has no key, a mapping lacks this one: a tag, left out
    return tuple(kept)


#: What a file has in place of a pydantic type's name (which the user never wrote).
_KINDS = {dict: "a mapping", list: "a list", str: "text", bool: "true or false", int: "a number", float: "a number"}
#: The wording of pydantic's type and bound errors (``Input should be ...``), by error type, from its context.
_EXPECTED = {
    "dict_type": "expected a mapping ('key: value' lines, or {{key: value}})",
    "model_type": "expected a mapping ('key: value' lines, or {{key: value}})",
    "model_attributes_type": "expected a mapping ('key: value' lines, or {{key: value}})",
    "list_type": "expected a list ('- item' lines, or [a, b])",
    "tuple_type": "expected a list ('- item' lines, or [a, b])",
    "string_type": "expected text",
    "int_type": "expected a whole number",
    "int_parsing": "expected a whole number",
    "int_from_float": "expected a whole number",
    "float_type": "expected a number",
    "float_parsing": "expected a number",
    "bool_type": "expected true or false",
    "bool_parsing": "expected true or false",
    "literal_error": "expected {expected}",
    "enum": "expected {expected}",
    "greater_than": "expected a value greater than {gt}",
    "greater_than_equal": "expected a value of at least {ge}",
    "less_than": "expected a value less than {lt}",
    "less_than_equal": "expected a value of at most {le}",
    "too_short": "expected at least {min_length} item(s), found {actual_length}",
    "too_long": "expected at most {max_length} item(s), found {actual_length}",
}


def _wording(err: dict) -> str | None:
    """``err`` in the words of a file (what to write, what was found), or None to keep pydantic's message."""
    template = _EXPECTED.get(err["type"])
    if template is None:
        return None
    try:
        message = template.format(**err.get("ctx", {}))
    except KeyError:  # a context this pydantic does not give: its own message
        return None
    found = err.get("input")
    if err["type"].startswith("too_") or found is None:
        return message
    bound = next((v for k, v in err.get("ctx", {}).items() if k in ("gt", "ge", "lt", "le")), 0)
    if isinstance(found, str) and bound != 0:  # a quantity's bound is on its SI value
        message += " in SI units (m, s, kg, N, rad)"
    if isinstance(found, (dict, list)):
        return f"{message}, found {_KINDS[type(found)]}"
    if err["type"] == "string_type" and isinstance(found, (int, float)):
        return f"{message}, found the number {found!r}: put it in quotes ('{found}') to read it as text"
    return f"{message}, found {str(found).lower() if isinstance(found, bool) else repr(found)}"


def problems_from_validation(exc: ValidationError, file: str, root: yaml.Node | None, prefix: tuple = ()) -> list[Problem]:
    """Turn a pydantic ``ValidationError`` into problems with file, line and field (the field as the
    file writes it: without the tags pydantic adds for a union)."""
    problems = []
    for err in exc.errors(include_url=False):
        loc = prefix + tuple(p for p in err["loc"] if not (isinstance(p, str) and p.startswith("function-")))
        message = err["msg"]
        for lead in ("Value error, ", "Assertion failed, "):
            if message.startswith(lead):
                message = message[len(lead) :]
        located = _FIELD_IN_MESSAGE.match(message) if err["type"] == "value_error" else None
        if located and "." not in located.group(1):  # one word: a field only if the file has that key there
            node = _node_at(root, _without_tags(root, loc, False))
            keys = {str(k.value) for k, _ in node.value} if isinstance(node, yaml.MappingNode) else set()
            located = located if located.group(1) in keys else None
        if located:  # a model's own check names the field it is about
            loc = loc + tuple(int(p) if p.isdigit() else p for p in located.group(1).split("."))
            message = located.group(2)
        loc = _without_tags(root, loc, err["type"] == "missing")
        if err["type"] == "extra_forbidden":
            message = "unknown key (check the spelling; see the documented keys)"
        elif err["type"] == "missing":
            message = "required field is missing"
        elif (worded := _wording(err)) is not None:
            message = worded
        elif "input" in err and err["type"] not in ("value_error",) and not isinstance(err["input"], (dict, list)):
            message = f"{message}, found {err['input']!r}"
        problems.append(Problem(file, line_of(root, loc), ".".join(str(p) for p in loc), message))
    return problems


def validate(model: type[BaseModel], data: Any, file: str, root: yaml.Node | None, context: dict | None = None):
    """Validate ``data`` against ``model``; raise :class:`InputError` listing every problem."""
    try:
        return model.model_validate(data, context=context)
    except ValidationError as exc:
        raise InputError(problems_from_validation(exc, file, root)) from None


def tag_problems(text: str, file: str) -> list[Problem]:
    """Every explicit YAML tag of ``text`` (``!!python/...``, ``!!binary``, ``!!str``, ``!custom``), as problems."""
    if "!" not in text:  # every tag starts with one
        return []
    for loader in dict.fromkeys((_fast_loader(text), yaml.SafeLoader)):
        problems = []
        try:
            for token in yaml.scan(text, Loader=loader):
                if isinstance(token, yaml.TagToken):
                    handle, suffix = token.value
                    problems.append(Problem(file, token.start_mark.line + 1, "",
                                            f"YAML tags are not allowed, found {(handle or '') + suffix!r}"))
            return problems
        except yaml.YAMLError:  # load_yaml has accepted the text: PyYAML's scanner reads it
            continue
    return problems


def yaml11_hint(problem: Problem) -> Problem:
    """YAML 1.1 reads ``no``, ``yes``, ``on``, ``off`` as booleans: say so where that bites."""
    if problem.message.lower().endswith(("found false", "found true")):  # (as the file writes it, or Python)
        return dataclasses.replace(problem, message=problem.message + " (YAML reads yes/no/on/off as true/false: quote the word)")
    return problem
