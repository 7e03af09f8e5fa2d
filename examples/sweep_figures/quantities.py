"""The figures' settings and the quantities they know: parameters, terminal states and
blast loads, with how their names and values are written."""

import math

DPI = 100
#: A factor with at most this many levels is discrete (legend entries, panels).
DISCRETE_MAX = 8
#: At most this many files of one kind when extra factors split the figures.
MAX_SPLIT_FILES = 6
#: Below this fraction of the largest value of its kind, a value is rounding noise.
NOISE = 1e-9

DEFAULTS = {"d0": 5.0, "theta_B": 90.0, "phi_B": 150.0}
ALIASES = {"W": "charge_mass", "C_D": "drag_coefficient", "rho": "air_density"}

#: name -> (axis title, symbol, unit) of the parameters the figures know; any other
#: parameter is shown by its name.
PARAMETERS = {
    "d0": ("stand-off d0", "d0", "m"),
    "theta_B": ("azimuth θ_B", "θ_B", "°"),
    "phi_B": ("polar angle φ_B", "φ_B", "°"),
    "charge_mass": ("charge mass W", "W", "kg"),
    "air_density": ("air density ρ", "ρ", "kg/m³"),
    "drag_coefficient": ("drag coefficient C_D (body and motors)", "C_D", ""),
    "body_drag_coefficient": ("body drag coefficient", "C_D,body", ""),
    "motor_drag_coefficient": ("motor drag coefficient", "C_D,motor", ""),
    "detonation_time": ("detonation time", "t_det", "s"),
    "overpressure_scale": ("overpressure scale", "overpressure_scale", ""),
    "body_mass": ("body mass", "body_mass", "kg"),
    "arm_length": ("arm length", "arm_length", "m"),
}

#: The paper's direction cases i = 1..6: (theta_B, phi_B) = (90 - 30(i-1), 150 - 30(i-1)).
PAPER_CASES = {(90.0 - 30 * k, 150.0 - 30 * k): k + 1 for k in range(6)}

DEG = 180 / math.pi
#: (key, title, unit, source outputs, kind) of the twelve terminal states.
STATES = [
    ("dx", "x displacement", "m", "x", "position"),
    ("dy", "y displacement", "m", "y", "position"),
    ("dz", "z displacement", "m", "z", "position"),
    ("vx", "velocity vx", "m/s", "vx", "velocity"),
    ("vy", "velocity vy", "m/s", "vy", "velocity"),
    ("vz", "velocity vz", "m/s", "vz", "velocity"),
    ("roll", "roll", "deg", "roll", "attitude"),
    ("pitch", "pitch", "deg", "pitch", "attitude"),
    ("yaw", "yaw", "deg", "yaw", "attitude"),
    ("p", "roll rate p", "deg/s", "p", "rates"),
    ("q", "pitch rate q", "deg/s", "q", "rates"),
    ("r", "yaw rate r", "deg/s", "r", "rates"),
]
LOADS = [
    ("peak_blast_force", "peak blast force", "N"),
    ("peak_blast_moment", "peak blast moment", "N·m"),
    ("impulse", "blast impulse magnitude |J|", "N·s"),
]
LOAD_SYMBOLS = {"peak_blast_force": "F_max", "peak_blast_moment": "M_max", "impulse": "|J|"}
IMPULSE = ["blast_impulse_x", "blast_impulse_y", "blast_impulse_z"]
KIND_TITLES = {"position": "displacement from the start", "velocity": "velocity",
               "attitude": "Euler angles", "rates": "body rates"}


def _canon(name):
    return ALIASES.get(name, name)


def _fmt(v):
    if isinstance(v, str):
        return v
    if isinstance(v, float) and v.is_integer() and abs(v) < 1e15:
        return f"{v:.0f}"
    return f"{v:.4g}"


def _sym(col):
    return PARAMETERS.get(col, (col, col, ""))[1]


def _unit(col):
    return PARAMETERS.get(col, (col, col, ""))[2]


def _with_unit(v, col):
    u = _unit(col)
    if u == "°":
        return f"{_fmt(v)}°"
    return f"{_fmt(v)} {u}".strip()


def axis_title(col):
    text, _sym, unit = PARAMETERS.get(col, (col, col, ""))
    return f"{text} [{unit}]" if unit else text


def quantity_label(key, unit):
    sym = "|J|" if key == "impulse" else key
    return f"{sym} [{unit}]" if unit else sym
