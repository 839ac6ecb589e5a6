"""design from Python against `irme design` on the Sacramento example (examples/design-sacramento),
shortened to one year to keep the suite fast."""
import csv
import io
import json

import numpy as np
import pytest

import irme
from conftest import REPO, cli_error, cli_outputs

PROJECT = REPO / "examples" / "design-sacramento" / "project.json"
SHORT = ["/time/design_life_years=1"]


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    return cli_outputs(cli, tmp_path_factory, "design", PROJECT, SHORT)


def test_design_equals_the_cli(cli_run):
    r = irme.design(PROJECT, set=SHORT, as_frame=False)
    assert r.usable
    # the files are the CLI's, byte for byte (summary.json except its run time)
    for name in ("distress.csv", "periods.csv", "distress.svg", "moduli.svg", "damage.svg", "temperatures.svg"):
        assert r.files[name] == (cli_run / name).read_text(), name
    summary = json.loads((cli_run / "summary.json").read_text())
    summary.pop("seconds", None)
    assert {k: v for k, v in r.summary.items() if k != "seconds"} == summary
    # the distress table holds distress.csv's columns at full precision
    rows = list(csv.DictReader(io.StringIO((cli_run / "distress.csv").read_text())))
    assert list(r.distress) == list(rows[0])
    assert r.increments == len(rows) == len(r.distress["increment"])
    assert r.distress["date"] == [x["date"] for x in rows]
    np.testing.assert_allclose(r.distress["rut_total_mm"], [float(x["rut_total_mm"]) for x in rows], rtol=1e-9)
    np.testing.assert_allclose(r.distress["pwc_percent"], [float(x["pwc_percent"]) for x in rows], rtol=1e-9)
    # failure ages are those of summary.json
    assert set(r.failures) == set(summary["failure"]) == {"cracking", "rutting"}
    for criterion, f in summary["failure"].items():
        assert r.failures[criterion]["age_years"] == f["age_years"]


def test_design_from_a_dict_equals_the_path():
    doc = json.loads(PROJECT.read_text())
    doc["time"]["design_life_years"] = 1
    a = irme.design(doc, directory=PROJECT.parent, as_frame=False)
    b = irme.design(PROJECT, set=SHORT, as_frame=False)
    assert a.files["distress.csv"] == b.files["distress.csv"]


def test_design_bad_input_carries_the_cli_message(cli, tmp_path):
    bad = ["/time/design_life_years=0"]
    p = cli("design", PROJECT, "-o", tmp_path / "out", "--set", bad[0], check=False)
    with pytest.raises(ValueError) as e:
        irme.design(PROJECT, set=bad)
    assert str(e.value) == cli_error(p)


def test_design_threads_give_the_same_files_and_bad_counts_are_refused():
    one = irme.design(PROJECT, set=SHORT, threads=1, as_frame=False)
    two = irme.design(PROJECT, set=SHORT, threads=2, as_frame=False)
    for name in ("distress.csv", "periods.csv"):
        assert one.files[name] == two.files[name], name
    with pytest.raises(ValueError, match="threads"):
        irme.design(PROJECT, set=SHORT, threads=-1)


MC_PROJECT = REPO / "tests" / "data" / "design-mc" / "project.json"
MC_SETS = ["/time/design_life_years=2", "/variability/realisations=6", "/traffic/volume/first_year_daily_trucks=4000"]


@pytest.fixture(scope="module")
def cli_mc_run(cli, tmp_path_factory):
    return cli_outputs(cli, tmp_path_factory, "design", MC_PROJECT, MC_SETS + ["/variability/seed=5"])


def test_reliability_equals_the_cli(cli_mc_run):
    r = irme.reliability(MC_PROJECT, set=MC_SETS, seed=5, threads=2, as_frame=False)
    assert r.usable and r.realisations == 6 and r.seed == 5
    # every file the CLI writes but its provenance, byte for byte (a Monte Carlo summary has no run time)
    for name in ("reliability.csv", "realisations.csv", "summary.json", "reliability.svg", "bands.svg", "distress.csv"):
        assert r.files[name] == (cli_mc_run / name).read_text(), name
    rows = list(csv.DictReader(io.StringIO((cli_mc_run / "reliability.csv").read_text())))
    assert list(r.reliability) == list(rows[0])
    np.testing.assert_allclose(r.reliability["p_either"], [float(x["p_either"]) for x in rows], rtol=0, atol=0)
    # the failure fractions are the shares of realisations failed by then (their ages at failure)
    samples = list(csv.DictReader(io.StringIO((cli_mc_run / "realisations.csv").read_text())))
    assert len(r.samples["realisation"]) == len(samples) == 6
    assert r.summary == json.loads((cli_mc_run / "summary.json").read_text())


def test_reliability_threads_and_defaults():
    a = irme.reliability(MC_PROJECT, set=MC_SETS, threads=1, as_frame=False)
    b = irme.reliability(MC_PROJECT, set=MC_SETS, realisations=6, seed=5, threads=3, as_frame=False)
    assert a.seed == 5 and a.realisations == 6 and a.files == b.files  # the block's seed and count; any thread count
    with pytest.raises(ValueError, match="realisations"):
        irme.reliability(MC_PROJECT, set=MC_SETS, realisations=-2)
    # the variability block's range, as for irme design --realisations (2e7 was accepted)
    with pytest.raises(ValueError, match="realisations: must be 0 .deterministic. or a positive number up to 10000000, got 20000000"):
        irme.reliability(MC_PROJECT, set=MC_SETS, realisations=20000000)
    with pytest.raises(ValueError, match="variability"):
        irme.reliability(PROJECT, set=SHORT)
