# SPDX-License-Identifier: BSD-3-Clause
"""Writes the type stubs of the built module: <package>/__init__.pyi and py.typed.

    python3 make_stubs.py <folder holding the built glidetrack package>

Run by the build after each build of the extension (python/CMakeLists.txt). The stubs come
from the module itself: every public class with its bases, properties, methods and
constructor, every public function, overloads as typing.overload, and the signatures the
package gives inspect (glidetrack/_api.py), so they cannot drift from the module.
"""
import ast
import inspect
import os
import re
import sys

HEADER = '''# SPDX-License-Identifier: BSD-3-Clause
# Generated from the built module by python/make_stubs.py; do not edit.
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Tuple, Union, overload

import numpy

'''


def _without_array_shapes(text):
    """numpy.ndarray[numpy.float64[12, 1]] -> numpy.ndarray (the stub cannot say the shape)."""
    out, i, key = "", 0, "numpy.ndarray["
    while True:
        j = text.find(key, i)
        if j < 0:
            return out + text[i:]
        out += text[i:j] + "numpy.ndarray"
        depth, k = 0, j + len("numpy.ndarray")
        while k < len(text):
            depth += {"[": 1, "]": -1}.get(text[k], 0)
            k += 1
            if depth == 0:
                break
        i = k


def annotation(text):
    """A pybind11 type as a valid Python annotation (Any when it is not one)."""
    if not text:
        return "Any"
    t = _without_array_shapes(text)
    t = t.replace("glidetrack.", "")
    t = re.sub(r"\bobject\b", "Any", t)
    try:
        ast.parse(t, mode="eval")
    except SyntaxError:
        return "Any"
    return t


def parameters_text(params, drop_self=False):
    out = []
    for p in params:
        if drop_self and p.name == "self":
            continue
        prefix = "*" if p.kind == p.VAR_POSITIONAL else "**" if p.kind == p.VAR_KEYWORD else ""
        text = prefix + p.name
        if p.name != "self" and not prefix:
            text += ": " + annotation(p.annotation if p.annotation is not p.empty else None)
        if p.default is not p.empty:
            text += " = ..."
        out.append(text)
    if any(p.kind == p.POSITIONAL_ONLY for p in params):
        out.append("/")
    return ", ".join(out)


def overload_lines(doc):
    """The signature lines of the overloads an overloaded pybind11 docstring lists."""
    return [m.group(1) for m in re.finditer(r"^\d+\. (\w+\(.*\).*)$", doc or "", re.MULTILINE)]


def function_lines(name, obj, api, indent="", method=False):
    doc = getattr(obj, "__doc__", None)
    if api.is_overloaded(doc):
        lines = []
        for line in overload_lines(doc):
            _, params, returns = api.parse_signature_line(line)
            sig = api.signature_of(line)
            first = "self, " if method and not params or (method and params[0][0] != "self") else ""
            text = parameters_text(list(sig.parameters.values()))
            lines.append(f"{indent}@overload")
            lines.append(f"{indent}def {name}({first}{text}) -> {annotation(returns)}: ...")
        return lines
    sig = inspect.signature(obj)
    returns = sig.return_annotation if sig.return_annotation is not sig.empty else None
    text = parameters_text(list(sig.parameters.values()))
    if method and not text.startswith("self"):
        text = "self" + (", " + text if text else "")
    return [f"{indent}def {name}({text}) -> {annotation(returns)}: ..."]


def property_type(prop):
    doc = getattr(prop.fget, "__doc__", None) or ""
    first = doc.splitlines()[0] if doc else ""
    m = re.match(r"^\((?:self|arg0): [^)]*\) -> (.*)$", first)
    return annotation(m.group(1)) if m else "Any"


def class_lines(cls, api, module, indent=""):
    bases = [b for b in cls.__bases__ if b.__module__ in (module.__name__, "builtins")
             and b.__name__ not in ("object", "pybind11_object")]
    base_text = ", ".join(b.__name__ for b in bases)
    lines = [f"{indent}class {cls.__name__}{'(' + base_text + ')' if base_text else ''}:"]
    body = indent + "    "
    n = len(lines)
    if issubclass(cls, BaseException):
        lines.append(body + "...")
        return lines
    members = getattr(cls, "__members__", None)
    if members:
        for m in members:
            lines.append(f"{body}{m}: {cls.__qualname__}")
    for name, attr in vars(cls).items():
        if isinstance(attr, type) and attr.__module__ == cls.__module__:
            lines += class_lines(attr, api, module, body)
    init = vars(cls).get("__init__")
    if init is not None and api._is_builtin(init):
        if api.is_overloaded(init.__doc__):
            lines += function_lines("__init__", init, api, body, method=True)
        else:
            sig = inspect.signature(cls)
            params = parameters_text(list(sig.parameters.values()))
            lines.append(f"{body}def __init__(self{', ' + params if params else ''}) -> None: ...")
    for name, attr in vars(cls).items():
        if name.startswith("_") or (members and name in members):
            continue
        if isinstance(attr, property):
            lines.append(f"{body}{name}: {property_type(attr)}")
        elif isinstance(attr, staticmethod):
            lines.append(f"{body}@staticmethod")
            lines += function_lines(name, getattr(cls, name), api, body)
        elif callable(getattr(cls, name)) and not isinstance(attr, type):
            lines += function_lines(name, getattr(cls, name), api, body, method=True)
    if len(lines) == n:
        lines.append(body + "...")
    return lines


def stub_text(module, api):
    out = [HEADER]
    public = [n for n in dir(module) if not n.startswith("_") and type(getattr(module, n)).__name__ != "module"]
    out.append(f"__version__: str\n")
    # classes first, bases before the classes derived from them
    classes = [getattr(module, n) for n in public if isinstance(getattr(module, n), type)]
    done, ordered = set(), []

    def add(c):
        if c in done:
            return
        for b in c.__bases__:
            if b in classes:
                add(b)
        done.add(c)
        ordered.append(c)

    for c in classes:
        add(c)
    for c in ordered:
        out.append("\n".join(class_lines(c, api, module)) + "\n")
    for n in public:
        obj = getattr(module, n)
        if isinstance(obj, type):
            continue
        if callable(obj):
            out.append("\n".join(function_lines(n, obj, api)) + "\n")
        else:
            out.append(f"{n}: {type(obj).__name__}\n")
    return "\n".join(out)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_stubs.py <folder holding the glidetrack package>")
    sys.path.insert(0, sys.argv[1])
    import glidetrack
    from glidetrack import _api

    folder = os.path.dirname(glidetrack.__file__)
    text = stub_text(glidetrack, _api)
    ast.parse(text)  # a stub that is not valid Python is a bug here, not a file to write
    for name, content in (("__init__.pyi", text), ("py.typed", "")):
        path = os.path.join(folder, name)
        old = open(path).read() if os.path.exists(path) else None
        if old != content:
            with open(path, "w") as f:
                f.write(content)


if __name__ == "__main__":
    main()
