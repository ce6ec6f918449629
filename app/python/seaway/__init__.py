"""Seaway from Python: cases, time-domain runs, hydrostatics, the panel method, RAOs, sweeps
and operability assessments.

    import seaway
    case = seaway.Case.load("resources/cases/s175_tank.yaml")
    case.set("ship.speed", "12 kn")
    result = seaway.run(case, progress=lambda t, duration: print(t, duration))
    result["roll_deg"]            # a NumPy array
    result.summary["stats"]       # the summary.json of `seaway run` as a dict

The core computes with the GIL released; a progress callback is called now and then with the
GIL taken and stops the computation when it returns False (or raises). A CancelToken stops it
from another thread. Bad input raises seaway.InputError (a ValueError) whose file, line and
key attributes say where.

Units: SI and radians, as inside Seaway; case values may carry units ("10 kn", "5 deg").
"""

import json
import math
import os

import numpy as np

from ._seaway import CancelToken, Error, InputError, __version__
from . import _seaway

__all__ = [
    "Case", "RunResult", "CancelToken", "Error", "InputError", "run", "hydrostatics", "bem",
    "raos", "sweep", "assess", "assess_time", "DOF_NAMES", "__version__",
]

# Capytaine's names of the six rigid-body degrees of freedom, in Seaway's order.
DOF_NAMES = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def _yaml_value(value):
    """A Python value as the YAML text of a case value: strings as they are (so "12 kn" keeps
    its unit, as with `seaway run --set`), everything else as JSON, which YAML reads."""
    if isinstance(value, str):
        return value
    return json.dumps(value, default=_json_default)


class Case:
    """A case file (or a dict laid out as one) with overrides, read by Seaway's own reader on
    every change, so that an error names the file, line and key at once."""

    def __init__(self, path, text=None, overrides=()):
        self._path = os.fspath(path)
        self._text = text
        self._overrides = list(overrides)
        self._info = _seaway.case_info(self._text, self._path, self._overrides)

    @classmethod
    def load(cls, path, overrides=()):
        """The case file at path, with "dotted.key=value" overrides."""
        return cls(path, None, overrides)

    @classmethod
    def from_yaml(cls, text, folder=".", name="case"):
        """A case from YAML text; relative paths in it are read from `folder`."""
        return cls(os.path.join(os.fspath(folder), name + ".yaml"), text)

    @classmethod
    def from_dict(cls, data, folder=".", name=None):
        """A case from a dict laid out as the case file (values may be strings with units)."""
        if not isinstance(data, dict):
            raise TypeError("a case is a dict of the case file's sections")
        name = name or str(data.get("name", "case"))
        return cls(os.path.join(os.fspath(folder), name + ".yaml"),
                   json.dumps(data, indent=2, default=_json_default))

    def set(self, key, value):
        """Overrides one key (a dotted path, e.g. "waves.seed"); returns the case."""
        overrides = self._overrides + [key + "=" + _yaml_value(value)]
        self._info = _seaway.case_info(self._text, self._path, overrides)
        self._overrides = overrides
        return self

    def copy(self):
        return Case(self._path, self._text, self._overrides)

    @property
    def name(self):
        return self._info["name"]

    @property
    def path(self):
        return self._path

    @property
    def folder(self):
        return self._info["folder"]

    @property
    def duration(self):
        """Simulated time of a run, s."""
        return self._info["duration"]

    @property
    def dt(self):
        return self._info["dt"]

    @property
    def overrides(self):
        return list(self._overrides)

    @property
    def text(self):
        """The YAML text (None for a case read from its file)."""
        return self._text

    def __repr__(self):
        return "seaway.Case(%r, %d overrides)" % (self.name, len(self._overrides))


def _json_default(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError("%r cannot be a case value" % (value,))


def _as_case(case):
    if isinstance(case, Case):
        return case
    if isinstance(case, dict):
        return Case.from_dict(case)
    return Case.load(case)


class RunResult:
    """A time-domain run: the recorded rows (columns as `seaway run`'s timeseries.csv) and the
    summary (its summary.json as a dict)."""

    def __init__(self, columns, data, summary, stop_reason, message, warnings):
        self.columns = list(columns)
        self.data = data
        self.summary = summary
        self.stop_reason = stop_reason
        self.message = message
        self.warnings = list(warnings)
        self._index = {c: i for i, c in enumerate(self.columns)}

    def __getitem__(self, column):
        try:
            return self.data[:, self._index[column]]
        except KeyError:
            raise KeyError("no column %r (the columns: %s)" % (column, ", ".join(self.columns)))

    def __contains__(self, column):
        return column in self._index

    def __len__(self):
        return self.data.shape[0]

    @property
    def time(self):
        return self["time_s"]

    def as_dict(self):
        """Column name -> NumPy array."""
        return {c: self.data[:, i] for i, c in enumerate(self.columns)}

    def to_csv(self, path):
        """Writes the rows as `seaway run` writes timeseries.csv (the same bytes)."""
        _seaway.write_csv(os.fspath(path), self.columns, self.data)

    def __repr__(self):
        return "seaway.RunResult(%d rows, %d columns, %s)" % (
            len(self), len(self.columns), self.stop_reason)


def run(case, progress=None, cancel=None, stats_from=0.0, threads=1, progress_interval=2.0):
    """Runs a case in the time domain (as `seaway run`) and returns a RunResult.

    case: a Case, a case file path or a dict. progress(t, duration) is called about every
    progress_interval wall seconds; returning False stops the run (stop reason "cancelled",
    the rows so far kept). cancel: a CancelToken another thread may cancel. stats_from: the
    statistics leave out the rows before this time (s). threads: of the body-nonlinear
    pressure integration (the results do not depend on it)."""
    c = _as_case(case)
    columns, data, summary, reason, message, warnings = _seaway.run_case(
        c.text, c.path, c.overrides, float(stats_from), int(threads), progress, cancel,
        float(progress_interval))
    return RunResult(columns, data, json.loads(summary), reason, message, warnings)


def hydrostatics(hull, draft=None, heel=0.0, trim=0.0, kg=None, rho=1025.0, scale=1.0,
                 lpp=None, midship=0.0, gz_heels=()):
    """Hydrostatics of a hull (a mesh file or a generator such as "box:100,20,5" or "s175"),
    as `seaway hydrostatics --json`, in SI units (angles in radians): a dict with the volume,
    centre of buoyancy, waterplane, metacentric heights, form coefficients and the 6x6
    restoring matrix; with gz_heels (rad) and kg also the free-trim GZ curve."""
    return _seaway.hydrostatics(os.fspath(hull), float(scale), draft, float(heel), float(trim),
                                kg, float(rho), lpp, float(midship),
                                [float(h) for h in gz_heels])


def bem(hull, omegas, headings=(math.pi,), depth=math.inf, lid=True, limits=True,
        rho=_seaway.RHO_SEA_WATER,
        g=_seaway.GRAVITY, draft=None, scale=1.0, symmetry="auto", body_name=None):
    """The panel method on a hull (as `seaway bem`), returned as an xarray Dataset laid out as
    Capytaine's (see seaway.xarray_layout): added_mass and radiation_damping
    (omega, radiating_dof, influenced_dof), excitation_force, Froude_Krylov_force and
    diffraction_force (omega, wave_direction, influenced_dof), hydrostatic_stiffness, with
    Capytaine's time convention e^{-i omega t} (the conjugates of Seaway's and WAMIT's
    e^{+i omega t} amplitudes). With limits, the zero- and infinite-frequency added mass are
    the entries omega = 0 (first) and omega = inf (last), as Capytaine puts them, with no
    damping and NaN forces there. seaway.xarray_layout.to_netcdf writes it as Capytaine
    does."""
    from . import xarray_layout
    r = _seaway.bem(os.fspath(hull), [float(w) for w in np.atleast_1d(omegas)],
                    [float(b) for b in np.atleast_1d(headings)], float(depth), bool(lid),
                    bool(limits), float(rho), float(g), draft, float(scale), symmetry)
    return xarray_layout.dataset(r, body_name or os.path.basename(os.fspath(hull)))


def raos(case, headings=None, wave_amplitude=None):
    """Motion RAOs of a case (as `seaway rao`): a dict of NumPy arrays keyed by the columns of
    its table (omega_rad_s, omega_e_rad_s, heading_deg, then amplitude and phase per degree of
    freedom, ...), with the keys "source" (where the coefficients came from) and
    "unconverged" (points whose roll damping linearisation did not converge)."""
    c = _as_case(case)
    text, source, unconverged = _seaway.raos(
        c.text, c.path, c.overrides,
        [] if headings is None else [float(h) for h in np.atleast_1d(headings)],
        None if wave_amplitude is None else float(wave_amplitude))
    table = _csv_table(text)
    table["source"] = source
    table["unconverged"] = unconverged
    return table


def load_raos(case, headings=None, wave_amplitude=None):
    """Hull-girder load RAOs of a case (as `seaway rao --loads`): a dict of NumPy arrays keyed
    by the columns of its table (omega_rad_s, heading_deg, x_m, then amplitude per metre of wave
    amplitude and phase of the axial force, horizontal and vertical shear, torsion, vertical and
    horizontal bending, doc/loads.md), with "closure" (what is left past the bow against the
    largest load) and "radii" and "ship_radii" (the mass distribution's and the ship's radii of
    gyration, m)."""
    c = _as_case(case)
    text, closure, radii, ship_radii = _seaway.load_raos(
        c.text, c.path, c.overrides,
        [] if headings is None else [float(h) for h in np.atleast_1d(headings)],
        None if wave_amplitude is None else float(wave_amplitude))
    table = _csv_table(text)
    table["closure"] = closure
    table["radii"] = np.array(radii)
    table["ship_radii"] = np.array(ship_radii)
    return table


def modes(case):
    """The hull girder's natural modes of a case (as `seaway modes`, its `loads: elastic:`
    section): a dict with "modes" (per elastic mode its plane, nodes, dry_hz and dry_mass_t,
    and wet_hz and wet_mass_t when wet), "beam", "wet" and "panels" as `--json` gives them, and
    "shapes", the `--csv` table (x_m, then each mode's deflection and bending moment along the
    ship) as a dict of NumPy arrays (doc/loads.md)."""
    c = _as_case(case)
    text, info = _seaway.modes(c.text, c.path, c.overrides)
    out = json.loads(info)
    out["shapes"] = _csv_table(text)
    return out


def _csv_table(text):
    """A CSV text with a header line as a dict of float arrays keyed by its columns."""
    lines = text.strip().splitlines()
    names = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]],
                      dtype=float).reshape(-1, len(names))
    return {n: values[:, i] for i, n in enumerate(names)}


def sweep(sweep_file, out, jobs=1, progress=None, cancel=None):
    """A sweep file run here on `jobs` threads, through its manifest in `out` as `seaway sweep
    FILE --out DIR` (finished cases are kept: a rerun continues); returns the path of
    out/sweep.csv. For a Dask cluster see seaway.dask.run_sweep."""
    out = os.fspath(out)
    _seaway.sweep_plan(os.fspath(sweep_file), out)
    _seaway.sweep_run_local(out, int(jobs), progress, cancel)
    _seaway.sweep_merge(out)
    return os.path.join(out, "sweep.csv")


def assess(assessment_file):
    """An operability assessment in the frequency domain (as `seaway assess`) as an xarray
    Dataset: limiting_hs (variant, speed, heading, tz, criterion) in m (inf: never limiting),
    operable (variant, speed, heading, criterion) and overall (variant, speed, heading) as
    fractions of the scatter diagram's probability; speed in m/s, heading in rad."""
    import xarray as xr
    r = _seaway.assess(os.fspath(assessment_file))
    coords = {"variant": r["variant"], "speed": r["speed"], "heading": r["heading"],
              "tz": r["tz"], "criterion": r["criterion"]}
    ds = xr.Dataset(
        {"limiting_hs": (("variant", "speed", "heading", "tz", "criterion"), r["limiting_hs"],
                         {"units": "m"}),
         "operable": (("variant", "speed", "heading", "criterion"), r["operable"]),
         "overall": (("variant", "speed", "heading"), r["overall"]),
         "limit": (("criterion",), np.array(r["limit"]))},
        coords=coords)
    ds["speed"].attrs["units"] = "m/s"
    ds["heading"].attrs["units"] = "rad"
    ds["tz"].attrs["units"] = "s"
    ds.attrs["scatter_diagram"] = r["scatter_path"]
    ds.attrs["scatter_source"] = "\n".join(r["scatter_notes"])
    return ds


def assess_time(assessment_file, out, jobs=1, progress=None):
    """The time domain's check of an assessment's conditions (as `seaway assess FILE --time
    --out DIR`): a list of dicts, one per variant and condition (speed m/s, heading rad, hs m,
    tz s), with each criterion's value over the seeds pooled ("time_domain") beside the
    frequency domain's at the same sea state ("frequency_domain", NaN where it cannot take
    the variant, "frequency_domain_why" says why), "operable" and "stop". Each run's records
    are kept in out/runs and read back by a later call (a killed assessment resumes;
    "runs_done" counts the runs made by this call). progress(done, total, seconds)."""
    return _seaway.assess_time(os.fspath(assessment_file), os.fspath(out), int(jobs), progress)
