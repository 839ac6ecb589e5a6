"""Layered elastic responses from Python against the CLI (`irme respond`) on the shared
reference cases (tests/data/lea/cases.json)."""
import json
import math

import numpy as np
import pytest

import irme
from conftest import cli_error, rel_close

FIELDS = [("displacement_m", "displacement", ("x", "y", "z")),
          ("stress_Pa", "stress", ("xx", "yy", "zz", "xy", "xz", "yz")),
          ("strain", "strain", ("xx", "yy", "zz", "xy", "xz", "yz")),
          ("principal_stress_Pa", "principal_stress", None),
          ("principal_strain", "principal_strain", None)]


def cli_arrays(points, key, comps):
    rows = []
    for p in points:
        v = p[key]
        rows.append([v[c] for c in comps] if comps else list(v))
    return np.array(rows)


def test_all_reference_cases_equal_the_cli(cli, lea_cases, tmp_path):
    batch = {"cases": [c["input"] for c in lea_cases]}
    path = tmp_path / "cases.json"
    path.write_text(json.dumps(batch))
    out = json.loads(cli("respond", path).stdout)["cases"]
    assert len(out) == len(lea_cases) == 10
    for case, expected in zip(lea_cases, out):
        r = irme.respond(case["input"])
        pts = expected["points"]
        assert len(r) == len(pts)
        for attr, key, comps in FIELDS:
            ours = getattr(r, attr)
            theirs = cli_arrays(pts, key, comps)
            assert ours.shape == theirs.shape
            # relative to the case's largest magnitude of the family where a component vanishes
            ok, err = rel_close(ours, theirs, 1e-12, atol=1e-300 + 1e-12 * np.abs(theirs).max())
            assert ok, f"{case['id']} {attr}: relative difference {err}"
        assert list(r.layer) == [p["layer"] for p in pts]


def test_case_from_parts_and_arrays_equals_case_from_dict(lea_cases):
    c = next(c for c in lea_cases if c["id"].startswith("C03"))["input"]
    pts = np.array([[p["x"], p["y"], p["z"], p.get("layer", 0)] for p in c["points"]])
    a = irme.respond(c)
    b = irme.respond(c["layers"], c["loads"], pts)
    case = irme.Case(c["layers"], c["loads"], pts)
    assert (case.n_layers, case.n_loads, case.n_points) == (5, 2, 28)
    d = irme.respond(case)
    for attr, _, _ in FIELDS:
        np.testing.assert_array_equal(getattr(a, attr), getattr(b, attr))
        np.testing.assert_array_equal(getattr(a, attr), getattr(d, attr))


def test_vectorised_points_equal_one_point_at_a_time(lea_cases):
    # The engine's contract: a result does not depend on which other points are requested.
    c = next(c for c in lea_cases if c["id"].startswith("C03"))["input"]
    all_points = irme.respond(c)
    for i, p in enumerate(c["points"]):
        one = irme.respond(c["layers"], c["loads"], [p])
        for attr, _, _ in FIELDS:
            ok, err = rel_close(getattr(one, attr)[0], getattr(all_points, attr)[i], 1e-12,
                                atol=1e-12 * np.abs(getattr(all_points, attr)).max())
            assert ok, (i, attr, err)


def test_response_model_new_moduli_match_one_shot_solves(lea_cases):
    c = next(c for c in lea_cases if c["id"].startswith("C03"))["input"]
    case = irme.Case(c)
    model = irme.ResponseModel(case)
    same = model.solve()
    ref = irme.respond(case)
    np.testing.assert_allclose(same.strain, ref.strain, rtol=0, atol=1e-12 * np.abs(ref.strain).max())
    moduli = case.moduli_Pa * np.array([0.5, 0.7, 1.0, 1.2, 0.9])
    layers = [dict(L, modulus=float(E)) for L, E in zip(c["layers"], moduli)]
    new = model.solve(moduli_Pa=moduli)
    one_shot = irme.respond(layers, c["loads"], c["points"])
    # both meet the engine's 1e-6 accuracy; they use different wavenumber grids
    np.testing.assert_allclose(new.displacement_m, one_shot.displacement_m, rtol=0,
                               atol=2e-6 * np.abs(one_shot.displacement_m).max())
    np.testing.assert_allclose(new.strain, one_shot.strain, rtol=0, atol=2e-6 * np.abs(one_shot.strain).max())
    # the moduli really changed the answer
    assert np.abs(new.strain - same.strain).max() > 1e-3 * np.abs(same.strain).max()


@pytest.mark.parametrize("mutate", [
    lambda c: c["layers"][1].__setitem__("poisson", 0.7),
    lambda c: c["layers"][0].__setitem__("thickness", "-3 mm"),
    lambda c: c["loads"][0].__setitem__("radius", 0.1),
    lambda c: c["points"][0].__setitem__("z", -1),
    lambda c: c["layers"][0].__setitem__("colour", "red"),
])
def test_bad_input_raises_value_error_with_the_cli_message(cli, lea_cases, tmp_path, mutate):
    c = json.loads(json.dumps(next(c for c in lea_cases if c["id"].startswith("C03"))["input"]))
    mutate(c)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(c))
    expected = cli_error(cli("respond", path, check=False))
    with pytest.raises(ValueError) as e:
        irme.respond(c)
    assert str(e.value) == expected


def test_points_array_shape_is_checked():
    with pytest.raises(ValueError, match="shape"):
        irme.Case([{"modulus": 1e8, "poisson": 0.35}], [{"force": 1e4, "pressure": 7e5}], np.zeros((3, 2)))


def test_threads_give_the_serial_results(lea_cases):
    # The GIL is released in the solves; one shared ResponseModel is serialised, not raced.
    from concurrent.futures import ThreadPoolExecutor
    c = next(c for c in lea_cases if c["id"].startswith("C03"))["input"]
    case = irme.Case(c)
    model = irme.ResponseModel(case)
    factors = [np.array([f, 1, 1, 1, 1.0]) for f in (0.5, 0.8, 1.0, 1.3)] * 3
    serial = [model.solve(moduli_Pa=case.moduli_Pa * f).strain for f in factors]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda f: model.solve(moduli_Pa=case.moduli_Pa * f).strain, factors))
        one_shot = list(pool.map(lambda _: irme.respond(case).strain, range(4)))
    for a, b in zip(serial, threaded):
        np.testing.assert_array_equal(a, b)
    for s in one_shot:
        np.testing.assert_array_equal(s, irme.respond(case).strain)


def test_batch_dict_gives_one_responses_per_case(cli, lea_cases, tmp_path):
    batch = {"cases": [c["input"] for c in lea_cases[:3]]}
    out = irme.respond(batch)
    assert len(out) == 3
    for case, r in zip(lea_cases[:3], out):
        np.testing.assert_array_equal(r.strain, irme.respond(case["input"]).strain)
    batch["cases"][1]["layers"][0]["poisson"] = 0.9
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(batch))
    with pytest.raises(ValueError) as e:
        irme.respond(batch)
    assert str(e.value) == cli_error(cli("respond", path, check=False))
    assert str(e.value).startswith("/cases/1/layers/0/poisson")


TWO_LAYERS = [{"thickness": 0.1, "modulus": 5e9, "poisson": 0.35}, {"modulus": 1e8, "poisson": 0.35}]
ONE_LOAD = [{"force": 40e3, "pressure": 700e3}]


@pytest.mark.parametrize("moduli, poisson", [
    ([1e14, 1e8], None),            # above 1e13 Pa: solved before (0.051 m)
    ([1e3, 1e-3], None),            # below 1 kPa: a 2.4e6 m deflection before
    ([5e9, 999.0], None),
    ([-5e9, 1e8], None),
    ([5e9, float("nan")], None),
    (None, [0.35, 0.7]),
    (None, [0.0, 0.35]),
])
def test_response_model_checks_new_properties_as_the_reader(cli, tmp_path, moduli, poisson):
    # ResponseModel.solve applies the respond reader's rules to the new values: the same field
    # and message as irme.respond and `irme respond` (which also show the value as written).
    model = irme.ResponseModel(irme.Case(TWO_LAYERS, ONE_LOAD, np.array([[0, 0, 0.0]])))
    layers = [dict(L) for L in TWO_LAYERS]
    for i, L in enumerate(layers):
        if moduli is not None:
            L["modulus"] = moduli[i]
        if poisson is not None:
            L["poisson"] = poisson[i]
    with pytest.raises(ValueError) as e:
        model.solve(moduli_Pa=moduli, poisson=poisson)
    got = str(e.value)
    if not math.isnan((moduli or [0, 0])[1]):
        path = tmp_path / "case.json"
        path.write_text(json.dumps({"layers": layers, "loads": ONE_LOAD, "points": [{"z": 0}]}))
        expected = cli_error(cli("respond", path, check=False))
        with pytest.raises(ValueError) as one_shot:
            irme.respond(layers, ONE_LOAD, [{"z": 0}])
        assert str(one_shot.value) == expected
        # the reader adds the value as written in the file: "got 1e+14 (1e14)"
        assert got == expected or expected.startswith(got + " ("), (got, expected)
    else:  # a NaN cannot be written in a JSON file
        assert got == "/layers/1/modulus: modulus must be between 1 kPa and 1e13 Pa, got nan"
    # the model still solves with good values
    assert model.solve(moduli_Pa=[5e9, 1e8]).displacement_m[0, 2] > 0


def test_response_model_accepts_the_range_limits():
    model = irme.ResponseModel(irme.Case(TWO_LAYERS, ONE_LOAD, np.array([[0, 0, 0.0]])))
    for moduli in ([1e13, 1e8], [1e4, 1e3]):
        r = model.solve(moduli_Pa=moduli)
        assert np.isfinite(r.displacement_m).all()
