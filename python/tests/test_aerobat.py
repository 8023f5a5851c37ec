"""The Python module against the command line it mirrors (docs/python.md)."""
import csv

import numpy as np
import pytest

import aerobat

# The CLI writes numbers with printf's %.10g (apps/aerobat/cli/lifting_line_commands.cc): the round trips compare
# to that, the last printed digit.
CLI_FORMAT = "%.10g"
# eps = 0 on both rate terms gives the simple model's force "up to rounding" (dynamics/aero_model.h):
# a few ulps of sums over the strips.
ROUNDING_TOLERANCE = 1e-12


def printed(value):
    return CLI_FORMAT % value


def test_a_sweep_equals_the_cli_csv_to_the_last_printed_digit(root, cli, tmp_path):
    planform = root / "planforms" / "nexus.yaml"
    out = tmp_path / "sweep.csv"
    cli("sweep", planform, "--alpha", "0:90:5", "-o", out)
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))

    s = aerobat.sweep(aerobat.load_planform(str(planform)), alpha_deg="0:90:5")

    assert len(rows) == len(s["alpha_deg"]) == 2 * 19  # horizontal and vertical plates
    for i, row in enumerate(rows):
        assert row["plate"] == s["plate"][i]
        for column in ("alpha_deg", "CL", "CN", "CDi", "residual", "resolution_change"):
            assert row[column] == printed(s[column][i]), (i, column)
        for column in ("converged", "resolution_checked", "resolution_dependent", "regularised"):
            assert row[column] == str(int(s[column][i])), (i, column)
        assert row["status"] == s["status"][i]
        assert row["iterations"] == str(s["iterations"][i])


def test_a_sweep_returns_numpy_arrays_with_the_flags(root):
    s = aerobat.sweep(aerobat.load_planform(str(root / "planforms" / "rectangular_ar6.yaml")), alpha_deg=[0, 10, 60])
    assert isinstance(s["CL"], np.ndarray) and s["CL"].dtype == np.float64
    assert s["converged"].dtype == np.bool_ and s["converged"].all()
    assert s["resolution_dependent"].dtype == np.bool_
    np.testing.assert_allclose(s["alpha_deg"], [0.0, 10.0, 60.0], rtol=1e-15)  # via radians, as the CLI
    assert s["CL"][0] == 0.0 and s["CL"][1] > 0.0


def test_the_table_law_takes_its_table_and_refuses_to_run_without_it(root):
    planform = aerobat.load_planform(str(root / "planforms" / "rectangular_ar6.yaml"))
    table = str(root / "examples" / "section_tables" / "flat_plate_measured_ar6.csv")
    s = aerobat.sweep(planform, alpha_deg=[0, 5], section_law="table", section_table=table)
    m = aerobat.sweep(planform, alpha_deg=[0, 5], section_law="flat_plate_measured")
    np.testing.assert_allclose(s["CL"], m["CL"], atol=1e-3)  # the table is sampled off that law at AR 6
    with pytest.raises(aerobat.InputError, match="section_law"):
        aerobat.sweep(planform, alpha_deg=[5], section_law="table")
    with pytest.raises(aerobat.InputError, match="section_table"):
        aerobat.sweep(planform, alpha_deg=[5], section_table=table)


def test_the_fit_equals_the_cli_fit_to_the_last_printed_digit(root, cli, tmp_path):
    planform = root / "planforms" / "nexus.yaml"
    result = cli("fit", planform, "-o", tmp_path / "c.yaml")
    line = next(l for l in result.stdout.splitlines() if l.startswith("simple model"))

    f = aerobat.fit(aerobat.load_planform(str(planform)))

    for name in ("k_h", "k_hp", "k_v", "k_vp"):
        assert f"{name} = {printed(f[name + '_kg_m'])}" in line
    horizontal = f["plates"][0]
    assert horizontal["plate"] == "horizontal"
    assert f"+- {printed(horizontal['k_standard_error'])}" in result.stdout
    assert 0.0 < f["k_h_standard_error_kg_m"] < 0.1 * f["k_h_kg_m"]
    assert f["constants"].k_h_kg_m == f["k_h_kg_m"]


def test_the_finite_section_model_without_its_rate_terms_gives_the_simple_models_force(root):
    planform = aerobat.load_planform(str(root / "planforms" / "nexus.yaml"))
    constants = aerobat.fit(planform)["constants"]
    v, w, wake = [3.0, 0.5, 1.2], [0.4, -0.3, 0.2], 2.0

    simple = aerobat.simple_wrench(constants, v, w, wake)
    strips = aerobat.finite_section_wrench(planform, constants, v, w, wake,
                                           rate_factor_in_wash=0.0, rate_factor_out_of_wash=0.0)
    full = aerobat.finite_section_wrench(planform, constants, v, w, wake)

    np.testing.assert_allclose(strips["force_B_N"], simple["force_B_N"], rtol=ROUNDING_TOLERANCE, atol=1e-12)
    np.testing.assert_array_equal(simple["moment_B_Nm"], [0.0, 0.0, 0.0])  # the simple model has none
    assert np.linalg.norm(full["moment_B_Nm"]) > 0.0
    assert aerobat.wake_velocity_mps(planform, 2.0, 0.0) > 0.0


def test_a_simulation_returns_its_log_as_arrays_like_the_cli_log(root, cli, tmp_path):
    scenario = root / "data" / "scenarios" / "hover_to_hover_beta.yaml"
    cli("simulate", scenario, "-o", tmp_path / "log.csv")
    with open(tmp_path / "log.csv") as f:
        provenance = f.readline().rstrip("\n")
        header = f.readline().rstrip("\n").split(",")
        table = np.loadtxt(f, delimiter=",", ndmin=2)

    run = aerobat.simulate(str(scenario))

    assert run["completed"] and run["outcome"] == "tracked"
    assert run["provenance"] == provenance
    assert list(run["log"].keys()) == header
    for j, name in enumerate(header):  # the same run, the same printed digits, parsed alike
        np.testing.assert_array_equal(run["log"][name], table[:, j], err_msg=name)
    assert np.all(np.diff(run["log"]["t_s"]) > 0.0)
    assert run["controller"] == "backstepping" and run["provenance"].endswith("controller=backstepping")


def test_a_simulations_lookup_rule_is_one_of_the_librarys_rules(root):
    scenario = str(root / "data" / "scenarios" / "hover_to_hover_beta.yaml")
    with pytest.raises(aerobat.InputError, match=r"lookup: unknown look-up rule \(known: coordinated, beta_coordinated"):
        aerobat.simulate(scenario, lookup="coordinatd")


def test_bad_input_raises_input_error_with_the_cli_message(root, cli, tmp_path):
    missing = tmp_path / "missing.yaml"
    result = cli("sweep", missing, check=False)
    with pytest.raises(aerobat.InputError) as error:
        aerobat.load_planform(str(missing))
    assert isinstance(error.value, ValueError)
    assert result.returncode == 1
    assert result.stderr.strip() == f"aerobat: error: {error.value}"


def test_a_bad_angle_names_the_field_and_the_value(root):
    planform = aerobat.load_planform(str(root / "planforms" / "rectangular_ar4.yaml"))
    with pytest.raises(aerobat.InputError, match=r"alpha_deg.*\[-90, 90\].*120"):
        aerobat.sweep(planform, alpha_deg=[10, 120])
    with pytest.raises(aerobat.InputError, match="alpha_deg"):
        aerobat.sweep(planform, alpha_deg="10:0:1")


def test_numerical_error_is_its_own_exception_type():
    assert issubclass(aerobat.NumericalError, ArithmeticError)
    assert not issubclass(aerobat.NumericalError, aerobat.InputError)
