"""The particle schema shared by case files and part files (DESIGN.md "Part files").

Every particle array lives under ``/particles`` with a fixed dtype and unit.  Particles are
stored sorted by ``idp``; the solver may reorder them internally.
"""

from __future__ import annotations

import numpy as np

TYPE_FIXED = 0
TYPE_MOVING = 1
TYPE_FLOATING = 2
TYPE_FLUID = 3
TYPE_BUFFER = 4
TYPE_NAMES = {TYPE_FIXED: "fixed", TYPE_MOVING: "moving", TYPE_FLOATING: "floating",
              TYPE_FLUID: "fluid", TYPE_BUFFER: "buffer"}

# name: (dtype, components or None for a scalar, unit, meaning)
PARTICLE_FIELDS = {
    "pos": (np.float64, 3, "m", "position"),
    "vel": (np.float32, 3, "m/s", "velocity"),
    "rho": (np.float32, None, "kg/m^3", "density"),
    "press": (np.float32, None, "Pa", "pressure (Tait equation of state)"),
    "idp": (np.uint32, None, "-", "permanent particle id"),
    "mk": (np.uint16, None, "-", "mk of the block the particle came from"),
    "type": (np.uint8, None, "-", "0 fixed, 1 moving, 2 floating, 3 fluid, 4 inout buffer"),
    "normal": (np.float32, 3, "m", "mDBC (case files only): vector from a boundary particle to "
               "the boundary limit; the ghost node is at pos + 2 normal; 0 for fluid and for "
               "particles without a normal"),
}
REQUIRED_FIELDS = ("pos", "vel", "rho", "idp", "mk", "type")

# Fields of /excluded: particles removed during the interval before a part.
EXCLUSION_REASONS = {1: "position", 2: "density", 3: "velocity", 4: "outlet"}
EXCLUDED_FIELDS = {
    "idp": (np.uint32, None, "-", "permanent particle id"),
    "pos": (np.float64, 3, "m", "position when excluded"),
    "vel": (np.float32, 3, "m/s", "velocity when excluded"),
    "rho": (np.float32, None, "kg/m^3", "density when excluded"),
    "reason": (np.uint8, None, "-", "1 position, 2 density, 3 velocity, 4 removed at an outlet"),
    "time": (np.float64, None, "s", "simulated time of the exclusion"),
}


def conform(arrays: dict, fields: dict, required=None, what: str = "particles") -> dict:
    """Arrays cast to the schema's dtypes and shapes; raises ValueError on a mismatch."""
    required = tuple(fields) if required is None else required
    out = {}
    n = None
    for name, (dtype, ncomp, _unit, _meaning) in fields.items():
        if name not in arrays or arrays[name] is None:
            if name in required:
                raise ValueError(f"{what}: missing array '{name}'")
            continue
        a = np.asarray(arrays[name])
        shape = (-1, ncomp) if ncomp else (-1,)
        a = np.ascontiguousarray(a.reshape(shape), dtype=dtype)
        if n is None:
            n = a.shape[0]
        elif a.shape[0] != n:
            raise ValueError(f"{what}: array '{name}' has {a.shape[0]} rows, expected {n}")
        out[name] = a
    unknown = set(arrays) - set(fields)
    if unknown:
        raise ValueError(f"{what}: unknown arrays {sorted(unknown)}; valid: {sorted(fields)}")
    return out


def empty_excluded() -> dict:
    """An /excluded table with no rows."""
    return {name: np.zeros((0, ncomp) if ncomp else (0,), dtype=dtype)
            for name, (dtype, ncomp, _u, _m) in EXCLUDED_FIELDS.items()}


def sort_by_idp(arrays: dict) -> dict:
    """The same particles ordered by increasing idp (the order of every file)."""
    order = np.argsort(arrays["idp"], kind="stable")
    if np.all(order == np.arange(order.size)):
        return arrays
    return {k: v[order] for k, v in arrays.items()}
