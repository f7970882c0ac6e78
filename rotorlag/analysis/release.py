"""The release test (paper section 4): hold an in-plane tip force, release
it, and identify frequency and damping of the lead-lag motion.

For a configuration, collective and force F:

1. hover trim (uniform inflow, airloads); a frictional root is trimmed
   ``relaxed`` by default (the frictionless trim with the sliders
   unstressed there: the state after vibration has settled) or ``virgin``
   (the sliders loaded along the trim from zero);
2. the force F in the rotor plane (lead, hub +y) at the tip, applied
   quasi-statically in 10 steps from the trim; the work of the force along
   that path, ``int F dx``, is the paper's estimate of the energy of the
   deflected state (from the tip force-displacement relation); less the
   friction work done while loading it is the energy actually stored;
3. step removal of F and generalized-alpha integration of the free motion
   for ``periods`` periods of that motion (default 3, the paper), counted
   from the tip's swings as they are computed, and optionally on until
   decay (a half swing below a share of the first); inflow frozen at the
   trim value or dynamic;
4. identification (:mod:`rotorlag.physics.identification`) of the in-plane tip
   displacement relative to the trim state over the window; friction work
   of the sliders over the window and the whole record and its ratio to
   the energy of step 2;
5. the energy balance of the free motion (:mod:`rotorlag.model.energy`):
   kinetic, strain, centrifugal and joint energy, the work of airloads,
   structural damping and friction, and the residual (the integrator's
   own dissipation).

The linearized reference is the lag mode about the same trim, with the
joint locked at its trim angle where there is one (paper Fig. 13 and
16 b).
"""
from __future__ import annotations

import dataclasses
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import exudyn as exu

from rotorlag.errors import InputError
from rotorlag.physics.aero import AeroSettings
from rotorlag.model.dynamics import DYNAMIC_TOLERANCE, simulate
from rotorlag.model.energy import ENERGIES, WORKS, EnergyBalance
from rotorlag.physics.identification import SwingCounter, identify, per_cycle_decrement
from rotorlag.analysis.modal import lag_mode_of
from rotorlag.model.build import build_model
from rotorlag.analysis.quasistatic import run_load_path
from rotorlag.analysis.trim import hover_trim

#: Time steps per linearized lag period (see docs/release.md: halving the
#: step changes the identified values by less than the issue's 0.2 % / 2 %).
STEPS_PER_PERIOD = 200
#: The fewest periods of the identification window (two peaks).
MIN_PERIODS = 1.2
#: The longest record, window or until decay, in periods (200 periods of
#: the default blade take about a minute).
MAX_PERIODS = 200.0
#: The largest collective pitch of a release test [deg].
MAX_COLLECTIVE_DEG = 45.0
#: The fewest time steps a period.
MIN_STEPS_PER_PERIOD = 10
#: The most time steps a period (10 times the default; 100 meet the
#: convergence criterion, docs/release.md): a record's cost is its number
#: of steps, about 1.5 ms each for the default blade.
MAX_STEPS_PER_PERIOD = 2000
#: Seconds of computing a time step of the default blade (9 elements).
STEP_COST_S = 1.5e-3
#: Largest tip deflection by the held force, as a share of the radius.
MAX_DEFLECTION = 0.3
#: The window is this much longer than its periods, so that the last peak
#: is inside.
WINDOW_MARGIN = 1.03
#: Until decay: the record ends when a half swing of the tip is smaller
#: than this share of the first one (energy left about its square, 1 %).
DECAY_AMPLITUDE = 0.1
#: Until decay, a frictional root whose sliders have all stuck for this
#: many periods ends the record too (its friction work is final).
STUCK_PERIODS = 2.0
#: Bound of the record: the motion's own period is at most this many
#: linearized (locked-joint) periods (ModNoFrict, the softest joint, has
#: about 1.5).
MAX_PERIOD_RATIO = 2.5


def check_periods(periods, option="periods"):
    """The identification window needs two peaks: at least
    :data:`MIN_PERIODS` periods."""
    if not (math.isfinite(periods) and periods >= MIN_PERIODS):
        raise InputError.of(option, periods, f"the identification needs at "
                            f"least {MIN_PERIODS:g} periods (two peaks)")
    if periods > MAX_PERIODS:
        raise InputError.of(option, periods, f"at most {MAX_PERIODS:g} "
                            f"periods (about a minute of computing)")


def check_decay_periods(decay_periods, periods, option="decay_periods"):
    """A record until decay is longer than the window (None: none)."""
    if decay_periods is not None and not (math.isfinite(decay_periods)
                                          and decay_periods > periods):
        raise InputError.of(option, decay_periods, f"the record until decay "
                            f"must be longer than the window of {periods:g} "
                            f"periods")
    if decay_periods is not None and decay_periods > MAX_PERIODS:
        raise InputError.of(option, decay_periods, f"at most "
                            f"{MAX_PERIODS:g} periods (about a minute of "
                            f"computing)")


def check_collective_deg(collective_deg, option="collective"):
    """A collective pitch [deg] within +-:data:`MAX_COLLECTIVE_DEG`."""
    if not (math.isfinite(collective_deg)
            and abs(collective_deg) <= MAX_COLLECTIVE_DEG):
        raise InputError(f"{option} = {collective_deg:g} deg: expected "
                         f"degrees within +-{MAX_COLLECTIVE_DEG:g}", option)


def check_force(force, option="force"):
    """A finite, nonzero tip force [N] (lead positive, lag negative)."""
    if not (isinstance(force, (int, float)) and math.isfinite(force)
            and force != 0):
        raise InputError.of(option, force, "the release test needs a "
                            "finite, nonzero tip force [N]")


def _steps_cost(steps_per_period, periods=3.0):
    """What a number of steps a period costs, for the messages."""
    steps = steps_per_period * periods
    return (f"a record of {periods:g} periods takes {steps:.3g} time "
            f"steps, about {steps * STEP_COST_S / 60:.3g} min for the "
            f"default blade; at most {MAX_STEPS_PER_PERIOD} steps a period "
            f"(the default is {STEPS_PER_PERIOD}, 100 meet the convergence "
            f"criterion)")


def check_steps(steps_per_period, option="steps_per_period"):
    """An integer number of steps a period, :data:`MIN_STEPS_PER_PERIOD`
    to :data:`MAX_STEPS_PER_PERIOD`."""
    if not (isinstance(steps_per_period, int)
            and not isinstance(steps_per_period, bool)
            and steps_per_period >= MIN_STEPS_PER_PERIOD):
        raise InputError.of(option, steps_per_period, f"expected an integer "
                            f"of at least {MIN_STEPS_PER_PERIOD}")
    if steps_per_period > MAX_STEPS_PER_PERIOD:
        raise InputError.of(option, steps_per_period,
                            _steps_cost(steps_per_period))


#: A linearized lag damping ratio above which the release test's three
#: periods hold little of the lag mode (:meth:`ReleaseResult.cautions`).
HEAVY_DAMPING = 0.2


@dataclass
class ReleaseResult:
    """Signals and identified values of one release test."""

    config: str
    collective: float
    force: float
    time: np.ndarray
    tip: np.ndarray                  # (n, 3) displacement from trim [m]
    joint_angle: np.ndarray | None   # [rad]
    sticking: np.ndarray | None      # (n, N) flags
    identified: dict
    linearized: dict
    potential_energy: float          # int F dx along the load path [J]
    stored_energy: float             # the same less the loading friction
    period: float                    # of the motion (its swings) [s]
    step: float
    wall_time: float
    trim: dict = field(default_factory=dict)
    soft_region: tuple | None = None  # the spring's soft bounds [rad]
    energy: dict = field(default_factory=dict, repr=False)
    energy_balance: dict = field(default_factory=dict)
    window: float = math.inf         # end of the identification window [s]
    slider_work: np.ndarray | None = field(default=None, repr=False)
    # (n, N) cumulative friction work of each slider [J], at joint_times
    joint_times: np.ndarray | None = field(default=None, repr=False)
    decay: dict | None = None        # how the record until decay ended
    # with ``record_shape``: (n, nodes + 1, 3) node and tip positions in the
    # hub frame at each time, and those of the trim
    shape: np.ndarray | None = field(default=None, repr=False)
    shape_trim: np.ndarray | None = field(default=None, repr=False)
    model: object = field(default=None, repr=False, compare=False)

    @property
    def friction_work(self):
        """(n,) cumulative friction work of all sliders [J] (None without a
        joint)."""
        return None if self.slider_work is None else \
            self.slider_work.sum(axis=1)

    def slider_work_at(self, until):
        """Friction work of each slider [J] up to time ``until`` [s]."""
        if self.slider_work is None or not len(self.slider_work):
            return []
        i = np.searchsorted(self.joint_times, until, side="right") - 1
        return [float(w) for w in self.slider_work[max(i, 0)]]

    def friction_ratio(self, until=math.inf, stored=False):
        """Friction work of the free motion up to ``until`` [s] over the
        energy of the deflected state: the paper's estimate ``int F dx``
        (:attr:`potential_energy`, the work of the tip force, which
        includes the friction work while loading) or, ``stored``, the
        energy actually stored (:attr:`stored_energy`)."""
        reference = self.stored_energy if stored else self.potential_energy
        if self.friction_work is None or reference <= 0:
            return 0.0
        e = self.energy
        work = e["friction"][e["time"] <= until][-1]
        return float(work / reference)

    @property
    def friction_work_ratio(self):
        """Friction work over the identification window / energy of the
        deflected state (the paper's estimate)."""
        return self.friction_ratio(self.window)

    @property
    def friction_work_ratio_decay(self):
        """The same over the whole record (until decay, when the record
        was continued with ``decay_periods``: paper Fig. 21)."""
        return self.friction_ratio(math.inf)

    def per_cycle(self):
        """Amplitude-dependent decay, one row per cycle: amplitude of the
        in-plane tip motion [m], frequency [Hz], damping ratio (about the
        fitted equilibrium; continue the record, ``decay_periods``, for a
        backbone)."""
        y = self.tip[:, 1] - self.identified["fit"]["offset"]
        rows = per_cycle_decrement(self.time, y)
        return [{"amplitude_m": float(a), "frequency_hz": float(f),
                 "damping_ratio": float(z)} for a, f, z in rows]

    def trajectory_slope(self):
        """Least-squares slope of tip flap over tip lead along the record
        (the flap-lag coupling of the motion, paper Fig. 15)."""
        return float(np.polyfit(self.tip[:, 1], self.tip[:, 2], 1)[0])

    def window_motion(self):
        """Over the identification window: the peak-to-peak tip lead
        ``tip_lead_range_m`` [m], the joint's peak-to-peak rotation
        ``joint_range_deg`` and the share of the window its angle spends
        inside the spring's soft region ``soft_share`` (None without a
        joint, or a soft region)."""
        lead = self.tip[self.time <= self.window, 1]
        out = {"tip_lead_range_m": float(lead.max() - lead.min()),
               "joint_range_deg": None, "soft_share": None}
        if self.joint_angle is not None:
            angle = self.joint_angle[self.joint_times <= self.window]
            out["joint_range_deg"] = math.degrees(float(angle.max()
                                                        - angle.min()))
            if self.soft_region is not None:
                low, high = self.soft_region
                out["soft_share"] = float(np.mean((angle > low)
                                                  & (angle < high)))
        return out

    def cautions(self):
        """What a reader of the identified numbers must know, as sentences
        (none on the default rotor's grid): the two estimators disagreeing
        (by more than a quarter of the larger and 0.01), a linearized lag
        mode so damped that three periods hold little of it (above
        :data:`HEAVY_DAMPING`), airloads that took more energy than the tip
        force put in (they exchange energy through the coupled flap and
        torsion motion as well as damping it, so the shares of the
        dissipated energy are no damping budget)."""
        out = []
        zeta = self.identified["damping_ratio"]
        fit = self.identified["fit"]["damping_ratio"]
        if abs(zeta - fit) > max(0.25 * max(abs(zeta), abs(fit)), 0.01):
            out.append(f"the log decrement (zeta {zeta:.3f}) and the "
                       f"damped-sine fit ({fit:.3f}) disagree: the motion "
                       f"is no single decaying sine over the window; trust "
                       f"neither alone")
        lin = self.linearized.get("damping_ratio")
        if lin is not None and lin > HEAVY_DAMPING:
            out.append(f"the linearized lag mode is damped {lin:.2f}: it "
                       f"decays within about a period, and what the window "
                       f"holds later is mostly other modes")
        dissipated = self.energy_balance.get("dissipated_j", {})
        aero = dissipated.get("aerodynamic", 0.0)
        if self.potential_energy > 0 and aero > self.potential_energy:
            out.append(f"the airloads took {aero:.3g} J, more than the "
                       f"{self.potential_energy:.3g} J the tip force put "
                       f"in: they exchange energy with the coupled flap and "
                       f"torsion motion besides damping it")
        return out

    def to_dict(self):
        f = self.identified["frequency_hz"]
        speed = self.trim.get("rotor_speed_rad_s")
        return {
            "config": self.config,
            "collective_deg": math.degrees(self.collective),
            "force_n": self.force,
            "frequency_hz": f,
            "frequency_per_rev": 2 * math.pi * f / speed if speed else None,
            "damping_ratio": self.identified["damping_ratio"],
            "fit": self.identified["fit"],
            "matrix_pencil": self.identified["matrix_pencil"],
            "friction_work_ratio": self.friction_work_ratio,
            "friction_work_ratio_decay": self.friction_work_ratio_decay,
            "friction_work_ratio_stored": self.friction_ratio(
                self.window, stored=True),
            "friction_work_ratio_decay_stored": self.friction_ratio(
                stored=True),
            "decay": self.decay,
            "slider_work_j": self.slider_work_at(self.window),
            "slider_work_decay_j": self.slider_work_at(math.inf),
            "friction_work_j": (float(self.friction_work[-1])
                                if self.friction_work is not None else 0.0),
            "potential_energy_j": self.potential_energy,
            "stored_energy_j": self.stored_energy,
            "loading_friction_work_j": self.potential_energy
            - self.stored_energy,
            "energy_balance": self.energy_balance,
            "linearized": self.linearized,
            "trajectory_flap_per_lag": self.trajectory_slope(),
            "per_cycle": self.per_cycle(),
            "joint_angle_range_deg": (
                [math.degrees(float(self.joint_angle.min())),
                 math.degrees(float(self.joint_angle.max()))]
                if self.joint_angle is not None else None),
            "sticking_share": (float(self.sticking.all(axis=1).mean())
                               if self.sticking is not None else None),
            **self.window_motion(),
            "cautions": self.cautions(),
            "period_s": self.period, "step_s": self.step,
            "window_s": self.window,
            "simulated_time_s": float(self.time[-1]),
            "wall_time_s": self.wall_time,
            "trim": self.trim,
        }

    def save(self, directory):
        """Write ``release.json`` and ``signals.csv`` into ``directory``."""
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        (out / "release.json").write_text(json.dumps(self.to_dict(),
                                                     indent=2))
        cols = [self.time, *self.tip.T]
        header = "time_s,tip_x_m,tip_lead_m,tip_flap_m"
        if self.joint_angle is not None:
            cols.append(self.joint_angle)
            header += ",joint_angle_rad"
        if self.energy:
            # energies as changes from the release (the centrifugal
            # potential itself is -2e5 J)
            for name in ENERGIES:
                cols.append(self.energy[name] - self.energy[name][0])
                header += f",{name}_energy_change_j"
            for name in WORKS + ("residual",):
                cols.append(self.energy[name])
                header += f",{name}_work_j"
        np.savetxt(out / "signals.csv", np.column_stack(cols), delimiter=",",
                   header=header, comments="", fmt="%.9g")
        return out

    def plot(self, path=None):
        from rotorlag.plots import plot_release
        return plot_release(self, path)


def view_in_exudyn(model, solution_file):
    """Replay a release test's solution file on its model in Exudyn's renderer
    with the solution viewer (needs a display; the window stays until
    closed).

    Parameters
    ----------
    model : rotorlag.model.blade_model.BladeModel
        ``ReleaseResult.model``, or a model rebuilt from the same trim
        (``trim_reference(...).model()``).
    solution_file : str or pathlib.Path
        Written by :func:`release_test` (``solution_file``).
    """
    from exudyn.interactive import SolutionViewer
    from exudyn.utilities import LoadSolutionFile
    SolutionViewer(model.mbs, LoadSolutionFile(str(solution_file)))


def _deformed(model):
    """Node positions and the tip point in the hub frame now (nodes + 1,
    3) [m]."""
    q = model.node_coordinates(exu.ConfigurationType.Current)
    return np.vstack([model.reference_positions + q[:, :3],
                      model.tip_position()])


def locked_lag_mode(blade, config, model, n_elements=9):
    """The linearized reference of a release test: the lag mode about the
    trim of ``model`` (a model of ``config`` for ``blade`` with
    ``n_elements``), with the joint locked at its
    trim angle where there is one. The locked model starts from the trimmed
    state with the trim's inflow, which is its own trim (the lock carries
    the joint torque), so no second trim is needed."""
    if not config.has_joint:
        return lag_mode_of(model)
    locked = build_model(
        blade, dataclasses.replace(config, root="locked"), model.rotor_speed,
        model.collective, n_elements, aero=model.aero,
        lock_angle=model.root.angle(model))
    locked.set_inflow(model.inflow_ratio)
    initial = exu.ConfigurationType.Initial
    locked.mbs.systemData.SetODE2Coordinates(
        model.mbs.systemData.GetODE2Coordinates(configuration=initial),
        configuration=initial)
    locked.solved = True
    return lag_mode_of(locked)


@dataclass
class Trimmed:
    """A configuration trimmed in hover at a collective, with its locked-
    joint reference: what the release tests of every tip force from that
    trim share (:func:`trim_reference`). :meth:`model` gives a new model in
    the trimmed state."""

    blade: object
    config: object
    collective: float           # [rad]
    n_elements: int
    aero: AeroSettings
    trim_state: str
    trim: dict                  # TrimResult.to_dict()
    linearized: dict            # the locked lag mode (locked_lag_mode)
    coordinates: np.ndarray     # ODE2 coordinates of the trim
    inflow_ratio: float
    root_state: dict            # Root.state()

    def model(self):
        """A new model of the configuration in the trimmed state (the
        same coordinates, inflow and root state: the release tests from it
        equal those from the trimmed model itself)."""
        model = build_model(self.blade, self.config, None, self.collective,
                            self.n_elements, aero=self.aero)
        model.set_inflow(self.inflow_ratio)
        for configuration in (exu.ConfigurationType.Initial,
                              exu.ConfigurationType.Current):
            model.mbs.systemData.SetODE2Coordinates(
                self.coordinates, configuration=configuration)
        model.root.restore(self.root_state)
        model.solved = True
        return model

    def fits(self, blade, config, collective, n_elements, dynamic_inflow,
             trim_state):
        return (blade is self.blade and config is self.config
                and collective == self.collective
                and n_elements == self.n_elements
                and dynamic_inflow == self.aero.dynamic_inflow
                and trim_state == self.trim_state)


def trim_reference(blade, config, collective, n_elements=9,
                   dynamic_inflow=False, trim_state="relaxed"):
    """The hover trim of ``config`` and its locked lag mode, for the release
    tests of several forces from it.

    Parameters
    ----------
    blade : rotorlag.inputs.blade.Blade
    config : rotorlag.inputs.configurations.Configuration
    collective : float
        Collective pitch at the pitch bearing [rad].
    n_elements : int
        Flexible beam elements.
    dynamic_inflow : bool
        As for :func:`release_test` (the model's aero settings).
    trim_state : str
        State of a frictional root at the trim
        (:data:`rotorlag.physics.friction.TRIM_STATES`).

    Returns
    -------
    Trimmed
    """
    aero = AeroSettings(dynamic_inflow=dynamic_inflow)
    model = build_model(blade, config, None, collective, n_elements,
                        aero=aero)
    trim = hover_trim(blade, collective, model=model, trim_state=trim_state)
    trim_data = trim.to_dict()
    trim_data["rotor_speed_rad_s"] = model.rotor_speed
    trim_data["trim_state"] = trim_state
    return Trimmed(
        blade=blade, config=config, collective=collective,
        n_elements=n_elements, aero=aero, trim_state=trim_state,
        trim=trim_data,
        linearized=locked_lag_mode(blade, config, model, n_elements),
        coordinates=np.array(model.mbs.systemData.GetODE2Coordinates(
            configuration=exu.ConfigurationType.Initial)),
        inflow_ratio=model.inflow_ratio, root_state=model.root.state())


def release_test(blade, config, collective, force, periods=3.0,
                 step=None, n_elements=9, dynamic_inflow=False,
                 load_steps=10, tolerance=DYNAMIC_TOLERANCE,
                 spectral_radius=0.9, steps_per_period=STEPS_PER_PERIOD,
                 decay_periods=None, decay_amplitude=DECAY_AMPLITUDE,
                 trim_state="relaxed", record_shape=False, trimmed=None,
                 solution_file=None):
    """Run the release test (module docstring, docs/release.md).

    Parameters
    ----------
    blade : rotorlag.inputs.blade.Blade
    config : rotorlag.inputs.configurations.Configuration
        With a numeric root lag factor (:func:`rotorlag.analysis.lin2.
        resolved` matches Lin2's ``"auto"``).
    collective : float
        Collective pitch at the pitch bearing [rad].
    force : float
        In-plane tip force held before the release [N], lead positive.
    periods : float
        Identification window in periods of the motion itself [-], counted
        from its swings as it is computed.
    step : float, optional
        Time step [s]; default the linearized lag period /
        ``steps_per_period``.
    n_elements : int
        Flexible beam elements.
    dynamic_inflow : bool
        Pitt-Peters uniform inflow in the integration (default frozen).
    load_steps : int
        Quasi-static steps of the tip force's load path.
    tolerance : float
        Newton relative tolerance of the integration [-].
    spectral_radius : float
        Of generalized-alpha [-].
    steps_per_period : int
        Time steps a linearized lag period.
    decay_periods : float, optional
        Continue the record after the window until decay [periods]: until
        a half swing falls below ``decay_amplitude`` of the first one, or
        the sliders of a frictional root have all stuck for
        :data:`STUCK_PERIODS` periods (the friction work is then final), at
        most ``decay_periods`` periods; gives ``friction_work_ratio_decay``
        and the energy balance until decay.
    decay_amplitude : float
        Share of the first half swing that ends the record until decay [-].
    trim_state : str
        State of a frictional root at the trim
        (:data:`rotorlag.physics.friction.TRIM_STATES`).
    record_shape : bool
        Record the deformed blade at every step (``ReleaseResult.shape``,
        for :func:`rotorlag.plots.animate_release`).
    trimmed : Trimmed, optional
        The :func:`trim_reference` of these inputs, shared by the release
        tests of several forces; default: trimmed here.
    solution_file : str or pathlib.Path, optional
        Write Exudyn's coordinates of every step of the free motion there
        (its text solution format, for :func:`view_in_exudyn`); the result's
        ``model`` is then the model it belongs to.

    Returns
    -------
    ReleaseResult
    """
    _check_release(collective, force, periods, step, steps_per_period,
                   decay_periods, decay_amplitude)
    start = time.perf_counter()
    if trimmed is None:
        trimmed = trim_reference(blade, config, collective, n_elements,
                                 dynamic_inflow, trim_state)
    elif not trimmed.fits(blade, config, collective, n_elements,
                          dynamic_inflow, trim_state):
        raise ValueError("trimmed: the trim reference of other inputs "
                         "(blade, configuration, collective, elements, "
                         "inflow or trim state)")
    model = trimmed.model()
    linearized = trimmed.linearized
    locked_period = 1.0 / linearized["frequency_hz"]
    step = _time_step(step, locked_period, steps_per_period,
                      decay_periods or periods)
    trim_tip = model.tip_displacement()
    trim_coordinates = np.array(model.mbs.systemData.GetODE2Coordinates())
    shape_trim = _deformed(model) if record_shape else None
    root = model.root
    work_trim = root.friction_work().sum()
    energy = _deflect(model, force, load_steps, trim_tip)
    work0 = root.friction_work()
    loading_friction = float(np.sum(work0) - work_trim)
    model.set_tip_force([0.0, 0.0, 0.0])
    motion = FreeMotion(model, trim_tip, trim_coordinates, periods,
                        decay_periods, decay_amplitude, record_shape)
    if solution_file is not None:
        out = model.settings.solution.file
        out.write, out.name, out.writePeriod = True, str(solution_file), 0.0
    history_start = root.history_length()
    # the bound of the record: the motion's own period is at most
    # MAX_PERIOD_RATIO linearized ones (the joint free and soft)
    end = MAX_PERIOD_RATIO * locked_period * (
        WINDOW_MARGIN * periods if decay_periods is None else decay_periods)
    simulate(model, end, step, spectral_radius, tolerance, record=motion)
    motion.finish()
    data = np.array(motion.rows)
    t, tip = data[:, 0], data[:, 1:]
    angle = sticking = slider_work = joint_times = None
    if root.free_joint:
        rec = root.records(history_start)
        joint_times, angle = rec["time"], rec["angle"]
        sticking = rec["sticking"] if root.has_friction else None
        slider_work = rec["work"] - work0
    # about the equilibrium the fit finds: with friction the motion settles
    # about another state than the trim (the sliders hold it)
    inside = t <= motion.window + 0.5 * step
    identified = identify(t[inside], tip[inside, 1], from_rest=True)
    arrays = motion.balance.arrays()
    return ReleaseResult(
        config=config.name, collective=collective, force=float(force),
        time=t, tip=tip, joint_angle=angle, sticking=sticking,
        identified=identified, linearized=linearized,
        potential_energy=energy, stored_energy=energy - loading_friction,
        period=motion.swings.period(), step=step,
        wall_time=time.perf_counter() - start, trim=dict(trimmed.trim),
        soft_region=root.soft_region(), energy=arrays,
        energy_balance=motion.balance.summary(energy, arrays),
        window=float(t[inside][-1]), slider_work=slider_work,
        joint_times=joint_times, decay=motion.decay(t[-1]),
        shape=None if motion.shapes is None else np.array(motion.shapes),
        shape_trim=shape_trim,
        model=model if solution_file is not None else None)


def _check_release(collective, force, periods, step, steps_per_period,
                   decay_periods, decay_amplitude):
    """The rules of :func:`release_test`'s inputs (InputError)."""
    check_periods(periods)
    check_collective_deg(math.degrees(collective))
    check_force(force)
    check_decay_periods(decay_periods, periods)
    if not 0 < decay_amplitude < 1:
        raise InputError.of("decay_amplitude", decay_amplitude,
                            "expected a fraction of the first swing in "
                            "(0, 1)")
    if step is not None and not (math.isfinite(step) and step > 0):
        raise InputError.of("step", step, "expected a positive time step "
                            "[s]")
    check_steps(steps_per_period)


def _time_step(step, locked_period, steps_per_period, periods=3.0):
    """The time step [s]: ``step``, the locked lag period over
    :data:`MAX_STEPS_PER_PERIOD` to over :data:`MIN_STEPS_PER_PERIOD`,
    default the period over ``steps_per_period``."""
    if step is None:
        return locked_period / steps_per_period
    if step < locked_period / MAX_STEPS_PER_PERIOD:
        steps = locked_period / step
        raise InputError.of("step", step, f"{steps:.3g} steps a period of "
                            f"the lag mode ({locked_period:.3g} s): "
                            f"{_steps_cost(steps, periods)}, so at least "
                            f"{locked_period / MAX_STEPS_PER_PERIOD:.3g} s")
    if step > locked_period / MIN_STEPS_PER_PERIOD:
        raise InputError.of("step", step, f"at most "
                            f"{locked_period / MIN_STEPS_PER_PERIOD:.3g} s "
                            f"({MIN_STEPS_PER_PERIOD} steps a period of the "
                            f"lag mode, {locked_period:.3g} s)")
    return step


def _deflect(model, force, load_steps, trim_tip):
    """Load the tip force from zero in ``load_steps`` static steps (the
    sliders follow the path); the work of the force along it [J] (the
    paper's estimate of the energy put in)."""
    try:
        path = run_load_path(model, np.linspace(0.0, force, load_steps + 1))
    except RuntimeError as err:
        raise InputError(f"force = {force:g} N: the blade finds no static "
                         f"equilibrium under it ({err}); a release test "
                         f"needs a tip force of small motion about the "
                         f"trim", "force") from None
    deflection = float(np.linalg.norm(model.tip_displacement() - trim_tip))
    radius = model.blade.radius
    if deflection > MAX_DEFLECTION * radius:
        raise InputError(
            f"force = {force:g} N deflects the tip by {deflection:.3g} m, "
            f"more than {MAX_DEFLECTION:g} of the radius {radius:g} m: "
            f"outside the range of a release test (the airloads and the "
            f"linearized reference assume small motion about the trim)",
            "force")
    return float(np.trapezoid(path.force, path.displacement))


class FreeMotion:
    """The record of a release's free motion and its stop criterion, called
    by the time integration after every step (``motion(model, t)``): the
    tip from its trim position, the deformed blade (``record_shape``), the
    energy balance and the swing counter; it stops the integration once the
    window of ``periods`` periods of the motion is recorded, or with
    ``decay_periods`` when the motion has decayed (a half swing below
    ``decay_amplitude`` of the first), the sliders have all stuck for
    :data:`STUCK_PERIODS` periods, or at the cap of ``decay_periods``."""

    def __init__(self, model, trim_tip, trim_coordinates, periods,
                 decay_periods, decay_amplitude, record_shape):
        self.trim_tip = trim_tip
        self.periods = periods
        self.decay_periods = decay_periods
        self.decay_amplitude = decay_amplitude
        self.rows = [(0.0, *(model.tip_displacement() - trim_tip))]
        self.shapes = [_deformed(model)] if record_shape else None
        self.balance = EnergyBalance(model, steady_state=trim_coordinates)
        self.balance.record(model, 0.0)
        self.swings = SwingCounter(self.rows[0][2])
        self.window_swings = math.ceil(2 * periods - 1e-9)
        #: end of the identification window [s], once known
        self.window = None
        #: why the record until decay ended
        self.reason = None
        self.slipped = 0.0

    def __call__(self, model, t):
        if not t > self.rows[-1][0]:
            return True
        root = model.root
        self.rows.append((t, *(model.tip_displacement() - self.trim_tip)))
        if self.shapes is not None:
            self.shapes.append(_deformed(model))
        self.balance.record(model, t)
        self.swings.add(t, self.rows[-1][2])
        if root.has_friction and not root.slider_state()[1].all():
            self.slipped = t
        if self.window is None and \
                self.swings.half_swings >= self.window_swings:
            # a little more than the periods, so the last peak is inside
            self.window = WINDOW_MARGIN * self.periods * self.swings.period()
        if self.window is None or t < self.window:
            return True
        if self.decay_periods is None:
            return False
        period = self.swings.period()
        amplitude = self.swings.amplitudes()
        if amplitude[-1] < self.decay_amplitude * amplitude[0]:
            self.reason = "amplitude"
        elif root.has_friction and t - self.slipped >= STUCK_PERIODS * period:
            # stuck for good: the decaying motion cannot load the sliders
            # to slip again, the friction work is final
            self.reason = "stuck"
        elif t >= self.decay_periods * period:
            self.reason = "cap"
        return self.reason is None

    def finish(self):
        """After the integration: the window must have been reached; a
        record until decay that ran to the integration's end is capped."""
        if self.window is None:
            raise RuntimeError(
                f"no lag oscillation to identify: {self.swings.half_swings} "
                f"half swings of the tip in {self.rows[-1][0]:.3g} s, "
                f"{self.window_swings} needed for {self.periods:g} periods")
        if self.decay_periods is not None and self.reason is None:
            self.reason = "cap"

    def decay(self, end):
        """The ``decay`` entry of the result (None without decay): how the
        record ended at ``end`` [s], in periods and amplitude left."""
        if self.decay_periods is None:
            return None
        amplitudes = self.swings.amplitudes()
        return {"stop": self.reason,
                "periods": float(end / self.swings.period()),
                "amplitude_left": float(amplitudes[-1] / amplitudes[0]),
                "decay_amplitude": float(self.decay_amplitude),
                "max_periods": float(self.decay_periods)}
