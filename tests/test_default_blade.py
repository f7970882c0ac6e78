"""The shipped Bo105-class blade against its published global data
(Heffley et al., NASA CR-3144; Padfield; docs/references.md section 2)."""
import math

import numpy as np
import pytest

from rotorlag.analysis.modal import campbell, modal_analysis

NOMINAL = 44.4


@pytest.fixture(scope="module")
def nominal(blade):
    return modal_analysis(blade, NOMINAL)


def test_global_data(blade):
    assert blade.radius == 4.91 and blade.number_of_blades == 4
    assert blade.rotor_speed == NOMINAL
    # I_beta is a tuning target: met to the table's printed precision
    assert blade.flap_inertia == pytest.approx(219.5, rel=1e-4)
    # Lock number 5.0 from rho a c R^4 / I_beta with a = 5.73, sea level
    assert blade.lock_number() == pytest.approx(5.0, abs=0.05)
    assert len(blade.structure.r) == 42
    # -8 deg per radius; the file prints 4 decimals of a degree
    assert np.degrees(blade.aero.twist[-1] - blade.aero.twist[0]) == \
        pytest.approx(-8.0 * (blade.radius - blade.aero.r[0]) / blade.radius,
                      abs=1e-3)


def test_root_lag_to_flap_stiffness_ratio(blade):
    # the paper: root stiffness in the airfoil direction about 6x flap
    t = blade.structure
    flexure = (t.r > 0.40) & (t.r < 0.76)
    assert np.allclose(t.edge_stiffness[flexure] / t.flap_stiffness[flexure],
                       6.0)


def test_tuning_targets_are_met(nominal):
    # REGRESSION PINS, not validation: tools/make_default_blade.py tunes
    # the flexure, edgewise and torsion stiffness so that, clamped, in
    # vacuo, at zero collective and 44.4 rad/s, flap1 = 1.12, lag1 = 0.67
    # and torsion1 = 3.50/rev (the published Bo105 values); they hold to
    # the tuner's 1e-5. A change here means the blade or the beam changed.
    # Validation of the blade's dynamics is what was not tuned: the peer
    # code on the same deck (test_peer_pybmodes.py), the flap-lag coupling
    # over collective (below, paper Fig. 14) and the hover trim against
    # the flight tests (test_aero.py).
    nu = nominal.frequency_per_rev
    for label, target in [("flap1", 1.12), ("lag1", 0.67),
                          ("torsion1", 3.50)]:
        assert nu[nominal.index(label)] == pytest.approx(target, rel=1e-5)
    # soft in-plane: the lowest mode is lag, and below 1/rev
    assert nominal.labels[0] == "lag1"


def test_structural_damping_is_moderate(blade, nominal):
    zeta = nominal.damping_ratio
    assert np.all(zeta > 0) and np.all(zeta[:4] < 0.01)
    # At rest the damping beta K0 is proportional to the whole stiffness
    # of the bending and torsion modes: zeta = beta omega / 2 exactly, 0.5 %
    # at 7 Hz (blade file). In rotation part of the stiffness is
    # centrifugal and undamped, so zeta is lower.
    rest = modal_analysis(blade, 0.0)
    omega = np.abs(rest.eigenvalues[:6])
    assert rest.damping_ratio[:6] == pytest.approx(
        blade.damping.beta * omega / 2, rel=2e-3)
    lag1 = nominal.index("lag1")
    assert zeta[lag1] < blade.damping.beta * abs(nominal.eigenvalues[lag1]) / 2


def test_lag_mode_coupling_changes_sign_with_collective(blade):
    # Paper Fig. 14 and section 4 (Lin linearized about its hover trim):
    # pitching the root flexure (lag EI = 6 flap EI) turns its stiff axis
    # out of the rotor plane, so "for a collective pitch of 11 deg almost
    # no flapping motion occurs and for 20 deg the fundamental mode
    # involves most out-of-plane motion; the sign of the lag-flap coupling
    # changes from 8 to 20 deg", and the lag frequency falls. Not tuned
    # (collective at the shaft, docs/aerodynamics.md): measured tip flap
    # per tip lag +0.053 / +0.007 / -0.182 at 8 / 11 / 20 deg.
    from rotorlag.analysis.lin2 import lag_mode
    from rotorlag.inputs.configurations import load_configurations
    lin = load_configurations()["Lin"]
    mode = {d: lag_mode(blade, lin, math.radians(d)) for d in (8, 11, 20)}
    flap = {d: m["tip_flap_per_lag"] for d, m in mode.items()}
    assert flap[8] > 0 > flap[20]
    assert abs(flap[11]) < 0.25 * min(abs(flap[8]), abs(flap[20]))
    assert mode[20]["frequency_hz"] < mode[8]["frequency_hz"]
    # the measured numbers as REGRESSION PINS (at 1e3359d; 1e-3 relative,
    # 1e-5 absolute at 11 deg where the ratio passes through zero: mode
    # shapes of converged trims, which rounding moves by 1e-8)
    assert [flap[8], flap[11], flap[20]] == pytest.approx(
        [0.052804, 0.0074603, -0.18163], rel=1e-3, abs=1e-5)
    assert [mode[d]["frequency_hz"] for d in (8, 11, 20)] == pytest.approx(
        [4.73520, 4.71810, 4.52006], rel=1e-5)


def test_campbell_tracks_and_labels(blade):
    omega = np.linspace(0.0, 1.2 * NOMINAL, 13)
    result = campbell(blade, omega, n_modes=5)
    assert result.labels == ["lag1", "flap1", "flap2", "lag2", "torsion1"]
    nominal = modal_analysis(blade, NOMINAL)
    j = int(np.argmin(np.abs(omega - NOMINAL)))
    for label, freq in zip(result.labels, result.frequency_hz):
        assert freq[j] == pytest.approx(
            nominal.frequency_hz[nominal.index(label)], rel=1e-6)
    flap1 = result.frequency_hz[result.labels.index("flap1")]
    lag1 = result.frequency_hz[result.labels.index("lag1")]
    # flap1 crosses lag1 near 15 rad/s: tracked branches, not sort order
    assert flap1[0] < lag1[0] and flap1[-1] > lag1[-1]
    assert np.all(np.diff(flap1) > 0)
    data = result.to_dict()
    assert data["omega"] == pytest.approx(list(omega))
    assert [m["label"] for m in data["modes"]] == result.labels


def test_names_do_not_depend_on_the_speed_grid(blade):
    # modes are named at the nominal speed, computed when the grid misses
    # it: on the default grid and on 0-50 rad/s by 12.5 the branches at
    # rest carry the same names (22.5 Hz is flap3 on both, 23.8 Hz
    # torsion1; the second grid called them the other way round before)
    grids = [np.linspace(0.0, 1.2 * NOMINAL, 13), np.linspace(0.0, 50.0, 5)]
    at_rest = []
    for omega in grids:
        result = campbell(blade, omega, n_modes=6)
        assert result.nominal_speed == NOMINAL
        at_rest.append(dict(zip(result.labels,
                                np.round(result.frequency_hz[:, 0], 6))))
    assert at_rest[0] == at_rest[1]


def test_mode_shape_normalization(nominal):
    shape = nominal.shape("lag1")
    assert shape["lag"][-1] == pytest.approx(1.0)
    assert shape["lag"][0] == pytest.approx(0.0, abs=1e-9)   # clamped
    assert shape["imaginary_fraction"] < 0.05
    assert nominal.shape("flap1")["flap"][-1] == pytest.approx(1.0)


@pytest.mark.parametrize("speed", [0.0, 1.0, 1.2])
def test_reduced_eigenproblem_gives_the_lowest_modes(blade, speed):
    # LinearSystem.reduced: the lowest undamped modes plus K^-1 D Phi span
    # the lowest modes with Coriolis and structural damping; against the
    # full eigenproblem of the 36-element blade in vacuo, the lowest 10
    # modes: measured within 3e-8 (frequency, relative) and 2e-9 (damping
    # ratio) at 0, 1 and 1.2 x the nominal speed
    from rotorlag.model.blade_model import BladeModel
    from rotorlag.physics.linear import LinearSystem
    model = BladeModel(blade, speed * blade.rotor_speed, math.radians(10), 36)
    model.solve_static()
    system = LinearSystem.from_model(model)
    full, shapes = system.modes()
    reduced, reduced_shapes = system.modes(10)
    assert system.reduced(10).mass.shape[0] == 60 < system.mass.shape[0]
    assert np.allclose(np.abs(reduced), np.abs(full[:10]), rtol=1e-7)
    assert np.allclose(-reduced.real / np.abs(reduced),
                       -full[:10].real / np.abs(full[:10]), atol=1e-8)
    # the same shapes (unit modal mass, up to a complex factor)
    overlap = np.abs(np.sum(reduced_shapes.conj() * shapes[:, :10], 0))
    norms = (np.linalg.norm(reduced_shapes, axis=0)
             * np.linalg.norm(shapes[:, :10], axis=0))
    assert np.all(overlap / norms > 1 - 1e-6)
