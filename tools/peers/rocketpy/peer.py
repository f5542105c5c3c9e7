"""A case of this project's 6-DOF flown again in RocketPy (docs in README.md).

`flight(case)` maps a case, as `tricyclic_compare.Case.to_dict()` gives it,
to a RocketPy flight with the same vehicle, laws, atmosphere and initial
state; `compare(case)` runs both and returns the largest differences on the
case's grid. A case field RocketPy cannot express is refused with a
`Refused` naming it.
"""

import math
import warnings
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np
import tricyclic_compare as tc
from rocketpy import Environment, Flight, Function, GenericSurface, LinearGenericSurface, Rocket
from rocketpy.control.controller import _Controller
from rocketpy.motors import EmptyMotor

# This project's inertial axes (X downrange, Y right, Z down) in RocketPy's
# East-North-Up, and its body axes (x nose, y, z) in RocketPy's (1, 2, 3),
# which are this project's (y, z, x).
INERTIAL = np.diag([1.0, -1.0, -1.0])
BODY = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])

G_SI = 9.80665
FOOT_M = 0.3048
SLUG_KG = 14.593902937206364


class Refused(ValueError):
    """A case field that the RocketPy flight cannot express."""


def isa_temperature(h_m: float) -> float:
    """ISA 1976 temperature (K), as crates/flight/src/atmosphere.rs takes it."""
    return 288.15 - 0.0065 * h_m if h_m <= 11_000.0 else 216.65


def isa_pressure(h_m: float) -> float:
    """ISA 1976 pressure (Pa), as crates/flight/src/atmosphere.rs takes it."""
    if h_m <= 11_000.0:
        return 101_325.0 * (isa_temperature(h_m) / 288.15) ** 5.25588
    return 22_632.1 * math.exp(-(h_m - 11_000.0) / 6_341.62)


def isa_density(h_m: float) -> float:
    return isa_pressure(h_m) / (287.053 * isa_temperature(h_m))


def isa_speed_of_sound(h_m: float) -> float:
    return math.sqrt(1.4 * 287.053 * isa_temperature(h_m))


@dataclass
class Si:
    """The case's numbers in SI (RocketPy's units)."""

    length: float
    mass: float

    @property
    def inertia(self) -> float:
        return self.mass * self.length**2


def _si(case: Mapping[str, Any]) -> Si:
    if case["units"] == "m-kg-s":
        return Si(1.0, 1.0)
    return Si(FOOT_M, SLUG_KG)


# What the mapping expresses, by table; anything else non-zero is refused.
SUPPORTED = {
    "vehicle": {"ix", "i", "iyy", "izz", "mass", "reference_area", "reference_length"},
    "aero": {"cm_alpha", "cm_alpha3", "cm_q_plus_alphadot", "cm_pbeta", "cn_alpha", "c_axial", "cl_p"},
    "flight": {"altitude", "speed", "spin_rad_s", "flight_path_deg", "gravity"},
    "initial": {"alpha_deg", "beta_deg"},
    "run": {"t_end_s", "dt_s"},
    "sixdof": {"dynamic_pressure", "angle_law", "rtol", "atol", "frame", "method", "max_steps", "rk4_steps_per_output"},
}


def check(case: Mapping[str, Any]) -> None:
    """Refuses what the RocketPy flight cannot express (README.md)."""
    for table, keys in SUPPORTED.items():
        for key, value in case.get(table, {}).items():
            if key not in keys and value not in (0, 0.0, False, None, "", [], {}):
                raise Refused(f"{table}.{key} = {value!r}: the RocketPy flight cannot express it")
    if case.get("sixdof", {}).get("dynamic_pressure", "constant") != "atmosphere":
        raise Refused('sixdof.dynamic_pressure must be "atmosphere": RocketPy has no constant-q\' flight')
    if case.get("initial", {}).get("beta_deg", 0.0) != 0.0:
        raise Refused("initial.beta_deg: only a launch in the vertical plane is mapped")


def _direction(alpha: float, beta: float):
    """(v/V, w/V, alpha_t, sin alpha_t) from RocketPy's angles, alpha =
    atan2(w, u) and beta = atan2(v, u) in this project's body components."""
    ta, tb = math.tan(alpha), math.tan(beta)
    n = math.sqrt(1.0 + ta * ta + tb * tb)
    transverse = math.sqrt(ta * ta + tb * tb)
    return tb / n, ta / n, math.atan(transverse), transverse / n


def flight(case: Mapping[str, Any], atmosphere: str = "matched") -> Flight:
    """The case's flight in RocketPy: `atmosphere` "matched" gives RocketPy
    this project's ISA formulas, "rocketpy" its own standard atmosphere."""
    check(case)
    si = _si(case)
    v, a, f, ini, run = (case.get(k, {}) for k in ("vehicle", "aero", "flight", "initial", "run"))
    d = v["reference_length"] * si.length
    area = v["reference_area"] * si.length**2
    iyy = v.get("iyy") or v["i"]
    izz = v.get("izz") or v["i"]
    sine = case.get("sixdof", {}).get("angle_law", "linear-total-angle") == "sine"

    env = Environment(gravity=G_SI if f.get("gravity", True) else 0.0, latitude=0, longitude=0, elevation=0)
    env.earth_rotation_vector = [0.0, 0.0, 0.0]
    if atmosphere == "matched":
        env.set_atmospheric_model(
            type="custom_atmosphere", pressure=isa_pressure, temperature=isa_temperature, wind_u=0, wind_v=0
        )
        env.density = Function(isa_density)
        env.speed_of_sound = Function(isa_speed_of_sound)
    else:
        env.set_atmospheric_model(type="standard_atmosphere")

    rocket = Rocket(
        radius=d / 2,
        mass=(v.get("mass") or 1.0) * si.mass,
        inertia=(iyy * si.inertia, izz * si.inertia, v["ix"] * si.inertia),
        power_off_drag=0,
        power_on_drag=0,
        center_of_mass_without_motor=0,
        coordinate_system_orientation="tail_to_nose",
    )
    rocket.add_motor(EmptyMotor(), position=0)
    cm_alpha, cm_alpha3 = a.get("cm_alpha", 0.0), a.get("cm_alpha3", 0.0)
    cn_alpha, c_axial, cm_pbeta = a.get("cn_alpha", 0.0), a.get("c_axial", 0.0), a.get("cm_pbeta", 0.0)

    def law(at: float, sin_at: float) -> float:
        if sine:
            return 1.0
        return 1.0 + at * at / 6.0 if at < 1e-4 else at / sin_at

    def static(alpha, beta):
        vn, wn, at, s = _direction(alpha, beta)
        k = (cm_alpha + cm_alpha3 * at * at) * law(at, s)
        return k * wn, -k * vn

    def force(alpha, beta):
        # This project's body force per q'S, through RocketPy 1.13's rotation
        # of (side, -lift, -drag) into body axes as coded (RocketPy issue 932):
        # (side, -lift, -drag) = Ry(beta)^T Rx(alpha)^T (F1, F2, F3).
        vn, wn, at, s = _direction(alpha, beta)
        k = cn_alpha * law(at, s)
        body = np.array([-k * vn, -k * wn, -c_axial])
        ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
        rx = np.array([[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]])
        ry = np.array([[cb, 0.0, -sb], [0.0, 1.0, 0.0], [sb, 0.0, cb]])
        side, minus_lift, minus_drag = ry.T @ rx.T @ body
        return -minus_lift, side, -minus_drag

    def magnus(alpha, beta):
        vn, wn, at, s = _direction(alpha, beta)
        k = cm_pbeta * law(at, s)
        return k * vn, k * wn

    surface = GenericSurface(
        reference_area=area,
        reference_length=d,
        coefficients={
            "cm": lambda al, be, M, Re, q, r, p: static(al, be)[0],
            "cn": lambda al, be, M, Re, q, r, p: static(al, be)[1],
            "cL": lambda al, be, M, Re, q, r, p: force(al, be)[0],
            "cQ": lambda al, be, M, Re, q, r, p: force(al, be)[1],
            "cD": lambda al, be, M, Re, q, r, p: force(al, be)[2],
        },
        name="static moment and forces",
    )
    damping, cl_p = a.get("cm_q_plus_alphadot", 0.0), a.get("cl_p", 0.0)
    rates = LinearGenericSurface(
        reference_area=area,
        reference_length=d,
        coefficients={
            "cm_q": lambda al, be, M, Re, q, r, p: damping,
            "cn_r": lambda al, be, M, Re, q, r, p: damping,
            "cl_p": lambda al, be, M, Re, q, r, p: cl_p,
            "cm_p": lambda al, be, M, Re, q, r, p: magnus(al, be)[0],
            "cn_p": lambda al, be, M, Re, q, r, p: magnus(al, be)[1],
        },
        name="damping, Magnus and roll damping",
    )
    rocket.add_surfaces([surface, rates], [0, 0])

    speed = f["speed"] * si.length
    gamma = math.radians(f.get("flight_path_deg", 0.0))
    theta = gamma + math.radians(ini.get("alpha_deg", 0.0))
    # The launch attitude: pitched up by gamma + alpha0 (crates/sixdof/src/frames.rs).
    r = np.array([[math.cos(theta), 0.0, math.sin(theta)], [0.0, 1.0, 0.0], [-math.sin(theta), 0.0, math.cos(theta)]])
    k = INERTIAL @ r @ BODY.T
    e0 = 0.5 * math.sqrt(1.0 + np.trace(k))
    e = [e0, (k[2, 1] - k[1, 2]) / (4 * e0), (k[0, 2] - k[2, 0]) / (4 * e0), (k[1, 0] - k[0, 1]) / (4 * e0)]
    velocity = INERTIAL @ np.array([speed * math.cos(gamma), 0.0, -speed * math.sin(gamma)])
    omega = BODY @ np.array([f.get("spin_rad_s", 0.0), 0.0, 0.0])
    altitude = f.get("altitude", 0.0) * si.length
    dt = run["dt_s"]
    # A controller that does nothing, at the grid's rate: RocketPy stops its
    # integration on every grid time, so that both are compared there.
    rocket._add_controllers(_Controller([], lambda t, rate, s, h, o, i: None, sampling_rate=1.0 / dt, name="grid"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return Flight(
            rocket,
            env,
            rail_length=1.0,
            initial_solution=[0.0, 0.0, 0.0, altitude, *velocity, *e, *omega],
            max_time=run["t_end_s"],
            terminate_on_apogee=False,
            rtol=1e-12,
            atol=1e-12,
            ode_solver="DOP853",
            time_overshoot=False,
        )


@dataclass
class Differences:
    """The largest differences on the grid, each over its quantity's peak
    (the body axis's direction, a unit vector, over the peak total angle)."""

    total_angle: float
    xi: float
    body_axis: float
    rates: float
    speed: float
    position: float
    peak_total_angle_deg: float
    #: Each fit's nutation and precession (lambda, omega), this project's
    #: then RocketPy's history (None for the fit not asked for).
    modes: Any = None


def compare(case_dict: Mapping[str, Any], atmosphere: str = "matched", with_modes: bool = False) -> Differences:
    """Runs the case in both (this project's 6-DOF at rtol = atol = 1e-12);
    `with_modes` also fits both histories (the extended model) for their
    modes."""
    case = dict(case_dict)
    case["sixdof"] = {**case.get("sixdof", {}), "rtol": 1e-12, "atol": 1e-12}
    si = _si(case)
    ours = tc.sixdof(tc.Case.from_dict(case))
    peer = flight(case, atmosphere)
    dt = case["run"]["dt_s"]
    unit = "m" if case["units"] == "m-kg-s" else "ft"
    speed_col = "speed_mps" if unit == "m" else "speed_fps"
    at = np.radians(np.asarray(ours["total_angle_deg"]))
    theta, psi = np.radians(np.asarray(ours["theta_deg"])), np.radians(np.asarray(ours["psi_deg"]))
    # The body's nose in this project's inertial axes (X, Y, Z down).
    nose = np.column_stack([np.cos(theta) * np.cos(psi), np.cos(theta) * np.sin(psi), -np.sin(theta)])
    rates = np.column_stack([ours["q_rad_s"], ours["r_rad_s"], ours["p_rad_s"]])
    position = np.column_stack([ours[f"x_{unit}"], ours[f"y_{unit}"], ours[f"z_{unit}"]]) * si.length
    speed = np.asarray(ours[speed_col]) * si.length
    h0 = case["flight"].get("altitude", 0.0) * si.length
    d_at = d_n = d_w = d_v = d_x = 0.0
    rows = {}
    for row in np.array(peer.solution):
        k = int(round(row[0] / dt))
        if k < len(at) and abs(row[0] - k * dt) <= 1e-9 * max(1.0, row[0]):
            rows[k] = row
    if len(rows) != len(at):
        raise AssertionError(f"RocketPy's solution holds {len(rows)} of the {len(at)} grid times")
    # RocketPy's roll angle phi = integral of p, by the trapezoid rule with
    # the end correction (dt^2/12)(p'(a) - p'(b)) from its own p' (fourth
    # order), for the non-rolling frame's complex yaw.
    p_rp = np.array([rows[k][13] for k in range(len(at))])
    phi = np.zeros(len(at))
    dp = np.gradient(p_rp, dt, edge_order=2)
    for k in range(1, len(at)):
        phi[k] = phi[k - 1] + 0.5 * dt * (p_rp[k - 1] + p_rp[k]) + dt * dt / 12.0 * (dp[k - 1] - dp[k])
    xi_ours = np.radians(np.asarray(ours["xi_beta_deg"])) + 1j * np.radians(np.asarray(ours["xi_alpha_deg"]))
    xi_peer = np.zeros(len(at), complex)
    alpha_peer, beta_peer = np.zeros(len(at)), np.zeros(len(at))
    for k in range(len(at)):
        row = rows[k]
        e0, e1, e2, e3 = row[7:11]
        kr = np.array(
            [
                [1 - 2 * (e2 * e2 + e3 * e3), 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)],
                [2 * (e1 * e2 + e0 * e3), 1 - 2 * (e1 * e1 + e3 * e3), 2 * (e2 * e3 - e0 * e1)],
                [2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), 1 - 2 * (e1 * e1 + e2 * e2)],
            ]
        )
        vb = kr.T @ row[4:7]
        total = math.atan2(math.hypot(vb[0], vb[1]), vb[2])
        d_at = max(d_at, abs(total - at[k]))
        # The transverse air velocity v + i w in the non-rolling frame (docs/model.md §2).
        c_nr = complex(vb[0], vb[1]) * complex(math.cos(phi[k]), math.sin(phi[k]))
        xi_peer[k] = total * c_nr / abs(c_nr) if abs(c_nr) > 0 else total
        alpha_peer[k] = math.atan2(c_nr.imag, vb[2])
        beta_peer[k] = math.asin(c_nr.real / float(np.linalg.norm(vb)))
        # RocketPy's axis 3 is the nose: K e3, back in this project's axes.
        d_n = max(d_n, float(np.linalg.norm(INERTIAL.T @ kr[:, 2] - nose[k])))
        d_w = max(d_w, float(np.max(np.abs(row[11:14] - rates[k]))))
        d_v = max(d_v, abs(float(np.linalg.norm(row[4:7])) - speed[k]))
        xyz = INERTIAL @ position[k] + np.array([0.0, 0.0, h0])
        d_x = max(d_x, float(np.max(np.abs(row[1:4] - xyz))))
    modes = None
    if with_modes:
        # Over the first second, where the coefficients have not yet moved
        # (the extended model: the gravity turn and the forces' turn).
        n = min(len(at), int(round(1.0 / dt)) + 1)
        times = np.arange(n) * dt
        theory = tc.Case.from_dict(case)
        histories = [
            (np.asarray(ours["alpha_deg"])[:n], np.asarray(ours["beta_deg"])[:n]),
            (np.degrees(alpha_peer[:n]), np.degrees(beta_peer[:n])),
        ]
        modes = []
        for alpha_deg, beta_deg in histories:
            # No trim arm: the mapped cases have no body-fixed asymmetry.
            fitted = tc.fit(theory, times, alpha_deg, beta_deg, model="extended", trim=False)
            modes.append(
                [(fitted["modes"][m]["lambda_per_s"], fitted["modes"][m]["omega_rad_s"]) for m in ("nutation", "precession")]
            )
    return Differences(
        total_angle=d_at / at.max(),
        xi=float(np.max(np.abs(xi_peer - xi_ours))) / at.max(),
        body_axis=d_n / at.max(),
        rates=d_w / max(float(np.max(np.abs(rates))), 1e-300),
        speed=d_v / speed.max(),
        position=d_x / max(float(np.max(np.abs(position))), 1e-300),
        peak_total_angle_deg=math.degrees(at.max()),
        modes=modes,
    )


def table(rows: Mapping[str, Differences], own_atmosphere: Differences) -> str:
    """results/peers/rocketpy.md: each case's differences to one significant
    digit, those below 1e-11 as "< 1e-11" (rounding noise does not show)."""
    def g(x: float) -> str:
        # One significant digit, and below 1e-11 (the two integrations'
        # rounding) only that bound, so that rounding noise does not show.
        return "< 1e-11" if x < 1e-11 else f"{x:.0e}"
    lines = [
        "# This project's 6-DOF against RocketPy 1.13",
        "",
        "Written by `REGENERATE_PEERS=1 python -m pytest tools/peers/rocketpy`",
        "(tools/peers/rocketpy/README.md); CI checks that the cases still give it.",
        "Each difference is the largest on the grid (4 s at 0.02 s) over its",
        "quantity's peak: the total angle, the complex yaw in the non-rolling frame",
        "(RocketPy's roll angle integrated from its own roll rate), the body axis's",
        "direction (over the peak angle), the body rates, the speed and the position.",
        "",
        "| flight | peak angle (deg) | total angle | xi | body axis | rates | speed | position |",
        "|---|---|---|---|---|---|---|---|",
    ]
    def line(name: str, d: Differences) -> str:
        return (
            f"| {name} | {d.peak_total_angle_deg:.1f} | {g(d.total_angle)} | {g(d.xi)} | {g(d.body_axis)} "
            f"| {g(d.rates)} | {g(d.speed)} | {g(d.position)} |"
        )
    lines += [line(name, d) for name, d in rows.items()]
    with_modes = {name: d for name, d in rows.items() if d.modes}
    if with_modes:
        lines += [
            "",
            "The modes of both histories over their first second (the tricyclic motion",
            "fitted with the extended model; lambda in 1/s, omega in rad/s), this",
            "project's 6-DOF then RocketPy's:",
            "",
            "| flight | nutation lambda | nutation omega | precession lambda | precession omega |",
            "|---|---|---|---|---|",
        ]
        for name, d in with_modes.items():
            (n1, p1), (n2, p2) = d.modes
            cells = [f"{a:.6g} / {b:.6g}" for a, b in zip((*n1, *p1), (*n2, *p2))]
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "With RocketPy's own standard atmosphere (its table) in place of this",
        "project's ISA formulas, the base flight:",
        "",
        "| flight | peak angle (deg) | total angle | xi | body axis | rates | speed | position |",
        "|---|---|---|---|---|---|---|---|",
        line("base, RocketPy's atmosphere", own_atmosphere),
        "",
    ]
    return "\n".join(lines)
