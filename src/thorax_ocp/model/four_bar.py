"""The crank-rocker four-bar drive of the paper's mechanism (docs/model.md §11): its closed-form
position analysis, the excitation theta_e(tau) it gives at constant crank speed, its swing, time
ratio, transmission angle, harmonics and left-right mismatch.

Geometry: the crank pivot O2 at the origin, the rocker pivot O4 at (ground, 0); the crank (length
a) turns counter-clockwise at the excitation frequency, theta_2 = theta_2,top + tau; the coupler
(b) joins the crank pin A to the rocker pin B; the rocker (c) swings about O4 at theta_4, the open
assembly (B above the ground line). The rocker angle is (Freudenstein's equation, solved in closed
form, eq. 9.1)

    K1 = d/a, K2 = d/c, K3 = (a^2 - b^2 + c^2 + d^2) / (2 a c),
    A = cos th2 - K1 - K2 cos th2 + K3,  B = -2 sin th2,  C = K1 - (K2 + 1) cos th2 + K3,
    theta_4 = 2 atan2(-B - sqrt(B^2 - 4 A C), 2 A).

The swing's ends are the toggle positions, where crank and coupler are collinear: there
|O2 B| = b + a (extended) or b - a (folded), and theta_4 = pi - acos((d^2 + c^2 - r^2) / (2 d c)).
theta_e is measured from the middle of the swing (the flap spring's neutral) and is largest at
tau = 0 (the top of the swing, the folded toggle), as the cosine excitation Theta_e cos tau is.
The transmission angle mu (between coupler and rocker) has cos mu = (b^2 + c^2 - a^2 - d^2 +
2 a d cos th2) / (2 b c); its extremes are at th2 = 0 and pi. Every function takes numbers or
CasADi expressions (the links may be NLP variables or model parameters).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import casadi as ca
import numpy as np

LINKS = ("ground_m", "crank_m", "coupler_m", "rocker_m")
#: the model parameters of the links, in the order of LINKS (model.thorax.PARAMETERS)
LINK_PARAMETERS = ("L_ground", "L_crank", "L_coupler", "L_rocker")
HARMONIC_ORDERS = 5             # harmonics reported (orders 1..5)
DISTORTION_ORDERS = 8           # harmonics 2..8 in `distortion`
SAMPLES = 256                   # crank positions of a turn (the harmonics' DFT)
TRANSMISSION_LIMITS_DEG = (40.0, 140.0)


def _toggle_rocker(links, r):
    """theta_4 at the toggle where |O2 B| = r."""
    d, _, _, c = links
    return np.pi - ca.acos((d * d + c * c - r * r) / (2 * d * c))


def rocker_angle(links, theta_2):
    """theta_4 (rad, mod 2 pi) of the open assembly at crank angle theta_2 (Freudenstein, closed form)."""
    d, a, b, c = links
    K1, K2, K3 = d / a, d / c, (a * a - b * b + c * c + d * d) / (2 * a * c)
    A = ca.cos(theta_2) - K1 - K2 * ca.cos(theta_2) + K3
    B = -2 * ca.sin(theta_2)
    C = K1 - (K2 + 1) * ca.cos(theta_2) + K3
    return 2 * ca.atan2(-B - ca.sqrt(B * B - 4 * A * C), 2 * A)


def toggles(links) -> dict:
    """The swing's ends: rocker angles (folded: top, extended: bottom) and the crank angles there."""
    d, a, b, c = links
    top, bottom = _toggle_rocker(links, b - a), _toggle_rocker(links, b + a)
    # B at the folded toggle lies on the line O2 B opposite the crank pin; at the extended one, beyond it
    crank_top = ca.atan2(c * ca.sin(top), d + c * ca.cos(top)) + np.pi
    crank_bottom = ca.atan2(c * ca.sin(bottom), d + c * ca.cos(bottom))
    return {"top": top, "bottom": bottom, "crank_top": crank_top, "crank_bottom": crank_bottom}


def amplitude(links):
    """Theta_e: half the rocker's swing (rad)."""
    t = toggles(links)
    return 0.5 * (t["top"] - t["bottom"])


def excitation(links, tau):
    """theta_e(tau) (rad): the rocker angle from the middle of its swing, the crank at theta_2,top + tau."""
    t = toggles(links)
    offset = rocker_angle(links, t["crank_top"] + tau) - 0.5 * (t["top"] + t["bottom"])
    return ca.atan2(ca.sin(offset), ca.cos(offset))


@functools.cache
def excitation_function() -> ca.Function:
    """(tau, links) -> (theta_e, dtheta_e/dtau, d2theta_e/dtau2), built once: the model's excitation and
    each orbit's crank torque evaluate it."""
    phase, links = ca.SX.sym("phase"), ca.SX.sym("links", 4)
    theta = excitation(tuple(links[i] for i in range(4)), phase)
    rate = ca.jacobian(theta, phase)
    return ca.Function("four_bar_excitation", [phase, links], [theta, rate, ca.jacobian(rate, phase)])


def excitation_derivatives(links, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """theta_e, dtheta_e/dtau and d2theta_e/dtau2 at the phases tau (numbers; tau = theta_s - theta_s,top)."""
    out = excitation_function()(np.asarray(tau, dtype=float).reshape(1, -1), np.asarray(links, dtype=float))
    return tuple(np.asarray(v).ravel() for v in out)


def transmission_range(links):
    """(smallest, largest) transmission angle over the crank's turn (rad)."""
    d, a, b, c = links
    mu = [ca.acos((b * b + c * c - (d - s * a) ** 2) / (2 * b * c)) for s in (1, -1)]
    return mu[0], mu[1]


def grashof_crank_rocker(links) -> bool:
    """Whether the crank is the shortest link and s + l <= p + q (it turns fully; the rocker rocks)."""
    d, a, b, c = (float(x) for x in links)
    shortest, longest = min(d, a, b, c), max(d, a, b, c)
    return a == shortest != d and shortest + longest <= d + a + b + c - shortest - longest


def _dft_matrices(samples: int, orders: int) -> tuple[np.ndarray, np.ndarray]:
    tau = 2 * np.pi * np.arange(samples) / samples
    k = np.arange(1, orders + 1)[:, None]
    return 2 / samples * np.cos(k * tau), -2 / samples * np.sin(k * tau)


def harmonics(values: np.ndarray, orders: int = HARMONIC_ORDERS) -> list[dict]:
    """theta_e = sum_k A_k cos(k tau + phi_k) from `values` at uniform tau over a turn (deg)."""
    re, im = _dft_matrices(len(values), orders)
    c = re @ values + 1j * (im @ values)
    return [{"order": k + 1, "amplitude_deg": float(np.degrees(abs(c[k]))),
             "phase_deg": float(np.degrees(np.angle(c[k])))} for k in range(orders)]


@dataclass(frozen=True)
class DriveAnalysis:
    """The kinematics of one crank-rocker (angles in degrees, lengths in metres)."""

    links: dict
    amplitude_deg: float
    mean_deg: float                         # theta_e's mean over the cycle (the middle of the swing is 0)
    time_ratio: float                       # the longer stroke's crank turn over the shorter's
    transmission_angle_deg: tuple
    harmonics: list
    left_right_mismatch_deg: float          # largest |theta_e(tau) - theta_e(-tau)|: the mirrored side
    grashof: bool
    amplitude_per_percent_deg: dict         # change of Theta_e per +1 % of each link

    def second_harmonic_ratio(self) -> float:
        return self.harmonics[1]["amplitude_deg"] / self.harmonics[0]["amplitude_deg"]


def _as_tuple(links: dict) -> tuple:
    return tuple(float(links[name]) for name in LINKS)


def analyse(links: dict, samples: int = SAMPLES) -> DriveAnalysis:
    """The drive's kinematics (`DriveAnalysis`) at constant crank speed."""
    x = _as_tuple(links)
    tau = 2 * np.pi * np.arange(samples) / samples
    theta = np.array(ca.evalf(excitation(x, ca.DM(tau)))).ravel()
    mirrored = np.array(ca.evalf(excitation(x, ca.DM(-tau)))).ravel()
    t = {k: float(v) for k, v in toggles(x).items()}
    down = (t["crank_bottom"] - t["crank_top"]) % (2 * np.pi)
    sym = ca.SX.sym("L", 4)
    gradient = ca.Function("dA", [sym], [ca.gradient(amplitude(tuple(sym[i] for i in range(4))), sym)])
    g = np.array(gradient(x)).ravel()
    mu = transmission_range(x)
    return DriveAnalysis(
        links=dict(zip(LINKS, x)), amplitude_deg=float(np.degrees(amplitude(x))),
        mean_deg=float(np.degrees(theta.mean())),
        time_ratio=float(max(down, 2 * np.pi - down) / min(down, 2 * np.pi - down)),
        transmission_angle_deg=(float(np.degrees(mu[0])), float(np.degrees(mu[1]))),
        harmonics=harmonics(theta), left_right_mismatch_deg=float(np.degrees(np.max(np.abs(theta - mirrored)))),
        grashof=grashof_crank_rocker(x),
        amplitude_per_percent_deg={name: float(np.degrees(0.01 * x[i] * g[i])) for i, name in enumerate(LINKS)})


def distortion(links, samples: int = SAMPLES):
    """Total harmonic distortion of theta_e (orders 2..DISTORTION_ORDERS over the first)."""
    tau = ca.DM(2 * np.pi * np.arange(samples) / samples)
    theta = excitation(links, tau)
    re, im = _dft_matrices(samples, DISTORTION_ORDERS)
    power = (ca.mtimes(ca.DM(re), theta)) ** 2 + (ca.mtimes(ca.DM(im), theta)) ** 2
    return ca.sqrt(ca.sum1(power[1:]) / power[0])


__all__ = [
    "excitation_derivatives",
    "excitation_function",
    "LINKS",
    "LINK_PARAMETERS",
    "DriveAnalysis",
    "amplitude",
    "analyse",
    "distortion",
    "excitation",
    "grashof_crank_rocker",
    "harmonics",
    "rocker_angle",
    "toggles",
    "transmission_range",
]
