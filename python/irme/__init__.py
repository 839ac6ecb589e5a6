"""irme — incremental-recursive mechanistic-empirical analysis of flexible pavements.

A thin binding of the irme C++ library (docs/python.md). SI units unless a name carries its
unit (modulus_MPa, temperature_C, strain_microstrain). Bad input raises ValueError with the
message the ``irme`` command line prints ("<field>: <what is wrong, with the value>"); a fit or
a run that is not usable raises irme.FitError / irme.SimulationError (pass ``check=False`` to get
the result with ``usable`` False instead). Long calls release the GIL.

This file only converts arguments (paths, dicts, NumPy arrays, pandas DataFrames) and results
(dicts of NumPy arrays, DataFrames when pandas is installed); every number comes from C++.

    >>> import irme
    >>> case = irme.Case(layers=[{"thickness": "150 mm", "modulus": "3 GPa", "poisson": 0.35},
    ...                          {"modulus": "100 MPa", "poisson": 0.45}],
    ...                  loads=[{"force": "40 kN", "pressure": "690 kPa"}],
    ...                  points=[[0, 0, 0.15, 1]])
    >>> r = irme.respond(case)
    >>> r.principal_strain[0, 2]      # max principal strain at the bottom of the asphalt
"""

import math
import os

from . import _irme
from ._irme import (  # noqa: F401  (re-exported)
    TENSOR_COMPONENTS,
    Case,
    FatigueModel,
    MasterCurve,
    Material,
    ResponseModel,
    Responses,
    beam_curve,
    cycles_to_stiffness_ratio,
    html_report,
    material_from_dict,
    read_material,
    respond,
    write_report,
)

__version__ = _irme.__version__

__all__ = [
    "TENSOR_COMPONENTS", "Case", "FatigueModel", "MasterCurve", "Material", "ResponseModel", "Responses",
    "beam_curve", "cycles_to_stiffness_ratio", "html_report", "material_from_dict", "read_material", "respond",
    "write_report", "fit_master_curve", "fit_fatigue", "simulate", "calibrate", "design", "reliability", "FitError", "SimulationError",
    "Result", "has_pandas",
]

try:  # pandas is optional
    import pandas as _pd
except ImportError:  # pragma: no cover - exercised on machines without pandas
    _pd = None


def has_pandas():
    """True if pandas is installed (tables are then returned as DataFrames by default)."""
    return _pd is not None


class FitError(RuntimeError):
    """A fit that did not converge or whose data do not determine the parameters.

    ``.result`` holds the full result (``usable`` False, ``message`` says why)."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


class SimulationError(RuntimeError):
    """A simulation that stopped on a numerical failure (``.result`` holds the hours up to it)."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


class Result(dict):
    """A dict whose keys are also attributes (``fit.parameters`` == ``fit["parameters"]``)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(self.keys()) + list(super().__dir__())


# ----------------------------------------------------------------------------------------------
# Argument conversion


def _is_path(x):
    return isinstance(x, (str, bytes, os.PathLike))


def _cell(v):
    """A table cell as the text a CSV file would hold (repr is the shortest round-trip form)."""
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return str(v)
    try:
        f = float(v)
    except (TypeError, ValueError):
        return str(v)
    if isinstance(v, int) or (hasattr(v, "dtype") and getattr(v.dtype, "kind", "") in "iu"):
        return str(int(v))
    return "nan" if math.isnan(f) else repr(f)


def _table(data, source="data"):
    """(header, rows of str) from a DataFrame or a dict of equal-length columns."""
    if _pd is not None and isinstance(data, _pd.DataFrame):
        header = [str(c) for c in data.columns]
        columns = [data[c].tolist() for c in data.columns]
    elif isinstance(data, dict):
        header = [str(k) for k in data.keys()]
        columns = [list(v.tolist() if hasattr(v, "tolist") else v) for v in data.values()]
    else:
        raise TypeError("expected a path, a dict of columns or a pandas DataFrame, got " + type(data).__name__)
    lengths = {len(c) for c in columns}
    if len(lengths) > 1:
        raise ValueError(source + ": the columns have different lengths: " +
                         ", ".join(f"{h} ({len(c)})" for h, c in zip(header, columns)))
    n = lengths.pop() if lengths else 0
    rows = [[_cell(c[i]) for c in columns] for i in range(n)]
    return header, rows


def _lab_options(columns, where):
    columns = dict(columns or {})
    if isinstance(where, dict):
        where = list(where.items())
    where = [(str(k), str(v)) for k, v in (where or [])]
    return columns, where


def _frame(table, as_frame):
    """A dict of columns as a DataFrame (when pandas is there and as_frame is not False)."""
    if as_frame is None:
        as_frame = _pd is not None
    if as_frame:
        if _pd is None:
            raise ImportError("as_frame=True needs pandas")
        return _pd.DataFrame(table)
    return table


def _check(result, check, error, what):
    if check and not result["usable"]:
        raise error(f"{what} is not usable: {result['message']}", result)
    return result


# ----------------------------------------------------------------------------------------------
# Fits


def fit_master_curve(data=None, *, temperature_C=None, frequency_Hz=None, modulus_MPa=None, A=9.6307,
                     VTS=-3.5047, reference_temperature_C=20.0, loading_time="1/(2*pi*f)", max_iterations=200,
                     columns=None, where=None, source=None, check=True):
    """Fits delta, alpha, beta, gamma, aT of the master curve to a frequency sweep (as
    ``irme fit master-curve``).

    ``data``: a CSV path (docs/lab-csv.md), a pandas DataFrame or a dict of columns with the
    lab-CSV headers (temperature_C, frequency_Hz, modulus_MPa, or unit variants such as
    temperature_F, modulus_GPa); or give the three arrays as keywords. ``columns`` maps canonical
    names to headers and ``where`` selects rows (the CLI's --column / --where).

    Returns a Result: curve (MasterCurve), parameters, standard_errors, covariance (p x p NumPy
    array in parameter_names order), n, rmse, r2, residual_standard_error, residuals_log10,
    usable, termination, message, summary (the material file's "fit" block). Raises FitError if
    the fit is not usable (unless check=False) and ValueError for bad data.
    """
    cols, wh = _lab_options(columns, where)
    args = (A, VTS, reference_temperature_C, loading_time, int(max_iterations))
    if data is None:
        if temperature_C is None or frequency_Hz is None or modulus_MPa is None:
            raise TypeError("give data, or temperature_C, frequency_Hz and modulus_MPa")
        data = {"temperature_C": temperature_C, "frequency_Hz": frequency_Hz, "modulus_MPa": modulus_MPa}
    if _is_path(data):
        r = _irme._fit_master_curve_file(os.fspath(data), cols, wh, *args)
    else:
        header, rows = _table(data)
        r = _irme._fit_master_curve_table(source or "data", header, rows, cols, wh, *args)
    return _check(Result(r), check, FitError, "the master-curve fit")


def fit_fatigue(data, master_curve, *, stiffness_ratio_cutoff=0.3, initial_cycle=50, free=(), max_iterations=200,
                columns=None, where=None, source=None, check=True):
    """Fits the fatigue model (A, beta, alpha0 [, gamma, delta, alpha1]) to constant-strain 4PB
    beam tests with a known master curve (as ``irme fit fatigue``).

    ``data``: a CSV path, DataFrame or dict of columns temperature_C, frequency_Hz,
    strain_microstrain, cycles, stiffness_MPa [, specimen]. ``master_curve``: a MasterCurve, a
    Material or a material file path. ``free``: any of "gamma", "delta", "alpha1" (a list or the
    CLI's comma-separated string).

    Returns a Result: fatigue (FatigueModel), parameters, standard_errors, covariance, beams
    (per beam: measured and fitted cycles to half stiffness, curves), warnings, n, rmse, r2,
    usable, message, summary. Raises FitError if not usable (unless check=False).
    """
    if _is_path(master_curve):
        master_curve = read_material(os.fspath(master_curve))
    if isinstance(master_curve, Material):
        master_curve = master_curve.master_curve
    free = free if isinstance(free, str) else ",".join(free)
    cols, wh = _lab_options(columns, where)
    args = (float(stiffness_ratio_cutoff), float(initial_cycle), free, int(max_iterations))
    if _is_path(data):
        r = _irme._fit_fatigue_file(os.fspath(data), master_curve, cols, wh, *args)
    else:
        header, rows = _table(data)
        r = _irme._fit_fatigue_table(source or "data", header, rows, master_curve, cols, wh, *args)
    return _check(Result(r), check, FitError, "the fatigue fit")


# ----------------------------------------------------------------------------------------------
# Simulation and calibration


def _project_arg(project):
    if isinstance(project, dict):
        return project
    if _is_path(project):
        return os.fspath(project)
    raise TypeError("project: expected a path or a dict, got " + type(project).__name__)


def _sets(set):
    if set is None:
        return []
    if isinstance(set, str):
        return [set]
    if isinstance(set, dict):
        import json
        return [f"{k}={json.dumps(v)}" for k, v in set.items()]
    return [str(s) for s in set]


def simulate(project, *, set=None, directory=None, as_frame=None, check=True):
    """Runs an HVS test simulation (as ``irme simulate``) and returns the results in memory.

    ``project``: a project file path or a dict (docs/project-file.md); ``directory`` resolves the
    dict's relative file names (default: the current folder; for a path, its folder). ``set``:
    overrides as the CLI's --set ("/shift_factor=2", or a list of them, or a dict
    {"/shift_factor": 2}).

    Returns a Result: usable, message, hours, summary (summary.json), history (history.csv: one
    row per hour), deflections (deflections.csv), inputs (structure, traffic, climate), files
    (the files the CLI writes, name -> text). Tables are DataFrames when pandas is installed
    (as_frame=None) or dicts of NumPy arrays (as_frame=False).
    """
    r = Result(_irme._simulate(_project_arg(project), _sets(set), directory))
    r["history"] = _frame(r["history"], as_frame)
    r["deflections"] = _frame(r["deflections"], as_frame)
    return _check(r, check, SimulationError, "the simulation")


def calibrate(project, measured, *, parameters=("/shift_factor",), set=None, max_iterations=50, directory=None,
              as_frame=None, check=True):
    """Fits project values (φ by default) to measured MDD deflections (as ``irme calibrate``).

    ``measured``: a CSV path, a DataFrame or a dict with columns repetitions, load_kN, station,
    depth_m, deflection_m. ``parameters``: JSON pointers of numeric project values.

    Returns a Result: usable, message, parameters ({pointer: {value, standard_error, initial,
    log_transformed}}), rmse_log10, n, iterations, simulations, termination, statistics (as
    the lab fits': covariance, standard errors, n, p, ssr, rmse, residual_standard_error, in
    log10 of the deflection), calculated (at the measured rows), curves (regular records with the
    calibrated values), summary (calibration.json), inputs, files. Raises FitError if not usable
    (unless check=False).
    """
    if not _is_path(measured):
        if not (isinstance(measured, dict) or (_pd is not None and isinstance(measured, _pd.DataFrame))):
            raise TypeError("measured: expected a path, a dict of columns or a DataFrame")
        # The cells as a CSV file holds them: read by the CLI's reader, with its rules and messages
        # ("measured:<line>: column 'deflection_m': ..."; row i is line i + 2).
        measured = ("measured", *_table(measured, "measured"))
    else:
        measured = os.fspath(measured)
    parameters = [parameters] if isinstance(parameters, str) else list(parameters)
    r = Result(_irme._calibrate(_project_arg(project), measured, parameters, _sets(set), int(max_iterations),
                                directory))
    r["calculated"] = _frame(r["calculated"], as_frame)
    r["curves"] = _frame(r["curves"], as_frame)
    return _check(r, check, FitError, "the calibration")


def design(project, *, set=None, directory=None, exact=False, threads=1, as_frame=None, check=True):
    """Runs a pavement's design life (as ``irme design``, deterministic) and returns it in memory.

    ``project``: a design project file path or a dict (docs/design-project.md); ``directory``
    resolves the dict's relative file names; ``set``: overrides as the CLI's --set; ``exact``: the
    brute-force responses (as ``--exact``); ``threads``: threads of the run (as ``--threads``; 0 =
    all cores; the results do not depend on it). Monte Carlo: ``reliability()``.

    Returns a Result: usable, message, increments, failures ({"cracking": {limit (PWC %),
    age_years}, "rutting": {limit (m), age_years}}, age None when not reached), distress (distress.csv: one row per increment),
    periods (periods.csv), summary (summary.json), files (name -> text, as the CLI writes them).
    Raises SimulationError if the run stopped on a numerical failure (unless check=False).
    """
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 0:
        raise ValueError(f"threads: expected an integer >= 0, got {threads!r}")
    r = Result(_irme._design(_project_arg(project), _sets(set), directory, bool(exact), threads))
    r["distress"] = _frame(r["distress"], as_frame)
    r["periods"] = _frame(r["periods"], as_frame)
    return _check(r, check, SimulationError, "the design run")


def reliability(project, *, realisations=None, seed=None, set=None, directory=None, threads=0, as_frame=None,
                check=True):
    """Runs a Monte Carlo design (as ``irme design --realisations N --seed S --threads T``) in memory.

    ``project``: a design project file path or a dict with a ``variability`` block
    (docs/reliability.md); ``realisations`` and ``seed`` default to the block's (60 and 1 unless it
    says otherwise); ``threads``: 0 = all cores (the results do not depend on it); ``set`` and
    ``directory`` as for ``design()``.

    Returns a Result: usable, message, realisations, seed, reliability (reliability.csv: per
    increment the failure fractions p_cracking, p_rutting, p_either and the 10/50/90 % quantiles of
    PWC and rut), samples (realisations.csv: each realisation's sampled values and ages at failure),
    distress (the mean project's distress.csv), summary (summary.json with its "reliability"
    object), files (name -> text, as the CLI writes them). Raises SimulationError if a run
    stopped on a numerical failure (unless check=False).
    """
    def count(name, v):
        if v is None:
            return -1
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise ValueError(f"{name}: expected an integer >= 0, got {v!r}")
        return v
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 0:
        raise ValueError(f"threads: expected an integer >= 0, got {threads!r}")
    r = Result(_irme._reliability(_project_arg(project), _sets(set), directory, count("realisations", realisations),
                                  count("seed", seed), threads))
    for key in ("reliability", "samples", "distress"):
        r[key] = _frame(r[key], as_frame)
    return _check(r, check, SimulationError, "the Monte Carlo run")
