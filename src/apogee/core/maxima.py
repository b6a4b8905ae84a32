"""The summary's maxima inside a step (numba kernels): speed, Mach, dynamic pressure and the
total angle of attack from the step's dense output, and the sensed acceleration from the
right-hand side there.

A flight's maxima are the flight's, not its step ends': a peak between two accepted points
(thrust tapering to zero, a corner of Mach at an atmosphere layer boundary, drag rising faster
than the mass falls) is found from the step's ends and a few samples of its interpolant, and
refined by a golden-section search on it.
"""

from __future__ import annotations

import math

from numba import njit

from apogee.core import integrator
from apogee.core.dynamics import derivatives
from apogee.core.flight_condition import condition, total_angle_of_attack
from apogee.core.jit import kernel
from apogee.core.layout import VEL_U, VEL_V, VEL_W
from apogee.core.quaternion import rotation_matrix


@kernel()
def figures(y, prm, bank):
    """``(ground speed [m/s], Mach, dynamic pressure [Pa], total angle of attack [rad])`` of
    the 6-DOF state ``y``, the air-relative ones from :func:`condition`."""
    rot = rotation_matrix(y[6], y[7], y[8], y[9])
    ua, va, wa, airspeed, mach, qbar, rho = condition(y, rot, prm, bank, False)
    return (math.sqrt(y[VEL_U] ** 2 + y[VEL_V] ** 2 + y[VEL_W] ** 2), mach, qbar,
            total_angle_of_attack(ua, va, wa))


@kernel()
def figure(which, y, prm, bank):
    """Figure ``which`` of :func:`figures` alone, the same number, without the others (the
    angle of attack's ``atan2`` is a twentieth of a flight's time)."""
    if which == 0:
        return math.sqrt(y[VEL_U] ** 2 + y[VEL_V] ** 2 + y[VEL_W] ** 2)
    rot = rotation_matrix(y[6], y[7], y[8], y[9])
    ua, va, wa, airspeed, mach, qbar, rho = condition(y, rot, prm, bank, False)
    if which == 1:
        return mach
    if which == 2:
        return qbar
    return total_angle_of_attack(ua, va, wa)


@kernel()
def mach_and_q(y, prm, bank):
    """``(Mach, dynamic pressure [Pa])``: figures 1 and 2 of :func:`figures` alone."""
    rot = rotation_matrix(y[6], y[7], y[8], y[9])
    mach, qbar = condition(y, rot, prm, bank, False)[4:6]
    return mach, qbar


#: Golden-section iterations refining a peak found inside a step: they shrink its bracket (half
#: the step) to 0.618**16 = 5e-4 of it, so the value is exact to ~1e-7 of its curvature.
PEAK_ITERATIONS = 16
_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


#: :func:`value` of the sensed acceleration (0-3 are the figures of :func:`figures`).
ACCELERATION = 4


@kernel()
def value(which, theta, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses):
    """Figure ``which`` of the step's dense output at ``theta``: a figure of :func:`figures`,
    or (``ACCELERATION``) the sensed acceleration [m/s^2] (``scratch`` takes the derivative;
    ``point_masses`` as :func:`apogee.core.dynamics.derivatives`)."""
    integrator.dense_point(theta, h, y, k, ytmp)
    if which == ACCELERATION:
        return integrator.norm(derivatives(t + theta * h, ytmp, prm, bank, phase, scratch,
                                           point_masses))
    return figure(which, ytmp, prm, bank)


@kernel(inline="always")
def peak(which, lo, hi, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses):
    """The largest value of figure ``which`` (see :func:`value`) of the step's dense output
    on ``[lo, hi]`` (fractions of the step), by golden-section search."""
    return peak_at(which, lo, hi, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses)[0]


@kernel()
def peak_at(which, lo, hi, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses):
    """``(value, theta)``: :func:`peak` and where it lies (a fraction of the step)."""
    a, b = lo, hi
    c = b - _GOLDEN * (b - a)
    d = a + _GOLDEN * (b - a)
    fc = value(which, c, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses)
    fd = value(which, d, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses)
    for _ in range(PEAK_ITERATIONS):
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - _GOLDEN * (b - a)
            fc = value(which, c, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses)
        else:
            a, c, fc = c, d, fd
            d = a + _GOLDEN * (b - a)
            fd = value(which, d, t, h, y, k, prm, bank, phase, ytmp, scratch, point_masses)
    if fc >= fd:
        return fc, c
    return fd, d


#: Mach and q are sampled inside a step only while one of its ends is at least this fraction of
#: the running maximum (near a peak): an accepted step's dense output cannot hold a bump of
#: a factor two between its ends.
NEAR_PEAK = 0.5
#: Where Mach and q are sampled inside a step (fractions of it). The two next to the ends give
#: the slope's sign there: a peak (a corner at an atmosphere layer boundary included) closer
#: than 1e-4 of the step to one of its ends is taken at that end.
SAMPLES = (1e-4, 0.25, 0.5, 0.75, 1.0 - 1e-4)
#: The samples next to the step's ends, which give the slopes' signs there.
EDGE = SAMPLES[0]


@kernel(inline="always")
def step_maxima(h, y, ynew, k, prm, bank, ytmp, start, end, maxima, point_masses):
    """The running ``maxima`` (speed, Mach, q) updated with a step's ends and its inside, and
    where in the step (a fraction of it; -1: not in this step) the running maximum of q now
    lies.

    The speed peaks inside the step when it rises at the start and falls at the end (its slope
    v . dv/dt comes with the stages: the rotation's part of dv/dt is normal to v). Mach and q
    (which depend on the air, and have corners at the atmosphere's layer boundaries) are
    sampled at every one of :data:`SAMPLES` near a peak (:data:`NEAR_PEAK`): a corner at a layer
    boundary inside a long coast step can make Mach fall at the step's start and end with a
    peak between them, which the slopes at the ends cannot see. A sample above both ends (a
    peak inside the step) is refined by :func:`peak` around it."""
    speed = max(maxima[0], end[0])
    up = y[VEL_U] * k[0, VEL_U] + y[VEL_V] * k[0, VEL_V] + y[VEL_W] * k[0, VEL_W]
    down = ynew[VEL_U] * k[6, VEL_U] + ynew[VEL_V] * k[6, VEL_V] + ynew[VEL_W] * k[6, VEL_W]
    if up > 0.0 and down < 0.0:
        speed = max(speed, peak(0, 0.0, 1.0, 0.0, h, y, k, prm, bank, 0, ytmp, ytmp,
                                point_masses))
    mach = max(maxima[1], end[1])
    q = max(maxima[2], end[2])
    q_at = 1.0 if end[2] > maxima[2] else -1.0
    if max(start[1], end[1]) >= NEAR_PEAK * maxima[1] or \
            max(start[2], end[2]) >= NEAR_PEAK * maxima[2]:
        best_mach, at_mach = max(start[1], end[1]), -1.0
        best_q, at_q = max(start[2], end[2]), -1.0
        for theta in SAMPLES:  # every sample: Mach and q have corners inside a step
            integrator.dense_point(theta, h, y, k, ytmp)
            f_mach, f_q = mach_and_q(ytmp, prm, bank)
            if f_mach > best_mach:
                best_mach, at_mach = f_mach, theta
            if f_q > best_q:
                best_q, at_q = f_q, theta
        mach = _refined(1, at_mach, best_mach, h, y, k, prm, bank, ytmp, point_masses, mach)[0]
        inside, where = _refined(2, at_q, best_q, h, y, k, prm, bank, ytmp, point_masses, q)
        if where >= 0.0:
            q, q_at = inside, where
    return speed, mach, q, q_at


#: :func:`figures`' index of the total angle of attack.
ANGLE_OF_ATTACK = 3


@kernel(inline="always")
def step_peak(j, h, y, k, prm, bank, ytmp, start, end, running, point_masses):
    """``(maximum, where)``: the ``running`` maximum of figure ``j`` of :func:`figures` updated
    with a step's ends ``start`` and ``end`` and its inside (``where`` as :func:`_refined`'s).

    Near a peak (:data:`NEAR_PEAK`) the figure is sampled next to the step's ends (:data:`EDGE`);
    only where it rises at the start and falls at the end does a peak lie inside (an angle of
    attack oscillating about the flight path peaks between step ends), and only then is it
    sampled inside at :data:`SAMPLES`; a sample above both ends is refined by :func:`peak`
    around it."""
    best, at = max(start, end), -1.0
    if best >= NEAR_PEAK * running:
        integrator.dense_point(EDGE, h, y, k, ytmp)
        first = figure(j, ytmp, prm, bank)
        integrator.dense_point(1.0 - EDGE, h, y, k, ytmp)
        last = figure(j, ytmp, prm, bank)
        if first > best:
            best, at = first, EDGE
        if last > best:
            best, at = last, 1.0 - EDGE
        if first > start and last > end:  # rising, then falling: a peak inside
            for theta in SAMPLES[1:-1]:
                integrator.dense_point(theta, h, y, k, ytmp)
                f = figure(j, ytmp, prm, bank)
                if f > best:
                    best, at = f, theta
    return _refined(j, at, best, h, y, k, prm, bank, ytmp, point_masses, max(running, start, end))


@njit(cache=True, error_model="numpy", inline="always")
def _refined(j, theta, best, h, y, k, prm, bank, ytmp, point_masses, running):
    """``(maximum, where)``: the ``running`` maximum of figure ``j`` given its ``best`` sample,
    at ``theta`` (< 0: at an end of the step); a new maximum inside the step is refined
    around ``theta``, and ``where`` is its place in the step (-1: no new one inside)."""
    if theta < 0.0 or best <= running:
        return running, -1.0
    lo, hi = max(0.0, theta - 0.25), min(1.0, theta + 0.25)
    value, at = peak_at(j, lo, hi, 0.0, h, y, k, prm, bank, 0, ytmp, ytmp, point_masses)
    if value > best:
        return value, at
    return best, theta
