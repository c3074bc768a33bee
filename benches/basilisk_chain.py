"""Basilisk's own attitude chain on the vehicle of docs/control.md "Beside Basilisk", for
benches/control_cases.py --basilisk (not a test; needs `pip install bsk`).

The chain is Basilisk's: simpleNav → hillPoint (or inertial3D) → attTrackingError → mrpFeedback
(K, P, no integral) → thrForceMapping (its least-squares force mapping, positive forces) →
thrFiringRemainder (the remainder trigger, 10 ms minimum) → thrusterDynamicEffector, at 10 Hz,
on a Spacecraft hub with point-mass gravity and the gravity-gradient torque, integrated by
Basilisk's RK4 at `step_s`. The initial state (r, v, attitude, rate) is impulso's row at t = 0
of the same case, so both start from the same numbers.
"""

from __future__ import annotations

import math

import numpy as np
from Basilisk import __version__ as BSK_VERSION  # noqa: F401  (re-exported for the bench's header)
from Basilisk.architecture import messaging
from Basilisk.fswAlgorithms import (
    attTrackingError,
    hillPoint,
    inertial3D,
    mrpFeedback,
    thrFiringRemainder,
    thrForceMapping,
)
from Basilisk.simulation import (
    GravityGradientEffector,
    simpleNav,
    spacecraft,
    thrusterDynamicEffector,
)
from Basilisk.utilities import RigidBodyKinematics as rbk
from Basilisk.utilities import (
    SimulationBaseClass,
    fswSetupThrusters,
    macros,
    simIncludeGravBody,
    simIncludeThruster,
)

G0 = 9.80665


def cube8(size_m):
    """impulso's cube8 table (crates/impulso-core/src/thrusters.rs): position, direction."""
    a, b, c = (0.5 * s for s in size_m)
    return [
        ([-a, b, -c], [1, 0, 0]),
        ([-a, -b, c], [1, 0, 0]),
        ([-a, b, c], [0, 0, -1]),
        ([-a, -b, -c], [0, 0, 1]),
        ([a, -b, -c], [-1, 0, 0]),
        ([a, b, c], [-1, 0, 0]),
        ([a, -b, c], [0, 0, -1]),
        ([a, b, -c], [0, 0, 1]),
    ]


def dcm_hill_to_lvlh():
    """impulso's LVLH (x along the velocity, y against the orbit normal, z to nadir) in Basilisk's
    Hill frame (radial, along-track, normal): rows are the LVLH axes in Hill components."""
    return np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]])


def dcm321(yaw_deg, pitch_deg, roll_deg):
    """[T L] of a body at 3-2-1 angles from its reference."""
    return rbk.euler3212C(np.radians([yaw_deg, pitch_deg, roll_deg]))


def fly(case: dict, start: dict, step_s: float = 1e-3) -> dict:
    """One run: `case` holds mass_kg, size_m, thrust_N, isp_s, min_on_time_s, K, P, duration_s,
    mode ('hold' with yaw_deg, or 'detumble'); `start` r_m, v_m_s, q (ECI from body, scalar
    first), w_rad_s. Returns t_s, the error to the target (principal angle, deg), |ω| (deg/s)
    at every control tick, and the propellant (kg) used by each tick."""
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("p")
    proc.addTask(sim.CreateNewTask("dyn", macros.sec2nano(step_s)))
    proc.addTask(sim.CreateNewTask("fsw", macros.sec2nano(0.1)))

    m, (x, y, z) = case["mass_kg"], case["size_m"]
    inertia = np.diag(
        [m / 12 * (y * y + z * z), m / 12 * (x * x + z * z), m / 12 * (x * x + y * y)]
    )
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "sc"
    sc.hub.mHub = m
    sc.hub.IHubPntBc_B = inertia.tolist()
    qw, qx, qy, qz = start["q"]
    dcm_bn = rbk.EP2C([qw, qx, qy, qz])  # for impulso's q (ECI from body) this is [B N]
    sc.hub.r_CN_NInit = [[v] for v in start["r_m"]]
    sc.hub.v_CN_NInit = [[v] for v in start["v_m_s"]]
    sc.hub.sigma_BNInit = [[v] for v in rbk.C2MRP(dcm_bn)]
    sc.hub.omega_BN_BInit = [[v] for v in start["w_rad_s"]]
    sim.AddModelToTask("dyn", sc)

    grav = simIncludeGravBody.gravBodyFactory()
    earth = grav.createEarth()
    earth.isCentralBody = True
    grav.addBodiesTo(sc)
    gg = GravityGradientEffector.GravityGradientEffector()
    gg.ModelTag = "gg"
    gg.addPlanetName(earth.planetName)
    sc.addDynamicEffector(gg)
    sim.AddModelToTask("dyn", gg)

    thr_factory = simIncludeThruster.thrusterFactory()
    fswSetupThrusters.clearSetup()
    for r_b, d_b in cube8(case["size_m"]):
        thr_factory.create(
            "Blank_Thruster",
            r_b,
            d_b,
            MaxThrust=case["thrust_N"],
            steadyIsp=case["isp_s"],
            MinOnTime=case["min_on_time_s"],
        )
        fswSetupThrusters.create(r_b, d_b, case["thrust_N"])
    thr = thrusterDynamicEffector.ThrusterDynamicEffector()
    thr.ModelTag = "thr"
    thr_factory.addToSpacecraft("thr", thr, sc)
    sim.AddModelToTask("dyn", thr)

    nav = simpleNav.SimpleNav()
    nav.ModelTag = "nav"
    nav.scStateInMsg.subscribeTo(sc.scStateOutMsg)
    sim.AddModelToTask("dyn", nav)

    if case["mode"] == "detumble":
        ref = inertial3D.inertial3D()
        ref.sigma_R0N = [0.0, 0.0, 0.0]
        k_gain = 0.0  # rate damping: no attitude term
    else:
        ref = hillPoint.hillPoint()
        ref.transNavInMsg.subscribeTo(nav.transOutMsg)
        k_gain = case["K"]
    ref.ModelTag = "ref"
    sim.AddModelToTask("fsw", ref)
    err = attTrackingError.attTrackingError()
    err.ModelTag = "err"
    if case["mode"] != "detumble":
        # The target in the Hill frame: [T H] = [T L][L H]; σ_R0R is the MRP of [R0 R] = [T H]ᵀ.
        dcm_t_h = dcm321(case.get("yaw_deg", 0.0), 0.0, 0.0) @ dcm_hill_to_lvlh()
        err.sigma_R0R = list(rbk.C2MRP(dcm_t_h.T))
    err.attNavInMsg.subscribeTo(nav.attOutMsg)
    err.attRefInMsg.subscribeTo(ref.attRefOutMsg)
    sim.AddModelToTask("fsw", err)

    veh = messaging.VehicleConfigMsgPayload()
    veh.ISCPntB_B = inertia.flatten().tolist()
    veh_msg = messaging.VehicleConfigMsg().write(veh)
    ctl = mrpFeedback.mrpFeedback()
    ctl.ModelTag = "mrpFeedback"
    ctl.K, ctl.P, ctl.Ki = k_gain, case["P"], -1.0
    ctl.guidInMsg.subscribeTo(err.attGuidOutMsg)
    ctl.vehConfigInMsg.subscribeTo(veh_msg)
    sim.AddModelToTask("fsw", ctl)

    thr_cfg = fswSetupThrusters.writeConfigMessage()
    fmap = thrForceMapping.thrForceMapping()
    fmap.ModelTag = "thrForceMapping"
    fmap.cmdTorqueInMsg.subscribeTo(ctl.cmdTorqueOutMsg)
    fmap.thrConfigInMsg.subscribeTo(thr_cfg)
    fmap.vehConfigInMsg.subscribeTo(veh_msg)
    fmap.controlAxes_B = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    fmap.thrForceSign = +1
    sim.AddModelToTask("fsw", fmap)
    fire = thrFiringRemainder.thrFiringRemainder()
    fire.ModelTag = "thrFiringRemainder"
    fire.thrMinFireTime = case["min_on_time_s"]
    fire.thrConfInMsg.subscribeTo(thr_cfg)
    fire.thrForceInMsg.subscribeTo(fmap.thrForceCmdOutMsg)
    sim.AddModelToTask("fsw", fire)
    thr.cmdsInMsg.subscribeTo(fire.onTimeOutMsg)

    guid_log = err.attGuidOutMsg.recorder(macros.sec2nano(0.1))
    nav_log = nav.attOutMsg.recorder(macros.sec2nano(0.1))
    sim.AddModelToTask("fsw", guid_log)
    sim.AddModelToTask("fsw", nav_log)
    thr_logs = [msg.recorder() for msg in thr.thrusterOutMsgs]
    for lg in thr_logs:
        sim.AddModelToTask("dyn", lg)

    sim.InitializeSimulation()
    mdot = case["thrust_N"] / (case["isp_s"] * G0)
    duration, chunk = case["duration_s"], 10.0
    used, t_done = [], 0.0
    # The thrusters' state is logged at every step: read and clear it a chunk at a time.
    while t_done < duration - 1e-9:
        t_done = min(duration, t_done + chunk)
        sim.ConfigureStopTime(macros.sec2nano(t_done))
        sim.ExecuteSimulation()
        for lg in thr_logs:
            used.append((lg.times() * 1e-9, np.asarray(lg.thrustFactor)))
            lg.clear()
    t = guid_log.times() * 1e-9
    sigma_br = np.asarray(guid_log.sigma_BR)
    omega = np.asarray(nav_log.omega_BN_B)
    # Propellant by each tick: the thrust factor held over each dynamics step.
    steps = np.concatenate([tt for tt, _ in used[0::8]]) if used else np.zeros(0)
    factor = np.zeros_like(steps)
    for k in range(8):
        factor += np.concatenate([f for _, f in used[k::8]])
    spent = np.cumsum(factor * step_s * mdot)
    used_at = np.interp(t, steps, spent) if len(steps) else np.zeros_like(t)
    return {
        "t_s": t,
        "error_deg": np.degrees(4.0 * np.arctan(np.linalg.norm(sigma_br, axis=1))),
        "rate_deg_s": np.degrees(np.linalg.norm(omega, axis=1)),
        "used_kg": used_at,
        "total_kg": float(spent[-1]) if len(spent) else 0.0,
    }


def _check():
    """The LVLH rotation is a proper rotation (guards the hand-typed matrix)."""
    d = dcm_hill_to_lvlh()
    assert math.isclose(np.linalg.det(d), 1.0) and np.allclose(d @ d.T, np.eye(3))


_check()
