"""An unstable mode (negative damping) is marked wherever a damping ratio
is printed: release, backbone, campbell (whose table shows damping with
--aero) and the study's per-point lines (issue 22, item 10)."""
import types

import numpy as np
import pytest

from rotorlag.analysis.modal import CampbellResult
from rotorlag.cli import main
from rotorlag.physics.linear import damping_text
from rotorlag.study.runner import _log_line

UNSTABLE = "-0.0240 (unstable)"


def test_damping_text():
    assert damping_text(-0.024) == UNSTABLE
    assert damping_text(0.024) == "0.0240"
    assert damping_text(-0.024, "8.4f") == " -0.0240 (unstable)"


def test_study_line_marks_negative_damping():
    record = {"status": "ok", "wall_time_s": 1.0,
              "result": {"frequency_per_rev": 0.65, "damping_ratio": -0.024}}
    assert f"zeta {UNSTABLE}" in _log_line(1, 2, 0, "Lin_8deg_150N", record)


def test_campbell_aero_table_has_damping(monkeypatch, capsys):
    import rotorlag.analysis.modal as modal

    def fake(blade, omega, *args, **kwargs):
        return CampbellResult(omega=np.asarray(omega), labels=["flap1",
                                                               "lag1"],
                              frequency_hz=np.array([[5.0, 5.1],
                                                     [3.0, 3.1]]),
                              damping_ratio=np.array([[0.2, 0.21],
                                                      [0.01, -0.024]]))

    monkeypatch.setattr(modal, "campbell", fake)
    assert main(["campbell", "--aero", "--omega", "40,44"]) == 0
    out = capsys.readouterr().out
    assert "[damping ratio]" in out and UNSTABLE in out and "0.2100" in out
    assert main(["campbell", "--omega", "40,44"]) == 0    # in vacuo: as was
    assert "damping" not in capsys.readouterr().out


def test_campbell_aero_prints_damping_for_real(capsys):
    assert main(["campbell", "--aero", "--omega", "44.4", "--elements", "4",
                 "--modes", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    i = next(i for i, line in enumerate(lines) if "[damping ratio]" in line)
    # the table prints the library's aeroelastic damping ratios, lag1 and
    # flap1 at 44.4 rad/s (to the 4 decimals printed)
    from rotorlag.analysis.modal import campbell
    from rotorlag.inputs.blade import default_blade
    from rotorlag.physics.aero import AeroSettings
    res = campbell(default_blade(), [44.4], 0.0, n_modes=2, n_elements=4,
                   aero=AeroSettings())
    printed = [float(x) for x in lines[i + 1].split()[1:]]
    assert printed == pytest.approx(
        [res.damping_ratio[res.labels.index(m), 0] for m in ("lag1",
                                                             "flap1")],
        abs=5e-5)


def test_release_and_backbone_mark_negative_damping(monkeypatch, capsys):
    import rotorlag.analysis.backbone as backbone
    import rotorlag.analysis.release as release
    data = {"frequency_hz": 4.0, "frequency_per_rev": 0.6,
            "damping_ratio": -0.024,
            "fit": {"frequency_hz": 4.0, "damping_ratio": -0.024},
            "linearized": {"frequency_hz": 4.1, "damping_ratio": -0.024},
            "energy_balance": {"dissipated_j": {"friction": 0.0,
                                                "aerodynamic": 0.0,
                                                "structural_damping": 0.0},
                               "residual_j": 0.0},
            "potential_energy_j": 1.0, "decay": None,
            "friction_work_ratio": 0.0, "simulated_time_s": 1.0,
            "wall_time_s": 1.0, "cautions": []}
    monkeypatch.setattr(release, "release_test", lambda *a, **k:
                        types.SimpleNamespace(to_dict=lambda: data))
    assert main(["release", "--config", "Lin", "--collective", "8",
                 "--force", "150"]) == 0
    assert capsys.readouterr().out.count(UNSTABLE) == 3
    fake = types.SimpleNamespace(
        tangent={"frequency_hz": 4.1, "damping_ratio": -0.024},
        amplitude=np.array([0.01]), frequency_hz=np.array([4.0]),
        frequency_per_rev=np.array([0.6]),
        damping_ratio=np.array([-0.024]), joint_amplitude=None,
        sticking=None)
    monkeypatch.setattr(backbone, "backbone", lambda *a, **k: fake)
    assert main(["backbone", "--config", "Lin", "--collective", "8"]) == 0
    assert capsys.readouterr().out.count(UNSTABLE) == 2


@pytest.mark.parametrize("text", ["negative: unstable", "damping"])
def test_campbell_help_says_so(text, capsys):
    with pytest.raises(SystemExit):
        main(["campbell", "--help"])
    assert text in " ".join(capsys.readouterr().out.split())


def test_damping_ratio_of_closed_form_oscillator():
    # m x'' + c x' + k x = 0 with c = 2 zeta sqrt(k m), zeta = 0.3: the
    # eigenvalues s = -zeta w +- i w sqrt(1 - zeta^2), w = sqrt(k / m), so
    # -Re(s)/|s| = zeta (-Re(s)/|Im(s)| would be zeta / sqrt(1 - zeta^2) =
    # 0.3145)
    from rotorlag.physics.linear import damping_ratio
    m, k, zeta = 2.5, 4.0e4, 0.3
    w = np.sqrt(k / m)
    c = 2 * zeta * np.sqrt(k * m)
    closed = np.array([-zeta * w + 1j * w * np.sqrt(1 - zeta**2),
                       -zeta * w - 1j * w * np.sqrt(1 - zeta**2)])
    state = np.array([[0.0, 1.0], [-k / m, -c / m]])
    for s in (closed, np.linalg.eigvals(state)):
        assert np.allclose(damping_ratio(s), 0.3, rtol=0, atol=1e-12)
