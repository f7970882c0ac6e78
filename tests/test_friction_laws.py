"""Friction and spring laws of the root model against closed forms
(docs/references.md section 4)."""
import numpy as np
import pytest

from rotorlag.physics.describing import jenkins_equivalent
from rotorlag.errors import FrictionParameterError
from rotorlag.physics.friction import Iwan, LinearSpring, NonlinearSpring


def drive(model, angles):
    """Apply a joint-angle history; torques, total work per slider."""
    z = np.zeros(model.n)
    torques, work = [], np.zeros(model.n)
    for a in angles:
        torque, z, _, _, w = model.step(a, z)
        torques.append(torque)
        work += w
    return np.array(torques), work


def harmonic(amplitude, cycles=3, per_cycle=4000):
    t = np.linspace(0, 2 * np.pi * cycles, cycles * per_cycle + 1)
    return t, amplitude * np.sin(t)


@pytest.mark.parametrize("amplitude", [0.02, 0.05, 0.2])
@pytest.mark.validation(
    reference='Jenkins element, 4 T (A - T/k) per cycle',
    quantity='friction work per cycle',
    tolerance='1e-5')
def test_jenkins_energy_per_cycle(amplitude):
    k, slip = 1000.0, 10.0                    # u_s = 0.01 rad
    jenkins = Iwan([k], [slip])
    t, phi = harmonic(amplitude)
    _, work_all = drive(jenkins, phi)
    _, work_first = drive(jenkins, phi[: len(phi) // 3 * 1 + 1])
    per_cycle = (work_all.sum() - work_first.sum()) / 2  # steady cycles
    # the return mapping is exact at every sample: the error is the
    # sampling of the reversal points, O((2 pi / 4000)^2)
    assert per_cycle == pytest.approx(4 * slip * (amplitude - slip / k),
                                      rel=1e-5)
    assert jenkins.energy_per_cycle(amplitude) == pytest.approx(per_cycle,
                                                                rel=1e-5)


def test_jenkins_equivalent_stiffness_and_damping():
    k, slip, amplitude = 1000.0, 10.0, 0.03
    jenkins = Iwan([k], [slip])
    t, phi = harmonic(amplitude, cycles=3)
    torque, _ = drive(jenkins, phi)
    last = t >= 4 * np.pi                     # the third (steady) cycle
    ts, ms = t[last], torque[last]
    k_eq = np.trapezoid(ms * np.sin(ts), ts) / (np.pi * amplitude)
    c_eq = np.trapezoid(ms * np.cos(ts), ts) / (np.pi * amplitude)
    ref = jenkins_equivalent(k, slip, amplitude, frequency=1.0)
    k_ref, c_ref = ref.k_eq, ref.c_eq
    assert k_eq == pytest.approx(k_ref, rel=1e-3)
    assert c_eq == pytest.approx(c_ref, rel=1e-3)
    # c_eq omega pi A^2 is the dissipated energy per cycle
    assert np.pi * c_ref * amplitude**2 == pytest.approx(
        4 * slip * (amplitude - slip / k), rel=1e-9)


def test_jenkins_equivalents_in_closed_form_at_two_frequencies():
    # REFERENCES section 4 by hand: k = 1000, T = 10, A = 0.03 (u_s =
    # 0.01): cos(beta) = 1/3, sin^2(beta) = 8/9, k_eq = (k/pi)(beta -
    # sin(2 beta)/2) = 291.791 (sin 2 beta = 4 sqrt 2 / 9), c_eq = k sin^2(beta) / (pi omega): 141.47 at
    # omega = 2 rad/s, 28.294 at 10 rad/s (rate-independent damping scales
    # with 1/omega); the energy per cycle pi c_eq omega A^2 is 4 T (A - u_s)
    # = 0.8 J at both
    beta = np.arccos(1 / 3)
    for omega, c_ref in ((2.0, 141.4710605), (10.0, 28.2942121)):
        eq = jenkins_equivalent(1000.0, 10.0, 0.03, frequency=omega)
        k_eq, c_eq = eq.k_eq, eq.c_eq
        assert k_eq == pytest.approx(1000 / np.pi * (beta - np.sin(2 * beta)
                                                     / 2), rel=1e-12)
        assert k_eq == pytest.approx(291.79141, rel=1e-6)
        assert c_eq == pytest.approx(c_ref, rel=1e-7)
        assert np.pi * c_eq * omega * 0.03**2 == pytest.approx(0.8, rel=1e-9)


def test_nonlinear_spring_closed_forms():
    # the stiffness blends linearly over transition -+ width/2: k_soft at
    # the start, (k_soft + k_stiff)/2 at the transition, k_stiff at the end;
    # beyond the ramp the torque is k_stiff phi - (k_stiff - k_soft) phi_t
    # for any width (the ramp's integral is half its width either side)
    k_soft, k_stiff, phi_t = 2e3, 5e4, 0.004
    for width in (0.0, 0.002, 0.006):
        spring = NonlinearSpring(k_soft, k_stiff, phi_t, width)
        if width:
            assert spring.stiffness(phi_t - width / 2) == pytest.approx(k_soft)
            assert spring.stiffness(phi_t) == pytest.approx(
                (k_soft + k_stiff) / 2)
            assert spring.stiffness(phi_t + width / 2) == pytest.approx(
                k_stiff)
        for phi in (phi_t + width / 2 + 1e-4, 0.02, -0.03):
            expected = np.sign(phi) * (k_stiff * abs(phi)
                                       - (k_stiff - k_soft) * phi_t)
            assert spring.torque(phi) == pytest.approx(expected, rel=1e-12)
            assert spring.torque_of(phi) == pytest.approx(expected,
                                                          rel=1e-12)
        below = phi_t - width / 2 - 1e-4
        assert spring.torque(below) == pytest.approx(k_soft * below)
        # energy beyond the ramp: the integral of the closed-form torque
        a = 0.02
        lo, hi = phi_t - width / 2, phi_t + width / 2
        ramp = k_soft * hi**2 / 2 + (k_stiff - k_soft) * width**2 / 6
        energy = ramp + (k_stiff * (a**2 - hi**2) / 2
                         - (k_stiff - k_soft) * phi_t * (a - hi))
        if width == 0:
            energy = k_soft * phi_t**2 / 2 + k_stiff * (a**2 - phi_t**2) / 2 \
                - (k_stiff - k_soft) * phi_t * (a - phi_t)
        assert spring.energy(a) == pytest.approx(energy, rel=1e-9)
        assert lo >= 0


def test_no_dissipation_below_slip():
    jenkins = Iwan([1000.0], [10.0])
    _, phi = harmonic(0.0099)
    torque, work = drive(jenkins, phi)
    assert work.sum() == 0.0
    assert torque == pytest.approx(1000.0 * phi)
    eq = jenkins_equivalent(1000.0, 10.0, 0.0099)
    assert (eq.k_eq, eq.c_eq, eq.sticking) == (1000.0, 0.0, 1.0)


def test_masing_rules_two_slider_iwan():
    iwan = Iwan([800.0, 300.0], [4.0, 9.0])  # slip at 0.005 and 0.03 rad
    up = np.linspace(0, 0.05, 2001)
    down = np.linspace(0.05, -0.05, 4001)[1:]
    torque, _ = drive(iwan, np.concatenate([up, down]))
    virgin, branch = torque[: len(up)], torque[len(up):]
    assert virgin == pytest.approx(iwan.backbone(up), rel=1e-12)
    x_r, f_r = 0.05, virgin[-1]
    # F = F_r - 2 f_bb((x_r - x)/2) after the reversal
    assert branch == pytest.approx(f_r - 2 * iwan.backbone((x_r - down) / 2),
                                   abs=1e-9)
    # energy per cycle: 8 int_0^A f_bb du - 4 A f_bb(A)
    a = 0.05
    u = np.linspace(0, a, 20001)
    masing = 8 * np.trapezoid(iwan.backbone(u), u) - 4 * a * iwan.backbone(a)
    assert iwan.energy_per_cycle(a) == pytest.approx(masing, rel=1e-6)


def test_tangent_is_sum_of_sticking_springs():
    iwan = Iwan([800.0, 300.0], [4.0, 9.0])
    assert iwan.tangent(0.001, [0, 0]) == 1100.0
    assert iwan.tangent(0.01, [0, 0]) == 300.0   # first slider slipping
    assert iwan.tangent(0.05, [0, 0]) == 0.0


def test_nonlinear_spring_is_c1_and_odd():
    spring = NonlinearSpring(k_soft=2e3, k_stiff=5e4, transition=0.004,
                             width=0.002)
    phi = np.linspace(-0.02, 0.02, 40001)
    m = spring.torque(phi)
    assert m == pytest.approx(-spring.torque(-phi))
    # the derivative of the torque is the documented stiffness, continuous;
    # central differences of step h are off by h/2 dk/dphi where the ramp
    # starts and ends (12 N m/rad here)
    dm = np.gradient(m, phi)
    h = phi[1] - phi[0]
    assert dm[1:-1] == pytest.approx(spring.stiffness(phi)[1:-1], rel=1e-6,
                                     abs=h * (5e4 - 2e3) / 0.002)
    assert np.max(np.abs(np.diff(spring.stiffness(phi)))) < 0.01 * 5e4
    assert spring.stiffness(0.0) == 2e3 and spring.stiffness(0.01) == 5e4


def test_centred_spring_closed_forms():
    # a soft region centred at phi_c: the centred law shifted by phi_c and
    # offset so that M(0) = 0; k_soft at the centre, the blend's middle at
    # phi_c -+ phi_t, torque differences as those of the odd law, the energy
    # the integral of the torque from 0, the regimes and bounds about phi_c
    k_soft, k_stiff, phi_t, width, c = 2e3, 5e4, 0.004, 0.002, 0.0015
    spring = NonlinearSpring(k_soft, k_stiff, phi_t, width, c)
    odd = NonlinearSpring(k_soft, k_stiff, phi_t, width)
    assert spring.torque(0.0) == 0.0 and spring.energy(0.0) == 0.0
    assert spring.stiffness(c) == k_soft
    for bound in (c - phi_t, c + phi_t):
        assert spring.stiffness(bound) == pytest.approx((k_soft + k_stiff) / 2)
    phi = np.linspace(-0.02, 0.02, 4001)
    assert spring.torque(phi) == pytest.approx(
        odd.torque(phi - c) + odd.torque(c), rel=1e-12, abs=1e-12)
    assert [spring.torque_of(float(a)) for a in phi[::50]] == pytest.approx(
        spring.torque(phi[::50]), rel=1e-12, abs=1e-12)
    # energy: trapezoidal integral of the torque from 0 (h = 1e-5: its error
    # in the ramp, h^2 (k_stiff - k_soft) / (12 width) per radian, is 1e-6
    # relative)
    positive = phi[phi >= 0]
    integral = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(positive) * (
        spring.torque(positive[1:]) + spring.torque(positive[:-1])))])
    assert spring.energy(positive) == pytest.approx(integral, rel=1e-5,
                                                    abs=1e-12)
    assert spring.soft_region == pytest.approx((c - phi_t, c + phi_t))
    assert spring.regime(c + phi_t - width) == "soft"
    assert spring.regime(-(phi_t - c) - width) == "stiff"
    assert spring.regime(phi_t) == "soft" and odd.regime(phi_t) == "transition"
    # centre 0 is the odd spring, to the bit
    same = NonlinearSpring(k_soft, k_stiff, phi_t, width, 0.0)
    assert np.array_equal(same.torque(phi), odd.torque(phi))
    assert np.array_equal(same.energy(phi), odd.energy(phi))


@pytest.mark.parametrize("make, words", [
    (lambda: NonlinearSpring(-1.0, 5e4, 0.004), ["k_soft", "-1.0"]),
    (lambda: NonlinearSpring(2e3, 5e4, 0.0), ["transition", "positive"]),
    (lambda: NonlinearSpring(2e3, 5e4, 0.004, 0.01), ["width"]),
    (lambda: NonlinearSpring(2e3, 5e4, 0.004, 0.002, 0.0035),
     ["center", "soft regime"]),
    (lambda: Iwan([1e3, -5.0], [1.0, 1.0]), ["k[1]", "-5.0"]),
    (lambda: Iwan([1e3], [-1.0]), ["slip[0]", "-1.0", "negative"]),
    (lambda: Iwan([], []), ["N = 0"]),
    (lambda: Iwan([1e3, 2e3], [1.0]), ["one entry per slider"]),
])
def test_bad_parameters(make, words):
    with pytest.raises(FrictionParameterError) as err:
        make()
    for word in words:
        assert word in str(err.value)


def test_scalar_torques_equal_the_array_laws():
    # the joint user function's scalar paths against the numpy laws
    angles = np.linspace(-0.03, 0.03, 1201)
    for spring in (NonlinearSpring(2.8e4, 1.5e6, 0.0105, 0.0039),
                   NonlinearSpring(2.8e4, 1.5e6, 0.0105),
                   LinearSpring(3.0e4)):
        scalar = np.array([spring.torque_of(float(a)) for a in angles])
        assert np.allclose(scalar, spring.torque(angles), rtol=1e-12,
                           atol=1e-9)
    iwan = Iwan((1.45e5, 1.27e5), (146.0, 268.0))
    sliders = [0.001, -0.002]
    for a in np.linspace(-0.01, 0.01, 401):
        assert iwan.torque_of(float(a), sliders, iwan.slip) == pytest.approx(
            iwan.step(a, np.array(sliders))[0], rel=1e-12, abs=1e-9)


def test_scalar_step_is_the_return_mapping_to_the_bit():
    # Iwan.step_of (the per-step commit, Python floats) against the numpy
    # Iwan.step on random angles, committed sliders and slip torques
    iwan = Iwan((1.5e5, 6.0e4, 2.0e4), (37.3, 150.0, 400.0))
    rng = np.random.default_rng(0)
    for _ in range(500):
        angle = rng.normal(0.0, 0.004)
        sliders = rng.normal(0.0, 0.003, 3)
        slip = np.array(iwan.slip) * rng.uniform(0.5, 1.5, 3)
        _, new, _, stick, work = iwan.step(angle, sliders, slip)
        assert iwan.step_of(angle, sliders.tolist(), slip.tolist()) == (
            new.tolist(), stick.tolist(), work.tolist())
