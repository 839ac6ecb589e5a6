"""simulate and calibrate from Python against `irme simulate` / `irme calibrate` on the HVS
example (examples/hvs-section)."""
import csv
import io
import json

import numpy as np
import pytest

import irme
from conftest import HVS, cli_error, cli_outputs

PROJECT = HVS / "project.json"
MEASURED = HVS / "measured-synthetic.csv"
# A shorter test (the first two phases and 100 000 repetitions of the third) keeps the suite fast.
SHORT = ["/traffic/phases/2/repetitions=100000"]


def read_csv(text):
    return list(csv.DictReader(io.StringIO(text)))


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    return cli_outputs(cli, tmp_path_factory, "simulate", PROJECT, SHORT)


def test_simulate_equals_the_cli(cli_run):
    r = irme.simulate(PROJECT, set=SHORT, as_frame=False)
    assert r.usable and r.message == "completed"
    # the files are the CLI's, byte for byte (except the run times in summary.json)
    for name in ("history.csv", "deflections.csv", "deflections.svg", "moduli.svg", "damage.svg"):
        assert r.files[name] == (cli_run / name).read_text(), name
    summary = json.loads((cli_run / "summary.json").read_text())
    for k in ("hours", "repetitions", "esal", "layers", "slipped", "deflections"):
        assert r.summary[k] == summary[k], k
    # the tables hold the CSV columns at full precision
    rows = read_csv((cli_run / "history.csv").read_text())
    assert list(r.history) == list(rows[0])
    assert r.hours == len(rows) == len(r.history["hour"])
    for name, col in r.history.items():
        if isinstance(col, np.ndarray):
            # a bonded interface's k (+inf) is an empty cell in history.csv (no non-finite numbers in files)
            expected = np.array([float(x[name]) if x[name] != "" else np.inf for x in rows])
            np.testing.assert_allclose(col, expected, rtol=1e-9, atol=1e-300, err_msg=name)
        else:
            assert col == [x[name] for x in rows]
    drows = read_csv((cli_run / "deflections.csv").read_text())
    np.testing.assert_allclose(r.deflections["deflection_m"], [float(x["deflection_m"]) for x in drows], rtol=1e-9)
    assert r.deflections["station"] == [x["station"] for x in drows]


def test_simulate_from_a_dict_equals_the_path():
    doc = json.loads(PROJECT.read_text())
    doc["traffic"]["phases"][2]["repetitions"] = 100000
    a = irme.simulate(doc, directory=HVS, as_frame=False)
    b = irme.simulate(PROJECT, set=SHORT, as_frame=False)
    np.testing.assert_array_equal(a.history["damage_HMA_top_lift"], b.history["damage_HMA_top_lift"])
    assert a.inputs == b.inputs
    assert [L["name"] for L in a.inputs["structure"]] == ["HMA top lift", "HMA bottom lift", "AB", "ASB", "SG"]
    assert a.inputs["structure"][0]["thickness_mm"] == pytest.approx(63.0)


def test_simulate_dataframes():
    pd = pytest.importorskip("pandas")
    r = irme.simulate(PROJECT, set=SHORT + ["/shift_factor=6"])
    assert isinstance(r.history, pd.DataFrame) and isinstance(r.deflections, pd.DataFrame)
    base = irme.simulate(PROJECT, set=SHORT)
    # a larger shift factor means less damage (phi multiplies the allowable loads)
    assert r.history["damage_HMA_top_lift"].iloc[-1] < base.history["damage_HMA_top_lift"].iloc[-1]


@pytest.mark.parametrize("sets", [["/shift_factor=-1"], ["/layers/9/E0=1"], ["/layers/0/thickness=\"6 parsecs\""],
                                  ["no-equals-sign"]])
def test_bad_project_raises_the_cli_message(cli, tmp_path, sets):
    expected = cli_error(cli("simulate", PROJECT, "-o", tmp_path / "o", "-q", *sum((["--set", s] for s in sets), []),
                             check=False))
    with pytest.raises(ValueError) as e:
        irme.simulate(PROJECT, set=sets)
    assert str(e.value) == expected
    assert not (tmp_path / "o").exists()


def test_calibrate_equals_the_cli(cli, tmp_path):
    # The synthetic measurements up to 200 000 repetitions (where the short test ends).
    rows = [r for r in read_csv(MEASURED.read_text()) if float(r["repetitions"]) <= 250000]
    measured = tmp_path / "measured.csv"
    with measured.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    sets = SHORT + ["/shift_factor=1"]
    out = tmp_path / "cal"
    cli("calibrate", PROJECT, "--measured", measured, "-o", out, *sum((["--set", s] for s in sets), []))
    expected = json.loads((out / "calibration.json").read_text())
    r = irme.calibrate(PROJECT, measured, set=sets, as_frame=False)
    assert r.usable
    phi = r.parameters["/shift_factor"]
    assert phi["value"] == expected["parameters"]["/shift_factor"]["value"]
    assert phi["standard_error"] == expected["parameters"]["/shift_factor"]["standard_error"]
    assert r.rmse_log10 == expected["rmse_log10"] and r.n == expected["n"]
    # the shared fitting layer's outcome and statistics, as the lab fits report them
    assert r.termination == "CONVERGENCE"
    st = r.statistics
    assert st["standard_errors"]["/shift_factor"] == phi["standard_error"]
    assert st["n"] == r.n and st["p"] == 1 and st["rmse"] == r.rmse_log10
    assert st["covariance_available"] and np.sqrt(st["covariance"][0, 0]) == pytest.approx(phi["standard_error"], rel=1e-12)
    assert r.files["deflections.csv"] == (out / "deflections.csv").read_text()
    # measured rows as columns give the same fit
    cols = {k: [x[k] for x in rows] for k in rows[0]}
    cols = {k: (v if k == "station" else np.array(v, float)) for k, v in cols.items()}
    r2 = irme.calibrate(PROJECT, cols, set=sets, as_frame=False)
    assert r2.parameters["/shift_factor"]["value"] == phi["value"]


@pytest.mark.parametrize("column, bad", [
    ("deflection_m", float("nan")),
    ("deflection_m", float("inf")),
    ("deflection_m", float("-inf")),
    ("depth_m", -0.5),
    ("load_kN", 0.0),
    ("repetitions", float("nan")),
])
def test_calibrate_measured_columns_meet_the_file_rules(cli, tmp_path, column, bad):
    # A dict of columns goes through the CLI's reader: the same message as for the CSV file, naming
    # "measured:<line>" (row i is line i + 2) and the column, raised before any simulation.
    rows = read_csv(MEASURED.read_text())[:20]
    cols = {k: [x[k] for x in rows] for k in rows[0]}
    cols = {k: (v if k == "station" else [float(x) for x in v]) for k, v in cols.items()}
    cols[column][3] = bad
    path = tmp_path / "m.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(cols))
        for i in range(len(rows)):
            w.writerow([cols[k][i] if k == "station" else repr(cols[k][i]) for k in cols])
    expected = cli_error(cli("calibrate", PROJECT, "--measured", path, "-o", tmp_path / "out", check=False))
    assert expected.startswith(f"{path}:5: column '{column}': ")
    for measured in (cols, {k: np.array(v) if k != "station" else v for k, v in cols.items()}):
        with pytest.raises(ValueError) as e:
            irme.calibrate(PROJECT, measured)
        assert str(e.value) == expected.replace(f"{path}:", "measured:", 1)
    if irme.has_pandas():
        import pandas as pd
        with pytest.raises(ValueError) as e:
            irme.calibrate(PROJECT, pd.DataFrame(cols))
        assert str(e.value) == expected.replace(f"{path}:", "measured:", 1)


def test_calibrate_measured_dict_errors_name_the_table(cli, tmp_path):
    rows = read_csv(MEASURED.read_text())[:5]
    cols = {k: [x[k] for x in rows] for k in rows[0] if k != "depth_m"}
    with pytest.raises(ValueError, match="^measured: missing column 'depth_m'"):
        irme.calibrate(PROJECT, cols)
    cols = {k: [x[k] for x in rows] for k in rows[0]}
    cols["load_kN"] = cols["load_kN"][:3]
    with pytest.raises(ValueError, match="^measured: the columns have different lengths"):
        irme.calibrate(PROJECT, cols)
