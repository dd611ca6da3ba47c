# SPDX-License-Identifier: BSD-3-Clause
"""What the package adds to the extension's classes and functions, once, at import.

- Signatures: pybind11's builtins have none that inspect can read, so every public function
  becomes a Python function (functools.wraps) with a __signature__ read from the first line of
  its pybind11 docstring, every public method of a class gets the same when it is read from the
  class, and every class a __signature__ from its __init__. An overloaded function has the
  signature (*args, **kwargs), and its docstring lists the overloads.
- Frozen copies: a property that gives a copy of settings its owner was built from (a model's
  parameters, a controller's configuration) gives a frozen copy, which raises AttributeError on
  assignment instead of ignoring it; arrays in it are read-only. copy.copy() of it is a normal,
  writeable copy.
"""
import copy as _copy
import functools
import inspect
import types
import weakref

import numpy as np

# --- signatures -----------------------------------------------------------------------------


class _DefaultText:
    """A default value as pybind11 wrote it into the signature, shown as that text."""

    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return self.text


_OPEN = {"(": ")", "[": "]", "{": "}", "<": ">"}


def _split_top_level(text, sep=","):
    """text split at `sep` outside brackets and quotes."""
    parts, depth, quote, start = [], [], None, 0
    i = 0
    while i < len(text):
        c = text[i]
        if quote:
            if c == "\\":
                i += 1
            elif c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c in _OPEN:
            depth.append(_OPEN[c])
        elif depth and c == depth[-1]:
            depth.pop()
        elif not depth and text.startswith(sep, i):
            parts.append(text[start:i])
            start = i + len(sep)
            i += len(sep) - 1
        i += 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def _closing_paren(text, open_at):
    depth, quote = 0, None
    for i in range(open_at, len(text)):
        c = text[i]
        if quote:
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
            if depth == 0:
                return i
    raise ValueError("unbalanced signature: " + text)


def parse_signature_line(line):
    """(name, [(name, annotation, default text or None)], return annotation) of a pybind11
    signature line 'name(a: T, b: U = 1) -> R'."""
    open_at = line.index("(")
    close_at = _closing_paren(line, open_at)
    name = line[:open_at].strip()
    params = []
    for p in _split_top_level(line[open_at + 1:close_at]):
        default = None
        if len(_split_top_level(p, " = ")) == 2:
            p, default = _split_top_level(p, " = ")
        pname, _, annotation = p.partition(":")
        params.append((pname.strip(), annotation.strip() or None, default))
    rest = line[close_at + 1:].strip()
    returns = rest[2:].strip() if rest.startswith("->") else None
    return name, params, returns


def is_overloaded(doc):
    lines = (doc or "").splitlines()
    return len(lines) > 1 and lines[1].strip() == "Overloaded function."


_ANY = inspect.Signature([inspect.Parameter("args", inspect.Parameter.VAR_POSITIONAL),
                          inspect.Parameter("kwargs", inspect.Parameter.VAR_KEYWORD)])


def signature_of(doc, drop_self=False):
    """The inspect.Signature of a pybind11 docstring; (*args, **kwargs) for an overloaded one."""
    if not doc or is_overloaded(doc):
        return _ANY
    _, params, returns = parse_signature_line(doc.splitlines()[0])
    if drop_self:  # a class: its __init__ without self, returning the object
        params = params[1:] if params and params[0][0] == "self" else params
        returns = None
    positional_only = any(p[0].startswith("arg") and p[0][3:].isdigit() for p in params)
    out = []
    for pname, annotation, default in params:
        if pname.startswith("**"):
            kind, pname = inspect.Parameter.VAR_KEYWORD, pname[2:]
        elif pname.startswith("*"):
            kind, pname = inspect.Parameter.VAR_POSITIONAL, pname[1:]
        elif positional_only:
            kind = inspect.Parameter.POSITIONAL_ONLY
        else:
            kind = inspect.Parameter.POSITIONAL_OR_KEYWORD
        out.append(inspect.Parameter(
            pname, kind,
            default=inspect.Parameter.empty if default is None else _DefaultText(default),
            annotation=inspect.Parameter.empty if annotation is None else annotation))
    try:
        return inspect.Signature(out, return_annotation=inspect.Signature.empty if returns is None else returns)
    except ValueError:  # e.g. a parameter without default after one with: not a Python signature
        return _ANY


def _is_builtin(f):
    return type(f).__name__ in ("builtin_function_or_method", "instancemethod")


def wrap_function(f, module="glidetrack"):
    """f as a Python function with the signature of its docstring (f itself if it has one)."""
    if not _is_builtin(f):
        return f

    @functools.wraps(f)
    def function(*args, **kwargs):
        return f(*args, **kwargs)

    function.__signature__ = signature_of(f.__doc__)
    function.__module__ = module
    return function


# Classes a Python subclass may override methods of (those with a pybind11 trampoline).
OVERRIDABLE = ()


class _Method:
    """A method of a bound class, with the method's signature whether read from the class or
    from an instance. On an instance of an overridable class (a Controller, a Reference), the
    bound C++ method itself: pybind11 looks a method up on the instance to find a Python
    override, and must find the C++ one where there is none."""

    def __init__(self, raw, owner):
        self._raw = raw
        func = raw.__func__ if hasattr(raw, "__func__") else raw
        self.__doc__ = func.__doc__
        self.__name__ = func.__name__

        @functools.wraps(func)
        def method(*args, **kwargs):
            return func(*args, **kwargs)

        method.__signature__ = signature_of(func.__doc__)
        method.__qualname__ = owner.__name__ + "." + func.__name__
        method.__module__ = owner.__module__
        self._function = method

    def __get__(self, obj, objtype=None):
        if obj is None:
            return self._function
        if isinstance(obj, OVERRIDABLE):
            return self._raw.__get__(obj, objtype)
        return types.MethodType(self._function, obj)

    @property
    def __signature__(self):
        return self._function.__signature__


def add_signatures(cls):
    """Gives the class's public methods and the class itself signatures that inspect reads."""
    for name, raw in list(vars(cls).items()):
        if name.startswith("_"):
            continue
        if isinstance(raw, type) and raw.__module__ == cls.__module__:
            add_signatures(raw)  # a nested class (an enum)
        elif type(raw).__name__ == "instancemethod":
            setattr(cls, name, _Method(raw, cls))
        elif isinstance(raw, staticmethod) and _is_builtin(raw.__func__):
            setattr(cls, name, staticmethod(wrap_function(raw.__func__, cls.__module__)))
    try:
        inspect.signature(cls)
    except (ValueError, TypeError):
        init = vars(cls).get("__init__")
        doc = getattr(init, "__doc__", None) if init is not None and _is_builtin(init) else None
        cls.__signature__ = signature_of(doc, drop_self=True) if doc and doc.startswith("__init__(") else _ANY


# --- frozen copies --------------------------------------------------------------------------

_frozen = {}  # id of a live frozen object -> what it is a copy of
_guarded = set()


def _frozen_setattr(self, name, value):
    where = _frozen.get(id(self))
    if where is not None:
        raise AttributeError(
            f"cannot set {type(self).__name__}.{name}: this is a frozen copy of {where}, so the assignment "
            "would change nothing; change a copy.copy() of it and build a new object from that")
    object.__setattr__(self, name, value)


def _frozen_getattribute(self, name):
    value = object.__getattribute__(self, name)
    if _frozen and not name.startswith("_"):
        where = _frozen.get(id(self))
        if where is not None and (isinstance(value, np.ndarray) or type(value) in _guarded):
            value = _freeze(value, where)
    return value


def _guard(cls):
    if cls in _guarded:
        return
    _guarded.add(cls)
    cls.__setattr__ = _frozen_setattr
    cls.__getattribute__ = _frozen_getattribute
    # the classes of its fields, which a frozen object gives frozen too
    try:
        sample = cls()
    except TypeError:
        return
    for name, attr in vars(cls).items():
        if isinstance(attr, property) and not name.startswith("_"):
            try:
                value = getattr(sample, name)
            except Exception:  # noqa: BLE001 - a field that cannot be read on a default object
                continue
            if hasattr(type(value), "__copy__") and type(value).__module__ == cls.__module__:
                _guard(type(value))


def _freeze(value, where):
    if isinstance(value, np.ndarray):
        value.setflags(write=False)
    elif isinstance(value, (list, tuple)):
        value = tuple(_freeze(v, where) for v in value)
    elif type(value) in _guarded and id(value) not in _frozen:
        key = id(value)
        _frozen[key] = where
        weakref.finalize(value, _frozen.pop, key, None)
    return value


def freeze_property(cls, name, value_class, hint):
    """cls.name gives a frozen copy (of value_class objects): `hint` says what it is a copy of."""
    original = vars(cls)[name]
    _guard(value_class)
    where = f"{cls.__name__}.{name} ({hint})"

    def fget(self):
        value = original.fget(self)
        if isinstance(value, (list, tuple)):
            return _freeze(tuple(value), where)  # its items are copies already
        return _freeze(_copy.copy(value), where)

    fget.__doc__ = original.fget.__doc__  # its signature line names the type (the stubs read it)
    setattr(cls, name, property(fget, original.fset, doc=original.__doc__))


def is_frozen(obj):
    """True for a frozen copy (see freeze_property)."""
    return id(obj) in _frozen
