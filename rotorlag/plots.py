"""Figures: blade properties (paper Fig. 2), Campbell diagram (Fig. 3) and
mode shapes (Fig. 4). Each function returns ``(figure, axes)`` and saves to
``path`` when one is given. matplotlib is imported here only."""
from __future__ import annotations

import math

import numpy as np


def pyplot():
    """matplotlib.pyplot, imported on first use. The backend is
    matplotlib's own choice: inline in a notebook, a window where there is
    a display, Agg (files only) where there is none (``MPLBACKEND``
    overrides it)."""
    import matplotlib.pyplot as plt
    return plt


def finish(fig, path):
    """Save ``fig`` to ``path`` (when given) and return it."""
    if path is not None:
        fig.savefig(path, dpi=120, bbox_inches="tight")
    return fig


def plot_blade(blade, path=None, element_radii=None):
    """Spanwise properties: stiffnesses, mass and inertia, twist; element
    boundaries as vertical lines (the paper's Fig. 2)."""
    plt = pyplot()
    t = blade.structure
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    ax = axes[0]
    ax.semilogy(t.r, t.flap_stiffness, label="flap EI")
    ax.semilogy(t.r, t.edge_stiffness, label="lag (edge) EI")
    ax.semilogy(t.r, t.torsion_stiffness, label="torsion GJ")
    ax.set_ylabel("stiffness [N m$^2$]")
    ax.legend()
    ax = axes[1]
    ax.plot(t.r, t.mass, label="mass per length")
    for pm in blade.point_masses:
        ax.axvline(pm.r, color="r", lw=0.8)
        ax.annotate(f"{pm.mass:g} kg", (pm.r, t.mass.max()), color="r",
                    fontsize=8, rotation=90, va="top")
    ax.set_ylabel("mass [kg/m]")
    ax2 = ax.twinx()
    ax2.plot(t.r, t.flap_inertia + t.edge_inertia, "g--",
             label="polar inertia")
    ax2.set_ylabel("polar inertia [kg m]", color="g")
    ax = axes[2]
    ax.plot(t.r, np.degrees(t.twist))
    ax.set_ylabel("structural twist [deg]")
    ax.set_xlabel("radius [m]")
    for a in axes:
        if element_radii is not None:
            for r in element_radii:
                a.axvline(r, color="0.7", lw=0.6, zorder=0)
        if blade.tip is not None:
            a.axvspan(blade.tip.start, blade.radius, color="0.9", zorder=0)
    axes[0].set_title(f"{blade.name}: section properties (grey: rigid tip)")
    return finish(fig, path), axes


def plot_campbell(result, path=None, per_rev_lines=8):
    """Frequencies [Hz] over rotor speed [rad/s] with the per-rev lines and
    the nominal speed; below, the damping ratios when they were computed
    with airloads."""
    plt = pyplot()
    rows = 2 if result.aero else 1
    fig, axes = plt.subplots(rows, 1, figsize=(8, 4.5 * rows), sharex=True,
                             squeeze=False)
    ax = axes[0, 0]
    omega = result.omega
    for label, freq in zip(result.labels, result.frequency_hz):
        ax.plot(omega, freq, "o-", ms=3, label=label)
    top = ax.get_ylim()[1]
    for k in range(1, per_rev_lines + 1):
        line = k * omega / (2 * np.pi)
        ax.plot(omega, line, color="0.6", lw=0.7, ls="--")
        # labelled just outside the axes where the line leaves them: past
        # the right edge, or above the top
        right = line[-1] < top
        ax.annotate(f"{k}/rev", (omega[-1], line[-1]) if right else
                    (2 * np.pi * top / k, top), xytext=(3, 0) if right
                    else (0, 3), textcoords="offset points", fontsize=8,
                    color="0.3", ha="left" if right else "center",
                    va="center" if right else "bottom",
                    annotation_clip=False)
    ax.set_ylim(0, top)
    ax.set_ylabel("frequency [Hz]")
    air = "hover trim with airloads" if result.aero else "in vacuo"
    ax.set_title(f"Campbell diagram, {result.blade_name}, collective "
                 f"{np.degrees(result.collective):.1f} deg, {air}",
                 fontsize=10, pad=14)
    if result.aero:
        low = axes[1, 0]
        for label, zeta in zip(result.labels, result.damping_ratio):
            low.plot(omega, zeta, "o-", ms=3, label=label)
        low.axhline(0, color="0.8", lw=0.5)
        low.set_ylabel("damping ratio [-]")
    if result.nominal_speed is not None:
        for a in axes[:, 0]:
            a.axvline(result.nominal_speed, color="k", lw=0.8, ls=":")
        ax.annotate(f"nominal {result.nominal_speed:.1f} rad/s",
                    (result.nominal_speed, 0), xytext=(-3, 3),
                    textcoords="offset points", rotation=90, fontsize=8,
                    ha="right", va="bottom")
    axes[-1, 0].set_xlabel("rotor speed $\\Omega$ [rad/s]")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.1, 1),
              title="mode (named at\nnominal speed)", title_fontsize=8)
    fig.tight_layout()
    return finish(fig, path), ax


UNITS = {"flap": "m", "lag": "m", "torsion": "rad"}


def plot_mode_shapes(result, labels=None, path=None):
    """Flap, lag and torsion components of modes over radius (Fig. 4),
    each normalized to a unit tip deflection of its own kind."""
    plt = pyplot()
    labels = labels or result.labels[:4]
    fig, axes = plt.subplots(len(labels), 1, figsize=(7, 2.4 * len(labels)),
                             sharex=True, squeeze=False)
    for ax, label in zip(axes[:, 0], labels):
        shape = result.shape(label)
        for kind in UNITS:
            ax.plot(shape["r"], shape[kind], label=f"{kind} [{UNITS[kind]}]")
        i = result.index(label)
        kind = shape["normalized_to"]
        ax.set_title(f"{label}: {result.frequency_hz[i]:.3f} Hz, "
                     f"{result.frequency_per_rev[i]:.2f}/rev, damping ratio "
                     f"{result.damping_ratio[i]:.3f}", fontsize=9)
        ax.set_ylabel(f"per unit tip\n{kind} [{UNITS[kind]}]")
        ax.axhline(0, color="0.8", lw=0.5)
    axes[0, 0].legend(fontsize=8)
    axes[-1, 0].set_xlabel("radius [m]")
    fig.tight_layout()
    return finish(fig, path), axes


def plot_hysteresis(loops, path=None, title=""):
    """Tip force over tip displacement, one closed loop per amplitude
    (paper Fig. 11)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for loop in loops:
        ax.plot(np.asarray(loop["displacement_m"]) * 1e3, loop["force_n"],
                label=f"{loop['amplitude']:g} N: {loop['area_j']:.3g} J")
    ax.set_xlabel("tip in-plane displacement [mm]")
    ax.set_ylabel("tip in-plane force [N]")
    ax.set_title(f"quasi-static loops {title}")
    ax.legend(fontsize=8)
    return finish(fig, path), ax


def plot_backbone(result, path=None):
    """Lag frequency [/rev] and damping ratio over tip lead amplitude from
    describing functions (:class:`rotorlag.analysis.backbone.
    BackboneResult`), with the per-cycle values of release tests where
    they were run, and the linearization's values as dotted lines."""
    plt = pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.5, 6))
    a = result.amplitude
    per_rev = 2 * math.pi / result.rotor_speed
    top.plot(a, result.frequency_per_rev, "k-", label="describing function")
    bottom.plot(a, result.damping_ratio, "k-")
    top.axhline(result.tangent["frequency_hz"] * per_rev, color="0.6",
                ls=":", label="linearized (sliders stuck)")
    bottom.axhline(result.tangent["damping_ratio"], color="0.6", ls=":")
    for (force, rows), marker in zip(result.releases.items(), "osd^v"):
        x = [r["amplitude_m"] for r in rows]
        top.plot(x, [r["frequency_hz"] * per_rev for r in rows], marker,
                 mfc="none", label=f"release {force:g} N, per cycle")
        bottom.plot(x, [r["damping_ratio"] for r in rows], marker,
                    mfc="none")
    top.set_ylabel("lag frequency [/rev]")
    bottom.set_ylabel("damping ratio [-]")
    bottom.set_xlabel("tip lead amplitude [m]")
    bottom.set_xscale("log")
    top.set_title(f"{result.config}, collective "
                  f"{math.degrees(result.collective):g} deg")
    top.legend(fontsize=8)
    return finish(fig, path), (top, bottom)


def plot_trim(model, path=None, title=""):
    """The trimmed blade in 3D (paper Fig. 5): deformed reference axis, the
    chord at each segment, airload vectors at the segments and the tuning
    masses (red). ``model`` is a trimmed :class:`rotorlag.model.blade_model.BladeModel`
    with airloads."""
    plt = pyplot()
    q = model.node_coordinates()
    nodes = model.reference_positions + q[:, :3]
    loads = model.rotor_airloads()
    position, force = loads["position"], loads["force"]
    fig = plt.figure(figsize=(9, 5))
    ax = fig.add_subplot(projection="3d")
    tip = model.tip_position() if model.load_radius is None else nodes[-1]
    axis = np.vstack([nodes, tip])
    ax.plot(axis[:, 0], axis[:, 1], axis[:, 2], color="green", lw=3,
            label="blade (deformed)")
    chord = model.segments.chord
    _, _, _, frames = model.airloads.kinematics(
        q.ravel(), np.zeros(q.size))
    for p, c, frame in zip(position, chord, frames):
        lead = p + 0.25 * c * frame[:, 1]
        trail = p - 0.75 * c * frame[:, 1]
        ax.plot(*zip(lead, trail), color="0.4", lw=1)
    scale = 0.3 * model.blade.radius / max(np.abs(force).max(), 1e-12) / 5
    ax.quiver(position[:, 0], position[:, 1], position[:, 2],
              force[:, 0] * scale, force[:, 1] * scale, force[:, 2] * scale,
              color="b", lw=1, label="airloads")
    radii = model.mesh.radii
    for pm in model.blade.point_masses:
        x = np.interp(pm.r, np.append(radii, model.blade.radius), axis[:, 0])
        y = np.interp(pm.r, np.append(radii, model.blade.radius), axis[:, 1])
        z = np.interp(pm.r, np.append(radii, model.blade.radius), axis[:, 2])
        ax.scatter([x], [y + pm.chord_offset], [z], color="r", s=40)
    ax.set_xlabel("x radial [m]")
    ax.set_ylabel("y lead [m]")
    ax.set_zlabel("z flap [m]")
    ax.set_box_aspect((4, 1, 1))
    ax.set_title(f"trimmed blade {title}")
    ax.legend(fontsize=8)
    return finish(fig, path), ax


def plot_release(result, path=None):
    """Release test (Figs. 15, 17, 18, 21): in-plane tip signal, tip
    trajectory (lag vs flap), joint angle with sticking phases shaded and
    the soft-spring region dashed, and the energy dissipated over time by
    friction, airloads and structural damping, with the balance's
    residual."""
    plt = pyplot()
    has_joint = result.joint_angle is not None
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    t, tip = result.time, result.tip
    ax = axes[0, 0]
    ax.plot(t, tip[:, 1] * 1e3)
    ax.axvspan(t[0], t[-1], color="0.95", zorder=0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tip lead from trim [mm]")
    f = result.identified["fit"]
    ax.set_title(f"{result.config}: {f['frequency_hz']:.3f} Hz, zeta "
                 f"{f['damping_ratio']:.4f} (fit)", fontsize=9)
    ax = axes[0, 1]
    ax.plot(tip[:, 1] * 1e3, tip[:, 2] * 1e3)
    ax.set_xlabel("tip lead [mm]")
    ax.set_ylabel("tip flap [mm]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title("tip trajectory", fontsize=9)
    ax = axes[1, 0]
    if has_joint:
        tj = result.joint_times
        ax.plot(tj, np.degrees(result.joint_angle))
        if result.sticking is not None:
            ax.fill_between(tj, 0, 1, where=result.sticking.all(axis=1),
                            color="orange", alpha=0.3, label="sticking",
                            transform=ax.get_xaxis_transform())
        for bound in result.soft_region or ():
            ax.axhline(np.degrees(bound), ls="--", color="0.5")
        ax.legend(fontsize=8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("joint angle [deg]")
    ax = axes[1, 1]
    e0 = max(result.potential_energy, 1e-12)
    if result.energy:
        e = result.energy
        for values, label in ((e["friction"], "friction"),
                              (-e["aero_perturbation"], "aerodynamic"),
                              (e["damping"], "structural damping"),
                              (e["residual"], "residual")):
            ax.plot(e["time"], values / e0, label=label)
        ax.legend(fontsize=8)
    elif has_joint:
        ax.plot(tj, result.friction_work / e0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("energy dissipated / initial energy [-]")
    fig.tight_layout()
    return finish(fig, path), axes


def animate_release(result, path, frames=120, fps=20, scale=None):
    """The blade in motion during a release test (a
    :class:`rotorlag.analysis.release.ReleaseResult` recorded with
    ``record_shape=True``): top view (lead-lag) and side view (flap) of the
    blade in the hub frame, its deflection from the trim scaled by
    ``scale`` (default: the largest tip deflection drawn as a tenth of the
    radius), the joint angle and time in the title; ``frames`` frames at
    ``fps`` frames a second, written to ``path`` (.gif by Pillow, .mp4
    where ffmpeg is installed). Returns the path."""
    from matplotlib import animation
    if result.shape is None:
        raise ValueError("the release test was run without record_shape")
    plt = pyplot()
    trim, shape, t = result.shape_trim, result.shape, result.time
    deflection = shape - trim
    radius = float(np.linalg.norm(trim[-1, :2]))
    if scale is None:
        largest = float(np.max(np.linalg.norm(deflection, axis=2)))
        scale = 0.1 * radius / largest if largest > 0 else 1.0
    picked = np.unique(np.linspace(0, len(t) - 1, frames).astype(int))
    fig, (top, side) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    for ax, k, label in ((top, 1, "lead [m]"), (side, 2, "flap [m]")):
        ax.plot(trim[:, 0], trim[:, k], color="0.7", lw=2, label="trim")
        span = 1.3 * scale * np.max(np.abs(deflection[:, :, k])) + 0.05
        centre = trim[-1, k]
        ax.set_ylim(centre - span, centre + span)
        ax.set_ylabel(label)
    top.legend(loc="upper left", fontsize=8)
    side.set_xlabel("hub x (along the blade) [m]")
    lines = [ax.plot([], [], "o-", color="C0", ms=3)[0] for ax in (top, side)]
    title = fig.suptitle("")

    def draw(i):
        drawn = trim + scale * deflection[i]
        for line, k in zip(lines, (1, 2)):
            line.set_data(drawn[:, 0], drawn[:, k])
        joint = ""
        if result.joint_angle is not None:
            angle = np.interp(t[i], result.joint_times, result.joint_angle)
            joint = f", joint {math.degrees(angle):+.3f} deg"
        title.set_text(f"{result.config}, {math.degrees(result.collective):g}"
                       f" deg, {result.force:g} N release: t = {t[i]:.3f} s"
                       f"{joint} (deflection x {scale:.0f})")
        return lines + [title]

    movie = animation.FuncAnimation(fig, draw, frames=picked, blit=False)
    suffix = str(path).rsplit(".", 1)[-1].lower()
    if suffix == "gif":
        writer = animation.PillowWriter(fps=fps)
    elif animation.writers.is_available("ffmpeg"):
        writer = animation.FFMpegWriter(fps=fps)
    else:
        raise ValueError(f"{path}: an .{suffix} movie needs ffmpeg, which "
                         f"is not installed; write a .gif")
    movie.save(path, writer=writer)
    plt.close(fig)
    return path


def plot_calibration(curves, spring, iwan, path=None, title=""):
    """The calibrated laws against their data (paper Figs. 10-11): the
    frictionless moment-angle curve with the spring, and each loop with
    the spring plus Iwan model driven along its angle history."""
    from rotorlag.physics.calibration import drive
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    angle, moment = curves.frictionless
    ax = axes[0]
    ax.plot(np.degrees(angle), moment, ".", ms=3, label="data")
    ax.plot(np.degrees(angle), spring.torque(angle), "-", label="spring fit")
    ax.set_title("frictionless loading", fontsize=9)
    ax = axes[1]
    for i, (name, (a, m)) in enumerate(curves.loops.items()):
        ax.plot(np.degrees(a), m, ".", ms=3, color=f"C{i}",
                label=f"{name} data")
        ax.plot(np.degrees(a), drive(spring, iwan, a), "-", color=f"C{i}",
                label=f"{name} fit")
    ax.set_title("hysteresis loops (spring + Iwan)", fontsize=9)
    for ax in axes:
        ax.set_xlabel("joint angle [deg]")
        ax.set_ylabel("joint moment [N m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return finish(fig, path), axes


def plot_resonance(result, path=None):
    """Ground resonance over rotor speed (:class:`rotorlag.rotor.resonance.
    ResonanceResult`): above, the fixed-frame frequencies of the body
    modes and of the fundamental lag's regressing (bold) and advancing
    modes, the support's body frequencies (rotor mass included) dashed
    and the speeds where the regressing lag meets one marked; below, the
    real parts, the unstable speed ranges shaded in both."""
    plt = pyplot()
    fig, (top, low) = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
    omega = result.omega
    shown = [(name, s) for name, s in zip(result.names, result.eigenvalues)
             if name.startswith(("regressing lag1", "advancing lag1",
                                 "body"))
             or name in ("regressing lag", "advancing lag")]
    for name, s in shown:
        bold = name.startswith("regressing lag")
        style = dict(lw=2.2 if bold else 1.0, label=name,
                     ls="-" if bold or name.startswith("body") else ":")
        top.plot(omega, np.abs(s.imag) / (2 * np.pi), **style)
        low.plot(omega, s.real, **style)
    if shown:
        top.set_ylim(0, 1.15 * max(np.abs(s.imag).max() / (2 * np.pi)
                                   for _, s in shown))
    for i, f in enumerate(result.body_frequencies_hz):
        top.axhline(f, color="0.4", ls="--", lw=0.8)
        top.annotate(f"body {'xy'[i]} {f:.2f} Hz", (omega[0], f),
                     xytext=(2, 2), textcoords="offset points", fontsize=8)
        for name, s in shown:
            if name.startswith("regressing lag"):
                g = np.abs(s.imag) / (2 * np.pi) - f
                for j in np.nonzero(np.sign(g[1:]) != np.sign(g[:-1]))[0]:
                    w = omega[j] - g[j] * (omega[j + 1] - omega[j]) / (
                        g[j + 1] - g[j])
                    top.plot([w], [f], "kx", ms=9, mew=2)
    for lo, hi in result.unstable_ranges():
        for ax in (top, low):
            ax.axvspan(lo, hi, color="tab:red", alpha=0.15, lw=0)
    low.plot(omega, result.max_real_part, color="k", lw=0.8, ls="--",
             label="largest of all")
    low.axhline(0, color="0.5", lw=0.6)
    info = result.info
    top.set_title(f"ground resonance: {info.get('blade', '')} x "
                  f"{info.get('number_of_blades', '')}, "
                  f"{info.get('config', '')}, collective "
                  f"{info.get('collective_deg', 0):.1f} deg, "
                  f"{'hover' if info.get('aero') else 'in vacuo'}, "
                  f"{result.method} (unstable shaded)", fontsize=9)
    top.set_ylabel("fixed-frame frequency [Hz]")
    low.set_ylabel("real part [1/s]")
    low.set_xlabel("rotor speed $\\Omega$ [rad/s]")
    top.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    low.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    return finish(fig, path), (top, low)


def plot_stability_map(result, path=None, runs=()):
    """The amplitude-dependent stability map (:class:`rotorlag.rotor.
    amplitude.StabilityMap`): the least-stable real part over rotor speed
    and amplitude (joint [deg] or tip [mm], log scale) in colour, its zero
    contour black (unstable where red), the limit cycles marked (filled:
    stable, open: unstable), and time-domain runs (:func:`rotorlag.rotor.
    amplitude.limit_cycle_run` dicts) as arrows from their start to their
    end amplitude."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5.5))
    by_tip = result.by_tip
    scale = 1e3 if by_tip else 180 / math.pi
    y = np.asarray(result.axis) * scale
    real = result.max_real_part
    limit = max(float(np.nanmax(np.abs(real))), 1e-9)
    if len(result.omega) > 1 and len(y) > 1:
        shade = ax.pcolormesh(result.omega, y, real.T, cmap="RdBu_r",
                              vmin=-limit, vmax=limit, shading="nearest")
        fig.colorbar(shade, ax=ax, label="largest real part [1/s]")
        if np.nanmin(real) < 0 < np.nanmax(real):
            ax.contour(result.omega, y, real.T, levels=[0.0], colors="k",
                       linewidths=1.5)
    for c in result.limit_cycles():
        value = (c["amplitude_m"] * 1e3 if by_tip
                 else c["joint_amplitude_deg"])
        ax.plot(c["omega_rad_s"], value, "o", ms=7, mec="k",
                mfc="k" if c["stable"] else "w")
    for run in runs:
        if by_tip:
            start, end = (1e3 * run["start_amplitude_m"],
                          1e3 * run["amplitude_m"][-1])
        else:
            start, end = (run["start_joint_amplitude_deg"],
                          run["joint_amplitude_deg"][-1])
        ax.annotate("", (run["omega_rad_s"], end),
                    (run["omega_rad_s"], start),
                    arrowprops=dict(arrowstyle="->", color="tab:green",
                                    lw=1.8))
        ax.plot(run["omega_rad_s"], end, "s", color="tab:green", ms=6)
    ax.set_yscale("log")
    ax.set_xlabel("rotor speed $\\Omega$ [rad/s]")
    ax.set_ylabel("tip lead amplitude [mm]" if by_tip
                  else "joint amplitude [deg]")
    info = result.info
    ax.set_title(f"amplitude-dependent ground resonance: {info.get('config')}"
                 f", collective {info.get('collective_deg', 0):.1f} deg "
                 f"(zero contour black; limit cycles: filled stable, open "
                 f"unstable; time domain green)", fontsize=8)
    fig.tight_layout()
    return finish(fig, path), ax
