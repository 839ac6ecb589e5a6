"""Master curve, fatigue law and 4PB beam from Python against the CLI (irme modulus,
irme fatigue-test) and against the closed forms of seed paper Eqs 1-6."""
import csv
import io
import json
import math

import numpy as np
import pytest

import irme
from conftest import REPO, cli_error

TOP = REPO / "data" / "materials" / "hvs-top-lift.json"


@pytest.fixture(scope="module")
def material():
    return irme.read_material(str(TOP))


def test_modulus_equals_the_cli(cli, material):
    mc = material.master_curve
    for T, lt, w in [(20, 0.015, 0), (-5, 0.1, 0), (45, 0.002, 0.3), (10, 1.0, 0.9)]:
        expected = float(cli("modulus", TOP, "--temperature", T, "--loading-time", lt, "--damage", w).stdout)
        assert abs(mc.modulus_MPa(T, lt, w) - expected) <= 1e-9 * expected  # the CLI prints 10 digits
    expected = float(cli("modulus", TOP, "--temperature", 20, "--frequency", 10).stdout)
    assert abs(mc.modulus_at_frequency_MPa(20, 10) - expected) <= 1e-9 * expected


def test_master_curve_closed_form(material):
    # Eqs 1-3 written out independently
    mc = material.master_curve
    T, lt, w = 30.0, 0.02, 0.25
    visc = lambda t: 10 ** (10 ** (mc.A + mc.VTS * math.log10(t + 273.15)))  # noqa: E731
    log_tr = math.log10(lt) - mc.aT * (math.log10(visc(T)) - math.log10(visc(mc.reference_temperature_C)))
    E = 10 ** (mc.delta + mc.alpha * (1 - w) / (1 + math.exp(mc.beta + mc.gamma * log_tr)))
    assert mc.modulus_MPa(T, lt, w) == pytest.approx(E, rel=1e-12)
    assert mc.log10_reduced_time(T, lt) == pytest.approx(log_tr, rel=1e-12, abs=1e-12)


def test_vectorised_equals_elementwise(material):
    mc, fat = material.master_curve, material.fatigue
    T = np.linspace(-10, 50, 13)[:, None]
    lt = np.logspace(-4, 1, 7)[None, :]
    E = mc.modulus_MPa(T, lt)
    assert E.shape == (13, 7)
    for i in range(13):
        for j in range(7):
            assert E[i, j] == mc.modulus_MPa(float(T[i, 0]), float(lt[0, j]))
    f = np.array([0.1, 1, 10, 25])
    np.testing.assert_array_equal(mc.modulus_at_frequency_MPa(20.0, f),
                                  [mc.modulus_at_frequency_MPa(20.0, x) for x in f])
    strain = np.array([50, 100, 200, 400.0])
    life = fat.allowable_MN(strain, 3000.0, 6000.0)
    np.testing.assert_array_equal(life, [fat.allowable_MN(s, 3000.0, 6000.0) for s in strain])
    # Eq 6 written out
    ref = fat.A * (strain / 200) ** fat.beta * (3000 / 3000) ** fat.gamma * (6000 / 3000) ** fat.delta
    np.testing.assert_allclose(life, ref, rtol=1e-14)
    np.testing.assert_allclose(fat.damage_exponent(np.array([10.0, 20.0])),
                               np.exp(fat.alpha0 + fat.alpha1 * np.array([10.0, 20.0])), rtol=1e-15)


def test_beam_curve_equals_the_cli_fatigue_test(cli, material, tmp_path):
    out = tmp_path / "beam.csv"
    cli("fatigue-test", TOP, "--temperature", 20, "--frequency", 10, "--strain", 400, "-o", out)
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    cycles = np.array([float(r["cycles"]) for r in rows])
    b = irme.beam_curve(material.master_curve, material.fatigue, 20, 10, 400, cycles)
    for key in ("stiffness_MPa", "stiffness_ratio", "damage"):
        expected = np.array([float(r[key]) for r in rows])
        np.testing.assert_allclose(b[key], expected, rtol=1e-9, atol=1e-15)
    # the last row is the cycles to the default stop ratio 0.2
    n = irme.cycles_to_stiffness_ratio(material.master_curve, material.fatigue, 20, 10, 400, 0.2)
    assert n == pytest.approx(cycles[-1], rel=1e-9)
    ns = irme.cycles_to_stiffness_ratio(material.master_curve, material.fatigue, 20, 10,
                                        np.array([200.0, 400.0]), 0.5)
    assert ns[1] == irme.cycles_to_stiffness_ratio(material.master_curve, material.fatigue, 20, 10, 400.0, 0.5)


def test_beam_reproduces_the_noise_free_cycles_to_half_stiffness():
    # tests/data/lab/top-lift/parameters.json: synthetic beams made from known parameters
    p = json.loads((REPO / "tests/data/lab/top-lift/parameters.json").read_text())
    mc = irme.MasterCurve(**{k: v for k, v in p["master_curve"].items() if k != "temperature_scale"})
    fat = irme.FatigueModel(**p["fatigue"])
    for b in p["beams"]:
        n = irme.cycles_to_stiffness_ratio(mc, fat, b["temperature_C"], b["frequency_Hz"], b["strain_microstrain"], 0.5)
        assert n == pytest.approx(b["cycles_to_half_stiffness"], rel=1e-6)


def test_errors_carry_the_cli_message(cli, material):
    expected = cli_error(cli("modulus", TOP, "--temperature", -300, "--loading-time", 0.1, check=False))
    with pytest.raises(ValueError) as e:
        material.master_curve.modulus_MPa(-300.0, 0.1)
    # same message; the field is the Python argument instead of the CLI option
    assert str(e.value).replace("temperature_C: ", "--temperature: ") == expected
    expected = cli_error(cli("modulus", TOP, "--temperature", 20, "--loading-time", 0.1, "--damage", 1, check=False))
    with pytest.raises(ValueError) as e:
        material.master_curve.modulus_MPa(20.0, 0.1, 1.0)
    assert str(e.value).replace("damage: ", "--damage: ").replace("got 1", "got 1") == expected
    bad = REPO / "tests" / "data" / "lab" / "top-lift" / "frequency_sweep.csv"
    expected = cli_error(cli("modulus", bad, "--temperature", 20, "--loading-time", 0.1, check=False))
    with pytest.raises(ValueError) as e:
        irme.read_material(str(bad))
    assert str(e.value) == expected


def fatigue_test_error(cli, tmp_path, *options):
    """The CLI's message for `irme fatigue-test TOP <options>` (exit 2)."""
    return cli_error(cli("fatigue-test", TOP, *map(str, options), "-o", tmp_path / "beam.csv", check=False))


def test_beam_refuses_a_stiffness_below_the_floor_as_the_cli(cli, material, tmp_path):
    # hvs-top-lift at 20 C, 10 Hz: Ei = 8938 MPa, the floor 10^delta = 200 MPa is ratio 0.02238.
    mc, fat = material.master_curve, material.fatigue
    base = ("--temperature", 20, "--frequency", 10, "--strain", 400)
    for ratio, damage in ((0.02, "1.03"), (0.01, "1.212"), (0.001, "1.818")):
        expected = fatigue_test_error(cli, tmp_path, *base, "--until-stiffness-ratio", ratio)
        assert f"needs damage {damage} >= 1" in expected and "10^delta = 200 MPa" in expected
        with pytest.raises(ValueError) as e:
            irme.cycles_to_stiffness_ratio(mc, fat, 20, 10, 400, ratio=ratio)
        assert str(e.value).replace("ratio: ", "--until-stiffness-ratio: ", 1) == expected
    # just above the floor: a damage below 1, a stiffness above 10^delta
    n = irme.cycles_to_stiffness_ratio(mc, fat, 20, 10, 400, ratio=0.0224)
    b = irme.beam_curve(mc, fat, 20, 10, 400, np.array([1e5, n]))
    assert b["damage"][-1] < 1 and b["stiffness_MPa"][-1] >= 10 ** mc.delta
    # cycles past the count at which the damage reaches 1: refused, naming the count
    for cycles in ([1e5, 3e7], [1e12], [1e5, 1e9, 1e12]):
        with pytest.raises(ValueError) as e:
            irme.beam_curve(mc, fat, 20, 10, 400, np.array(cycles))
        msg = str(e.value)
        assert msg.startswith(f"cycles: {next(c for c in cycles if c > n):.0f} cycles needs damage "), msg
        assert "the damaged master curve cannot fall below 10^delta = 200 MPa" in msg
        assert "the beam reaches damage 1 after" in msg


def test_beam_has_the_cli_checks_of_the_conditions(cli, material, tmp_path):
    mc, fat = material.master_curve, material.fatigue
    cases = [  # (CLI options, Python arguments T, f, strain, shift_factor, the Python name, the CLI option)
        (("--temperature=400", "--frequency=10", "--strain=400"), (400, 10, 400, 1), "temperature_C", "--temperature"),
        (("--temperature=20", "--frequency=10000000", "--strain=400"), (20, 1e7, 400, 1), "frequency_Hz",
         "--frequency"),
        (("--temperature=20", "--frequency=10", "--strain=-5"), (20, 10, -5, 1), "strain_microstrain", "--strain"),
        (("--temperature=20", "--frequency=10", "--strain=400", "--shift-factor=0"), (20, 10, 400, 0),
         "shift_factor", "--shift-factor"),
    ]
    for options, (T, f, strain, phi), name, option in cases:
        expected = fatigue_test_error(cli, tmp_path, *options)
        for call in (lambda: irme.cycles_to_stiffness_ratio(mc, fat, T, f, strain, 0.5, shift_factor=phi),
                     lambda: irme.beam_curve(mc, fat, T, f, strain, np.array([10.0]), shift_factor=phi)):
            with pytest.raises(ValueError) as e:
                call()
            assert str(e.value).replace(name + ": ", option + ": ", 1) == expected


@pytest.mark.parametrize("args, field", [
    (dict(damage=1.5), "damage"),
    (dict(damage=-0.1), "damage"),
    (dict(damage=float("nan")), "damage"),
    (dict(delta_MN=-1.0), "delta_MN"),
    (dict(delta_MN=float("inf")), "delta_MN"),
    (dict(shift_factor=0.0), "shift_factor"),
    (dict(shift_factor=-1.0), "shift_factor"),
    (dict(shift_factor=float("nan")), "shift_factor"),
    (dict(strain_microstrain=float("nan")), "strain_microstrain"),
    (dict(E_MPa=0.0), "E_MPa"),
    (dict(Ei_MPa=float("inf")), "Ei_MPa"),
    (dict(temperature_C=-300.0), "temperature_C"),
])
def test_damage_after_block_refuses_bad_arguments(args, field):
    fm = irme.FatigueModel(14.47997, 0.09845, -3.75102, -1.87551)
    good = dict(damage=0.1, delta_MN=1.0, strain_microstrain=200.0, E_MPa=3000.0, Ei_MPa=6000.0, temperature_C=20.0)
    assert 0.1 < fm.damage_after_block(**good) < 1
    with pytest.raises(ValueError) as e:
        fm.damage_after_block(**dict(good, **args))
    value = next(iter(args.values()))
    assert str(e.value).startswith(field + ": ") and str(e.value).endswith(f"got {value:g}"), str(e.value)
    # in a vectorised call too
    bad = dict(good, **{k: np.array([good.get(k, 1.0), v]) for k, v in args.items()})
    with pytest.raises(ValueError, match="^" + field + ": "):
        fm.damage_after_block(**bad)


def test_damage_after_block_limits_that_stay_allowed():
    fm = irme.FatigueModel(14.47997, 0.09845, -3.75102, -1.87551)
    # no loads, or a compressive strain, do no damage; a fresh layer starts at 0
    assert fm.damage_after_block(0.1, 0.0, 200, 3000, 6000, 20) == 0.1
    assert fm.damage_after_block(0.1, 1.0, -50, 3000, 6000, 20) == 0.1
    assert fm.damage_after_block(0.0, 1.0, 200, 3000, 6000, 20) > 0


MC = dict(delta=2.301, alpha=1.855, beta=-0.3984, gamma=0.938905, aT=1.354133, A=9.6307, VTS=-3.5047)
FAT = dict(A=14.47997, alpha0=0.09845, beta=-3.75102, gamma=-1.87551)


@pytest.mark.parametrize("block, change", [
    ("master_curve", dict(delta=float("nan"))),
    ("master_curve", dict(delta=-200.0)),
    ("master_curve", dict(alpha=0.0)),
    ("master_curve", dict(alpha=99.0)),
    ("master_curve", dict(A=400.0)),
    ("master_curve", dict(reference_temperature_C=-300.0)),
    ("master_curve", dict(aT=float("inf"))),
    ("fatigue", dict(A=-1.0)),
    ("fatigue", dict(alpha0=6.0)),
    ("fatigue", dict(alpha1=float("nan"))),
    ("fatigue", dict(beta=31.0)),
    ("fatigue", dict(E_ref_MPa=0.0)),
])
def test_model_constructors_check_as_the_material_reader(block, change):
    cls, params = (irme.MasterCurve, MC) if block == "master_curve" else (irme.FatigueModel, FAT)
    mc_block = dict(MC, **change) if block == "master_curve" else MC
    fat_block = dict(FAT, **change) if block == "fatigue" else FAT
    with pytest.raises(ValueError) as reader:
        irme.material_from_dict({"name": "x", "master_curve": mc_block, "fatigue": fat_block})
    reader = str(reader.value)
    (name, value), = change.items()
    assert reader.startswith(f"/{block}/")
    with pytest.raises(ValueError) as e:
        cls(**dict(params, **change))
    # the reader's rule and message, with the argument as the field (and the value if the reader omits it)
    expected = reader[len(f"/{block}/"):]
    if "got" not in expected:
        expected += f", got {value:g}"
    assert str(e.value) == expected
    # setting the attribute is checked the same way, and leaves the model as it was
    model = cls(**params)
    with pytest.raises(ValueError) as e2:
        setattr(model, name, value)
    assert str(e2.value) == expected
    assert model == cls(**params)


def test_model_constructors_keep_valid_parameters_exactly(material):
    mc, fat = material.master_curve, material.fatigue
    assert irme.MasterCurve(**{k: getattr(mc, k) for k in ("delta", "alpha", "beta", "gamma", "aT", "A", "VTS",
                                                            "reference_temperature_C", "loading_time")}) == mc
    assert irme.FatigueModel(**{k: getattr(fat, k) for k in ("A", "alpha0", "beta", "gamma", "alpha1", "delta",
                                                             "strain_ref_microstrain", "E_ref_MPa")}) == fat
    c = irme.MasterCurve(**MC)
    c.delta = 2.0
    assert c.delta == 2.0 and c.modulus_MPa(20, 0.015) > 100
