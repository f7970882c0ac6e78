"""Blade-element aerodynamics against the closed forms of
docs/references.md section 3 (hover momentum theory; rigid-blade
aerodynamic damping, Lock number)."""
import math

import numpy as np
import pytest

from rotorlag.physics.aero import AeroSettings
from rotorlag.inputs.airfoil import LinearPolar
from rotorlag.inputs.blade import (AeroTable, Blade, default_blade,
                                   structural_table_from_columns)
from rotorlag.errors import BladeDataError
from rotorlag.analysis.modal import modes_of
from rotorlag.model.blade_model import BladeModel
from rotorlag.model.roots import ClampedRoot
from rotorlag.inputs.blade_file import load_blade
from rotorlag.analysis.trim import closed_form_inflow, hover_trim

R, CHORD, NB, OMEGA = 5.0, 0.3, 4, 40.0
LIFT_SLOPE, CD0 = 5.73, 0.01
RHO = 1.225


def rigid_blade(root, flexure=None, spring_term=None, mass=5.0):
    """Untwisted blade of constant chord, aero from the root; with
    ``flexure`` a short hinge-like flexure at the root of the given spring
    term K / (I Omega^2), rigid outboard."""
    stiff = 1e8
    if flexure is None:
        r = [root, R]
        ei = [stiff, stiff]
    else:
        inertia = mass * (R - root)**3 / 3
        ei_f = spring_term * inertia * OMEGA**2 * flexure
        r = [root, root + flexure, root + flexure + 1e-4, R]
        ei = [ei_f, ei_f, stiff, stiff]
    n = len(r)
    table = structural_table_from_columns(
        {"r": r, "mass_den": [mass] * n, "flp_stff": ei, "edge_stff": ei,
         "tor_stff": [stiff] * n, "axial_stff": [1e10] * n,
         "shear_flp_stff": [1e10] * n, "shear_edge_stff": [1e10] * n,
         "flp_iner": [1e-5] * n, "edge_iner": [1e-5] * n}, source="rigid")
    aero = AeroTable(r=[root, R], chord=[CHORD, CHORD], twist=[0, 0],
                     airfoil=["lin", "lin"], source="rigid aero")
    return Blade(name="rigid", structure=table, radius=R, root=root,
                 rotor_speed=OMEGA, number_of_blades=NB, aero=aero,
                 source="rigid")


SETTINGS = AeroSettings(polars={"lin": LinearPolar(LIFT_SLOPE, cd0=CD0,
                                                   cl_max=10.0)})


@pytest.mark.parametrize("deg", [4, 8, 12, 16])
@pytest.mark.validation(
    reference='blade-element momentum theory, C_T = (sigma a/2)(theta/3 - lambda/2)',
    quantity='hover inflow and C_T, 4-16 deg',
    tolerance='1 %',
    achieved='0.75 % at 16 deg')
def test_hover_thrust_and_inflow_of_rigid_blade(deg):
    # C_T = (sigma a / 2)(theta/3 - lambda/2), lambda = sqrt(C_T/2): the
    # closed form makes small-angle approximations (lift normal to the
    # plane, U = Omega r, drag neglected) that the model does not; they
    # grow with theta to 0.75 % at 16 deg, within the 1 % asked for
    settings = AeroSettings(polars={"lin": LinearPolar(LIFT_SLOPE, cd0=0.0,
                                                       cl_max=10.0)})
    blade = rigid_blade(root=0.02 * R)
    result = hover_trim(blade, math.radians(deg), aero=settings,
                        n_elements=4)
    sigma = NB * CHORD / (math.pi * R)
    lam = closed_form_inflow(math.radians(deg), sigma, LIFT_SLOPE)
    assert result.inflow_ratio == pytest.approx(lam, rel=1e-2)
    assert result.ct == pytest.approx(2 * lam**2, rel=1e-2)
    thrust = result.ct * RHO * math.pi * R**2 * (OMEGA * R)**2
    assert result.thrust_n == pytest.approx(thrust, rel=1e-9)


@pytest.mark.parametrize("deg", [4, 8, 16])
@pytest.mark.validation(
    reference='blade-element momentum theory mirrored: lambda = -(sigma a/16)'
              '(sqrt(1 + 64 |theta|/(3 sigma a)) - 1) for negative theta',
    quantity='hover inflow and C_T at -4, -8, -16 deg',
    tolerance='1 % (closed form); 1e-6 (mirror of +theta)',
    achieved='the mirror to round-off of the trim tolerance')
def test_negative_collective_is_the_mirrored_hover(deg):
    """Negative thrust: the inflow goes up through the disc, lambda =
    sign(C_T) sqrt(|C_T|/2) (docs/aerodynamics.md). With a symmetric polar
    and no precone the blade at -theta is the mirror of the blade at
    +theta, so thrust, C_T and inflow change sign and nothing else (the
    zero inflow of before gave -4 deg 2.7x the thrust of +4 deg)."""
    settings = AeroSettings(polars={"lin": LinearPolar(LIFT_SLOPE, cd0=0.0,
                                                       cl_max=10.0)})
    blade = rigid_blade(root=0.02 * R)
    up = hover_trim(blade, math.radians(deg), aero=settings, n_elements=4)
    down = hover_trim(blade, math.radians(-deg), aero=settings,
                      n_elements=4)
    sigma = NB * CHORD / (math.pi * R)
    lam = closed_form_inflow(math.radians(-deg), sigma, LIFT_SLOPE)
    assert lam < 0
    assert lam == -closed_form_inflow(math.radians(deg), sigma, LIFT_SLOPE)
    assert down.inflow_ratio == pytest.approx(lam, rel=1e-2)
    assert down.ct == pytest.approx(-2 * lam**2, rel=1e-2)
    # momentum theory of the trim's own thrust, with its sign
    assert down.inflow_ratio == pytest.approx(
        -math.sqrt(-down.ct / 2), rel=1e-5)
    assert down.thrust_n == pytest.approx(-up.thrust_n, rel=1e-5)
    assert down.inflow_ratio == pytest.approx(-up.inflow_ratio, rel=1e-5)
    assert down.torque_nm == pytest.approx(up.torque_nm, rel=1e-5)
    assert down.thrust_note.startswith("negative thrust")
    assert up.thrust_note is None and up.pitch_75_deg == pytest.approx(deg)


def test_trim_of_default_rotor_through_zero_thrust():
    """The default rotor trims through zero thrust: the inflow has the sign
    of the thrust and is its momentum value on both sides, the thrust
    grows monotonically with collective (at zero collective it was -28.8
    kN with a zero inflow, the blade seeing no upwash)."""
    blade = default_blade()
    rows = [hover_trim(blade, math.radians(d)) for d in (0.0, 6.0, 8.0)]
    for row in rows:
        assert row.inflow_ratio == pytest.approx(
            math.copysign(math.sqrt(abs(row.ct) / 2), row.ct), rel=1e-4)
    zero, low, near = rows
    assert zero.thrust_n < low.thrust_n < 0 < near.thrust_n
    # REGRESSION PINS (measured at 1e3359d: -12891, -31.9, 2046.0 N; 1e-4
    # relative, 0.1 N at 6 deg where it passes through zero: converged
    # trims)
    assert [r.thrust_n for r in rows] == pytest.approx(
        [-12890.6, -31.86, 2046.0], rel=1e-4, abs=0.1)
    assert zero.pitch_75_deg == pytest.approx(-6.0)
    assert zero.thrust_note.startswith("negative thrust")
    assert near.thrust_note.startswith("thrust near zero")


def hinged_modes(offset):
    flexure = 0.002 * R
    blade = rigid_blade(root=offset - flexure / 2, flexure=flexure,
                        spring_term=0.2)
    model = BladeModel(blade, OMEGA, 0.0, 12,
                       ClampedRoot([blade.root + flexure]), aero=SETTINGS)
    return blade, modes_of(model)


def damping_integral(e, start):
    """int_start^R r (r - e)^2 dr."""
    r = np.linspace(start, R, 20001)
    return float(np.trapezoid(r * (r - e)**2, r))


@pytest.mark.validation(
    reference='rigid flapping, Re(s) = -C/(2I), gamma Omega / 16',
    quantity='aerodynamic flap damping',
    tolerance='5 % (10 % to gamma/16)')
def test_flap_damping_of_stiff_blade_against_lock_number():
    # rigid flapping about a hinge at e: Re(s) = -C / (2 I) with
    # C = rho a c Omega / 2 int r (r-e)^2 dr, I = int m (r-e)^2 dr; for e -> 0
    # the textbook -gamma Omega / 16. The 24 midpoint segments and the
    # flexure standing for the hinge are good to about 1 %, so 5 %.
    e = 0.01 * R
    blade, res = hinged_modes(e)
    flap = res.eigenvalues[res.index("flap1")]
    inertia = 5.0 * (R - e)**3 / 3
    c = 0.5 * RHO * LIFT_SLOPE * CHORD * OMEGA * damping_integral(e,
                                                                  blade.root)
    assert -flap.real == pytest.approx(c / (2 * inertia), rel=0.05)
    gamma = RHO * LIFT_SLOPE * CHORD * R**4 / (5.0 * R**3 / 3)
    assert -flap.real / OMEGA == pytest.approx(gamma / 16, rel=0.1)


def test_lag_damping_at_zero_collective():
    # drag only at theta = 0 (no thrust, no inflow): Re(s) = -C / (2 I),
    # C = rho c c_d0 Omega int r (r-e)^2 dr; -> -gamma c_d0 Omega / (8 a)
    e = 0.01 * R
    blade, res = hinged_modes(e)
    lag = res.eigenvalues[res.index("lag1")]
    inertia = 5.0 * (R - e)**3 / 3
    c = RHO * CHORD * CD0 * OMEGA * damping_integral(e, blade.root)
    assert -lag.real == pytest.approx(c / (2 * inertia), rel=0.05)
    gamma = RHO * LIFT_SLOPE * CHORD * R**4 / (5.0 * R**3 / 3)
    assert -lag.real / OMEGA == pytest.approx(gamma * CD0 / (8 * LIFT_SLOPE),
                                              rel=0.1)


def test_trim_outputs_of_default_rotor():
    from rotorlag.inputs.blade import default_blade
    # The DLR flight test of the Bo105 hovers at 2200 kg (21.6 kN, sea
    # level) with 14.22 deg collective at the shaft (Padfield, Fig. 4.6 a;
    # docs/aerodynamics.md). The elastic blade gives 18.5 kN there (its
    # nose-down twist of 2.3 deg; the blade's torsion data are not public),
    # the same blade rigid in torsion 25.3 kN: the flight lies between.
    # The flight's 21.6 kN validates the bracket (elastic below, rigid in
    # torsion above); the elastic blade's own numbers are REGRESSION PINS
    # (measured at 1e3359d: 18465 N, tip twist -2.313 deg, 271.15 kW; held
    # to 1e-4, the trim converges far tighter)
    blade = default_blade()
    result = hover_trim(blade, math.radians(14.22))
    data = result.to_dict()
    assert data["thrust_n"] < 21.6e3
    assert data["thrust_n"] == pytest.approx(18465.0, rel=1e-4)
    structure = blade.structure
    rigid = blade.replace(structure=structure.replace(
        torsion_stiffness=100 * structure.torsion_stiffness))
    assert hover_trim(rigid, math.radians(14.22)).thrust_n > 21.6e3
    assert data["tip_twist_deg"] == pytest.approx(-2.313, abs=1e-3)
    assert data["power_w"] == pytest.approx(271150.0, rel=1e-4)
    assert data["ct"] == pytest.approx(2 * data["inflow_ratio"]**2, rel=1e-6)
    # momentum power plus profile power: C_P = kappa lambda C_T + sigma
    # c_d0 / 8 with kappa ~ 1.1-1.3 for this blade (twist, non-ideal
    # loading) and c_d0 ~ 0.008-0.013
    cp = data["power_w"] / (RHO * math.pi * 4.91**2 * (44.4 * 4.91)**3)
    ideal = data["inflow_ratio"] * data["ct"]
    assert 1.05 * ideal < cp < 1.6 * ideal + 0.07 * 0.015 / 8
    # deflections are from the undeformed (2.5 deg preconed) blade: the
    # thrust cones the blade up to about the precone, which relieves the
    # root flap moment, so the tip flap deflection is small; the drag lags it
    assert abs(data["tip_flap_m"]) < 0.05 * blade.radius
    height = data["tip_flap_m"] + blade.radius * math.sin(blade.precone)
    assert height > 0 and data["tip_lag_m"] > 0
    assert data["joint_angle_deg"] is None


@pytest.mark.validation(
    reference='rigid flapping, Re(s) = -gamma Omega / 16 (gamma 5.0 '
              'published)',
    quantity='flap1 damping of the default elastic blade, 14 deg, hover',
    tolerance='3 %',
    achieved='0.8 %')
def test_aerodynamic_damping_appears_in_campbell():
    from rotorlag.inputs.blade import default_blade
    from rotorlag.analysis.modal import campbell
    blade = default_blade()
    # 14 deg at the shaft is the hover collective (8 deg is near zero
    # thrust, where the lag mode's aerodynamic damping is its profile
    # drag's alone)
    res = campbell(blade, [30.0, 44.4], math.radians(14), n_modes=3,
                   aero=AeroSettings())
    i = res.labels.index("flap1")
    flap = res.damping_ratio[i]
    # Rigid flapping (docs/references.md section 3): Re(s) = -gamma Omega
    # / 16 with the published Lock number 5.0 (Heffley, Table III-1), i.e.
    # zeta |s| = 13.875 rad/s at nominal speed. The elastic blade's flap
    # mode with its flexure is not the rigid blade: measured +0.8 % here
    # (-0.6 %, +2.3 % and -4.9 % at 0, 8 and 20 deg, where the coupling with
    # lag and torsion grows), held to 3 %. Damping ratio -Re(s)/|s|: read
    # as -Re(s)/Im(s) it would be 4.3 % larger at zeta 0.28
    s_abs = 2 * math.pi * res.frequency_hz[i, -1]
    assert flap[-1] * s_abs == pytest.approx(5.0 * 44.4 / 16, rel=0.03)
    vacuo = campbell(blade, [30.0, 44.4], math.radians(14), n_modes=3)
    lag = res.damping_ratio[res.labels.index("lag1")]
    lag_vacuo = vacuo.damping_ratio[vacuo.labels.index("lag1")]
    assert np.all(lag > lag_vacuo)


def test_aeroelastic_modes_are_named_after_their_structural_parents():
    # the torsion mode with airloads carries flap motion from its lift, so
    # kinetic-energy shares call it flap3 and a direct MAC against the
    # in-vacuo modes favours flap1; followed through the air density it
    # is torsion1, at a frequency within 1 % of the in-vacuo torsion1 (the
    # airloads' pitch stiffness is small), and the mode shapes of the
    # diagram (result.reference) are its own modes at the nominal speed
    from rotorlag.inputs.blade import default_blade
    from rotorlag.analysis.modal import campbell
    blade = default_blade()
    theta = math.radians(8)
    aero = campbell(blade, [20.0, 44.4], theta, n_modes=6,
                    aero=AeroSettings())
    vacuo = campbell(blade, [20.0, 44.4], theta, n_modes=6)
    assert aero.labels == vacuo.labels
    assert "torsion1" in aero.labels
    for label in aero.labels:
        f_aero = aero.frequency_hz[aero.labels.index(label), -1]
        f_vacuo = vacuo.frequency_hz[vacuo.labels.index(label), -1]
        assert f_aero == pytest.approx(f_vacuo, rel=0.02), label
        ref = aero.reference
        assert ref.frequency_hz[ref.index(label)] == pytest.approx(
            f_aero, rel=1e-6)
    # the torsion mode twists: its tip twist per unit tip flap is large
    shape = aero.reference.shape("torsion1", normalize="flap")
    assert abs(shape["torsion"][-1]) > 1.0      # rad per m of tip flap


@pytest.mark.parametrize("make, words", [
    (lambda: LinearPolar(lift_slope=0.1, name="deg"),
     ["lift_slope", "0.1", "per degree"]),
    (lambda: LinearPolar(lift_slope=5.7, zero_lift_angle=-1.2, name="z"),
     ["zero_lift_angle", "-1.2", "deg"]),
    (lambda: AeroTable(r=[1, 2], chord=[0.3, 0.0], twist=[0, 0],
                       airfoil=["a", "a"], source="t.csv"),
     ["t.csv", "chord", "data row 2", "0.0"]),
    (lambda: make_segments_for("UNKNOWN"), ["UNKNOWN", "no polar"]),
    (lambda: rigid_blade(0.1).replace(aero=AeroTable(
        r=[0.1, 6.0], chord=[0.3, 0.3], twist=[0, 0], airfoil=["a", "a"],
        source="t.csv")), ["t.csv", "outside the blade"]),
])
def test_bad_aero_inputs(make, words):
    with pytest.raises(BladeDataError) as err:
        make()
    for word in words:
        assert word in str(err.value)


def make_segments_for(airfoil):
    from rotorlag.inputs.airfoil import make_segments
    blade = rigid_blade(0.1)
    aero = AeroTable(r=[0.1, R], chord=[0.3, 0.3], twist=[0, 0],
                     airfoil=[airfoil, airfoil], source="t.csv")
    return make_segments(blade.replace(aero=aero))


def test_polar_table_in_radians_is_rejected(tmp_path):
    from rotorlag.inputs.airfoil import read_polar
    path = tmp_path / "rad.csv"
    alpha = np.linspace(-0.3, 0.3, 13)
    path.write_text("alpha_deg,cl,cd,cm\n" + "\n".join(
        f"{a},{5.7 * a},0.01,0" for a in alpha) + "\n")
    with pytest.raises(BladeDataError, match="radians"):
        read_polar(path)


def test_shipped_polar_provenance_and_slope():
    from rotorlag.inputs.airfoil import SHIPPED, polar_for
    polar = polar_for("NACA23012")
    assert "Abbott" in SHIPPED["NACA23012"].read_text()
    assert polar.lift_slope(math.radians(2)) == pytest.approx(5.73, rel=0.01)
    cl0 = polar.coefficients(math.radians(-1.2))[0]
    assert abs(cl0) < 1e-3


def test_airfoil_names_match_regardless_of_case_and_errors_name_the_line(
        tmp_path):
    from rotorlag.inputs.airfoil import make_segments
    from rotorlag.inputs.blade import default_blade, read_aero_table
    path = tmp_path / "aero.csv"
    path.write_text("r,chord,twist,airfoil\n1.0,0.27,0,naca23012\n"
                    "4.91,0.27,-8,naca23012\n")
    blade = default_blade().replace(aero=read_aero_table(path))
    assert make_segments(blade).polars[0].name == "NACA23012"
    path.write_text("# stations\nr,chord,twist,airfoil\n"
                    "1.0,0.27,0,NACA23012\n4.91,0.27,-8,NACA0012\n")
    blade = default_blade().replace(aero=read_aero_table(path))
    with pytest.raises(BladeDataError) as err:
        make_segments(blade)
    for word in (str(path), "line 4", "column 'airfoil'", "'NACA0012'",
                 "known: NACA23012"):
        assert word in str(err.value)


@pytest.mark.parametrize("deg", [8, 12])
def test_prandtl_tip_loss_against_blade_element_integral(deg):
    # with Prandtl's factor F(x) on lift, hover blade-element theory gives
    # C_T = (sigma a / 2) int F(x) (theta x^2 - lambda x) dx = 2 lambda^2;
    # solved here by quadrature and fixed point, against the model (the
    # same small-angle terms as the untwisted case: 1 %). F falls to zero
    # within a few per cent of the radius, which 24 midpoint segments
    # resolve only to about 1 % of thrust: 96 here. Tip loss costs 3.5-5 %
    # of the thrust at these collectives.
    from rotorlag.physics.aero import prandtl_tip_loss
    theta = math.radians(deg)
    sigma = NB * CHORD / (math.pi * R)
    x = np.linspace(0.02, 1.0, 20001)
    lam = 0.05
    for _ in range(200):
        f = prandtl_tip_loss(x * R, R, NB, lam)
        ct = 0.5 * sigma * LIFT_SLOPE * np.trapezoid(
            f * (theta * x**2 - lam * x), x)
        lam = 0.5 * lam + 0.5 * math.sqrt(ct / 2)
    settings = AeroSettings(polars={"lin": LinearPolar(LIFT_SLOPE, cd0=0.0,
                                                       cl_max=10.0)},
                            tip_loss=True, n_segments=96)
    result = hover_trim(rigid_blade(root=0.02 * R), theta, aero=settings,
                        n_elements=4)
    assert result.ct == pytest.approx(ct, rel=0.01)
    assert result.inflow_ratio == pytest.approx(lam, rel=0.01)


def test_trim_does_not_accept_a_folded_branch(tmp_path):
    # a blade of one's own (5.5 m, GJ 4.5e3 N m^2, the issue 16 walk-
    # through): the first static solve of its trim at 10 deg, ramping
    # Omega^2 from rest, converged on a branch folded back by 4 m with the
    # tip twisted by -122 deg; BladeModel.try_static now refuses solutions
    # beyond 1 rad or half the radius, the ramp takes smaller steps, and
    # the trim is the small-deflection one (twist -2.4 deg, the same as a
    # solve at that inflow from rest)
    (tmp_path / "s.csv").write_text(
        "r,mass_den,flp_stff,edge_stff,tor_stff,axial_stff\n"
        "0.35,25.0,9.0e4,5.0e5,6.0e4,5.0e8\n0.80,14.0,2.5e4,2.5e5,1.5e4,2.0e8\n"
        "1.50,9.0,1.6e4,3.2e5,6.0e3,1.2e8\n3.00,8.0,1.4e4,3.0e5,5.0e3,1.1e8\n"
        "5.50,7.5,1.2e4,2.8e5,4.5e3,1.0e8\n")
    (tmp_path / "a.csv").write_text("r,chord,twist,airfoil\n"
                                    "1.00,0.32,0.0,NACA23012\n"
                                    "5.50,0.32,-9.0,NACA23012\n")
    (tmp_path / "b.toml").write_text(
        'name = "walk-through"\nradius_m = 5.5\nrotor_speed_rad_s = 40.0\n'
        'number_of_blades = 4\nroot_m = 0.35\nstructure = "s.csv"\n'
        'aero = "a.csv"\n')
    blade = load_blade(tmp_path / "b.toml")
    trim = hover_trim(blade, math.radians(10))
    # REGRESSION PINS (measured at 1e3359d; 1e-4, the trim converges far
    # tighter): the small-deflection branch's 6440.5 N and -2.446 deg (the
    # folded one twisted the tip by -122 deg)
    assert abs(trim.tip_twist_deg) < 5 and abs(trim.tip_lag_m) < 0.1
    assert trim.thrust_n == pytest.approx(6440.5, rel=1e-4)
    assert trim.tip_twist_deg == pytest.approx(-2.446, abs=1e-3)
    assert trim.inflow_ratio == pytest.approx(math.sqrt(trim.ct / 2),
                                              rel=1e-5)


def test_prandtl_tip_loss_hand_value():
    # F = (2/pi) arccos(exp(-N (1 - r/R) / (2 phi))), phi the inflow angle
    # at the tip (the inflow ratio in hover): N = 4, r/R = 0.95,
    # phi = 0.05 gives the exponent 2 and F = 0.91357 (by hand:
    # exp(-2) = 0.135335, arccos = 1.435040 rad)
    from rotorlag.physics.aero import prandtl_tip_loss
    n, r_over_r, phi = 4, 0.95, 0.05
    hand = 2 / math.pi * math.acos(math.exp(-n * (1 - r_over_r) / (2 * phi)))
    assert hand == pytest.approx(0.91357, abs=1e-5)
    assert float(prandtl_tip_loss(r_over_r * R, R, n, phi)) == pytest.approx(
        hand, rel=1e-12)
    # the tip itself: no lift
    assert float(prandtl_tip_loss(R, R, n, phi)) == pytest.approx(0.0,
                                                                 abs=1e-12)
