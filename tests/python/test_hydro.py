"""Hydrostatics, the panel method and RAOs from Python: against analytic values and against the
command line's own files (WAMIT files of `seaway bem`, the table of `seaway rao`)."""

import math
import os

import numpy as np
import pytest

import seaway
from conftest import seaway_cli, source


def test_hydrostatics_of_a_box_is_the_analytic_one():
    L, B, D, T, kg, rho, g = 100.0, 20.0, 12.0, 5.0, 6.0, 1025.0, seaway._seaway.GRAVITY
    h = seaway.hydrostatics("box:%g,%g,%g" % (L, B, D), draft=T, kg=kg, rho=rho,
                            gz_heels=[math.radians(5), math.radians(10)])
    assert h["volume_m3"] == pytest.approx(L * B * T, rel=1e-12)
    assert h["displacement_kg"] == pytest.approx(rho * L * B * T, rel=1e-12)
    assert h["kb_m"] == pytest.approx(T / 2, rel=1e-12)
    assert h["bmt_m"] == pytest.approx(B ** 2 / (12 * T), rel=1e-12)
    assert h["gmt_m"] == pytest.approx(T / 2 + B ** 2 / (12 * T) - kg, rel=1e-12)
    assert h["awp_m2"] == pytest.approx(L * B, rel=1e-12)
    C = h["restoring_matrix"]
    assert C.shape == (6, 6)
    assert C[2, 2] == pytest.approx(rho * g * L * B, rel=1e-12)
    # A wall-sided box: GZ = sin(phi) (GM + BM tan^2(phi) / 2) until the deck or bilge.
    for phi, gz in zip(h["gz_heel_rad"], h["gz_m"]):
        expected = math.sin(phi) * (h["gmt_m"] + 0.5 * h["bmt_m"] * math.tan(phi) ** 2)
        assert gz == pytest.approx(expected, rel=1e-6)


def read_wamit(prefix, rho, g):
    """The .1 and .3 files by their documented layout (WAMIT User Manual v7 section 4, L = 1):
    A = rho Abar, B = rho omega Bbar, X = rho g Xbar."""
    added, damping, excitation = {}, {}, {}
    for line in open(prefix + ".1"):
        f = line.split()
        per, i, j = float(f[0]), int(f[1]) - 1, int(f[2]) - 1
        if per <= 0:
            continue
        w = 2 * math.pi / per
        added[(w, i, j)] = rho * float(f[3])
        damping[(w, i, j)] = rho * w * float(f[4])
    for line in open(prefix + ".3"):
        f = line.split()
        w, beta, i = 2 * math.pi / float(f[0]), math.radians(float(f[1])), int(f[2]) - 1
        excitation[(w, beta, i)] = rho * g * complex(float(f[5]), float(f[6]))
    return added, damping, excitation


def test_the_panel_method_dataset_is_the_wamit_files_in_capytaines_layout(tmp_path):
    omegas, headings = [0.5, 1.0, 2.0], [0.0, 45.0]
    seaway_cli("bem", "--hull", "hemisphere:1@200", "--omega", "0.5,1,2", "--headings",
               "0,45", "--out", tmp_path / "h")
    ds = seaway.bem("hemisphere:1@200", omegas, headings=[math.radians(b) for b in headings])
    rho, g = float(ds.rho), float(ds.g)
    assert set(ds.dims) == {"omega", "wave_direction", "radiating_dof", "influenced_dof"}
    assert list(ds.radiating_dof.values) == list(seaway.DOF_NAMES)
    assert ds.added_mass.dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds.excitation_force.dims == ("omega", "wave_direction", "influenced_dof")
    # The limits are the first and the last omega, as in Capytaine's datasets.
    assert ds.omega.values[0] == 0.0 and ds.omega.values[-1] == math.inf
    assert np.isnan(ds.excitation_force.values[[0, -1]]).all()
    limits = ds.isel(omega=[0, -1])
    ds = ds.isel(omega=slice(1, -1))
    added, damping, excitation = read_wamit(str(tmp_path / "h"), rho, g)
    scale_a = max(abs(v) for v in added.values())
    scale_b = max(abs(v) for v in damping.values())
    scale_x = max(abs(v) for v in excitation.values())
    dofs = seaway.DOF_NAMES
    for (w, i, j), a in added.items():
        wi = int(np.argmin(abs(ds.omega.values - w)))
        # WAMIT's I J: the force in I per motion of J; Capytaine's [radiating J, influenced I].
        cell = dict(omega=ds.omega.values[wi], radiating_dof=dofs[j], influenced_dof=dofs[i])
        assert float(ds.added_mass.sel(**cell)) == pytest.approx(a, abs=1e-5 * scale_a)
        assert float(ds.radiation_damping.sel(**cell)) == pytest.approx(
            damping[(w, i, j)], abs=1e-5 * scale_b)
    for (w, beta, i), x in excitation.items():
        wi = int(np.argmin(abs(ds.omega.values - w)))
        bi = int(np.argmin(abs(ds.wave_direction.values - beta)))
        value = complex(ds.excitation_force.values[wi, bi, i])
        # Capytaine's e^{-i omega t}: the conjugate of WAMIT's e^{+i omega t} amplitude.
        assert abs(value - x.conjugate()) < 1e-5 * scale_x
    # The parts sum to the total.
    total = ds.Froude_Krylov_force + ds.diffraction_force
    assert np.allclose(total.values, ds.excitation_force.values, atol=1e-9 * scale_x)
    # Heave of a floating hemisphere: the deep-water zero-frequency limit lies above A(inf)
    # (Hulme 1982: 0.830 and 0.5 of rho 2/3 pi a^3).
    mass = rho * 2.0 / 3.0 * math.pi
    a0, ainf = limits.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
    assert a0 / mass == pytest.approx(0.830, rel=0.05)
    assert ainf / mass == pytest.approx(0.5, rel=0.05)


def test_complex_values_separate_for_netcdf_and_merge_back():
    from seaway import xarray_layout
    ds = seaway.bem("hemisphere:1@100", [0.8, 1.6], limits=False)
    split = xarray_layout.separate_complex_values(ds)
    assert list(split.complex.values) == ["re", "im"]
    assert split.excitation_force.dims[0] == "complex"
    back = xarray_layout.merge_complex_values(split)
    assert np.array_equal(back.excitation_force.values, ds.excitation_force.values)


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("bem_cache")
    old = os.environ.get("SEAWAY_CACHE_DIR")
    os.environ["SEAWAY_CACHE_DIR"] = str(d)
    yield d
    if old is None:
        del os.environ["SEAWAY_CACHE_DIR"]
    else:
        os.environ["SEAWAY_CACHE_DIR"] = old


def test_raos_are_the_command_lines_table(tmp_path, cache_dir):
    case = source("resources", "cases", "s175_tank_tuning_bem.yaml")
    seaway_cli("rao", case, "--headings", "90,180", "--out", tmp_path / "rao.csv")
    r = seaway.raos(case, headings=[math.radians(90), math.radians(180)])
    lines = (tmp_path / "rao.csv").read_text().splitlines()
    names = lines[0].split(",")
    assert [n for n in r if n not in ("source", "unconverged")] == names
    assert "panel method" in r["source"]
    table = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    for k, n in enumerate(names):
        assert np.array_equal(r[n], table[:, k]), n
    roll = r["roll_deg_per_m"][r["heading_deg"] == 90]
    assert roll.max() > 1.0


def test_load_raos_are_the_command_lines_table(tmp_path, cache_dir):
    case = source("resources", "cases", "s175_loads.yaml")
    seaway_cli("rao", case, "--headings", "180", "--loads", tmp_path / "loads.csv", "--out",
               tmp_path / "rao.csv")
    r = seaway.load_raos(case, headings=[math.pi])
    lines = (tmp_path / "loads.csv").read_text().splitlines()
    names = lines[0].split(",")
    assert [n for n in r if n not in ("closure", "radii", "ship_radii")] == names
    table = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    for k, n in enumerate(names):
        assert np.array_equal(r[n], table[:, k]), n
    assert r["closure"] < 0.005
    assert np.allclose(r["radii"], r["ship_radii"], rtol=0.01)
    amidships = r["vertical_bending_kNm_per_m"][r["x_m"] == 0]
    assert amidships.max() > 5e4


def test_modes_are_the_command_lines(tmp_path, cache_dir):
    case = source("resources", "cases", "s175_elastic.yaml")
    seaway_cli("modes", case, "--csv", tmp_path / "modes.csv")
    m = seaway.modes(case)
    assert m["wet"] is True
    assert [(d["plane"], d["nodes"]) for d in m["modes"]] == [("vertical", 2), ("horizontal", 2)]
    for d in m["modes"]:
        assert 0 < d["wet_hz"] < d["dry_hz"]
    lines = (tmp_path / "modes.csv").read_text().splitlines()
    names = lines[0].split(",")
    assert list(m["shapes"]) == names
    table = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    for k, n in enumerate(names):
        assert np.array_equal(m["shapes"][n], table[:, k]), n
    # The 2-node mode: the ends up (1 m where largest, the aft end positive), the middle down.
    w = m["shapes"]["vertical_2node_w_m"]
    assert 0.5 < w[0] <= 1 + 1e-12 and w[len(w) // 2] < -0.2
