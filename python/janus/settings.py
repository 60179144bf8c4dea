"""Physical parameters and numerical options: the library's defaults
(``janus_params_default``, ``janus_options_default``) with the caller's
changes, checked by name and type before they reach the library, which then
checks their values.

``Params`` and ``Options`` are the records generated from ``janus_params``
and ``janus_options`` (fields, units, ranges and defaults in their
docstrings). ``Options.flow`` may also be given by name: ``"none"``,
``"shear"``, ``"taylor_green"`` (a callable flow is ``Simulation(flow=...)``),
and ``Options.interactions`` by name: ``"auto"``, ``"direct"``, ``"tree"``.
"""

from __future__ import annotations

import ctypes
import dataclasses
import numbers
from typing import Any, Mapping, Optional, TypeVar, Union

from . import _abi
from ._library import lib
from .errors import InvalidParameterError, check

Params = _abi.Params
Options = _abi.Options

FLOWS = {
    "none": _abi.JANUS_FLOW_NONE,
    "shear": _abi.JANUS_FLOW_SHEAR,
    "taylor_green": _abi.JANUS_FLOW_TAYLOR_GREEN,
}
"""The background flows by name, for ``Options.flow``."""

INTERACTIONS = {
    "auto": _abi.JANUS_INTERACTIONS_AUTO,
    "direct": _abi.JANUS_INTERACTIONS_DIRECT,
    "tree": _abi.JANUS_INTERACTIONS_TREE,
}
"""How both solves sum the interactions, by name, for
``Options.interactions``: directly, through the quadtree, or by size (the
tree from ``JANUS_TREE_CROSSOVER`` particles on at ``gmres_tol >=
JANUS_TREE_CROSSOVER_TOL``, from ``JANUS_TREE_CROSSOVER_TIGHT`` at tighter
tolerances; the default)."""

NAMED = {"flow": FLOWS, "interactions": INTERACTIONS}
"""The ``Options`` fields that also take a name."""

R = TypeVar("R", _abi.Params, _abi.Options)


def _default(record: Any) -> Any:
    """The library's default of a record type (``janus_<name>_default``)."""
    c = record.C_TYPE()
    c.struct_size = ctypes.sizeof(c)
    check(getattr(lib(), f"{record.C_TYPE.__name__}_default")(c))
    return record.from_c(c)


def _field_value(record: Any, field: dataclasses.Field, value: Any) -> Any:
    """``value`` as the type of ``field``, or an error naming it."""
    name = f"{record.__name__.lower()}.{field.name}"
    if record is Options and field.name in NAMED and isinstance(value, str):
        names = NAMED[field.name]
        if value not in names:
            raise InvalidParameterError(f"{name} = {value!r}: not one of {sorted(names)}")
        return names[value]
    if field.type == "int":
        # bool is an integer: the effect switches take True and False.
        if not isinstance(value, numbers.Integral):
            raise InvalidParameterError(f"{name} must be an integer, is {value!r}")
        if not -(2**63) <= int(value) < 2**63:
            raise InvalidParameterError(f"{name} = {value} does not fit in 64 bits")
        return int(value)
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InvalidParameterError(f"{name} must be a number, is {value!r}")
    return float(value)


def _with(record: Any, base: Any, changes: Mapping[str, Any]) -> Any:
    fields = {f.name: f for f in dataclasses.fields(record)}
    values = {}
    for key, value in changes.items():
        if key not in fields:
            raise InvalidParameterError(
                f"{record.__name__.lower()} has no field {key!r} (fields: {', '.join(fields)})"
            )
        values[key] = _field_value(record, fields[key], value)
    return dataclasses.replace(base, **values)


def default_params(**changes: Any) -> _abi.Params:
    """The paper's parameters (``janus_params_default``), with ``changes``
    (field names of ``Params``: ``rho``, ``gamma``, ``repulsion_modulus``,
    ``repulsion_distance``, ``mu``, ``kbt``, ``contact_gap``)."""
    return _with(Params, _default(Params), changes)


def default_options(**changes: Any) -> _abi.Options:
    """The library's default options (``janus_options_default``: N = 16,
    GMRES 1e-13, one thread, no flow), with ``changes`` (field names of
    ``Options``, e.g. ``points=24``, ``flow="shear", shear_rate=0.05``,
    ``tolerance=1e-4``, ``interactions="tree"``)."""
    return _with(Options, _default(Options), changes)


def resolve(
    record: Any, value: Optional[Union[R, Mapping[str, Any]]], **changes: Any
) -> R:
    """A record from ``None`` (the defaults), a record (checked field by
    field) or a mapping of changes to the defaults; then ``changes`` whose
    value is not ``None``."""
    base = _default(record)
    if isinstance(value, record):
        base = _with(record, base, dataclasses.asdict(value))
    elif value is not None:
        if not isinstance(value, Mapping):
            raise InvalidParameterError(
                f"{record.__name__.lower()} must be a {record.__name__} or a mapping, "
                f"is {type(value).__name__}"
            )
        base = _with(record, base, value)
    return _with(record, base, {k: v for k, v in changes.items() if v is not None})
