"""The rocket's 6-DOF flight from lift-off to its end (numba kernels).

One step of the ascent is: the time events that may end it (:func:`time_mark`), the
integrator's accepted step (:func:`integrator.advance`), a kink of a Mach table inside it
(:func:`land_mach_node`), the root events inside it (:func:`detect`: rail exit, a stop on the
rail, the highest point, ground contact), the step shortened to its event (:func:`take_located`),
the maxima of the step (:func:`update_maxima`), the event applied (:func:`apply_event`: a stop
or release on the rail, burnout, rail exit, the apogee or the ground reached), the energy test
that confirms the apogee (:func:`confirm_apogee`), and the flight's end (:func:`finish`: at the
apogee, at impact, or at deployment under a canopy).

Everything the ascent carries from one step to the next is in one running-state array
(:func:`running_state`, its slots below); ``out`` is the flight's summary row
(:mod:`apogee.core.layout`). The parts of a step are inlined into :func:`ascend` (numba IR):
as separate compiled calls, passing their arrays (each call counts references to every array
it is given) made flights 28-35 % slower.
"""

from __future__ import annotations

import math

import numpy as np

from apogee.core import events, integrator, maxima, roll, stability, trim
from apogee.core.dynamics import derivatives
from apogee.core.environment import potential
from apogee.core.jit import kernel
from apogee.core.layout import (
    APOGEE, APOGEE_EAST, APOGEE_NORTH, BURN_TIME, BURNOUT_ALTITUDE, BURNOUT_SPEED,
    BURNOUT_TIME, CNA_TABLE, DEPLOY_ALTITUDE, DEPLOY_DELAY, DEPLOY_TIME, DROGUE_DRAG_AREA,
    EVENT_NOT_LOCATED, GROUND_CONTACT, IMPACT_EAST, IMPACT_NORTH, IMPACT_SPEED, IMPACT_TIME,
    LIFT_COEFFICIENT, MAIN_DRAG_AREA, MAX_ACCELERATION, MAX_ANGLE_OF_ATTACK,
    MAX_DYNAMIC_PRESSURE, MAX_DYNAMIC_PRESSURE_MACH, MAX_DYNAMIC_PRESSURE_TIME, MAX_MACH,
    MAX_SPEED, MAX_TIME, N_STATES, OK, OPT_FIRST_STEP, OPT_MAX_STEP, OPT_MAX_TIME,
    OPT_STOP_AT, PH_BURNING, PH_HELD, PH_RAIL, PH_TRIMMED, POS_D, POS_E, POS_N, QUAT_0,
    RAIL_EXIT_SPEED, RAIL_EXIT_TIME, RAIL_LENGTH, RAIL_NOT_CLEARED, RAIL_TRAVEL, RATE_P,
    SPEED_AT_APOGEE, STOP_IMPACT, TIME_TO_APOGEE, TRIM_TIME, VEL_U, VEL_V, VEL_W)
from apogee.core.propulsion import release_time
from apogee.core.quaternion import rotation_matrix

# --- running state of the ascent (one float64 array; flags are 0.0 / 1.0) --------------------
TIME = 0           # [s] the last accepted point
STEP = 1           # [s] the next step's length
PHASE = 2          # flight phase bits (layout.PH_*), an integer held as a float
TOP = 3            # [m] the running maximum of altitude
CONFIRMED = 4      # the running maximum is the apogee
REPORTED = 5       # the apogee has been written to the summary
COAST_TOP = 6      # a maximum after burnout has been passed (what avionics take for apogee)
DEPLOY_AT = 7      # [s] when the recovery system deploys; inf: not yet known
RELEASE_AT = 8     # [s] when a rocket stopped on its rail is lifted again; -1: not held
MACH = 9           # [1] Mach at the last accepted point
ACC_START = 10     # [m/s^2] sensed acceleration at the start of the next step
MAX_ACC = 11       # [m/s^2] running maxima
MAX_SPEED_SO_FAR = 12
MAX_MACH_SO_FAR = 13
MAX_Q = 14
MAX_AOA = 15
START = 16         # 4 slots: maxima.figures of the last accepted point
DEPLOYED = 20      # the flight ended at deployment (``y`` is then a point mass)
KINKED = 21        # a Mach table's kinks are landed (events.has_mach_tables)
LIFT_FREE = 22     # no normal force and no lift: the first maximum after burnout is the apogee
RECOVERY = 23      # flying to impact with a canopy: deploy at apogee + delay
TO_IMPACT = 24     # flying to impact (not stopping at the apogee)
Q_TIME = 25        # [s] when the dynamic pressure is largest (the running maximum MAX_Q)
Q_MACH = 26        # [1] the Mach number there
ROLL_MEMORY = 27   # 3 slots: time, |p| / omega_n at the last point, q of the kept resonance
TRIMMABLE = 30     # the fast model may take the flight on once its attitude settles (core/trim)
RETRIM = 31        # the 6-DOF took a trimmed flight back: the fast model may again past the apogee
N_RUNNING = 32

NO_PHASE = 0       # no phase bit set: a free 6-DOF flight after burnout
#: [s] the longest first step of the 6-DOF where it takes a trimmed flight back: the trimmed
#: flight's steps are seconds long, the pitch mode's a fraction of its period.
RIGID_FIRST_STEP = 0.1


@kernel(inline="always")
def running_state(t, y, prm, bank, opts, rail, k, point_masses):
    """The running state at lift-off (``t`` [s], state ``y``); ``k[0]`` gets f(t, y)."""
    run = np.zeros(N_RUNNING)
    run[TIME] = t
    run[STEP] = opts[OPT_FIRST_STEP]
    run[PHASE] = PH_BURNING | rail
    run[DEPLOY_AT] = np.inf
    run[RELEASE_AT] = -1.0
    run[TO_IMPACT] = opts[OPT_STOP_AT] == STOP_IMPACT
    run[Q_TIME] = t
    run[ROLL_MEMORY + 1] = np.nan
    if point_masses is not None:  # none: the rigid body alone (dynamics.derivatives)
        run[RECOVERY] = run[TO_IMPACT] != 0.0 and (prm[DROGUE_DRAG_AREA] > 0.0
                                                   or prm[MAIN_DRAG_AREA] > 0.0)
        run[TRIMMABLE] = trim.applies(prm, opts)
    run[LIFT_FREE] = lift_free(prm)
    run[KINKED] = events.has_mach_tables(prm, bank)
    run[MAX_ACC] = segment_start(run, t, y, prm, bank, PH_BURNING | rail, k, point_masses)
    return run


@kernel(inline="always")
def lift_free(prm):
    """No normal force and no lift: the first maximum after burnout is the apogee."""
    return prm[CNA_TABLE] < 0.0 and prm[LIFT_COEFFICIENT] == 0.0


@kernel(inline="always")
def segment_start(run, t, y, prm, bank, phase, k, point_masses):
    """Where the flight's equations change at ``t`` (lift-off, the fast model's switch either
    way): ``k[0]`` = f(t, y) in ``phase``, the acceleration and the in-step maxima's figures
    start again from there. Returns the acceleration [m/s^2]."""
    acc = integrator.norm(derivatives(t, y, prm, bank, phase, k[0], point_masses))
    run[ACC_START] = acc
    start = maxima.figures(y, prm, bank)
    for i in range(4):
        run[START + i] = start[i]
    return acc


@kernel(inline="always")
def ascend(run, y, prm, bank, opts, atol, out, counts, ws, record, rec, n_rec, point_masses):
    """Fly the ascent from the running state ``run`` to its end: the apogee (stopping there),
    deployment (``y`` is then the deployment state, a point mass), impact or a failure.
    ``ws`` holds the flight's scratch arrays (stages, locator stages, three states), ``rec``
    the time-series buffers, written from step ``n_rec`` on when ``record``. Returns
    ``(status, n_rec)``; the time reached is ``run[TIME]``."""
    status = OK
    stability.start(run[TIME], prm, bank, out)
    roll.start(y, out)
    k, kl, ytmp, ynew, yloc = ws  # once: unpacking a tuple of arrays counts references
    while True:
        status, n_rec, done = ascent_step(run, y, prm, bank, opts, atol, out, counts, k, kl,
                                          ytmp, ynew, yloc, record, rec, n_rec, point_masses)
        if done:
            break
    out[MAX_SPEED] = run[MAX_SPEED_SO_FAR]
    out[MAX_MACH] = run[MAX_MACH_SO_FAR]
    out[MAX_DYNAMIC_PRESSURE] = run[MAX_Q]
    out[MAX_DYNAMIC_PRESSURE_TIME] = run[Q_TIME]
    out[MAX_DYNAMIC_PRESSURE_MACH] = run[Q_MACH]
    out[MAX_ACCELERATION] = run[MAX_ACC]
    out[MAX_ANGLE_OF_ATTACK] = run[MAX_AOA]
    roll.finish(out)
    return status, n_rec


@kernel(inline="always")
def ascent_step(run, y, prm, bank, opts, atol, out, counts, k, kl, ytmp, ynew, yloc, record,
                rec, n_rec, point_masses):
    """One accepted step of the ascent, with its events (``k``, ``kl``: the step's and the
    locator's stages; ``ytmp``, ``ynew``, ``yloc``: scratch, end and located states). Returns
    ``(status, n_rec, done)``."""
    t = run[TIME]
    if t >= opts[OPT_MAX_TIME]:
        return MAX_TIME, n_rec, True
    phase = int(run[PHASE])
    burning = (phase & PH_BURNING) != 0
    limit, t_mark, on_mark = time_mark(run, t, prm, bank, opts)
    h, err, status, ax, ay, az, inner = integrator.advance(t, y, limit, prm, bank, phase, opts,
                                                           atol, k, ytmp, ynew, counts,
                                                           point_masses)
    if status != OK:
        return status, n_rec, True
    on_mark = on_mark and h == limit
    end = maxima.figures(ynew, prm, bank)
    accepted = h  # the step the controller accepted, before an event shortens it
    node = np.nan
    if run[KINKED] != 0.0 and not (phase & (PH_RAIL | PH_TRIMMED)):
        node, c, located, converged = land_mach_node(run, t, y, h, end[1], burning, prm, bank,
                                                     phase, k, kl, ytmp, yloc, point_masses)
        if not converged:
            return EVENT_NOT_LOCATED, n_rec, True
        if node == node:
            on_mark = on_mark and c == h
            h, inner = c, located
            ax, ay, az, end = take_located(t, h, prm, bank, phase, k, kl, ynew, yloc,
                                           point_masses)
    event, g_end, span, c, located, stop, converged = detect(run, t, y, h, prm, bank, phase,
                                                            burning, out, k, kl, ytmp, ynew,
                                                            yloc, point_masses)
    if event == events.EV_RAIL or event == events.EV_GROUND or event == events.EV_HOLD:
        integrator.copy_into(k[0], kl[0])
        c, located, converged = events.locate(event, t, y, span, g_end, prm, bank, phase, kl,
                                              ytmp, yloc, 0.0, point_masses)
    if not converged:
        return EVENT_NOT_LOCATED, n_rec, True
    if event != events.EV_NONE:  # the step ends at the event: its stages are the locator's
        on_mark = on_mark and c == h
        h, inner = c, located
        ax, ay, az, end = take_located(t, h, prm, bank, phase, k, kl, ynew, yloc,
                                       point_masses)
    if record:
        n_rec = record_step(n_rec, t, h, y, k, phase, rec)
    update_maxima(run, t, h, y, prm, bank, phase, k, kl, ytmp, ynew, ax, ay, az, inner, end,
                  point_masses)
    if node == node and event == events.EV_NONE:
        run[MACH] = node  # landed (to the locator's tolerance): the next step starts past it
    t = t_mark if on_mark else t + h
    integrator.copy_into(ynew, y)
    _normalise_quaternion(y)
    integrator.copy_into(k[6], k[0])
    run[TIME] = t
    counts[0] += 1
    status, done = apply_event(run, event, on_mark, stop, burning, y, prm, bank, out, k,
                               point_masses)
    if done:
        return status, n_rec, True
    confirm_apogee(run, y, k, prm)
    if finish(run, event, y, prm, out):
        return OK, n_rec, True
    if point_masses is not None:
        phase = int(run[PHASE])
        if run[RETRIM] != 0.0 and run[CONFIRMED] != 0.0:  # past the apogee: settled again
            run[TRIMMABLE], run[RETRIM] = 1.0, 0.0
        if run[TRIMMABLE] != 0.0 and trim.settled(t, y, prm, bank, phase):
            take_trimmed(run, y, prm, bank, out, k, point_masses)
        elif (phase & PH_TRIMMED and run[TO_IMPACT] != 0.0
              and not trim.trimmed_follows(t, y, prm, bank, phase)):
            take_rigid(run, y, prm, bank, k, point_masses)
            run[STEP] = min(h, RIGID_FIRST_STEP)
            return OK, n_rec, False
    # After a Mach node the next step grows from the accepted one (its error is err), not
    # from the part of it before the node, which may be arbitrarily short.
    run[STEP] = (accepted if node == node else h) * integrator.growth(err)
    return OK, n_rec, False


@kernel(inline="always")
def time_mark(run, t, prm, bank, opts):
    """The next step's length limit, the time event that may end it (the next thrust node,
    burnout, deployment, a release from the rail; inf: none) and whether it reaches that
    event: ``(limit, t_mark, on_mark)``."""
    phase = int(run[PHASE])
    limit = min(run[STEP], opts[OPT_MAX_STEP])
    t_mark = np.inf
    if phase & PH_BURNING:
        t_mark = min(events.next_thrust_node(t, prm, bank), prm[BURN_TIME])
    if run[DEPLOY_AT] < t_mark:
        t_mark = run[DEPLOY_AT]
    if phase & PH_HELD and 0.0 < run[RELEASE_AT] < t_mark:
        t_mark = run[RELEASE_AT]
    on_mark = t + limit >= t_mark - events.MARK_TOLERANCE * (1.0 + abs(t_mark))
    if on_mark:
        limit = t_mark - t
    return limit, t_mark, on_mark


@kernel(inline="always")
def land_mach_node(run, t, y, h, mach_end, burning, prm, bank, phase, k, kl, ytmp, yloc,
                   point_masses):
    """A node of the Mach tables (a kink of a coefficient) inside the step from Mach
    ``run[MACH]`` to ``mach_end``: the step is located on it (``kl`` and ``yloc`` hold the
    shortened step). Returns ``(node, step, inner, converged)``, the node NaN if none."""
    node = events.mach_node(run[MACH], mach_end, burning, prm, bank)
    if node != node:
        return node, h, 0.0, True
    integrator.copy_into(k[0], kl[0])
    c, inner, converged = events.locate(events.EV_MACH, t, y, h, mach_end - node, prm, bank,
                                        phase, kl, ytmp, yloc, node, point_masses)
    return node, c, inner, converged


@kernel(inline="always")
def take_located(t, h, prm, bank, phase, k, kl, ynew, yloc, point_masses):
    """Make the located step (``yloc``, stages ``kl``, length ``h``) the step taken: its end
    state, its stages and f at its end. Returns ``(ax, ay, az, figures)`` at its end."""
    integrator.copy_into(yloc, ynew)
    a6 = derivatives(t + h, ynew, prm, bank, phase, kl[6], point_masses)
    for j in range(integrator.N_STAGES):
        integrator.copy_into(kl[j], k[j])
    return a6[0], a6[1], a6[2], maxima.figures(ynew, prm, bank)


@kernel(inline="always")
def detect(run, t, y, h, prm, bank, phase, burning, out, k, kl, ytmp, ynew, yloc, point_masses):
    """The root events inside the step from (t, y) to ``ynew``: rail exit, a stop on the rail,
    the rail not cleared (``stop``), the highest point (located here: a new running maximum is
    kept, the step ends there when that is the apogee or the deployment), ground contact, and
    a lowest point below the pad. Returns ``(event, g_end, span, step, inner, stop,
    converged)``: the event, its function's value at the end of ``span`` (the part of the
    step where it is located), and the located step and its interior acceleration where this
    function located it already."""
    event = events.EV_NONE
    g_end = 0.0
    c = h
    located = 0.0
    stop = False
    converged = True
    span = h
    if phase & PH_RAIL:
        g_end = events.event_value(events.EV_RAIL, ynew, prm, bank, phase, 0.0)
        if g_end >= 0.0:
            event = events.EV_RAIL
        elif not burning and ynew[VEL_U] <= 0.0:
            out[RAIL_TRAVEL] = math.sqrt(ynew[POS_N] ** 2 + ynew[POS_E] ** 2 + ynew[POS_D] ** 2)
            stop = True
        elif ynew[VEL_U] < 0.0 < y[VEL_U]:  # the rail holds it: it stops, never slides back
            event = events.EV_HOLD
            g_end = ynew[VEL_U]
        return event, g_end, span, c, located, stop, converged
    vd0, vd1 = k[0, POS_D], k[6, POS_D]
    if run[CONFIRMED] == 0.0 and vd0 < 0.0 <= vd1:  # a highest point inside this step
        integrator.copy_into(k[0], kl[0])
        c, located, converged = events.locate(events.EV_TOP, t, y, h, vd1, prm, bank, phase,
                                              kl, ytmp, yloc, 0.0, point_masses)
        if -yloc[POS_D] > run[TOP]:
            run[TOP] = keep_top(out, t + c, yloc)
            stability.track(t + c, maxima.figure(1, yloc, prm, bank), prm, bank, out)
        if not burning:
            run[COAST_TOP] = 1.0
            if run[LIFT_FREE] != 0.0 or run[RECOVERY] != 0.0:  # the apogee, or deployment
                event = events.EV_TOP
                g_end = vd1
    if event == events.EV_NONE and ynew[POS_D] > 0.0 and vd1 > 0.0:
        event = events.EV_GROUND
        g_end = -ynew[POS_D]
    elif event == events.EV_NONE and vd0 > 0.0 > vd1:  # a lowest point inside this step
        integrator.copy_into(k[0], kl[0])
        c, located, converged = events.locate(events.EV_TOP, t, y, h, vd1, prm, bank, phase,
                                              kl, ytmp, yloc, 0.0, point_masses)
        if yloc[POS_D] > 0.0:  # below the pad there: it touched the ground before
            event = events.EV_GROUND
            span = c
            g_end = -yloc[POS_D]
    return event, g_end, span, c, located, stop, converged


@kernel(inline="always")
def update_maxima(run, t, h, y, prm, bank, phase, k, kl, ytmp, ynew, ax, ay, az, inner, end,
                  point_masses):
    """The running maxima with the step taken from (t, y) (length ``h``, end figures ``end``,
    sensed acceleration (ax, ay, az) at its end, ``inner`` the largest of its interior
    stages): speed, Mach and q inside it (:func:`maxima.step_maxima`) and the time and Mach
    of the largest q, the acceleration, and the total angle of attack inside it while burning
    off the rail (:func:`maxima.step_peak`)."""
    start = (run[START], run[START + 1], run[START + 2], run[START + 3])
    speed, mach, q, q_at = maxima.step_maxima(h, y, ynew, k, prm, bank, ytmp, start, end,
                                              (run[MAX_SPEED_SO_FAR], run[MAX_MACH_SO_FAR],
                                               run[MAX_Q]), point_masses)
    run[MAX_SPEED_SO_FAR], run[MAX_MACH_SO_FAR], run[MAX_Q] = speed, mach, q
    if q_at >= 0.0:  # a new largest q in this step: where (its Mach at the end is known)
        run[Q_TIME] = t + q_at * h
        run[Q_MACH] = end[1] if q_at == 1.0 else maxima.value(1, q_at, t, h, y, k, prm, bank,
                                                              phase, ytmp, kl[1], point_masses)
    for i in range(4):
        run[START + i] = end[i]
    acc_start, max_acc = run[ACC_START], run[MAX_ACC]
    acc_end = math.sqrt(ax * ax + ay * ay + az * az)
    if inner > max(acc_start, acc_end, max_acc):  # an interior stage beat the maximum
        max_acc = max(max_acc, maxima.peak(maxima.ACCELERATION, 0.0, 1.0, t, h, y, k, prm,
                                           bank, phase, ytmp, kl[1], point_masses))
    elif acc_start >= max_acc and acc_end < acc_start:  # the maximum so far at the start,
        # falling across the step: the peak may lie just after the start, before the first
        # interior stage (at a fifth of the step)
        max_acc = max(max_acc, maxima.peak(maxima.ACCELERATION, 0.0, 0.25, t, h, y, k, prm,
                                           bank, phase, ytmp, kl[1], point_masses))
    run[MAX_ACC] = max(max_acc, acc_end)
    run[ACC_START] = acc_end
    run[MACH] = end[1]
    if (phase & PH_BURNING) and not (phase & (PH_RAIL | PH_TRIMMED)):
        run[MAX_AOA] = maxima.step_peak(maxima.ANGLE_OF_ATTACK, h, y, k, prm, bank, ytmp,
                                        start[maxima.ANGLE_OF_ATTACK],
                                        end[maxima.ANGLE_OF_ATTACK], run[MAX_AOA],
                                        point_masses)[0]


@kernel(inline="always")
def apply_event(run, event, on_mark, stop, burning, y, prm, bank, out, k, point_masses):
    """After the step (now at ``run[TIME]``, state ``y``, ``k[0]`` = f there): a stop on the
    rail or a release from it, the running maximum, the rail not cleared, burnout, rail exit,
    the apogee or the ground reached. Returns ``(status, done)``."""
    t = run[TIME]
    phase = int(run[PHASE])
    if event == events.EV_HOLD:  # stopped on the rail: held until the thrust lifts it again
        y[VEL_U] = 0.0
        run[RELEASE_AT] = release_time(t, prm, bank)
        phase |= PH_HELD
        run[ACC_START] = integrator.norm(derivatives(t, y, prm, bank, phase, k[0], point_masses))
    elif phase & PH_HELD and on_mark and t == run[RELEASE_AT]:
        phase &= ~PH_HELD
        run[ACC_START] = integrator.norm(derivatives(t, y, prm, bank, phase, k[0], point_masses))
    run[PHASE] = phase
    altitude = -y[POS_D]
    if altitude > run[TOP] and run[CONFIRMED] == 0.0:
        run[TOP] = keep_top(out, t, y)
        stability.track(t, run[MACH], prm, bank, out)  # the margin over the ascent
        roll.track(t, y, run[START + 1], run[START + 2], prm, bank, run, ROLL_MEMORY, out)
    if stop:
        return RAIL_NOT_CLEARED, True
    if on_mark and burning and t == prm[BURN_TIME]:
        phase &= ~(PH_BURNING | PH_HELD)
        run[PHASE] = phase
        out[BURNOUT_TIME] = t
        out[BURNOUT_ALTITUDE] = altitude
        out[BURNOUT_SPEED] = math.sqrt(y[VEL_U] ** 2 + y[VEL_V] ** 2 + y[VEL_W] ** 2)
        # drag alone, after
        acc = integrator.norm(derivatives(t, y, prm, bank, phase, k[0], point_masses))
        run[ACC_START] = acc
        run[MAX_ACC] = max(run[MAX_ACC], acc)
        if k[0, POS_D] >= 0.0 and not (phase & PH_RAIL):
            run[COAST_TOP] = 1.0  # already descending: the highest point is behind
            if run[LIFT_FREE] != 0.0:
                run[CONFIRMED] = 1.0
    if event == events.EV_RAIL:
        phase &= ~PH_RAIL
        run[PHASE] = phase
        out[RAIL_EXIT_TIME] = t
        out[RAIL_EXIT_SPEED] = y[VEL_U]
        out[RAIL_TRAVEL] = prm[RAIL_LENGTH]
        run[ACC_START] = integrator.norm(derivatives(t, y, prm, bank, phase, k[0], point_masses))
    elif event == events.EV_TOP:
        run[CONFIRMED] = 1.0
    elif event == events.EV_GROUND:
        if burning:
            return GROUND_CONTACT, True
        run[CONFIRMED] = 1.0
    return OK, False


@kernel(inline="always")
def confirm_apogee(run, y, k, prm):
    """Confirm the running maximum as the apogee once, descending off the rail after burnout,
    the rocket's energy (potential + kinetic per kg) cannot take it back above it."""
    phase = int(run[PHASE])
    if run[CONFIRMED] != 0.0 or phase & (PH_BURNING | PH_RAIL) or k[0, POS_D] <= 0.0:
        return
    speed = math.sqrt(y[VEL_U] ** 2 + y[VEL_V] ** 2 + y[VEL_W] ** 2)
    if potential(-y[POS_D], prm) + 0.5 * speed * speed < potential(run[TOP], prm):
        run[CONFIRMED] = 1.0


@kernel(inline="always")
def finish(run, event, y, prm, out):
    """Whether the flight's ascent ends here: at impact (ground contact after burnout), at the
    apogee when it stops there, or at deployment (``y`` becomes the point-mass state under the
    canopy). Writes the apogee once it is confirmed, the impact and the deployment."""
    t = run[TIME]
    if event == events.EV_GROUND:
        out[IMPACT_TIME] = t
        out[IMPACT_NORTH] = y[POS_N]
        out[IMPACT_EAST] = y[POS_E]
        out[IMPACT_SPEED] = math.sqrt(y[VEL_U] ** 2 + y[VEL_V] ** 2 + y[VEL_W] ** 2)
        out[APOGEE] = run[TOP]
        return True
    if run[CONFIRMED] != 0.0 and run[REPORTED] == 0.0:
        out[APOGEE] = run[TOP]
        run[REPORTED] = 1.0
        if run[TO_IMPACT] == 0.0:
            return True
    if run[RECOVERY] != 0.0 and run[COAST_TOP] != 0.0 and run[DEPLOY_AT] == np.inf:
        run[DEPLOY_AT] = max(out[TIME_TO_APOGEE] + prm[DEPLOY_DELAY], t)
    if not t >= run[DEPLOY_AT]:
        return False
    out[APOGEE] = run[TOP]  # under its canopy a point mass climbs no more
    run[DEPLOYED] = 1.0
    out[DEPLOY_TIME] = t
    out[DEPLOY_ALTITUDE] = -y[POS_D]
    rot = rotation_matrix(y[6], y[7], y[8], y[9])
    vn = rot[0] * y[VEL_U] + rot[1] * y[VEL_V] + rot[2] * y[VEL_W]
    ve = rot[3] * y[VEL_U] + rot[4] * y[VEL_V] + rot[5] * y[VEL_W]
    vd = rot[6] * y[VEL_U] + rot[7] * y[VEL_V] + rot[8] * y[VEL_W]
    y[VEL_U], y[VEL_V], y[VEL_W] = vn, ve, vd
    for i in range(RATE_P, N_STATES):
        y[i] = 0.0
    return True


@kernel(inline="always")
def take_trimmed(run, y, prm, bank, out, k, point_masses):
    """The fast model takes the flight on at ``run[TIME]``: the state becomes the trimmed
    point mass's (``k[0]`` = f there), to the apogee, or flying to impact until the body stops
    following its velocity (:func:`take_rigid`); with no normal force left the first highest
    point after burnout is the apogee."""
    t = run[TIME]
    trim.to_trimmed(y)
    phase = int(run[PHASE]) | PH_TRIMMED
    run[PHASE] = phase
    run[TRIMMABLE] = 0.0
    run[LIFT_FREE] = 1.0
    if math.isnan(out[TRIM_TIME]):  # the first switch (a flight to impact may switch again)
        out[TRIM_TIME] = t
    segment_start(run, t, y, prm, bank, phase, k, point_masses)


@kernel(inline="always")
def take_rigid(run, y, prm, bank, k, point_masses):
    """Flying to impact, the full 6-DOF takes a trimmed flight back where its body stops
    following its velocity (``run[TIME]``; ``k[0]`` = the trimmed flight's f there, and after,
    the 6-DOF's): the body along its air-relative velocity and turning with it
    (:func:`apogee.core.trim.to_rigid`). Past the apogee, once settled again, the fast model may
    take it on once more (:func:`ascent_step`)."""
    t = run[TIME]
    trim.to_rigid(y, prm, bank, k[0, VEL_U], k[0, VEL_V], k[0, VEL_W])
    phase = int(run[PHASE]) & ~PH_TRIMMED
    run[PHASE] = phase
    run[LIFT_FREE] = lift_free(prm)
    run[RETRIM] = 1.0
    segment_start(run, t, y, prm, bank, phase, k, point_masses)


@kernel(inline="always")
def keep_top(out, t, y):
    """Record a new running maximum of altitude; return it [m]."""
    out[TIME_TO_APOGEE] = t
    out[APOGEE_NORTH] = y[POS_N]
    out[APOGEE_EAST] = y[POS_E]
    out[SPEED_AT_APOGEE] = math.sqrt(y[VEL_U] ** 2 + y[VEL_V] ** 2 + y[VEL_W] ** 2)
    return -y[POS_D]


@kernel()
def record_step(n, t, h, y, k, phase, rec):
    """Write one accepted step (start time, length, start state, stages, phase) to the
    time-series buffers ``rec`` at row ``n``; returns ``n + 1`` (counted past the buffers'
    end, so the caller learns they were too small)."""
    rec_t, rec_h, rec_y, rec_k, rec_phase = rec
    if n >= rec_t.size:
        return n + 1
    rec_t[n] = t
    rec_h[n] = h
    for i in range(N_STATES):
        rec_y[n, i] = y[i]
        for j in range(integrator.N_STAGES):
            rec_k[n, j, i] = k[j, i]
    rec_phase[n] = phase
    return n + 1


@kernel()
def _normalise_quaternion(y):
    n = math.sqrt(y[6] ** 2 + y[7] ** 2 + y[8] ** 2 + y[9] ** 2)
    for i in range(QUAT_0, QUAT_0 + 4):
        y[i] /= n
