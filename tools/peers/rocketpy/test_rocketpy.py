"""This project's 6-DOF against RocketPy 1.13 on the same flights (README.md):
with RocketPy given this project's ISA formulas, every case agrees to 1e-6
of its peak in the total angle, the body axis, the body rates, the speed
and the position."""

import copy
import functools
import os
from pathlib import Path

import pytest

import peer

TABLE = Path(__file__).resolve().parents[3] / "results" / "peers" / "rocketpy.md"

# A 25 kg finned body at 300 m/s climbing at 45 deg, 5 deg of initial angle
# and 30 rad/s of spin, over 4 s (SI), and its variants.
BASE = {
    "name": "peer-finned-body",
    "units": "m-kg-s",
    "vehicle": {"ix": 0.05, "i": 1.2, "mass": 25.0, "reference_area": 0.007853981633974483, "reference_length": 0.1},
    "aero": {"cm_alpha": -8.0, "cm_q_plus_alphadot": -150.0, "cn_alpha": 10.0, "c_axial": 0.4},
    "flight": {"altitude": 1000.0, "speed": 300.0, "spin_rad_s": 30.0, "flight_path_deg": 45.0, "gravity": True},
    "initial": {"alpha_deg": 5.0},
    "run": {"t_end_s": 4.0, "dt_s": 0.02},
    "sixdof": {"dynamic_pressure": "atmosphere"},
}


def variant(**changes):
    case = copy.deepcopy(BASE)
    for path, value in changes.items():
        table, key = path.split("__")
        case[table][key] = value
    return case


def in_feet(case):
    """The same flight in ft-slug-s."""
    ft, slug = peer.FOOT_M, peer.SLUG_KG
    c = copy.deepcopy(case)
    c["units"] = "ft-slug-s"
    v = c["vehicle"]
    v["ix"] /= slug * ft * ft
    v["i"] /= slug * ft * ft
    v["mass"] /= slug
    v["reference_area"] /= ft * ft
    v["reference_length"] /= ft
    c["flight"]["altitude"] /= ft
    c["flight"]["speed"] /= ft
    return c


CASES = {
    "base": BASE,
    "spin 0": variant(flight__spin_rad_s=0.0),
    "spin 80 rad/s": variant(flight__spin_rad_s=80.0),
    "no drag": variant(aero__c_axial=0.0),
    "no normal force": variant(aero__cn_alpha=0.0),
    "no gravity": variant(flight__gravity=False),
    "Magnus moment": variant(aero__cm_pbeta=2.0),
    "roll damping": variant(aero__cl_p=-0.5),
    "15 deg": variant(initial__alpha_deg=15.0),
    "sine law": variant(sixdof__angle_law="sine"),
    "cubic static term": variant(aero__cm_alpha3=-40.0, initial__alpha_deg=10.0),
    "base, ft-slug-s": in_feet(BASE),
    "Magnus, ft-slug-s": in_feet(variant(aero__cm_pbeta=2.0)),
}


@functools.cache
def compared(name, atmosphere="matched"):
    return peer.compare(CASES[name], atmosphere=atmosphere, with_modes=atmosphere == "matched")


@pytest.mark.parametrize("name", list(CASES))
def test_rocketpy_flies_the_same_motion_with_the_matched_atmosphere(name):
    d = compared(name)
    print(f"{name}: {d}")
    assert d.total_angle <= 1e-6, d
    assert d.xi <= 1e-6, d
    assert d.body_axis <= 1e-6, d
    assert d.rates <= 1e-6, d
    assert d.speed <= 1e-6, d
    assert d.position <= 1e-6, d
    # Both histories' modes, fitted alike, agree to 1e-6.
    (ours, peers) = d.modes
    for (l1, w1), (l2, w2) in zip(ours, peers):
        assert abs(w1 - w2) <= 1e-6 * abs(w1) and abs(l1 - l2) <= 1e-6 * abs(w1), d.modes


def test_rocketpys_own_atmosphere_is_reported_not_asserted():
    d = compared("base", atmosphere="rocketpy")
    print(f"RocketPy's standard atmosphere: {d}")
    # Its table differs from the ISA formulas by a fraction of a percent.
    assert d.total_angle <= 5e-3, d


def test_what_rocketpy_cannot_express_is_refused_by_name():
    for table, key, value in [
        ("aero", "cm_delta", 30.0),
        ("aero", "deck", {"file": "x.csv"}),
        ("vehicle", "ixy", 0.01),
        ("initial", "alpha_dot_deg_s", 5.0),
    ]:
        case = copy.deepcopy(BASE)
        case[table][key] = value
        with pytest.raises(peer.Refused, match=f"{table}.{key}"):
            peer.check(case)
    constant = copy.deepcopy(BASE)
    del constant["sixdof"]
    with pytest.raises(peer.Refused, match="dynamic_pressure"):
        peer.check(constant)


def test_the_committed_table_is_what_the_flights_give():
    """results/peers/rocketpy.md, regenerated (REGENERATE_PEERS=1 writes it)."""
    text = peer.table({name: compared(name) for name in CASES}, compared("base", atmosphere="rocketpy"))
    if os.environ.get("REGENERATE_PEERS"):
        TABLE.parent.mkdir(parents=True, exist_ok=True)
        TABLE.write_text(text)
    assert TABLE.read_text() == text, f"{TABLE} is stale: REGENERATE_PEERS=1 python -m pytest tools/peers/rocketpy"


def test_rocketpys_generic_surface_still_rotates_with_the_angles_reversed():
    """RocketPy 1.13 turns a GenericSurface's drag into body axes with the
    angles' signs reversed (RocketPy issue 932), which `peer.flight`
    compensates: pure drag at an angle of attack alpha comes out 2 alpha off
    the air velocity. A release that fixes it fails here, and the
    compensation in `peer.flight` must go."""
    import math

    import numpy as np
    from rocketpy import GenericSurface
    from rocketpy.mathutils.vector_matrix import Vector

    surface = GenericSurface(
        reference_area=1.0,
        reference_length=1.0,
        coefficients={"cD": lambda a, b, M, Re, q, r, p: 1.0},
        name="drag",
    )
    alpha = math.radians(10.0)
    # The air velocity relative to the body, in RocketPy's body axes: from
    # ahead (along -3) and below, at alpha in the 2-3 plane.
    stream = Vector([0.0, -math.sin(alpha), -math.cos(alpha)])
    r1, r2, r3, *_ = surface.compute_forces_and_moments(
        stream, 1.0, 0.0, 2.0, Vector([0.0, 0.0, 0.0]), (0.0, 0.0, 0.0), 1.0
    )
    force = np.array([r1, r2, r3])
    angle = math.acos(float(np.dot(force, np.array(stream))) / (np.linalg.norm(force) * abs(stream)))
    assert abs(angle - 2 * alpha) < 1e-9, (
        f"drag lies {math.degrees(angle):.3f} deg off the air velocity, not {2 * math.degrees(alpha):.1f}: "
        "RocketPy's rotation changed (issue 932 fixed?); remove the compensation in peer.flight"
    )
