"""The rotor on its support (rotorlag/rotor): multiblade (Coleman) and
Floquet analyses against the closed forms of the classical rotor, and
against each other.

The classical rotor (Coleman and Feingold, NACA Report 1351, 1958): N
rigid blades on lag hinges at offset e, a hub of mass M_h on springs K_h
in x and y (isotropic). In complex multiblade coordinates
``zeta = zeta_1c + i zeta_1s`` and hub ``X = x + i y``, a whirl
``e^{i w t}`` (w signed: positive with the rotor) obeys

    (w0^2 - (w - Omega)^2) (wh^2 - w^2) = kappa w^4,
    w0^2 = e S Omega^2 / I,  wh^2 = K_h / M_t,  kappa = N S^2 / (2 I M_t)

(M_t = M_h + N m): four real roots where stable; a complex pair inside
the instability zone around the coincidence of the regressing lag
``(1 - nu) Omega`` with the body frequency ``wh``. The zone edges below are
the speeds where that quartic (numpy.roots, not the code's matrices) gains
or loses its complex pair.
"""
import math

import numpy as np
import pytest

from rotorlag.errors import InputError
from rotorlag.rotor.resonance import sweep
from rotorlag.rotor.stability import coleman_modes, floquet_modes
from rotorlag.rotor.system import RotorSystem, rigid_lag_blade

# a uniform rigid blade 5 m from its hinge, hinge at 0.3 m
MASS, LENGTH, OFFSET = 50.0, 5.0, 0.3
S, I = MASS * LENGTH / 2, MASS * LENGTH**2 / 3
NU = math.sqrt(OFFSET * S / I)          # lag frequency per rev, 0.30
HUB_MASS, HUB_STIFFNESS = 8000.0, 1.6e6


def rotor(omega, n_blades=4, lag_damping=0.0, hub_damping=0.0,
          dampers=None, hub_mass=HUB_MASS, stiffness=(HUB_STIFFNESS,) * 2):
    dampers = dampers or [lag_damping] * n_blades
    blades = [rigid_lag_blade(MASS, S, I, OFFSET, omega, damping=c)
              for c in dampers]
    return RotorSystem(blades, np.eye(2) * hub_mass,
                       np.eye(2) * hub_damping, np.diag(stiffness), omega)


def growth(omega, **kwargs):
    return max(m.eigenvalue.real for m in coleman_modes(rotor(omega,
                                                              **kwargs)))


def closed_form_unstable(omega, n_blades=4):
    total = HUB_MASS + n_blades * MASS
    wh2 = HUB_STIFFNESS / total
    kappa = n_blades * S**2 / (2 * I * total)
    blade = np.poly1d([-1.0, 2 * omega, (NU**2 - 1) * omega**2])
    hub = np.poly1d([-1.0, 0.0, wh2])
    roots = np.roots((blade * hub - np.poly1d([kappa, 0, 0, 0, 0])).coeffs)
    return np.abs(roots.imag).max() > 1e-6 * np.abs(roots).max()


def edge(unstable, stable_at, unstable_at, tol=1e-7):
    """The speed between a stable and an unstable one where ``unstable``
    switches, by bisection."""
    a, b = stable_at, unstable_at
    while abs(b - a) > tol * abs(b):
        mid = 0.5 * (a + b)
        a, b = (mid, b) if not unstable(mid) else (a, mid)
    return 0.5 * (a + b)


def test_instability_zone_edges_match_coleman_and_feingold():
    wh = math.sqrt(HUB_STIFFNESS / (HUB_MASS + 4 * MASS))
    centre = wh / (1 - NU)                # the coincidence, 19.9 rad/s
    assert not closed_form_unstable(0.7 * centre)
    assert closed_form_unstable(centre)
    assert not closed_form_unstable(1.4 * centre)

    def code(om):
        return growth(om) > 1e-8 * om
    for outside in (0.7 * centre, 1.4 * centre):
        exact = edge(closed_form_unstable, outside, centre)
        ours = edge(code, outside, centre)
        assert ours == pytest.approx(exact, rel=5e-3)
        # the code and the closed form are the same equation: much closer
        # than the required 0.5 %
        assert ours == pytest.approx(exact, rel=1e-5)
    lower = edge(closed_form_unstable, 0.7 * centre, centre)
    upper = edge(closed_form_unstable, 1.4 * centre, centre)
    assert lower < centre < upper


def test_zone_closes_with_the_damping_deutsch_asks():
    """Deutsch's criterion at the coincidence w_r = (1 - nu) Omega = wh:
    with the lag damper c (rotating frame) and the hub damper C the
    characteristic equation of the whirl e^{i w t},
    ``[I (w0^2 - (w - Omega)^2) + i c (w - Omega)] [K - M_t w^2 + i C w]
    = (N/2) S^2 w^4``, has the neutral root w = wh exactly when
    ``c C = N S^2 wh^3 / (2 w0)``, w0 = nu Omega (the blade factor is then
    -i c w0, the hub's i C wh): the damping product Deutsch asks. The code
    must find that lag damping by bisection (5 % required; it agrees to
    the bisection's tolerance)."""
    total = HUB_MASS + 4 * MASS
    wh = math.sqrt(HUB_STIFFNESS / total)
    omega = wh / (1 - NU)
    hub_damping = 0.02 * 2 * total * wh           # 2 % body damping
    deutsch = 4 * S**2 * wh**3 / (2 * NU * omega) / hub_damping
    ours = edge(lambda c: growth(omega, lag_damping=c,
                                 hub_damping=hub_damping) <= 0,
                0.2 * deutsch, 5 * deutsch, tol=1e-6)
    assert ours == pytest.approx(deutsch, rel=0.05)
    assert ours == pytest.approx(deutsch, rel=1e-5)
    # neither damping alone suffices
    assert growth(omega, lag_damping=100 * deutsch) > 0
    assert growth(omega, hub_damping=100 * hub_damping) > 0


def test_coleman_equals_floquet_on_an_isotropic_rotor():
    system = rotor(18.0, lag_damping=300.0, hub_damping=2.0e3,
                   stiffness=(1.6e6, 1.1e6))
    cm = [m.eigenvalue for m in coleman_modes(system)]
    fm = np.array([m.eigenvalue for m in floquet_modes(system)])
    assert len(cm) == len(fm)
    scale = max(abs(s) for s in cm)
    for s in cm:
        assert np.abs(fm - s).min() < 1e-6 * scale


@pytest.mark.parametrize("n_blades", [3, 4, 5])
def test_reactionless_mode_only_for_even_n_and_free_of_the_hub(n_blades):
    modes = coleman_modes(rotor(25.0, n_blades=n_blades, lag_damping=200.0))
    names = [m.name for m in modes]
    assert ("reactionless lag" in names) == (n_blades % 2 == 0)
    # the collective and reactionless lag are the isolated blade's: the
    # rotating-frame root of I s^2 + c s + e S Omega^2 (the hub not seen)
    c, k = 200.0, OFFSET * S * 25.0**2
    isolated = (-c + np.sqrt(complex(c**2 - 4 * I * k))) / (2 * I)
    for mode in modes:
        if mode.name in ("collective lag", "reactionless lag"):
            assert mode.eigenvalue == pytest.approx(isolated, rel=1e-9)
            assert np.abs(mode.shape[-2:]).max() < 1e-9 * np.abs(
                mode.shape).max()


def test_two_blades_and_dissimilar_blades_need_floquet():
    with pytest.raises(InputError, match="Floquet"):
        coleman_modes(rotor(20.0, n_blades=2))
    with pytest.raises(InputError, match="Floquet"):
        coleman_modes(rotor(20.0, dampers=[300.0, 300.0, 0.0, 300.0]))
    # a two-bladed rotor on an isotropic hub: Floquet runs; the collective
    # lag does not couple with the hub in any case
    modes = floquet_modes(rotor(20.0, n_blades=2, lag_damping=200.0))
    k = OFFSET * S * 20.0**2
    isolated = (-200.0 + np.sqrt(complex(200.0**2 - 4 * I * k))) / (2 * I)
    collective = [m for m in modes if m.name == "collective lag"]
    assert collective and collective[0].eigenvalue == pytest.approx(
        isolated, rel=1e-6)


def test_sweep_names_tracks_and_ranges():
    total = HUB_MASS + 4 * MASS
    wh = math.sqrt(HUB_STIFFNESS / total)
    omegas = np.linspace(10.0, 35.0, 26)
    result = sweep(lambda om: rotor(om, lag_damping=50.0, hub_damping=500.0),
                   omegas)
    regressing = result.mode("regressing lag")
    # far from the coincidence the regressing lag is at (1 - nu) Omega
    assert abs(regressing[0].imag) == pytest.approx((1 - NU) * 10.0,
                                                    rel=0.02)
    (lo, hi), = result.unstable_ranges()
    assert lo < wh / (1 - NU) < hi
    data = result.to_dict()
    assert data["unstable_omega_rad_s"] == [[lo, hi]]
    assert len(data["max_real_part_per_s"]) == len(omegas)


# -- the elastic blade on a lag hinge with a damper ---------------------------

HINGE = """
[attachment.hinge]
root_end_m = 0.60
damper = { c_nms_per_rad = %s }
[config.Hinge]
root = "joint"
spring = "none"
friction = false
attachment = "hinge"
"""


def hinge_configuration(tmp_path, damper=800.0):
    from rotorlag.inputs.configurations import load_configurations
    path = tmp_path / "hinge.toml"
    path.write_text(HINGE % damper)
    return load_configurations(path)["Hinge"]


def test_damper_field_is_checked(tmp_path):
    from rotorlag.errors import BladeDataError
    from rotorlag.inputs.configurations import load_configurations
    path = tmp_path / "bad.toml"
    path.write_text(HINGE.replace("c_nms_per_rad = %s", "c_nm = 3.0"))
    with pytest.raises(BladeDataError, match="unknown field 'c_nm'"):
        load_configurations(path)
    path.write_text(HINGE % "-1.0")
    with pytest.raises(BladeDataError, match="c_nms_per_rad"):
        load_configurations(path)
    path.write_text((HINGE % "1.0").replace('spring = "none"',
                                            'spring = "nonlinear"'))
    with pytest.raises(BladeDataError, match="no \\[spring\\] table"):
        load_configurations(path)


def test_stiff_blade_on_a_hinge_is_the_rigid_blade(tmp_path):
    """The default blade without precone, flap, lag and torsion stiffness
    times 1e4, on the attachment's hinge at 0.40 m with a damper: its multiblade modes
    on a support equal those of the rigid blade of the same mass
    distribution (first and second moment of the nodal masses, plus their
    lag inertia, about the hinge)."""
    from rotorlag.inputs.blade import default_blade
    from rotorlag.model.build import build_model, pivot_of
    from rotorlag.rotor.blades import elastic_blade
    config = hinge_configuration(tmp_path, 800.0)
    blade = default_blade()
    t = blade.structure
    stiff = blade.replace(precone=0.0, structure=t.replace(
        flap_stiffness=t.flap_stiffness * 1e4,
        edge_stiffness=t.edge_stiffness * 1e4,
        torsion_stiffness=t.torsion_stiffness * 1e4))
    omega = 44.4
    model = build_model(stiff, config, omega, 0.0)
    model.solve_static()
    mesh, e = model.mesh, pivot_of(stiff, config)
    arm = mesh.radii - e
    first = float(np.sum(mesh.mass * arm))
    inertia = float(np.sum(mesh.mass * arm**2 + mesh.inertia[:, 2, 2]))
    elastic = elastic_blade(stiff, config, omega, 0.0, n_modes=3)
    support = (np.eye(2) * 2000.0, np.eye(2) * 1.0e4,
               np.diag([3.0e5, 4.0e5]))
    rigid = rigid_lag_blade(elastic.blade_mass, first, inertia, e, omega,
                            damping=800.0)
    ours = {m.name: m.eigenvalue for m in coleman_modes(
        RotorSystem([elastic] * 4, *support, omega))}
    reference = {m.name: m.eigenvalue for m in coleman_modes(
        RotorSystem([rigid] * 4, *support, omega))}
    for name in ("regressing lag1", "advancing lag1", "collective lag1"):
        s, r = ours[name], reference[name.rstrip("1")]
        # measured: frequencies within 0.18 %, real parts within 1.7 %
        # (the rigid reference leaves out the chordwise mass offsets)
        assert abs(s.imag) == pytest.approx(abs(r.imag), rel=0.005)
        assert s.real == pytest.approx(r.real, rel=0.025)


# -- the elastic default rotor, the command line ---------------------------

def test_default_rotor_coleman_equals_floquet_with_airloads():
    """The default rotor (4 elastic blades, Lin, hover trim at 8 deg) on
    the shipped skid gear at its nominal speed: the two methods on the
    same periodic system, 1e-6 of the largest eigenvalue; the regressing
    lag1 sits at (1 - nu) Omega of the single blade's lag1 (the coupling
    moves it by less than 3 % this far from the coincidences)."""
    from rotorlag.inputs.blade import default_blade
    from rotorlag.inputs.configurations import get_configuration
    from rotorlag.inputs.support import load_support
    from rotorlag.physics.aero import AeroSettings
    from rotorlag.rotor.blades import elastic_blade
    blade, omega = default_blade(), 30.0
    one = elastic_blade(blade, get_configuration("Lin"), omega,
                        math.radians(8.0), AeroSettings())
    support = load_support("skid")
    system = RotorSystem([one] * 4, *support.matrices(), omega)
    cm = coleman_modes(system)
    fm = np.array([m.eigenvalue for m in floquet_modes(system)])
    scale = max(abs(m.eigenvalue) for m in cm)
    for m in cm:
        if abs(m.eigenvalue) < 0.3 * scale:      # the harmonics resolved
            assert np.abs(fm - m.eigenvalue).min() < 1e-6 * scale
    n = one.size
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(one.mass, one.stiffness),
                   -np.linalg.solve(one.mass, one.damping)]])
    s = np.linalg.eigvals(a)
    lag1 = s[np.argmin(np.abs(s.imag - 2 * math.pi * 3.87)
                       + 1e9 * (s.imag <= 0))]
    regressing = next(m for m in cm if m.name == "regressing lag1")
    assert abs(regressing.eigenvalue.imag) == pytest.approx(
        abs(omega - lag1.imag), rel=0.03)


def test_resonance_command(capsys, tmp_path):
    import json

    from rotorlag.cli import main
    assert main(["resonance", "--support", "skid", "--omega", "36,46",
                 "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["method"] == "coleman" and data["omega_rad_s"] == [36, 46]
    names = [m["name"] for m in data["modes"]]
    assert "regressing lag1" in names and "body x" in names
    # measured: stable at 36 rad/s, unstable at 46 rad/s (the skid gear's
    # y coincidence) for the clamped default rotor at 8 deg
    assert data["max_real_part_per_s"][0] < 0 < data["max_real_part_per_s"][1]
    assert data["support"]["name"].startswith("representative skid")
    bad = tmp_path / "s.toml"
    bad.write_text("[support]\nmass_kg = [1.0]\nstiffness_n_per_m = [1, 2]\n")
    assert main(["resonance", "--support", str(bad)]) == 2
    assert "field 'mass_kg'" in capsys.readouterr().err
    bad.write_text("[support]\nmass = [1.0, 2.0]\n")
    assert main(["resonance", "--support", str(bad)]) == 2
    assert "unknown field 'mass'" in capsys.readouterr().err
    assert main(["resonance", "--support", "skid", "--omega", "0,10"]) == 2
    assert main(["resonance", "--support", "skid", "--dampers-off", "2"]) == 2
    assert "no lag damper" in capsys.readouterr().err


def test_inoperative_damper_by_floquet(tmp_path):
    """The stiff-hinged rigid-blade rotor of 4 with one damper off: Floquet
    runs (Coleman is refused) and the least-damped mode is less damped
    than with all four dampers (measured)."""
    damped = rotor(22.0, lag_damping=3000.0, hub_damping=5.0e3)
    one_off = rotor(22.0, dampers=[0.0, 3000.0, 3000.0, 3000.0],
                    hub_damping=5.0e3)
    worst = max(m.eigenvalue.real for m in floquet_modes(damped))
    worst_off = max(m.eigenvalue.real for m in floquet_modes(one_off))
    assert worst < 0 and worst_off > worst


@pytest.mark.parametrize("text, message", [
    ("[gear]\nmass_kg = [1.0, 2.0]\n", "expected one table \\[support\\] "
                                        "\\(unknown table 'gear'\\)"),
    ("[support]\nstiffness_n_per_m = [1.0, 2.0]\n",
     "\\[support\\] needs field 'mass_kg'"),
    ("[support]\nmass_kg = [1.0, -2.0]\nstiffness_n_per_m = [1.0, 2.0]\n",
     "field 'mass_kg' = \\[1.0, -2.0\\]: each must be finite and positive"),
    ("[support]\nmass_kg = [1.0, 2.0]\nstiffness_n_per_m = [1.0, nan]\n",
     "field 'stiffness_n_per_m'"),
    ("[support]\nmass_kg = [1.0, 2.0]\nstiffness_n_per_m = [1.0, 2.0]\n"
     "damping_n_s_per_m = \"none\"\n", "field 'damping_n_s_per_m' = 'none'"),
    ("[support]\nmass_kg = [1.0, 2.0]\nstiffness_n_per_m = [1.0, 2.0]\n"
     "name = 3\n", "field 'name' = 3 should be a string"),
])
def test_bad_support_files_name_file_and_field(tmp_path, text, message):
    from rotorlag.errors import BladeDataError
    from rotorlag.inputs.support import load_support
    path = tmp_path / "gear.toml"
    path.write_text(text)
    with pytest.raises(BladeDataError, match=str(path) + ": " + message):
        load_support(path)


def test_shipped_support_body_frequencies():
    """The skid gear's stated body frequencies (its header): 2.0 Hz in x
    and 2.5 Hz in y with the default rotor's four 25.4 kg blades."""
    from rotorlag.inputs.support import load_support
    fx, fy = load_support("skid").frequencies_hz(4 * 25.38)
    assert fx == pytest.approx(math.sqrt(3.0e5 / 1901.52) / (2 * math.pi))
    assert (round(fx, 2), round(fy, 2)) == (2.0, 2.51)


def test_per_blade_dampers(tmp_path):
    """``dampers``: each blade's own damper. Equal values are the
    attachment's damper (Coleman, to round-off); one zero is the
    inoperative damper (Floquet, as ``dampers_off``); bad lists refused."""
    from rotorlag.inputs.blade import default_blade
    from rotorlag.inputs.support import load_support
    from rotorlag.rotor.resonance import rotor_resonance
    blade, support = default_blade(), load_support("skid")
    hinge = hinge_configuration(tmp_path, 400.0)
    plain = rotor_resonance(blade, hinge, support, [24.0], aero=False)
    same = rotor_resonance(blade, hinge, support, [24.0], aero=False,
                           dampers=[400.0] * 4)
    assert same.max_real_part[0] == pytest.approx(plain.max_real_part[0],
                                                  rel=1e-9)
    off = rotor_resonance(blade, hinge, support, [24.0], aero=False,
                          dampers_off=(2,), method="floquet")
    listed = rotor_resonance(blade, hinge, support, [24.0], aero=False,
                             dampers=[400.0, 0.0, 400.0, 400.0],
                             method="floquet")
    assert listed.max_real_part[0] == pytest.approx(off.max_real_part[0],
                                                    rel=1e-9)
    for bad in ([400.0] * 3, [400.0, -1.0, 400.0, 400.0]):
        with pytest.raises(InputError, match="dampers"):
            rotor_resonance(blade, hinge, support, [24.0], aero=False,
                            dampers=bad)
