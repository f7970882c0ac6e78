"""The paper's equivalent damper (rotorlag/analysis/equivalent.py,
``rotorlag equivalent``): the attachment's equivalent spring and damper
over amplitude against closed forms.

A joint with a linear spring ``k_s`` in parallel with one Jenkins element
(a spring ``k`` in series with a Coulomb slider of slip torque ``T``,
``u = T / k``) has, at a joint amplitude ``a > u`` (Caughey 1960; the
Masing loop), ``cos(beta) = 1 - 2 u / a``,

    stiffness = k_s + (k / pi) (beta - sin(2 beta) / 2)
    loss stiffness = D / (pi a^2) = 4 T (a - u) / (pi a^2)

(``D = 4 T (a - u)`` the loop's area), and ``k_s + k``, no loss, while it
sticks (``a <= u``). The limits: vanishing friction is the linear hinge
``k_s``; at large amplitude the slider slips all the cycle, ``k_s`` and
``4 T / (pi a)``.
"""
import json
import math

import numpy as np
import pytest

from rotorlag.analysis.equivalent import equivalent_damper
from rotorlag.inputs.configurations import load_configurations

K_SPRING, K_SLIDER = 2.0e4, 1.0e5


def jenkins_configuration(tmp_path, slip, damper=None):
    path = tmp_path / "jenkins.toml"
    extra = (f"damper = {{ c_nms_per_rad = {damper} }}\n" if damper else "")
    path.write_text(f"""
[attachment.j]
root_end_m = 0.75
spring = {{ k_soft = {K_SPRING}, k_stiff = 6e4, transition_deg = 0.35, width_deg = 0.2, center_deg = 0.0 }}
friction = {{ k = [{K_SLIDER}], slip_nm = [{slip}] }}
{extra}
[config.J]
root = "joint"
spring = "linear_soft"
friction = true
attachment = "j"
[config.S]
root = "joint"
spring = "linear_soft"
friction = false
attachment = "j"
""")
    return load_configurations(path)


def caughey(a, slip):
    u = slip / K_SLIDER
    if a <= u:
        return K_SPRING + K_SLIDER, 0.0
    beta = math.acos(1 - 2 * u / a)
    return (K_SPRING + K_SLIDER / math.pi * (beta - math.sin(2 * beta) / 2),
            4 * slip * (a - u) / (math.pi * a**2))


@pytest.mark.validation(
    reference="Caughey's closed form of a linear spring in parallel with a "
              "Jenkins element", quantity="equivalent stiffness and loss "
              "stiffness over joint amplitude", tolerance="1 %",
    achieved="1e-6")
def test_jenkins_hinge_is_caughey(blade, tmp_path):
    slip = 20.0                                   # u = 0.2 mrad = 0.0115 deg
    configs = jenkins_configuration(tmp_path, slip)
    joint = np.radians([0.005, 0.02, 0.05, 0.2, 1.0])
    result = equivalent_damper(blade, configs["J"], math.radians(8.0),
                               joint_amplitudes=joint)
    for a, k, loss in zip(joint, result.stiffness, result.loss_stiffness):
        k_ref, loss_ref = caughey(a, slip)
        assert k == pytest.approx(k_ref, rel=1e-6)
        assert loss == pytest.approx(loss_ref, rel=1e-6, abs=1e-6)
    # c = k_loss / w at the lag mode's frequency; the energy per cycle
    w = 2 * math.pi * result.frequency_hz
    assert np.allclose(result.damping * w, result.loss_stiffness)
    # the first amplitude sticks: the stuck stiffness, no loss
    assert result.sticking[0] == 1.0 and result.loss_stiffness[0] == 0.0


def test_vanishing_friction_is_the_linear_hinge(blade, tmp_path):
    """Slip torque 1e-6 N m: the spring alone (k_s to 1e-6), a loss below
    1e-6 of it (4 T / (pi a), 1.5e-3 N m/rad at 0.05 deg), and
    the lag mode of the frictionless joint (its ordinary linearization)."""
    configs = jenkins_configuration(tmp_path, 1e-6)
    result = equivalent_damper(blade, configs["J"], math.radians(8.0),
                               joint_amplitudes=np.radians([0.05, 0.5]))
    assert np.allclose(result.stiffness, K_SPRING, rtol=1e-6)
    assert np.all(result.loss_stiffness < 1e-6 * K_SPRING)
    plain = equivalent_damper(blade, configs["S"], math.radians(8.0),
                              joint_amplitudes=np.radians([0.05]))
    assert plain.loss_stiffness[0] == 0.0
    assert result.frequency_hz[0] == pytest.approx(plain.frequency_hz[0],
                                                   rel=1e-6)


def test_large_amplitude_is_the_slipping_limit(blade, tmp_path):
    """At 100 slip angles the slider slides nearly all the cycle: the
    stiffness tends to k_s (here within 1.3 % of k: (k/pi)(beta - sin 2
    beta / 2) ~ (4/3 pi) k (2u/a)^{3/2}) and the loss to 4 T / (pi a)
    within 1 % (the factor 1 - u/a)."""
    slip = 20.0
    configs = jenkins_configuration(tmp_path, slip)
    a = 100 * slip / K_SLIDER
    result = equivalent_damper(blade, configs["J"], math.radians(8.0),
                               joint_amplitudes=[a])
    assert result.stiffness[0] == pytest.approx(K_SPRING,
                                                abs=0.013 * K_SLIDER)
    assert result.loss_stiffness[0] == pytest.approx(
        4 * slip / (math.pi * a), rel=0.011)


def test_a_linear_damper_adds_its_c(blade, tmp_path):
    """The attachment's viscous damper adds c to c_eq and c w to the loss
    stiffness, on top of the friction's."""
    base = jenkins_configuration(tmp_path, 20.0)["J"]
    damped = jenkins_configuration(tmp_path, 20.0, damper=300.0)["J"]
    joint = np.radians([0.2])
    r0 = equivalent_damper(blade, base, math.radians(8.0),
                           joint_amplitudes=joint)
    r1 = equivalent_damper(blade, damped, math.radians(8.0),
                           joint_amplitudes=joint)
    w = 2 * math.pi * r1.frequency_hz[0]
    assert r1.loss_stiffness[0] == pytest.approx(
        caughey(joint[0], 20.0)[1] + 300.0 * w, rel=1e-6)
    assert r1.damping[0] == pytest.approx(
        caughey(joint[0], 20.0)[1] / w + 300.0, rel=1e-6)
    assert r1.damping_ratio[0] > r0.damping_ratio[0]


def test_equivalent_command(capsys, tmp_path):
    from rotorlag.cli import main
    assert main(["equivalent", "--config", "Mod", "--collective", "8",
                 "--joint-amplitudes", "0.05,0.5", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["config"] == "Mod" and data["rotor_speed_rad_s"] == 44.4
    assert data["joint_amplitude_deg"] == pytest.approx([0.05, 0.5])
    for key in ("tip_amplitude_m", "stiffness_nm_per_rad",
                "loss_stiffness_nm_per_rad", "damping_nms_per_rad",
                "frequency_hz", "damping_ratio"):
        assert len(data[key]) == 2
    # friction softens and damps: stiffness falls, c_eq w is the loss
    assert data["stiffness_nm_per_rad"][1] < data["stiffness_nm_per_rad"][0]
    out = tmp_path / "eq.csv"
    assert main(["equivalent", "--config", "Mod", "--collective", "8",
                 "--joint-amplitudes", "0.05", "--csv", str(out)]) == 0
    lines = [line for line in out.read_text().splitlines()
             if not line.startswith("#")]
    assert lines[0].split(",")[0] == "joint_amplitude_deg"
    assert float(lines[1].split(",")[0]) == pytest.approx(0.05)
    assert main(["equivalent", "--config", "Lin", "--collective", "8"]) == 2
    assert "no free lag joint" in capsys.readouterr().err
    assert main(["equivalent", "--config", "Mod", "--collective", "8",
                 "--joint-amplitudes", "20"]) == 2


def test_equivalent_command_over_collective_and_speed(capsys, blade,
                                                      configs):
    """``--collective`` and ``--omega`` lists: one table of every
    collective and speed (the collective and speed columns first), each
    row the single point's table; JSON a list of the single points'
    objects."""
    from rotorlag.cli import main
    assert main(["equivalent", "--config", "Mod", "--collective", "8,14",
                 "--omega", "36,44.4", "--joint-amplitudes", "0.05",
                 "--csv", "-"]) == 0
    lines = [line.split(",") for line in capsys.readouterr().out.splitlines()
             if not line.startswith("#")]
    assert lines[0][:3] == ["collective_deg", "rotor_speed_rad_s",
                            "joint_amplitude_deg"]
    assert [(float(r[0]), float(r[1])) for r in lines[1:]] == [
        (8, 36), (8, 44.4), (14, 36), (14, 44.4)]
    one = equivalent_damper(blade, configs["Mod"], math.radians(14.0), 36.0,
                            joint_amplitudes=np.radians([0.05]))
    assert [float(v) for v in lines[3][2:8]] == pytest.approx(
        [v[0] for v in list(one.columns().values())[:6]], rel=1e-7)
    assert main(["equivalent", "--config", "Mod", "--collective", "8,14",
                 "--joint-amplitudes", "0.05", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [d["collective_deg"] for d in data] == pytest.approx([8, 14])
    assert main(["equivalent", "--config", "Mod", "--collective", "8",
                 "--omega", "36,0", "--joint-amplitudes", "0.05"]) == 2
    assert "--omega 0" in capsys.readouterr().err
