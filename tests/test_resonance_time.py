"""The time domain of the rotor on its support (rotorlag/rotor/
time_domain.py): N full nonlinear Exudyn blades and the hub in one system,
against the single blade's linearization and the multiblade (Coleman)
analysis of rotorlag/rotor/system.py (issue 23, item 3).

Numbers measured on this machine are in the comments.
"""
import math

import numpy as np
import pytest

from rotorlag.inputs.support import Support, load_support
from rotorlag.physics.identification import signal_poles
from rotorlag.rotor.time_domain import (HubCoupling, RotorTimeDomain,
                                        growth_rate)

OMEGA = 46.0                  # rad/s: unstable on the skid gear, in vacuo


@pytest.fixture(scope="module")
def lin(configs):
    return configs["Lin"]


def test_coupling_kernel_is_the_numpy_reference_and_b_is_dc_dq(blade, lin):
    """The compiled kernel of the hub coupling equals the numpy kernels;
    ``B`` is the derivative of the blades' first moment, ``c'`` its rate,
    ``a`` its second rate at constant coordinate rates (central
    differences, measured 6e-9, 4e-9, 4e-10 absolute on O(10), O(1),
    O(0.1)); the mass matrix is symmetric."""
    rotor = RotorTimeDomain(blade, lin, load_support("skid"), OMEGA)
    cp = rotor.coupling
    rng = np.random.default_rng(0)
    q = np.zeros(cp.size)
    q[2:] = 0.05 * rng.normal(size=cp.size - 2)
    v = 0.3 * rng.normal(size=cp.size)
    compiled, inertial = cp.terms(0.37, q, v)
    reference, inertial_ref = cp.terms_numpy(0.37, q, v)
    assert np.abs(compiled - reference).max() < 1e-12
    assert np.abs(inertial - inertial_ref).max() < 1e-9 * np.abs(
        inertial_ref).max()
    e = 1e-6
    dq = rng.normal(size=cp.size)
    dq[:2] = 0.0
    plus, _, _ = cp.first_moments(q + e * dq, v)
    minus, _, _ = cp.first_moments(q - e * dq, v)
    # at t with all azimuths zero the coupling rows are B itself
    rows, _ = cp.terms_numpy(-cp.phases[0] / OMEGA, q, v)
    n6 = 6 * cp.n_nodes
    for k in range(cp.n_blades):
        psi = cp.phases[k]
        rk = np.array([[math.cos(psi), -math.sin(psi)],
                       [math.sin(psi), math.cos(psi)]])
        b_k = rk.T @ rows[:, k * n6:(k + 1) * n6]
        predicted = b_k @ dq[2 + k * n6:2 + (k + 1) * n6]
        assert np.allclose((plus - minus)[k, :2] / (2 * e), predicted,
                           atol=1e-7)
    _, c_t, a = cp.first_moments(q, v)
    plus, _, _ = cp.first_moments(q + e * v, v)
    minus, _, _ = cp.first_moments(q - e * v, v)
    assert np.allclose((plus - minus) / (2 * e), c_t, atol=1e-7)
    _, plus, _ = cp.first_moments(q + e * v, v)
    _, minus, _ = cp.first_moments(q - e * v, v)
    assert np.allclose((plus - minus) / (2 * e), a, atol=1e-8)
    m = cp.mass_matrix(None, 0.2, 0, q, v)
    assert np.array_equal(m, m.T)


@pytest.mark.validation(
    reference="the single blade's linearized lag mode (same "
              "configuration, speed, in vacuo)",
    quantity="lag frequency of one blade of the rotor on a massive hub",
    tolerance="0.5 %", achieved="0.03 %")
def test_blade_on_a_massive_hub_is_the_single_blade(blade, lin):
    """Four blades on a hub of 1e9 kg (the coupling computed, its effect
    ~1e-8): blade 1 released from a 200 N lead tip force, the others at
    the trim, oscillates at the single blade's linearized lag frequency.
    Measured (200 steps a revolution, 0.8 s, matrix pencil of the tip
    lag): 4.83431 Hz against 4.83560 Hz linearized (-0.027 %), damping
    ratio 0.00130 against 0.00137 (structural only, in vacuo; -5 %, the
    integrator's own dissipation at spectral radius 0.9); the other
    blades' tip lag stays below 1.4e-6 of blade 1's, the hub below 1.1e-8
    m. 3 s wall time."""
    from rotorlag.analysis.modal import lag_mode_of
    support = Support(mass=(1e9, 1e9), stiffness=(0.0, 0.0))
    rotor = RotorTimeDomain(blade, lin, support, OMEGA)
    linear = lag_mode_of(rotor.reference)
    blades = [rotor.trim_coordinates] * rotor.n_blades
    blades[0] = rotor.deflected(200.0)
    rotor.set_state(blades)
    res = rotor.simulate(0.8)
    s, amps = signal_poles(res.time, res.lag[:, 0], order=4)
    pole = s[s.imag > 0][0]
    frequency = abs(pole) / (2 * math.pi)
    assert frequency == pytest.approx(linear["frequency_hz"], rel=5e-3)
    assert -pole.real / abs(pole) == pytest.approx(
        linear["damping_ratio"], rel=0.1)
    assert np.abs(res.lag[:, 1:]).max() < 1e-5 * np.abs(res.lag[:, 0]).max()
    assert np.abs(res.hub).max() < 1e-7


def kicked_growth_is(rotor, unstable):
    """Kick the hub sideways (1 cm/s), integrate 3 s at 100 steps a
    revolution and check the matrix pencil (order 12, after 0.5 s) of the
    hub's lateral and longitudinal motion and of the cyclic lag (cos, sin)
    against the eigenvalue ``unstable``: real part 5 %, frequency 0.5 %.
    Returns the record."""
    rotor.set_state(hub_velocity=(0.0, 0.01))
    res = rotor.simulate(3.0, steps_per_revolution=100)
    for signal in (res.hub[:, 1], res.hub[:, 0], res.cyclic_lag[:, 0],
                   res.cyclic_lag[:, 1]):
        pole, _, _ = growth_rate(res.time, signal, order=12, start=0.5,
                                 decimate=4)
        assert pole.real == pytest.approx(unstable.real, rel=0.05)
        assert pole.imag == pytest.approx(unstable.imag, rel=0.005)
    return res


@pytest.mark.validation(
    reference="Coleman's largest real part (rotorlag.rotor.resonance, "
              "default rotor Lin on the skid gear, 46 rad/s, in vacuo)",
    quantity="growth rate of the hub and the cyclic lag",
    tolerance="5 %", achieved="1.4 %")
def test_growth_on_the_skid_gear_is_coleman(blade, lin):
    """The default rotor (4 elastic blades, Lin, no air) on the skid gear
    at 46 rad/s: Coleman's largest real part +0.4450 /s at 15.598 rad/s
    (the regressing lag coalesced with the lateral body mode). Hub kicked
    sideways (1 cm/s), 3 s at 100 steps a revolution; the matrix pencil
    (order 12) of the hub's lateral and longitudinal motion and of the
    cyclic lag (cos, sin) after 0.5 s: measured 0.44552, 0.43873,
    0.44262, 0.44501 /s (+0.11, -1.4, -0.54, -0.006 %) at 15.599-15.608
    rad/s; 7 s at 200 steps a revolution: 0.4452 /s at 15.5989 rad/s
    from every signal (+0.04 %). The hub moves at most 0.9 mm. 7 s wall
    time."""
    from rotorlag.rotor.resonance import rotor_resonance
    support = load_support("skid")
    coleman = rotor_resonance(blade, lin, support, [OMEGA], aero=False)
    unstable = max((s[0] for s in coleman.eigenvalues), key=lambda s: s.real)
    assert unstable.real == pytest.approx(coleman.max_real_part[0])
    assert unstable.real > 0.3
    rotor = RotorTimeDomain(blade, lin, support, OMEGA)
    res = kicked_growth_is(rotor, unstable)
    # small enough to stay linear: the hub moves millimetres
    assert np.abs(res.hub).max() < 5e-3


@pytest.mark.validation(
    reference="Coleman's largest real part with airloads (hover trim at "
              "8 deg, 47 rad/s, skid gear)",
    quantity="growth rate of the hub and the cyclic lag, with air",
    tolerance="5 %", achieved="1.8 %")
def test_growth_with_airloads_is_coleman(blade, lin):
    """The same rotor trimmed in hover at 8 deg collective, at 47 rad/s,
    the airloads feeling the hub's velocity: Coleman +0.45755 /s at
    15.9879 rad/s. Measured (3 s at 100 steps a revolution, pencil after
    0.5 s): 0.45439, 0.44927, 0.45960, 0.45962 /s (-0.7, -1.8, +0.45,
    +0.45 %) at 15.985-15.995 rad/s; 11 s wall time."""
    from rotorlag.physics.aero import AeroSettings
    from rotorlag.rotor.resonance import rotor_resonance
    support, omega, collective = load_support("skid"), 47.0, math.radians(8)
    coleman = rotor_resonance(blade, lin, support, [omega],
                              collective=collective, aero=True)
    unstable = max((s[0] for s in coleman.eigenvalues), key=lambda s: s.real)
    assert unstable.real > 0.3
    rotor = RotorTimeDomain(blade, lin, support, omega, collective,
                            aero=AeroSettings())
    kicked_growth_is(rotor, unstable)


@pytest.mark.validation(
    reference="Floquet's largest characteristic exponent (one damper "
              "inoperative, elastic blades on a lag hinge, skid gear, "
              "24 rad/s, in vacuo)",
    quantity="growth rate of the hub motion",
    tolerance="5 %", achieved="3 %")
def test_inoperative_damper_growth_is_floquet(blade, tmp_path):
    """The default blade on the attachment's lag hinge at 0.40 m with a
    400 N m s/rad damper, four blades, blade 1's damper off: no longer
    isotropic, so Coleman does not apply; Floquet gives +0.7403 /s at
    15.404 rad/s (all dampers on: +0.5633 /s; all off: +1.1001 /s, which
    the time domain reproduces, 1.102 /s). Hub kicked sideways, 4 s at
    100 steps a revolution, the matrix pencil (order 24) of the hub's
    motion after 1.5 s: the rate of the same Floquet mode, seen at its
    harmonics 15.40 and 2 Omega - 15.40 = 32.60 rad/s: measured 0.7624
    and 0.7629 /s at 32.59 rad/s (+3.0 %; longer records come closer,
    records of 2-3 s are still in the transient, 0.75 to 0.98 /s). About
    20 s wall time."""
    from rotorlag.inputs.configurations import load_configurations
    from rotorlag.rotor.resonance import rotor_resonance
    path = tmp_path / "hinge.toml"
    path.write_text('[attachment.hinge]\nroot_end_m = 0.60\n'
                    'damper = { c_nms_per_rad = 400.0 }\n'
                    '[config.Hinge]\nroot = "joint"\nspring = "none"\n'
                    'friction = false\nattachment = "hinge"\n')
    hinge = load_configurations(path)["Hinge"]
    support, omega = load_support("skid"), 24.0
    floquet = rotor_resonance(blade, hinge, support, [omega], aero=False,
                              dampers_off=(1,), method="floquet")
    rate = floquet.max_real_part[0]
    assert rate == pytest.approx(0.7403, rel=1e-3)
    rotor = RotorTimeDomain(blade, hinge, support, omega, dampers_off=(1,))
    rotor.set_state(hub_velocity=(0.0, 0.01))
    res = rotor.simulate(4.0, steps_per_revolution=100)
    for signal in (res.hub[:, 1], res.hub[:, 0]):
        pole, _, _ = growth_rate(res.time, signal, order=24, start=1.5,
                                 decimate=4)
        assert pole.real == pytest.approx(rate, rel=0.05)


def test_resonance_command_time_domain(capsys):
    """``rotorlag resonance --time-domain``: the fitted growth beside the
    linear one in the JSON (measured 0.4452 against Coleman's 0.4559 /s
    over a 1.5 s record at 46 rad/s in vacuo, -2.3 %); out-of-range
    durations refused."""
    import json

    from rotorlag.cli import main
    assert main(["resonance", "--support", "skid", "--omega", "46",
                 "--no-aero", "--time-domain", "1.5", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    check, = data["time_domain"]
    assert check["linear_max_real_part_per_s"] == data[
        "max_real_part_per_s"][0]
    assert check["growth_rate_per_s"] == pytest.approx(
        check["linear_max_real_part_per_s"], rel=0.05)
    assert len(check["time_s"]) == len(check["hub_m"]) > 1000
    assert main(["resonance", "--support", "skid", "--omega", "46",
                 "--time-domain", "0.1"]) == 2
    assert "--time-domain 0.1" in capsys.readouterr().err
