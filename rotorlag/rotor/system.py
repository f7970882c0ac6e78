"""The N-bladed rotor on a hub that translates in the rotor plane: the
periodic linear system in the blades' own coordinates, and its
multiblade (Coleman) form.

Each blade is linear in its rotating frame (:class:`BladeLinear`): blade
``k`` at azimuth ``psi_k = Omega t + 2 pi k / N`` has coordinates ``z_k``
and, with ``R_k`` the in-plane rotation from its frame to the fixed frame
and ``h`` the hub's in-plane displacement (fixed frame),

    M z_k'' + D_k z_k' + K z_k + b^T R_k^T h'' + E R_k^T h' = 0

(the hub's acceleration as an inertial load on every mass, and the
airload of the hub's velocity). ``b`` maps the coordinates to the change
of the blade's in-plane first moment (blade frame): the blade's mass
matrix seen by a rigid translation, ``b = T^T M``. The hub's momentum
balance is

    (M_s + N m_b) h'' + C_s h' + K_s h
        + sum_k R_k [b z_k'' + 2 Omega J b z_k' - Omega^2 b z_k
                     + F_K z_k + F_D z_k' + F_v R_k^T h'] = 0

with ``J`` the quarter turn, ``d^2/dt^2 (R_k b z_k)`` the blade's share of
the rotor's momentum (its steady first moment sums to zero over identical
blades) and ``-F_K z - F_D z' - F_v R^T h'`` the in-plane airload
perturbation of the blade (blade frame), the rotor's H-force. The support
(``M_s``, ``C_s``, ``K_s``) holds the fuselage without the rotor; ``m_b``
is one blade's mass.

The multiblade coordinates (collective, cyclic ``nc``/``ns`` for
``n < N / 2`` and, for even N, the reactionless ``(-1)^k`` coordinate)
make the system of N >= 3 identical blades time-invariant, also on an
anisotropic support (Johnson, Rotorcraft Aeromechanics, 2013; Coleman and
Feingold, NACA Report 1351). :meth:`RotorSystem.coleman` transforms the
periodic system numerically, ``x = T(psi) y``, and checks that the result
does not depend on the azimuth; it is not derived by hand, so that its
only hand-made part is the periodic system above.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from rotorlag.errors import InputError

QUARTER_TURN = np.array([[0.0, -1.0], [1.0, 0.0]])


def rotation(psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


@dataclass
class BladeLinear:
    """One blade linearized in its rotating frame, on ``n`` coordinates
    (``x`` radial, ``y`` lead, i.e. in the direction of rotation), and its
    coupling with the hub's in-plane translation.

    mass, damping, stiffness : (n, n)
        ``M``, ``D`` (Coriolis included), ``K`` (centrifugal included).
    first_moment : (2, n)
        ``b``: change of the in-plane first moment per coordinate [kg m].
    blade_mass : float
        ``m_b`` [kg].
    hub_velocity_load : (n, 2)
        ``E``: generalized airload per hub velocity (blade frame), minus.
    force_stiffness, force_damping : (2, n)
        ``F_K``, ``F_D``: in-plane airload per coordinate and per
        coordinate rate, minus.
    force_hub_velocity : (2, 2)
        ``F_v``: in-plane airload per hub velocity, minus.
    names : list of str
        What each coordinate is (for the mode names).
    basis : (full coordinates, n), optional
        The blade model's coordinates per reduced coordinate (None for an
        analytic blade).
    kinds : list of str
        The kind of motion of each coordinate: "lag", "flap", "torsion",
        "axial" (for the mode names).
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    first_moment: np.ndarray
    blade_mass: float
    names: list
    kinds: list
    hub_velocity_load: np.ndarray = None
    force_stiffness: np.ndarray = None
    force_damping: np.ndarray = None
    force_hub_velocity: np.ndarray = None
    basis: np.ndarray = field(default=None, repr=False)

    def __post_init__(self):
        n = self.mass.shape[0]
        for name, shape in (("hub_velocity_load", (n, 2)),
                            ("force_stiffness", (2, n)),
                            ("force_damping", (2, n)),
                            ("force_hub_velocity", (2, 2))):
            if getattr(self, name) is None:
                setattr(self, name, np.zeros(shape))

    @property
    def size(self):
        return self.mass.shape[0]


def rigid_lag_blade(mass, first_moment, inertia, offset, rotor_speed,
                    damping=0.0, spring=0.0):
    """A rigid blade on a lag hinge at ``offset`` [m] from the shaft: blade
    mass [kg], first moment [kg m] and inertia [kg m^2] about the hinge,
    lag damper [N m s/rad] and spring [N m/rad]. Its lag angle (lead
    positive) obeys ``I z'' + c z' + (k + e S Omega^2) z = -S a_y`` with
    ``a_y`` the hub's acceleration along the lead direction (Coleman and
    Feingold's blade)."""
    return BladeLinear(
        mass=np.array([[float(inertia)]]),
        damping=np.array([[float(damping)]]),
        stiffness=np.array([[spring + offset * first_moment
                             * rotor_speed**2]]),
        first_moment=np.array([[0.0], [float(first_moment)]]),
        blade_mass=float(mass), names=["lag"], kinds=["lag"])


def multiblade_harmonics(n_blades):
    """The multiblade coordinates of ``n_blades``: (name, kind, order) with
    kind "0" (collective), "c"/"s" (cyclic of ``order``) or "d"
    (reactionless, even N)."""
    out = [("0", "0", 0)]
    for order in range(1, (n_blades - 1) // 2 + 1):
        out += [(f"{order}c", "c", order), (f"{order}s", "s", order)]
    if n_blades % 2 == 0:
        out.append(("d", "d", n_blades // 2))
    return out


@dataclass
class RotorSystem:
    """N blades (a list of :class:`BladeLinear`, one per blade, alike but
    for their damping) on the support (``(2, 2)`` mass, damping and
    stiffness matrices of the hub without the rotor) at ``rotor_speed``."""

    blades: list
    support_mass: np.ndarray
    support_damping: np.ndarray
    support_stiffness: np.ndarray
    rotor_speed: float
    labels: list = field(default=None)

    def __post_init__(self):
        if len(self.blades) < 2:
            raise InputError.of("blades", len(self.blades),
                                "a rotor needs at least 2 blades")
        first = self.blades[0]
        for k, blade in enumerate(self.blades[1:], 2):
            if blade.size != first.size or not (
                    np.allclose(blade.mass, first.mass)
                    and np.allclose(blade.stiffness, first.stiffness)
                    and np.allclose(blade.first_moment, first.first_moment)):
                raise InputError.of(
                    "blades", k, "the blades must have the same mass, "
                    "stiffness and first moment (they may differ in "
                    "damping only)")
        if not self.rotor_speed > 0:
            raise InputError.of("rotor_speed", self.rotor_speed,
                                "must be positive [rad/s]")

    @property
    def n_blades(self):
        return len(self.blades)

    @property
    def n(self):
        return self.blades[0].size

    @property
    def size(self):
        return self.n_blades * self.n + 2

    @property
    def isotropic(self):
        """All blades alike (their damping too)."""
        d = self.blades[0]
        return all(np.allclose(b.damping, d.damping)
                   and np.allclose(b.hub_velocity_load, d.hub_velocity_load)
                   and np.allclose(b.force_damping, d.force_damping)
                   for b in self.blades[1:])

    def azimuths(self, t):
        return [self.rotor_speed * t + 2 * math.pi * k / self.n_blades
                for k in range(self.n_blades)]

    def matrices(self, t):
        """Mass, damping and stiffness of the periodic system at time
        ``t`` [s] on ``[z_1, ..., z_N, h_x, h_y]``."""
        n, size, om = self.n, self.size, self.rotor_speed
        m = np.zeros((size, size))
        d = np.zeros((size, size))
        k = np.zeros((size, size))
        hub = slice(size - 2, size)
        m[hub, hub] = self.support_mass + self.n_blades * np.eye(2) * \
            self.blades[0].blade_mass
        d[hub, hub] = self.support_damping
        k[hub, hub] = self.support_stiffness
        for i, (blade, psi) in enumerate(zip(self.blades, self.azimuths(t))):
            z = slice(i * n, (i + 1) * n)
            r = rotation(psi)
            b = blade.first_moment
            m[z, z] = blade.mass
            d[z, z] = blade.damping
            k[z, z] = blade.stiffness
            m[z, hub] = b.T @ r.T
            d[z, hub] = blade.hub_velocity_load @ r.T
            m[hub, z] = r @ b
            d[hub, z] = r @ (2 * om * QUARTER_TURN @ b + blade.force_damping)
            k[hub, z] = r @ (-om**2 * b + blade.force_stiffness)
            d[hub, hub] += r @ blade.force_hub_velocity @ r.T
        return m, d, k

    def state_matrix(self, t):
        """``A(t)`` of ``x' = A x`` on the state ``[q, q']``."""
        m, d, k = self.matrices(t)
        size = self.size
        minv = np.linalg.solve(m, np.hstack([k, d]))
        return np.block([[np.zeros((size, size)), np.eye(size)],
                         [-minv[:, :size], -minv[:, size:]]])

    # -- multiblade coordinates ---------------------------------------------
    def transformation(self, psi, derivative=0):
        """``T`` (``derivative`` 0), ``dT/dpsi`` (1) or ``d2T/dpsi2`` (2) of
        ``q = T(psi) y`` with ``y`` the multiblade coordinates (each
        harmonic a block of the blade's ``n``) and the hub."""
        n, nb, size = self.n, self.n_blades, self.size
        t = np.zeros((size, size))
        eye = np.eye(n)
        for kb in range(nb):
            psi_k = psi + 2 * math.pi * kb / nb
            for j, (_, kind, order) in enumerate(multiblade_harmonics(nb)):
                if kind == "0":
                    c = 1.0 if derivative == 0 else 0.0
                elif kind == "d":
                    c = (-1.0)**kb if derivative == 0 else 0.0
                else:
                    a = order * psi_k
                    base = (math.cos, math.sin)[kind == "s"]
                    if derivative == 0:
                        c = base(a)
                    elif derivative == 1:
                        c = order * (-math.sin(a) if kind == "c"
                                     else math.cos(a))
                    else:
                        c = -order**2 * base(a)
                t[kb * n:(kb + 1) * n, j * n:(j + 1) * n] = c * eye
        if derivative == 0:
            t[-2:, -2:] = np.eye(2)
        return t

    def coordinate_names(self):
        """Names of the multiblade coordinates: ``"<harmonic> <blade
        coordinate>"`` and the hub's ``x``, ``y``."""
        names = [f"{h} {c}" for h, _, _ in multiblade_harmonics(self.n_blades)
                 for c in self.blades[0].names]
        return names + ["hub x", "hub y"]

    def multiblade_weight(self):
        """The mass of each multiblade coordinate's motion (the blade's
        mass diagonal per harmonic, the hub's with the rotor): the weight
        of the mode names."""
        blade = np.abs(np.diag(self.blades[0].mass))
        hub = np.diag(self.support_mass) + self.n_blades * \
            self.blades[0].blade_mass
        return np.concatenate([np.tile(blade, self.n_blades), hub])

    def coleman(self, psi=0.0, check=True):
        """Constant mass, damping and stiffness in multiblade coordinates
        (``y``), transformed at azimuth ``psi``. Refused for a rotor that
        is not isotropic or has 2 blades (periodic: use Floquet);
        ``check``: that the matrices at another azimuth agree (1e-9 of the
        largest entry)."""
        if self.n_blades < 3 or not self.isotropic:
            raise InputError.of(
                "method", "coleman", f"the multiblade system of "
                f"{'2 blades' if self.n_blades < 3 else 'dissimilar blades'}"
                f" stays periodic: use Floquet")
        out = self._coleman_at(psi)
        if check:
            other = self._coleman_at(psi + 0.7137)
            for a, b in zip(out, other):
                scale = max(np.abs(a).max(), 1e-300)
                if np.abs(a - b).max() > 1e-9 * scale:
                    raise RuntimeError("the multiblade system depends on the "
                                       "azimuth: not an isotropic rotor")
        return out

    def _coleman_at(self, psi):
        om = self.rotor_speed
        m, d, k = self.matrices(psi / om)
        t0 = self.transformation(psi)
        t1 = om * self.transformation(psi, 1)
        t2 = om**2 * self.transformation(psi, 2)
        inverse = np.linalg.inv(t0)
        return (inverse @ m @ t0, inverse @ (2 * m @ t1 + d @ t0),
                inverse @ (m @ t2 + d @ t1 + k @ t0))
