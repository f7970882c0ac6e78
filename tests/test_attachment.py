"""The root attachment model on the rotating blade: loading path, loop
energy and the sticking tangent."""
import math

import numpy as np
import pytest

from rotorlag.model.roots import JointRoot
from rotorlag.physics.friction import Attachment
from rotorlag.inputs.blade import default_blade
from rotorlag.errors import FrictionParameterError
from rotorlag.physics.friction import Iwan, NonlinearSpring
from rotorlag.physics.linear import LinearSystem
from rotorlag.model.blade_model import BladeModel
from rotorlag.analysis.quasistatic import LAG, run_load_path, zigzag

SPRING = NonlinearSpring(4e4, 8e5, math.radians(0.3), math.radians(0.2))
IWAN = Iwan([3e4, 1e4], [60.0, 160.0])


def rom_model(attachment=Attachment(spring=SPRING, friction=IWAN)):
    model = BladeModel(default_blade(), 44.4, math.radians(10), 9,
                       JointRoot(attachment, 0.40, 0.75))
    model.solve_static()
    return model


def test_loop_area_equals_friction_work():
    # quasi-static: elastic and centrifugal forces are conservative, so the
    # work of the tip force over a closed cycle is the sliders' work. The
    # sliders' work is exact; the trapezoid area of the sampled loop has an
    # O(step) error at the slip onsets: 0.3 % at 20 steps a quarter.
    model = rom_model()
    path = run_load_path(model, zigzag(600.0, steps_per_quarter=20))
    _, _, area, work = path.cycle(20, len(path.force) - 1)
    assert work > 0.1
    assert area == pytest.approx(work, rel=5e-3)
    # a closed cycle returns to its start: Masing loop
    assert path.displacement[-1] == pytest.approx(path.displacement[20],
                                                  rel=1e-6)


def test_static_solve_follows_virgin_curve():
    # one static solve from the unloaded state and a 20-step path give the
    # same state: the return mapping from the committed state is the
    # monotonic loading path
    one = rom_model()
    one.set_tip_force(500.0 * LAG)
    one.solve_static()
    many = rom_model()
    run_load_path(many, np.linspace(0, 500.0, 21))
    # (to the Newton tolerance 1e-6)
    assert one.root.angle(one) == pytest.approx(many.root.angle(many),
                                                rel=1e-5)
    assert one.root.torque.sliders == pytest.approx(many.root.torque.sliders,
                                                    rel=1e-5)
    assert one.tip_displacement() == pytest.approx(many.tip_displacement(),
                                                   rel=1e-5, abs=1e-8)


def test_unloading_follows_sticking_tangent():
    model = rom_model()
    run_load_path(model, np.linspace(0, 500.0, 11))
    # the stiff spring regime holds the joint: slider 0 slips, 1 sticks,
    # so the unloading tangent is stiffer than the loading one
    assert model.root.torque.sticking.tolist() == [False, True]
    x0 = model.tip_displacement() @ LAG
    # linearized compliance with the sliders held (sticking tangent)
    model.root.torque.stick = True
    lin = LinearSystem.from_model(model)
    model.root.torque.stick = False
    n = lin.null_space
    load = np.zeros(n.shape[0])
    tip_node = 6 * (len(model.nodes) - 1)
    arm = model.blade.radius - model.mesh.radii[-1]
    load[tip_node + 1] = 1.0                  # y force at the last node ...
    load[tip_node + 5] = arm                  # ... moved to the tip: + moment
    dq = n @ np.linalg.solve(lin.stiffness, n.T @ load)
    compliance = dq[tip_node + 1] + arm * dq[tip_node + 5]
    step = -20.0
    run_load_path(model, [500.0 + step])
    dx = model.tip_displacement() @ LAG - x0
    assert model.root.torque.sticking.all()
    assert dx == pytest.approx(compliance * step, rel=2e-2)


@pytest.mark.parametrize("make, words", [
    (lambda: Attachment(spring=SPRING, friction=IWAN,
                        friction_coefficients=[0.1]), ["1 entries", "2"]),
    (lambda: Attachment(spring=SPRING, friction=IWAN,
                        friction_coefficients=[0.1, -0.1], lever=0.03),
     ["friction_coefficients[1]", "-0.1"]),
    (lambda: Attachment(spring=SPRING, friction=IWAN,
                        friction_coefficients=[0.1, 0.1]), ["lever"]),
    # a joint with neither spring nor friction is the articulated hinge
    # (docs/resonance.md); a negative damper is refused
    (lambda: Attachment(damper=-1.0), ["damper = -1.0", "N m s/rad"]),
    (lambda: JointRoot(Attachment(spring=SPRING), 0.5, 0.4), ["root_end"]),
])
def test_bad_attachment_parameters(make, words):
    with pytest.raises(FrictionParameterError) as err:
        make()
    for word in words:
        assert word in str(err.value)


def test_component_test_under_prescribed_axial_load():
    # the paper's component test: a 1.6 m blade sample loaded in-plane near
    # its outer end under a large axial load, not rotating
    from rotorlag.inputs.configurations import get_configuration
    from rotorlag.analysis.quasistatic import hysteresis_loops
    loops = hysteresis_loops(default_blade(), get_configuration("Mod"),
                             [1000.0], 0.0, axial_force=123868.0,
                             steps_per_quarter=20, load_radius=2.0)
    loop = loops[0]
    assert loop["friction_work_j"] > 0
    assert loop["area_j"] == pytest.approx(loop["friction_work_j"], rel=1e-2)
    # the sliders' work over the closed cycle is the Iwan model's energy
    # per cycle at the joint's amplitude (half its travel; Masing, for any
    # monotone half cycles), pi c_eq w A^2 of its describing function:
    # within 1 % (the load steps sample the reversal points)
    from rotorlag.physics.describing import iwan_equivalent
    attachment = get_configuration("Mod").attachment()
    angle = np.array(loop["joint_angle_rad"])
    amplitude = 0.5 * (angle.max() - angle.min())
    equivalent = iwan_equivalent(attachment.friction, amplitude,
                                 slip=attachment.slip_torques(123868.0))
    assert loop["friction_work_j"] == pytest.approx(
        equivalent.energy_per_cycle(amplitude), rel=1e-2)
    # the axial load stiffens: far less travel than the rotating blade tip
    assert max(loop["displacement_m"]) < 0.02


def test_records_of_the_sliders():
    model = rom_model()
    run_load_path(model, zigzag(400.0, steps_per_quarter=5))
    rec = model.root.records()
    n = len(rec["angle"])
    assert rec["sliders"].shape == (n, 2) and rec["work"].shape == (n, 2)
    # cumulative work never decreases, and grows only while slipping
    assert np.all(np.diff(rec["work"], axis=0) >= 0)
    grew = np.diff(rec["work"], axis=0) > 0
    assert not np.any(grew & rec["sticking"][1:])
