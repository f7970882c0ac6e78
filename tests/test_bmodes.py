"""Tests of the BModes reader and exporter (rotorlag.inputs.bmodes).

The hand-written files under tests/data/bmodes/ follow the real BModes line
layout (see tests/data/bmodes/README.md). The section file copies
CertTest/blade_sec_props.dat of the NWTC BModes repository (old-NWTC/BModes),
whose reader is src/BModes.f90. The main file has the v3.00 layout, i.e. the
v1.03 CertTest/Test02_blade_with_tip_mass.bmi plus the v3.00 cm_axial line
(order as in SNL NuMAD readBModesMain.m and the pyBModes sample .bmi files).
"""
import dataclasses
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from rotorlag.inputs.blade import (Blade, PointMass, StructuralDamping,
                                   TipElement, structural_table_from_columns)
from rotorlag.errors import BladeDataError
from rotorlag.inputs.bmodes import (BMI_HEADER, SEC_COLUMNS,
                                    BModesExportWarning, BModesImportWarning,
                                    export_bmodes, load_bmodes_blade,
                                    read_bmodes_bmi, read_bmodes_dat)

DATA = Path(__file__).parent / "data" / "bmodes"
SAMPLE_DAT = DATA / "hingeless_blade_sec_props.dat"
SAMPLE_BMI = DATA / "hingeless_blade.bmi"

ROOT, RADIUS = 0.3, 4.9
# Printed precision of the export: sec_loc to 1e-10 (of the blade length),
# every other column to ten significant digits (%.9E), so a round trip is
# exact to a relative 5e-10; 1e-9 leaves room for the sec_loc -> r sums.
RTOL = 1e-9


def make_table(n=7, r0=ROOT, shear=False):
    """A smooth, twisted, offset table from r0 to RADIUS."""
    r = np.linspace(r0, RADIUS, n)
    s = (r - r0) / (RADIUS - r0)
    columns = {
        "r": r,
        "mass_den": 12.0 - 4.0 * s,
        "flp_iner": 3e-3 - 1e-3 * s,
        "edge_iner": 0.09 - 0.03 * s ** 2,
        "flp_stff": 3e4 * (1 - 0.5 * s),
        "edge_stff": 9e5 * (1 - 0.4 * s),
        "tor_stff": 2.5e4 * (1 - 0.5 * s),
        "axial_stff": 1.2e8 * (1 - 0.3 * s),
        "cg_offst": 0.01 - 0.012 * s,
        "sc_offst": -0.005 * s,
        "tc_offst": 0.002 * s,
        "str_tw": -8.0 * s + 0.3,
    }
    if shear:
        columns["shear_flp_stff"] = 0.3 * columns["axial_stff"]
        columns["shear_edge_stff"] = 0.4 * columns["axial_stff"]
    return structural_table_from_columns(columns, source="test table")


def make_blade(**changes):
    fields = dict(name="test blade", structure=make_table(), radius=RADIUS,
                  root=ROOT, rotor_speed=44.4, number_of_blades=4)
    fields.update(changes)
    return Blade(**fields)


def export_quietly(blade, directory, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BModesExportWarning)
        return export_bmodes(blade, directory, **kwargs)


def mass_integrals(table):
    """Exact mass and first moment of the piecewise-linear mass [kg, kg m].

    On a station interval [a, b] with end values ma, mb the mass is
    (b - a)(ma + mb)/2 and its moment (b - a)(ma (2a + b) + mb (a + 2b))/6.
    """
    a, b = table.r[:-1], table.r[1:]
    ma, mb = table.mass[:-1], table.mass[1:]
    mass = np.sum((b - a) * (ma + mb)) / 2
    moment = np.sum((b - a) * (ma * (2 * a + b) + mb * (a + 2 * b))) / 6
    return float(mass), float(moment)


# Round trip -----------------------------------------------------------
def test_round_trip_gives_back_the_table(tmp_path):
    blade = make_blade()
    paths = export_bmodes(blade, tmp_path)
    table = read_bmodes_dat(paths["sec_props"], RADIUS, ROOT)
    ref = blade.structure
    np.testing.assert_allclose(table.r, ref.r, rtol=0, atol=RTOL * RADIUS)
    for name in ["mass", "flap_inertia", "edge_inertia", "flap_stiffness",
                 "edge_stiffness", "torsion_stiffness", "axial_stiffness",
                 "cg_offset", "sc_offset", "tc_offset", "twist"]:
        np.testing.assert_allclose(getattr(table, name), getattr(ref, name),
                                   rtol=RTOL, atol=1e-15, err_msg=name)
    # Not a BModes column: read back as the Euler-Bernoulli default.
    np.testing.assert_array_equal(table.shear_flap_stiffness,
                                  table.axial_stiffness)


def test_round_trip_through_bmi_gives_back_the_blade(tmp_path):
    blade = make_blade(point_masses=[PointMass(RADIUS, 1.5, 0.02, "tip")],
                       precone=math.radians(2.5))
    with pytest.warns(BModesExportWarning, match="no centrifugal tension"):
        paths = export_bmodes(blade, tmp_path)
    back = load_bmodes_blade(paths["bmi"])
    assert back.precone == pytest.approx(math.radians(2.5), rel=1e-9)
    assert back.root == pytest.approx(ROOT)
    assert back.radius == pytest.approx(RADIUS)
    assert back.rotor_speed == pytest.approx(44.4, rel=1e-9)
    assert back.number_of_blades == 4
    (pm,) = back.point_masses
    assert (pm.r, pm.mass, pm.chord_offset) == pytest.approx(
        (RADIUS, 1.5, 0.02))
    assert back.mass == pytest.approx(blade.mass, rel=1e-9)


def test_table_starting_inboard_of_root_is_cut_at_root(tmp_path):
    table = make_table(r0=0.1)
    blade = make_blade(structure=table, root=0.45)
    paths = export_bmodes(blade, tmp_path)
    back = read_bmodes_dat(paths["sec_props"], RADIUS, 0.45)
    assert back.r[0] == pytest.approx(0.45)
    expected = table.interpolate(back.r)
    np.testing.assert_allclose(back.mass, expected["mass"], rtol=RTOL)
    np.testing.assert_allclose(back.twist, expected["twist"], rtol=RTOL,
                               atol=1e-15)


# Reading the hand-written files --------------------------------------------
def test_read_sample_dat():
    table = read_bmodes_dat(SAMPLE_DAT, radius=4.9, hub_radius=0.3)
    np.testing.assert_allclose(table.r, 0.3 + 4.6 * np.array(
        [0, 0.25, 0.5, 0.75, 1.0]))
    np.testing.assert_allclose(table.mass, [12.5, 10.2, 9.1, 8.4, 8.0])
    np.testing.assert_allclose(table.flap_stiffness,
                               [30e3, 22.5e3, 18e3, 16e3, 15e3])
    np.testing.assert_allclose(table.twist, np.radians([0, -2, -4, -6, -8]))
    np.testing.assert_allclose(table.sc_offset,
                               [0, -0.002, -0.003, -0.004, -0.005])
    assert table.source == str(SAMPLE_DAT)


def test_read_sample_bmi():
    inp = read_bmodes_bmi(SAMPLE_BMI)
    assert inp.version == "3"
    assert inp.beam_type == 1 and inp.hub_conn == 1 and inp.id_mat == 1
    assert inp.rotor_speed == pytest.approx(425.0 * math.pi / 30)
    assert (inp.radius, inp.hub_rad) == (4.9, 0.3)
    assert inp.pitch == pytest.approx(math.radians(6.0))
    assert inp.n_modes == 12
    assert (inp.tip.mass, inp.tip.cm_loc) == (1.2, 0.015)
    assert inp.sec_props_file == "hingeless_blade_sec_props.dat"
    assert inp.sec_props_path == SAMPLE_DAT
    assert len(inp.el_loc) == 11
    assert inp.number_of_blades is None


def test_load_sample_blade():
    blade = load_bmodes_blade(SAMPLE_BMI)
    assert blade.name == "hingeless_blade"
    assert (blade.root, blade.radius) == (0.3, 4.9)
    assert blade.number_of_blades == 1
    (pm,) = blade.point_masses
    assert (pm.r, pm.mass, pm.chord_offset) == (4.9, 1.2, 0.015)


def test_v1_layout_without_cm_axial_is_read(tmp_path):
    lines = SAMPLE_BMI.read_text().splitlines()
    lines = [line for line in lines if "cm_axial" not in line]
    bmi = tmp_path / "old.bmi"
    bmi.write_text("\n".join(lines) + "\n")
    (tmp_path / SAMPLE_DAT.name).write_text(SAMPLE_DAT.read_text())
    inp = read_bmodes_bmi(bmi)
    assert inp.version == "1"
    assert inp.tip.ixx == 0.0 and inp.sec_props_file == SAMPLE_DAT.name
    assert inp.n_modes == 12


def test_inertia_twist_is_rotated_onto_the_elastic_axes(tmp_path):
    # tw_iner 30 deg off str_tw: flap' = mean - half cos(60 deg).
    lines = SAMPLE_DAT.read_text().splitlines()
    lines[5] = lines[5].replace("0.000    0.000   12.500",
                                "0.000   30.000   12.500")
    dat = tmp_path / "tw.dat"
    dat.write_text("\n".join(lines) + "\n")
    table = read_bmodes_dat(dat, 4.9, 0.3)
    mean, half = 0.5 * (0.09 + 0.003), 0.5 * (0.09 - 0.003)
    assert table.flap_inertia[0] == pytest.approx(mean - 0.5 * half)
    # then moved from the reference axis to the mass centre (cg 0.010 m)
    assert table.edge_inertia[0] == pytest.approx(mean + 0.5 * half
                                                  - 12.5 * 0.010 ** 2)
    assert table.flap_inertia[1] == pytest.approx(0.0025)


def test_multipliers_are_applied(tmp_path):
    text = SAMPLE_BMI.read_text().replace("1.0       sec_mass_mult",
                                          "2.0       sec_mass_mult")
    (tmp_path / "m.bmi").write_text(text)
    (tmp_path / SAMPLE_DAT.name).write_text(SAMPLE_DAT.read_text())
    blade = load_bmodes_blade(tmp_path / "m.bmi")
    assert blade.structure.mass[0] == pytest.approx(25.0)


# Malformed files -------------------------------------------------------------
def write_dat(tmp_path, edit):
    lines = SAMPLE_DAT.read_text().splitlines()
    edit(lines)
    path = tmp_path / "bad_sec_props.dat"
    path.write_text("\n".join(lines) + "\n")
    return path


def set_line(number, text):
    def edit(lines):
        lines[number - 1] = text
    return edit


def replace_in_line(number, old, new):
    def edit(lines):
        assert old in lines[number - 1]
        lines[number - 1] = lines[number - 1].replace(old, new, 1)
    return edit


@pytest.mark.parametrize("edit, expected", [
    (replace_in_line(7, "10.200", "10.2x0"),
     ["line 7", "column 'mass_den'", "10.2x0"]),
    (replace_in_line(8, "600.0E+03", ""), ["line 8", "12 values"]),
    (set_line(2, "six       n_secs:"), ["line 2", "'n_secs'", "six"]),
    (set_line(2, "9         n_secs:"), ["line 2", "lines 6 to 14"]),
    (lambda lines: lines.pop(2), ["line 5", "column units"]),
    (replace_in_line(6, "0.00000", "0.10000"), ["line 6", "'sec_loc'",
                                                "must be 0"]),
    (replace_in_line(8, "0.50000", "0.20000"), ["line 8", "'sec_loc'"]),
    (replace_in_line(9, "13.5E+03", "-13.5E+03"),
     ["line 9", "column 'tor_stff'", "must be positive"]),
    (replace_in_line(7, "0.008", "inf  "), ["line 7", "'cg_offst'", "inf"]),
])
def test_malformed_dat_names_file_line_and_column(tmp_path, edit, expected):
    path = write_dat(tmp_path, edit)
    with pytest.raises(BladeDataError) as err:
        read_bmodes_dat(path, 4.9, 0.3)
    message = str(err.value)
    assert str(path) in message
    for text in expected:
        assert text in message


def test_implausible_value_names_the_file_line(tmp_path):
    path = write_dat(tmp_path, replace_in_line(8, "9.100", "9100."))
    with pytest.raises(BladeDataError, match="'mass_den', line 8") as err:
        read_bmodes_dat(path, 4.9, 0.3)
    assert str(path) in str(err.value) and "9100" in str(err.value)


@pytest.mark.parametrize("old, new, expected", [
    ("425.0     rot_rpm", "fast      rot_rpm", ["line 7", "'rot_rpm'",
                                                "fast"]),
    ("4.9       radius", "0.2       radius", ["line 9", "'radius'"]),
    ("12        modepr", "12.5      modepr", ["line 14", "'modepr'"]),
    ("false     Echo", "maybe     Echo", ["line 5", "'Echo'", "maybe"]),
    ("0.  0.1  0.2  0.3  0.4  0.5  0.6  0.7  0.8  0.9  1.0",
     "0.  0.5  1.0", ["line 48", "'el_loc'", "3 values"]),
])
def test_malformed_bmi_names_file_line_and_field(tmp_path, old, new,
                                                 expected):
    text = SAMPLE_BMI.read_text()
    assert old in text
    path = tmp_path / "bad.bmi"
    path.write_text(text.replace(old, new))
    with pytest.raises(BladeDataError) as err:
        read_bmodes_bmi(path)
    message = str(err.value)
    assert str(path) in message
    for item in expected:
        assert item in message


def test_truncated_bmi_names_the_missing_field(tmp_path):
    lines = SAMPLE_BMI.read_text().splitlines()[:21]
    path = tmp_path / "short.bmi"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(BladeDataError, match="before field 'ixx_tip'"):
        read_bmodes_bmi(path)


def test_tower_input_is_not_a_blade(tmp_path):
    text = SAMPLE_BMI.read_text().replace("1         beam_type",
                                          "2         beam_type")
    (tmp_path / "t.bmi").write_text(text)
    (tmp_path / SAMPLE_DAT.name).write_text(SAMPLE_DAT.read_text())
    with pytest.raises(BladeDataError, match="'beam_type' = 2"):
        load_bmodes_blade(tmp_path / "t.bmi")


def test_tip_rotary_inertia_is_dropped_with_a_warning(tmp_path):
    text = SAMPLE_BMI.read_text().replace("0.        izz_tip",
                                          "0.4       izz_tip")
    (tmp_path / "i.bmi").write_text(text)
    (tmp_path / SAMPLE_DAT.name).write_text(SAMPLE_DAT.read_text())
    with pytest.warns(BModesImportWarning, match="rotary inertias"):
        load_bmodes_blade(tmp_path / "i.bmi")


# The exported main file ------------------------------------------------------
def test_exported_bmi_has_the_expected_numbers(tmp_path):
    blade = make_blade(point_masses=[PointMass(RADIUS, 0.8, 0.01, "a"),
                                     PointMass(RADIUS, 0.4, 0.04, "b")])
    paths = export_quietly(blade, tmp_path, rotor_speed=40.0,
                           collective=math.radians(7.5), n_modes=14,
                           n_elements=16)
    assert paths["bmi"] == tmp_path / "test_blade.bmi"
    assert paths["sec_props"] == tmp_path / "test_blade_sec_props.dat"
    inp = read_bmodes_bmi(paths["bmi"])
    assert inp.rot_rpm == pytest.approx(40.0 * 30 / math.pi, rel=1e-9)
    assert inp.rotor_speed == pytest.approx(40.0, rel=1e-9)
    assert inp.rpm_mult == 1.0
    assert (inp.radius, inp.hub_rad) == (RADIUS, ROOT)
    assert math.degrees(inp.pitch) == pytest.approx(7.5)
    assert inp.precone == 0.0 and inp.hub_conn == 1 and inp.beam_type == 1
    assert inp.id_mat == 1 and inp.n_modes == 14
    assert inp.tip.mass == pytest.approx(1.2)
    assert inp.tip.cm_loc == pytest.approx(0.02)
    spread = 0.8 * 0.01 ** 2 + 0.4 * 0.02 ** 2
    assert inp.tip.izz == pytest.approx(spread)
    assert inp.tip.ixx == pytest.approx(spread) and inp.tip.iyy == 0.0
    assert inp.sec_props_file == "test_blade_sec_props.dat"
    assert inp.sec_props_path == paths["sec_props"]
    assert set(inp.multipliers.values()) == {1.0}
    # a boundary at each of the 7 stations (every 1/6), each interval cut
    # into ceil(16/6) = 3 elements no longer than 1/16
    np.testing.assert_allclose(inp.el_loc, np.linspace(0, 1, 19), atol=1e-8)
    assert inp.number_of_blades == 4


def test_exported_bmi_follows_the_v3_line_layout(tmp_path):
    paths = export_bmodes(make_blade(), tmp_path)
    lines = paths["bmi"].read_text().splitlines()
    assert lines[0] == BMI_HEADER
    assert lines[2] == ""
    # (line number, label) of the BModes v3.00 main file, 1-based.
    layout = {5: "Echo", 6: "beam_type", 7: "rot_rpm:", 8: "rpm_mult:",
              9: "radius:", 10: "hub_rad:", 11: "precone:", 12: "bl_thp:",
              13: "hub_conn:", 14: "modepr:", 15: "TabDelim",
              16: "mid_node_tw", 19: "tip_mass", 20: "cm_loc",
              21: "cm_axial", 22: "ixx_tip", 27: "iyz_tip", 30: "id_mat:",
              31: "sec_props_file", 34: "sec_mass_mult:",
              43: "tc_offst_mult:", 46: "nselt:"}
    for number, label in layout.items():
        assert lines[number - 1].split()[1] == label, number
    for number in (17, 28, 32, 44):
        assert lines[number - 1] == ""
    assert lines[30].startswith("'test_blade_sec_props.dat' ")
    sec = paths["sec_props"].read_text().splitlines()
    assert sec[1].split()[:2] == ["7", "n_secs:"] and sec[2] == ""
    assert sec[3].split() == ["sec_loc", "str_tw", "tw_iner", "mass_den",
                              "flp_iner", "edge_iner", "flp_stff",
                              "edge_stff", "tor_stff", "axial_stff",
                              "cg_offst", "sc_offst", "tc_offst"]
    assert len(sec) == 5 + 7
    assert all(len(row.split()) == 13 for row in sec[5:])


def test_export_needs_a_rotor_speed(tmp_path):
    with pytest.raises(BladeDataError, match="rotor speed"):
        export_bmodes(make_blade(rotor_speed=None), tmp_path)
    paths = export_bmodes(make_blade(rotor_speed=None), tmp_path,
                          rotor_speed=0.0)
    assert read_bmodes_bmi(paths["bmi"]).rot_rpm == 0.0


# What BModes cannot represent ------------------------------------------------
def bmodes_samples(paths, el_loc=None):
    """What (py)BModes takes from an exported deck: every section property
    once per element, at the element midpoint (src/BModes.f90 'xmid';
    pyBModes fem/assembly.py compute_element_props). ``el_loc`` replaces
    the deck's elements. Returns the element lengths [m], midpoint radii
    [m] and the sampled columns."""
    inp = read_bmodes_bmi(paths["bmi"])
    el_loc = inp.el_loc if el_loc is None else el_loc
    lines = paths["sec_props"].read_text().splitlines()
    n = int(lines[1].split()[0])
    rows = np.array([[float(x) for x in line.split()]
                     for line in lines[5:5 + n]])
    mid = 0.5 * (el_loc[1:] + el_loc[:-1])
    length = inp.radius - inp.hub_rad
    sampled = {name: np.interp(mid, rows[:, 0], rows[:, j])
               for j, name in enumerate(SEC_COLUMNS)}
    return np.diff(el_loc) * length, inp.hub_rad + mid * length, sampled


def blade_moments(blade):
    """Exact mass [kg], spanwise first moment [kg m], chordwise static
    moment [kg m] and polar inertia about the reference axis [kg m^2] of
    the blade outboard of the root (table piecewise linear, point masses
    as points)."""
    t = blade.structure
    x = np.linspace(blade.root, blade.radius, 400001)
    p = t.interpolate(x)
    m, cg = p["mass"], p["cg_offset"]
    out = np.array([np.trapezoid(m, x), np.trapezoid(m * x, x),
                    np.trapezoid(m * cg, x),
                    np.trapezoid(p["flap_inertia"] + p["edge_inertia"]
                                 + m * cg ** 2, x)])
    for pm in blade.point_masses:
        out += pm.mass * np.array([1.0, pm.r, pm.chord_offset,
                                   pm.chord_offset ** 2])
    return out


def sampled_moments(paths, el_loc=None):
    """The same four quantities as BModes samples them."""
    dl, r, s = bmodes_samples(paths, el_loc)
    m = s["mass_den"]
    return np.array([m @ dl, (m * r) @ dl, (m * s["cg_offst"]) @ dl,
                     (s["flp_iner"] + s["edge_iner"]) @ dl])


def test_smeared_point_masses_conserve_mass_moments_and_inertia(tmp_path):
    # Two offset masses on a table with its own (varying) mass-centre
    # offset; compared with and without them, as BModes samples the deck.
    masses = [PointMass(2.0, 3.0, 0.03, "a"), PointMass(3.7, 0.8, -0.05, "b")]
    blade = make_blade(point_masses=masses)
    bare = export_quietly(make_blade(), tmp_path / "bare")
    with pytest.warns(BModesExportWarning, match="top hat"):
        paths = export_bmodes(blade, tmp_path / "masses")
    # the bare table sampled on the same elements, so that its own
    # midpoint-rule error cancels
    el_loc = read_bmodes_bmi(paths["bmi"]).el_loc
    added = sampled_moments(paths) - sampled_moments(bare, el_loc)
    expected = sum(pm.mass * np.array([1.0, pm.r, pm.chord_offset,
                                       pm.chord_offset ** 2])
                   for pm in masses)
    # Mass, spanwise first moment and the inertia about the reference axis
    # of the masses reach BModes exactly (to the ten printed digits). The
    # chordwise static moment does up to the second-order error of BModes
    # interpolating cg_offst rather than mass_den * cg_offst where the
    # table's own mass and offset vary under the hat: 8e-6 measured here,
    # 0 where the table's offset is zero (default blade). The triangular
    # hats of earlier versions lost 26 % of the static moment and 77 % of
    # the inertia.
    np.testing.assert_allclose(added[[0, 1, 3]], expected[[0, 1, 3]],
                               rtol=1e-9)
    assert added[2] == pytest.approx(expected[2], rel=1e-4)
    # and read back by rotorlag (piecewise linear, edge_iner moved to the
    # mass centre) the distribution holds the same.
    table = read_bmodes_dat(paths["sec_props"], RADIUS, ROOT)
    (m1, s1), (m0, s0) = mass_integrals(table), mass_integrals(make_table())
    assert m1 - m0 == pytest.approx(expected[0], rel=1e-9)
    assert s1 - s0 == pytest.approx(expected[1], rel=1e-9)
    # Inside the top hat the mass per length is m / (2 h) above the table's.
    i = int(np.argmin(np.abs(table.r - 2.0)))
    base = make_table().interpolate(table.r[i])
    half = 0.01 * (RADIUS - ROOT)
    assert table.mass[i] - base["mass"] == pytest.approx(3.0 / (2 * half))
    # and its mass centre is the mass-weighted mean of the table's and
    # the point mass's 0.03 m (to the ten printed digits: 1e-9)
    added_mass = 3.0 / (2 * half)
    assert table.cg_offset[i] == pytest.approx(
        (base["mass"] * base["cg_offset"] + added_mass * 0.03)
        / (base["mass"] + added_mass), rel=1e-9)
    # Away from the masses the table is unchanged.
    far = (table.r > 2.2) & (table.r < 3.5)
    np.testing.assert_allclose(table.mass[far],
                               make_table().interpolate(table.r[far])["mass"],
                               rtol=RTOL)


def test_default_blade_deck_holds_the_blade_exactly(tmp_path):
    from rotorlag.inputs.blade import default_blade
    blade = default_blade()
    paths = export_quietly(blade, tmp_path)
    exact, seen = blade_moments(blade), sampled_moments(paths)
    # mass, chordwise static moment (all of it the two offset tuning
    # masses') and polar inertia about the reference axis: exact; the
    # spanwise first moment to the midpoint rule on the linear mass ramps
    # (3.6e-5 measured with the default 20 elements per length)
    np.testing.assert_allclose(seen[[0, 2, 3]], exact[[0, 2, 3]], rtol=1e-6)
    assert seen[1] == pytest.approx(exact[1], rel=1e-4)


def test_element_boundaries_lie_on_every_station(tmp_path):
    masses = [PointMass(2.0, 3.0, 0.03, "a"), PointMass(4.52, 0.5, 0.0, "b")]
    blade = make_blade(point_masses=masses, tip=TipElement(4.6),
                       mesh_stations=[1.234])
    length = RADIUS - ROOT
    for n in (1, 20, 100):
        paths = export_quietly(blade, tmp_path / str(n), n_elements=n)
        el_loc = read_bmodes_bmi(paths["bmi"]).el_loc
        lines = paths["sec_props"].read_text().splitlines()
        loc = np.array([float(line.split()[0]) for line in
                        lines[5:5 + int(lines[1].split()[0])]])
        sizes = np.diff(el_loc)
        assert el_loc[0] == 0.0 and el_loc[-1] == 1.0
        assert sizes.min() >= 1e-3 - 1e-9          # pyBModes' limit
        assert sizes.max() <= 1.0 / n + 1e-9
        # every station is a boundary, or half a step pair (1e-5) from one
        gap = np.min(np.abs(loc[:, None] - el_loc[None, :]), axis=1)
        assert gap.max() <= 0.5e-5 + 1e-8
        # the steps themselves (hat edges, tip start) are boundaries
        half = 0.01 * length
        for r in [2.0 - half, 2.0 + half, 4.52 - half, 4.52 + half, 4.6,
                  1.234]:
            assert np.min(np.abs(el_loc - (r - ROOT) / length)) < 1e-8, r
        # one sample per element then gives each hat exactly
        dl, r_mid, s = bmodes_samples(paths)
        inside = np.abs(r_mid - 2.0) < half
        assert dl[inside].sum() == pytest.approx(2 * half, rel=1e-7)


def test_steep_station_interval_is_cut_finer(tmp_path):
    # A 20:1 flap-stiffness ramp over 1 % of the blade (like the default
    # blade's fitting-to-flexure ramp): cut into 8 elements, none < 1e-3.
    r = np.array([ROOT, 1.0, 1.046, RADIUS])
    columns = {"r": r, "mass_den": [10.0] * 4,
               "flp_stff": [4e5, 4e5, 2e4, 2e4], "edge_stff": [1e6] * 4,
               "tor_stff": [2e4] * 4, "axial_stff": [1e8] * 4}
    blade = make_blade(structure=structural_table_from_columns(columns))
    el_loc = read_bmodes_bmi(export_quietly(blade, tmp_path)["bmi"]).el_loc
    s = (r - ROOT) / (RADIUS - ROOT)
    inside = el_loc[(el_loc > s[1] + 1e-8) & (el_loc < s[2] - 1e-8)]
    assert len(inside) == 7
    np.testing.assert_allclose(np.diff(np.r_[s[1], inside, s[2]]),
                               (s[2] - s[1]) / 8)


def test_edge_inertia_is_written_about_the_reference_axis(tmp_path):
    blade = make_blade()
    paths = export_bmodes(blade, tmp_path)
    _, _, s = bmodes_samples(paths)
    lines = paths["sec_props"].read_text().splitlines()
    rows = np.array([[float(x) for x in line.split()]
                     for line in lines[5:12]])
    t = blade.structure
    np.testing.assert_allclose(rows[:, 5], t.edge_inertia
                               + t.mass * t.cg_offset ** 2, rtol=1e-9)
    np.testing.assert_allclose(rows[:, 4], t.flap_inertia, rtol=1e-9)
    # the reader moves it back (see also the round-trip test)
    back = read_bmodes_dat(paths["sec_props"], RADIUS, ROOT)
    np.testing.assert_allclose(back.edge_inertia, t.edge_inertia, rtol=1e-9)


def test_edge_inertia_below_the_parallel_axis_term_is_refused(tmp_path):
    """An inertia about the reference axis below mass_den * cg_offst^2 is
    not what BModes means (the mass matrix would be singular: it ended in
    numpy's LinAlgError): refused, naming line, column and values."""
    path = write_dat(tmp_path, replace_in_line(6, "0.09000", "0.00100"))
    with pytest.raises(BladeDataError) as err:
        read_bmodes_dat(path, 4.9, 0.3)
    for word in ("line 6", "'edge_iner'", "0.001", "cg_offst^2"):
        assert word in str(err.value)


def test_multipliers_apply_before_the_parallel_axis_term(tmp_path):
    text = SAMPLE_BMI.read_text().replace(
        "1.0       sec_mass_mult", "2.0       sec_mass_mult").replace(
        "1.0       cg_offst_mult", "3.0       cg_offst_mult")
    (tmp_path / "m.bmi").write_text(text)
    (tmp_path / SAMPLE_DAT.name).write_text(SAMPLE_DAT.read_text())
    blade = load_bmodes_blade(tmp_path / "m.bmi")
    assert blade.structure.edge_inertia[0] == pytest.approx(
        0.09 - 25.0 * 0.030 ** 2)


def test_precone_is_written_in_degrees_and_read_back(tmp_path):
    blade = make_blade(precone=math.radians(-3.25))
    paths = export_bmodes(blade, tmp_path)
    line = paths["bmi"].read_text().splitlines()[10]
    assert line.split()[:2] == ["-3.25", "precone:"]
    assert read_bmodes_bmi(paths["bmi"]).precone == pytest.approx(
        math.radians(-3.25))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        back = load_bmodes_blade(paths["bmi"])
    assert back.precone == pytest.approx(math.radians(-3.25), rel=1e-12)


def test_precone_beyond_rotorlag_limit_names_the_field(tmp_path):
    text = SAMPLE_BMI.read_text().replace("0.        precone",
                                          "12.5      precone")
    (tmp_path / "p.bmi").write_text(text)
    (tmp_path / SAMPLE_DAT.name).write_text(SAMPLE_DAT.read_text())
    with pytest.raises(BladeDataError, match="line 11: field 'precone'"):
        load_bmodes_blade(tmp_path / "p.bmi")


def test_collective_can_be_folded_into_the_twist(tmp_path):
    blade = make_blade()
    pitch = math.radians(7.5)
    plain = export_bmodes(blade, tmp_path / "plain", collective=pitch)
    folded = export_bmodes(blade, tmp_path / "folded", collective=pitch,
                           fold_collective_into_twist=True)
    assert math.degrees(read_bmodes_bmi(plain["bmi"]).pitch) == \
        pytest.approx(7.5)
    assert read_bmodes_bmi(folded["bmi"]).pitch == 0.0
    _, _, a = bmodes_samples(plain)
    _, _, b = bmodes_samples(folded)
    # BModes uses th0 = bl_thp + str_tw: the same in both decks
    np.testing.assert_allclose(b["str_tw"], a["str_tw"] + 7.5, rtol=1e-9)
    np.testing.assert_allclose(b["tw_iner"], a["tw_iner"] + 7.5, rtol=1e-9)
    for name in SEC_COLUMNS[3:]:
        np.testing.assert_array_equal(a[name], b[name])


def test_rigid_tip_is_stiffened_and_keeps_its_mass(tmp_path):
    start = 4.5
    blade = make_blade(tip=TipElement(start))
    with pytest.warns(BModesExportWarning, match="rigid tip"):
        paths = export_bmodes(blade, tmp_path, rigid_tip_factor=500.0)
    table = read_bmodes_dat(paths["sec_props"], RADIUS, ROOT)
    base = blade.structure.interpolate(table.r)
    ratio = table.flap_stiffness / base["flap_stiffness"]
    np.testing.assert_allclose(ratio[table.r > start + 1e-3], 500.0)
    np.testing.assert_allclose(ratio[table.r <= start + 1e-9], 1.0)
    assert mass_integrals(table) == pytest.approx(
        mass_integrals(blade.structure), rel=1e-9)
    el_loc = read_bmodes_bmi(paths["bmi"]).el_loc
    assert np.min(np.abs(el_loc - (start - ROOT) / (RADIUS - ROOT))) < 1e-8


@pytest.mark.parametrize("changes, match", [
    (dict(pivot=0.5), "clamped at root"),
    (dict(damping=StructuralDamping(0.01, 5.0)), "damping"),
    (dict(structure=make_table(shear=True)), "shear"),
    (dict(point_masses=[PointMass(ROOT, 1.0)]), "clamped root"),
])
def test_unrepresentable_features_warn(tmp_path, changes, match):
    with pytest.warns(BModesExportWarning, match=match):
        export_bmodes(make_blade(**changes), tmp_path)


def test_plain_blade_exports_without_warnings(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        export_bmodes(make_blade(), tmp_path)


def test_round_trip_keeps_mesh_stations_and_rigid_tip(tmp_path):
    # Issue 22, item 13: the round trip lost blade.mesh_stations and the
    # rigid tip (default blade lag1 -2 %, flap3 -5 % in rotorlag's modal
    # analysis). Both now travel in the .bmi title, which BModes ignores.
    from rotorlag.analysis.modal import modal_analysis
    from rotorlag.inputs.blade import default_blade
    # Point masses are smeared and damping is dropped, each with its own
    # warning; without them the round trip is exact.
    blade = dataclasses.replace(default_blade(), point_masses=(),
                                damping=StructuralDamping())
    assert blade.mesh_stations and blade.tip is not None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        paths = export_bmodes(blade, tmp_path)
    notes = " ".join(str(w.message) for w in caught)
    assert "mesh stations" in notes and "rigid tip" in notes
    assert "title" in notes
    back = load_bmodes_blade(paths["bmi"])
    assert back.mesh_stations == pytest.approx(blade.mesh_stations,
                                               rel=1e-12)
    assert back.tip.start == pytest.approx(blade.tip.start, rel=1e-12)
    before, after = modal_analysis(blade), modal_analysis(back)
    for label in ("lag1", "flap1", "flap3", "torsion1"):
        f0 = before.frequency_hz[before.labels.index(label)]
        f1 = after.frequency_hz[after.labels.index(label)]
        assert f1 == pytest.approx(f0, rel=1e-6), label


def test_smeared_point_mass_warning_says_it_comes_back_as_section_mass(
        tmp_path):
    blade = make_blade(point_masses=[PointMass(2.5, 0.6, 0.0, "tuning")])
    with pytest.warns(BModesExportWarning,
                      match="read back as section mass"):
        export_bmodes(blade, tmp_path)


def test_malformed_title_field_names_the_field(tmp_path):
    paths = export_quietly(make_blade(mesh_stations=(1.0, 2.0),
                                      tip=TipElement(4.5)), tmp_path)
    bmi = paths["bmi"]
    inp = read_bmodes_bmi(bmi)
    assert inp.mesh_stations == (1.0, 2.0) and inp.tip_start == 4.5
    bmi.write_text(bmi.read_text().replace("tip_start_m=4.5",
                                           "tip_start_m=4.5x"))
    with pytest.raises(BladeDataError, match="line 2.*'tip_start_m'"):
        read_bmodes_bmi(bmi)


def test_deck_without_title_fields_has_no_mesh_stations_or_tip():
    back = load_bmodes_blade(SAMPLE_BMI)
    assert back.mesh_stations == () and back.tip is None
