"""pads: precision attitude determination mission design, from Python.

The analyses of the ``pads`` command line on scenario dicts (the JSON scenario document as a
dict; ``None`` or ``{}`` is the default scenario)::

    import pads
    a = pads.availability({"tracker": {"mag_limit": 4.0}})
    len(a["sightings"]), a["gaps"]["max_deg"]
    c = pads.covariance({})
    c["dense"]["t_s"], c["dense"]["sigma_arcsec"]      # numpy arrays, (1000,) and (1000, 3)
    t = pads.trade({}, vary={"tracker.gimbal_freedom_deg": "20:90:10"},
                   metrics=["max_gap_deg", "mean_sigma_arcsec"])
    pads.trade_grid(t, "mean_sigma_arcsec")             # shape (8, 3), NaN where a point failed

Each result is the dict ``pads <command>`` prints as JSON for the same scenario and options,
with every list of numbers (or of booleans) a numpy array, and every list of equal-length number
lists a 2-D array (``to_json`` turns a result back into plain JSON values). The analyses run
with the GIL released: Python threads run them in parallel. Invalid input raises
:class:`PadsError`, carrying the field, the value, the allowed range and the reason.
"""

from __future__ import annotations

import json
import math
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _pads

__all__ = [
    "PadsError",
    "availability",
    "covariance",
    "budget",
    "compare",
    "simulate",
    "trade",
    "trade_fields",
    "trade_grid",
    "to_json",
    "__version__",
]

__version__ = _pads.version()

#: Samples of the dense sigma(t) history of :func:`covariance` (the CLI's default).
DEFAULT_DENSE_POINTS = 1000
#: Gyro sample rate of :func:`simulate`, Hz (the CLI's default).
DEFAULT_GYRO_RATE_HZ = 10.0

Scenario = Union[Mapping[str, Any], str, None]


class PadsError(ValueError):
    """Invalid input: a scenario field (or an argument) out of its allowed range.

    ``field`` is the dotted document path (``"tracker.gimbal_freedom_deg"``), ``value`` the
    offending value as JSON text, ``allowed`` the allowed values or range, ``reason`` what is
    wrong; ``errors`` lists every invalid field (dicts with those four keys; the first is the
    one above) and ``kind`` is ``"validation"``, ``"catalog"`` or ``"no_user_catalog"``.
    """

    def __init__(self, doc: Mapping[str, Any]):
        self.kind: str = doc.get("kind", "validation")
        self.field: str = doc.get("field", "")
        self.value: str = doc.get("value", "")
        self.allowed: str = doc.get("allowed", "")
        self.reason: str = doc.get("reason", "")
        self.errors: list = list(doc.get("errors", []))
        super().__init__(doc.get("message") or f"{self.field} = {self.value}: {self.reason}")


def _call(fn, *args):
    try:
        return json.loads(fn(*args))
    except _pads.InputError as e:
        raise PadsError(json.loads(e.args[0])) from None


def _scenario_text(scenario: Scenario) -> str:
    if scenario is None:
        return ""
    if isinstance(scenario, str):
        return scenario
    return json.dumps(scenario, default=_json_default)


def _json_default(v):
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    raise TypeError(f"{type(v).__name__} is not JSON")


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _arrays(v):
    """Lists of numbers (or booleans) → numpy arrays; lists of equal-length number lists → 2-D."""
    if isinstance(v, dict):
        return {k: _arrays(x) for k, x in v.items()}
    if isinstance(v, list):
        if v and all(_is_number(x) for x in v):
            ints = all(isinstance(x, int) for x in v)
            return np.array(v, dtype=np.int64 if ints else np.float64)
        if v and all(isinstance(x, bool) for x in v):
            return np.array(v, dtype=bool)
        if (
            v
            and all(isinstance(x, list) and x and all(_is_number(y) for y in x) for x in v)
            and len({len(x) for x in v}) == 1
        ):
            return np.array(v, dtype=np.float64)
        return [_arrays(x) for x in v]
    return v


def to_json(result):
    """A result with its numpy arrays back as lists: the JSON document the CLI prints."""
    if isinstance(result, dict):
        return {k: to_json(x) for k, x in result.items()}
    if isinstance(result, (list, tuple)):
        return [to_json(x) for x in result]
    if isinstance(result, np.ndarray):
        return result.tolist()
    if isinstance(result, np.generic):
        return result.item()
    return result


def availability(scenario: Scenario = None, *, catalog_csv: Optional[str] = None) -> dict:
    """Star availability over one orbit (``pads availability``): the single gimbal's sightings,
    gaps and rejections, each fixed head's availability, or the two-axis tracker's candidates.
    ``catalog_csv``: the text of a user catalog for ``"catalog": "user"``."""
    return _arrays(_call(_pads.availability, _scenario_text(scenario), catalog_csv))


def covariance(
    scenario: Scenario = None,
    *,
    dense_points: int = DEFAULT_DENSE_POINTS,
    catalog_csv: Optional[str] = None,
) -> dict:
    """Attitude and gyro-bias covariance over the run (``pads covariance``): per-update
    history, the dense sigma(t) history (``dense``), performance measures, final bias sigma."""
    return _arrays(
        _call(_pads.covariance, _scenario_text(scenario), int(dense_points), catalog_csv)
    )


def budget(scenario: Scenario = None, *, catalog_csv: Optional[str] = None) -> dict:
    """The attitude error budget with pass/fail against the goal (``pads budget``)."""
    return _arrays(_call(_pads.budget, _scenario_text(scenario), catalog_csv))


def compare(
    scenario: Scenario = None, *, dense_points: int = 0, catalog_csv: Optional[str] = None
) -> dict:
    """Single-axis gimbal vs two-axis gimbal vs fixed heads on one scenario (``pads compare``)."""
    return _arrays(
        _call(_pads.compare, _scenario_text(scenario), int(dense_points), catalog_csv)
    )


def simulate(
    scenario: Scenario = None,
    *,
    runs: int = 20,
    seed: int = 1,
    gyro_rate_hz: float = DEFAULT_GYRO_RATE_HZ,
    catalog_csv: Optional[str] = None,
) -> dict:
    """Nonlinear truth + EKF runs against the covariance analysis (``pads simulate``): NEES,
    RMS error vs sigma per axis and the first run's histories (``first_run``)."""
    return _arrays(
        _call(
            _pads.simulate,
            _scenario_text(scenario),
            int(runs),
            int(seed),
            float(gyro_rate_hz),
            catalog_csv,
        )
    )


Vary = Union[Mapping[str, Any], Sequence[Any]]


def _vary_list(vary: Vary) -> list:
    """``{"path": spec-or-values}``, ``[("path", spec)]``, ``["path=spec"]`` or
    ``[{"path", "values"}]`` → the definition's ``vary`` list."""
    if isinstance(vary, Mapping):
        items: Iterable = vary.items()
    else:
        items = vary
    out = []
    for i, item in enumerate(items):
        if isinstance(item, Mapping):
            out.append(dict(item))
            continue
        if isinstance(item, str):
            path, sep, spec = item.partition("=")
            if not sep:
                raise PadsError(
                    {
                        "field": f"vary[{i}]",
                        "value": json.dumps(item),
                        "allowed": "PATH=SPEC, e.g. tracker.mag_limit=3:5:0.5",
                        "reason": "no '='",
                    }
                )
            item = (path.strip(), spec.strip())
        path, values = item
        if isinstance(values, np.ndarray):
            values = values.tolist()
        elif not isinstance(values, str):
            values = list(values) if isinstance(values, (list, tuple, range)) else values
        out.append({"path": path, "values": values})
    return out


def _parse(scenario: Scenario):
    if scenario is None:
        return {}
    if isinstance(scenario, str):
        return json.loads(scenario) if scenario.strip() else {}
    return scenario


def trade(
    scenario: Scenario = None,
    *,
    vary: Vary,
    metrics: Optional[Sequence[str]] = None,
    points: Union[Sequence[int], range, None] = None,
    catalog_csv: Optional[str] = None,
) -> dict:
    """A trade study (``pads trade --vary ... --metrics ...``): every combination of 1-3
    varied inputs, each design point's metrics or its error.

    ``vary``: ``{"tracker.gimbal_freedom_deg": "20:90:10", "gyro.preset": ["stim300",
    "ln200s"]}`` (a ``start:stop:step`` / ``a,b,c`` spec or a list per document path).
    ``metrics``: metric names (default: all). ``points``: only these point indices (a
    ``range`` for a contiguous shard), to spread one study over processes or machines —
    the points of the shards together are the points of the whole study.

    Returns ``axes`` (path, label, unit, values, current), ``metrics``, ``shape`` and
    ``points`` (``index``, ``values``, and ``metrics`` or ``error``); see :func:`trade_grid`.
    """
    definition = {"scenario": _parse(scenario), "vary": _vary_list(vary)}
    if metrics is not None:
        definition["metrics"] = list(metrics)
    if points is None:
        range_text = None
    elif isinstance(points, range) and points.step == 1:
        range_text = json.dumps({"start": points.start, "count": len(points)})
    else:
        range_text = json.dumps({"points": [int(i) for i in points]})
    text = json.dumps(definition, default=_json_default)
    return _arrays(_call(_pads.trade, text, range_text, catalog_csv))


def trade_fields(scenario: Scenario = None) -> list:
    """Every input a study may vary (path, label, unit, allowed, default range) with the
    scenario's current value (``pads trade --fields``)."""
    return _call(_pads.trade_fields, _scenario_text(scenario))


def trade_grid(result: Mapping[str, Any], metric: str, points=None) -> np.ndarray:
    """Metric ``metric`` of a trade study as an array over the grid: shape ``result["shape"]``
    (plus 3 for per-axis metrics), NaN where a point failed or was not computed. ``points``:
    the points to use (default: ``result["points"]``; e.g. the shards of a study joined)."""
    shape = tuple(int(n) for n in result["shape"])
    pts = result["points"] if points is None else points
    per_axis = None
    for p in pts:
        v = p.get("metrics", {}).get(metric)
        if v is not None:
            per_axis = np.ndim(v) == 1
            break
    full = shape + ((3,) if per_axis else ())
    grid = np.full(full, math.nan)
    for p in pts:
        v = p.get("metrics", {}).get(metric)
        if v is None:
            continue
        grid[np.unravel_index(int(p["index"]), shape)] = np.asarray(v, dtype=np.float64)
    return grid
