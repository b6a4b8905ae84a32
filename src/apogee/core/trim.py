"""The fast model (numba kernels): once the attitude has settled, a trimmed point mass.

With a normal-force slope the rocket's short-period pitch mode is stiff for the explicit
Dormand-Prince step: at speed its natural frequency omega_n = sqrt(q S C_N_alpha x_cp / I_yy)
reaches tens of rad/s and the step sits on the method's stability limit (h omega ~ 2.8) for
the rest of the flight, whatever the tolerance. A statically stable rocket whose oscillation
has died out follows its air-relative velocity at a small quasi-steady angle of attack
(docs/model.md, "The fast model"); from there on the fast model flies it as a point mass:
thrust and axial drag along the air-relative velocity, and across it the normal force of the
trim angle that keeps the body turning with the velocity (:func:`trim_angle`; the trimmed
flight of Zipfel, "Modeling and Simulation of Aerospace Vehicle Dynamics", 2nd ed., ch. 8,
here with the moment balance of the pitch mode, its damping and the inertia of the turn).

The switch is made at an accepted point after rail exit, once the body follows its velocity
(the pitch frequency above :data:`SETTLED_FREQUENCY`, or a slower pitch mode that the motion
it follows changes slowly against: :func:`follows`) and the oscillation's amplitude,
sqrt(alpha_t^2 + ((q^2 + r^2) / omega_n^2)), is below :data:`SETTLED_ANGLE`, and only where
the trimmed flight is the 6-DOF's limit: a normal-force slope (a static margin that restores),
no lift coefficient, no roll forcing (core/roll.py tracks the roll-pitch resonance in the
6-DOF), and with a thrust misalignment only after burnout. Flying to impact, the 6-DOF takes
the body back where it stops following its velocity (:func:`trimmed_follows`, near the apogee;
:func:`to_rigid`), and the trimmed point mass once more where it has settled past the apogee,
to the ground or to the canopy's deployment (docs/model.md, "To impact").
"""

from __future__ import annotations

import math

from apogee.core import aerodynamics, earth, roll, stability, tables
from apogee.core.environment import gravity, wind
from apogee.core.flight_condition import condition, total_angle_of_attack
from apogee.core.jit import kernel
from apogee.core.layout import (CNA_SCALE, CNA_TABLE, DIAMETER, EARTH_RADIUS_PAD,
                                LIFT_COEFFICIENT, PITCH_DAMPING,
                                MISALIGNMENT, MODEL_FAST, N_STATES, OPT_MODEL,
                                PH_BURNING, PH_HELD, PH_POINT_MASS, PH_RAIL, PH_TRIMMED, POS_D,
                                POS_E, POS_N, QUAT_0, RATE_P, RATE_Q, RATE_R, REF_AREA,
                                ROLL_FORCING_TABLE, VEL_U, VEL_V, VEL_W)
from apogee.core.propulsion import mass, thrust_at_altitude
from apogee.core.quaternion import from_euler, rotation_matrix

#: [rad/s] the pitch natural frequency above which the attitude follows the air-relative
#: velocity within a fraction of a second (benchmarks/fast_model.py: 5 rad/s left 0.2 %
#: apogee differences on a 300-design sample, 7 rad/s 0.06 %, 10 rad/s 0.04 % at 20 % more
#: steps).
SETTLED_FREQUENCY = 7.0
#: [1] the largest ratio eps = (|a| + 2 g) / (V omega_n) (:func:`follows`) at which a pitch mode
#: slower than :data:`SETTLED_FREQUENCY` counts as following the velocity quasi-steadily.
QUASI_STEADY = 0.1
#: [rad] the largest amplitude of the pitch oscillation at the switch (1 degree).
SETTLED_ANGLE = math.radians(1.0)
IDENTITY = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
_NOT_TRIMMABLE = PH_RAIL | PH_HELD | PH_POINT_MASS | PH_TRIMMED


@kernel()
def applies(prm, opts):
    """Whether the fast model may take this flight on (a flag, 0.0 or 1.0); with a thrust
    misalignment, after burnout (:func:`attitude`)."""
    ok = (opts[OPT_MODEL] == MODEL_FAST
          and prm[CNA_TABLE] >= 0.0 and prm[LIFT_COEFFICIENT] == 0.0
          and prm[ROLL_FORCING_TABLE] < 0.0)
    return 1.0 if ok else 0.0


@kernel()
def follows(omega, speed, along, g):
    """Whether the body follows its air-relative velocity at the quasi-steady trim angle: the
    pitch frequency ``omega`` [rad/s] above :data:`SETTLED_FREQUENCY`, or both rates of the
    motion it follows slow against it. The velocity turns at Omega = g cos(gamma) / V and
    Omega changes at dOmega/dt / Omega = -(``along`` + 2 g ed) / V (:func:`trim_angle`);
    (|along| + 2 g) / V bounds both, and the trim angle is the pitch equation's solution to
    first order in eps = (|along| + 2 g) / (V omega), taken below :data:`QUASI_STEADY`.
    ``speed`` [m/s], ``along`` the acceleration along the velocity less gravity's [m/s^2],
    ``g`` gravity [m/s^2]."""
    if omega > SETTLED_FREQUENCY:
        return True
    return omega > 0.0 and abs(along) + 2.0 * g < QUASI_STEADY * speed * omega


@kernel()
def attitude(t, y, prm, bank, phase):
    """``(follows, amplitude)`` of the 6-DOF state ``y`` at time ``t`` in ``phase``: whether
    the body follows its velocity (:func:`follows`; never on the rail, held, already
    trimmed, or burning with a misaligned thrust) and the pitch oscillation's amplitude
    sqrt(alpha_t^2 + (q^2 + r^2) / omega_n^2) [rad] (inf where it does not follow)."""
    if phase & _NOT_TRIMMABLE:
        return False, math.inf
    if phase & PH_BURNING and prm[MISALIGNMENT] != 0.0:
        return False, math.inf
    rot = rotation_matrix(y[6], y[7], y[8], y[9])
    ua, va, wa, speed, mach, qbar, rho = condition(y, rot, prm, bank, False)
    following, omega = _following(t, y, speed, mach, qbar, prm, bank, phase)
    if not following:
        return False, math.inf
    alpha = total_angle_of_attack(ua, va, wa)
    rate2 = (y[RATE_Q] ** 2 + y[RATE_R] ** 2) / (omega * omega)
    return True, math.sqrt(alpha * alpha + rate2)


@kernel()
def _following(t, y, speed, mach, qbar, prm, bank, phase):
    """``(follows, omega_n)``: :func:`follows` of a flight at time ``t``, state ``y`` (its
    altitude), airspeed ``speed``, ``mach`` and dynamic pressure ``qbar`` in ``phase``, with
    its pitch frequency [rad/s]."""
    omega = roll.natural_frequency(t, mach, qbar, prm, bank)
    if omega > SETTLED_FREQUENCY:
        return True, omega
    burning = (phase & PH_BURNING) != 0
    thrust = thrust_at_altitude(t, -y[POS_D], prm, bank) if burning else 0.0
    drag = qbar * prm[REF_AREA] * aerodynamics.drag_coefficient(mach, burning, prm, bank)
    along = (thrust - drag) / mass(t, prm, bank)
    return follows(omega, speed, along, gravity(-y[POS_D], prm)), omega


@kernel()
def settled(t, y, prm, bank, phase):
    """Whether the 6-DOF state ``y`` at time ``t`` has settled: off the rail, the body
    following its velocity (:func:`follows`), the oscillation below :data:`SETTLED_ANGLE`."""
    following, amplitude = attitude(t, y, prm, bank, phase)
    return following and amplitude < SETTLED_ANGLE


@kernel()
def to_trimmed(y):
    """Turn the 6-DOF state ``y`` into the trimmed point mass's: NED velocity in the
    velocity slots, the attitude identity, no rates."""
    rot = rotation_matrix(y[6], y[7], y[8], y[9])
    u, v, w = y[VEL_U], y[VEL_V], y[VEL_W]
    y[VEL_U] = rot[0] * u + rot[1] * v + rot[2] * w
    y[VEL_V] = rot[3] * u + rot[4] * v + rot[5] * w
    y[VEL_W] = rot[6] * u + rot[7] * v + rot[8] * w
    y[QUAT_0] = 1.0
    for i in range(QUAT_0 + 1, N_STATES):
        y[i] = 0.0


@kernel()
def trimmed_follows(t, y, prm, bank, phase):
    """Whether the trimmed point mass's body still follows its air-relative velocity
    (:func:`follows`, the test :func:`trim_angle` makes) at time ``t``, state ``y``."""
    _, _, _, speed, mach, qbar, _ = condition(y, IDENTITY, prm, bank, True)
    return speed > 0.0 and _following(t, y, speed, mach, qbar, prm, bank, phase)[0]


@kernel()
def to_rigid(y, prm, bank, an, ae, ad):
    """Turn the trimmed point mass's state ``y`` back into a 6-DOF state where its body stops
    following its velocity: the body axis along the air-relative velocity (no roll; the trim
    angle, first order in the small ratio :func:`follows` bounds, is left out), the velocity in
    body axes, and the body turning with its air-relative velocity's direction,
    omega = v x dv/dt / |v|^2 (``an, ae, ad`` the NED acceleration [m/s^2]; the wind's change
    along the path from its profile over +-1 m of height)."""
    vn, ve, vd, speed, _, _, _ = condition(y, IDENTITY, prm, bank, True)
    heading = math.atan2(ve, vn)
    pitch = math.atan2(-vd, math.sqrt(vn * vn + ve * ve))
    q0, q1, q2, q3 = from_euler(heading, pitch, 0.0)
    rot = rotation_matrix(q0, q1, q2, q3)
    wn, we, wd = 0.0, 0.0, 0.0
    if speed > 0.0:
        altitude = -y[POS_D]
        up_n, up_e = wind(altitude + 1.0, prm, bank)
        down_n, down_e = wind(altitude - 1.0, prm, bank)
        climb = -y[VEL_W]  # [m/s]: the wind seen changes at dW/dh climb
        an -= 0.5 * (up_n - down_n) * climb
        ae -= 0.5 * (up_e - down_e) * climb
        s2 = speed * speed
        wn = (ve * ad - vd * ae) / s2
        we = (vd * an - vn * ad) / s2
        wd = (vn * ae - ve * an) / s2
    gn, ge, gd = y[VEL_U], y[VEL_V], y[VEL_W]
    y[VEL_U] = rot[0] * gn + rot[3] * ge + rot[6] * gd
    y[VEL_V] = rot[1] * gn + rot[4] * ge + rot[7] * gd
    y[VEL_W] = rot[2] * gn + rot[5] * ge + rot[8] * gd
    y[QUAT_0], y[QUAT_0 + 1], y[QUAT_0 + 2], y[QUAT_0 + 3] = q0, q1, q2, q3
    y[RATE_P] = rot[0] * wn + rot[3] * we + rot[6] * wd
    y[RATE_Q] = rot[1] * wn + rot[4] * we + rot[7] * wd
    y[RATE_R] = rot[2] * wn + rot[5] * we + rot[8] * wd


@kernel()
def trim_angle(t, speed, mach, qbar, rho, ed, along, g, prm, bank):
    """``(alpha, q S C_N_alpha)``: the quasi-steady trim angle of attack [rad] of a body that
    turns with its air-relative velocity (positive: the nose above it), and the normal force's
    slope [N/rad] (the thrust's, T, adds to it across the velocity). ``ed`` is the velocity's
    down component over its magnitude, ``along`` the acceleration along it less gravity's
    [m/s^2], ``g`` gravity [m/s^2].

    Gravity turns the velocity at Omega = g cos(gamma) / V; the body follows it when the
    restoring moment K alpha (K = q S C_N_alpha x_cp) balances the damping moment and the
    inertia of that turn: K alpha = I_yy dOmega/dt - D Omega (D = rho V S d^2 C_mq / 4), with
    dOmega/dt = -Omega (V' + g ed) / V. Zero where the body does not follow the velocity
    (:func:`follows`)."""
    m = mass(t, prm, bank)
    cna = prm[CNA_SCALE] * tables.interpolate(bank, prm[CNA_TABLE], 0, mach)
    qsn = qbar * prm[REF_AREA] * cna
    stiffness = qsn * stability.moment_arm(m, mach, prm, bank)
    i_yy = stability.inertia(m, prm)[1]
    if not stiffness > 0.0 or speed <= 0.0:
        return 0.0, 0.0
    if not follows(math.sqrt(stiffness / i_yy), speed, along, g):
        return 0.0, 0.0
    omega = g * math.sqrt(max(0.0, 1.0 - ed * ed)) / speed
    d = prm[DIAMETER]
    damping = 0.25 * rho * speed * prm[REF_AREA] * d * d * prm[PITCH_DAMPING]
    rate = -omega * (along + 2.0 * g * ed) / speed
    return (i_yy * rate - damping * omega) / stiffness, qsn


@kernel()
def trimmed_rhs(t, y, prm, bank, phase, out):
    """dy/dt of the trimmed point mass into ``out``: thrust and the axial drag q S C_d(M)
    along the air-relative velocity, the trim angle's normal force (:func:`trim_angle`)
    across it in the plane of gravity, gravity, the round Earth's terms. Returns the sensed
    acceleration [m/s^2] in NED."""
    vn, ve, vd, speed, mach, qbar, rho = condition(y, IDENTITY, prm, bank, True)
    burning = (phase & PH_BURNING) != 0
    m = mass(t, prm, bank)
    g = gravity(-y[POS_D], prm)
    fn, fe, fd = 0.0, 0.0, 0.0
    if speed > 0.0:
        thrust = thrust_at_altitude(t, -y[POS_D], prm, bank) if burning else 0.0
        drag = qbar * prm[REF_AREA] * aerodynamics.drag_coefficient(mach, burning, prm, bank)
        en, ee, ed = vn / speed, ve / speed, vd / speed
        fn, fe, fd = (thrust - drag) * en, (thrust - drag) * ee, (thrust - drag) * ed
        alpha, qsn = trim_angle(t, speed, mach, qbar, rho, ed, (thrust - drag) / m, g,
                                prm, bank)
        across = math.sqrt(max(0.0, 1.0 - ed * ed))
        if alpha != 0.0 and across > 0.0:
            # "up" across the velocity: -(gravity's part across it) / its magnitude
            normal = (qsn + thrust) * alpha / across
            fn += normal * ed * en
            fe += normal * ed * ee
            fd -= normal * (1.0 - ed * ed)
    out[POS_N] = y[VEL_U]
    out[POS_E] = y[VEL_V]
    out[POS_D] = y[VEL_W]
    out[VEL_U] = fn / m
    out[VEL_V] = fe / m
    out[VEL_W] = fd / m + g
    if prm[EARTH_RADIUS_PAD] > 0.0:
        earth.point_mass_terms(y, prm, out)
    for i in range(QUAT_0, N_STATES):
        out[i] = 0.0
    return fn / m, fe / m, fd / m
