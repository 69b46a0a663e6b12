"""railwave: how a rail bends under a moving multi-axle locomotive.

The batch commands of the ``railwave`` program as functions over the same
library, with the same options, checks and messages::

    import railwave
    r = railwave.profile(vehicle="D", modulus=24, speed=100)
    r["xi_m"], r["w_mm"]            # numpy arrays, the CSV's columns
    r["metrics"]["max_deflection_mm"]

Keyword names are the command line's long options with ``-`` written as
``_`` (``axle_load=230`` is ``--axle-load 230``; ``from`` is ``from_``).
Numbers are in the command line's units (km/h, kN, MPa, mm, m, kN*s/m^2).
A list or tuple is joined the way the option's value is written:
``speeds=(60, 120, 10)`` is ``--speeds 60:120:10``, ``vehicles=["A", "D"]``
is ``--vehicles A,D``, ``loads=[(0, 115), (-2.3, 115)]`` is ``--loads
0:115,-2.3:115``. Bad input raises :class:`InputError` (a ``ValueError``),
a failed computation or output :class:`ComputeError` (a
``RuntimeError``); both carry the line the program prints after
``railwave: ``. ``help(railwave.profile)`` shows the options.
"""
import json as _json
import numbers as _numbers
import re as _re

from ._railwave import ComputeError, Error, InputError  # noqa: F401
from . import _railwave

__all__ = ["profile", "run", "sweep", "Error", "InputError", "ComputeError", "MODEL"]

#: The physical model of every result: constant moving loads on the beam.
MODEL = _railwave._model()

# Options whose value is a colon-separated tuple rather than a list.
_COLON = {"speeds", "random_stiffness"}


def _sequence(value):
    """A list, a tuple or a numpy array (as a list); None for a scalar."""
    if isinstance(value, (list, tuple)):
        return list(value)
    if hasattr(value, "tolist") and getattr(value, "ndim", 0) > 0:
        return value.tolist()
    return None


def _scalar(value):
    if hasattr(value, "item") and getattr(value, "ndim", 1) == 0:
        value = value.item()  # a numpy scalar
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    if isinstance(value, _numbers.Real):
        return repr(float(value))
    return str(value)


def _value(key, value):
    seq = _sequence(value)
    if seq is None:
        return _scalar(value)
    if any(_sequence(v) is not None for v in seq):
        return ",".join(":".join(_scalar(x) for x in _sequence(v)) if _sequence(v) is not None
                        else _scalar(v) for v in seq)
    return (":" if key in _COLON else ",").join(_scalar(v) for v in seq)


_OPTIONS = {}


def _options(command):
    """The long options of a command, read off its help text."""
    if command not in _OPTIONS:
        _OPTIONS[command] = set(_re.findall(r"--([a-z][a-z0-9-]*)", _railwave._help(command)))
    return _OPTIONS[command]


def _words(command, options):
    words = []
    known = _options(command)
    for key, value in options.items():
        if value is None:
            continue
        name = ("from" if key == "from_" else key).replace("_", "-")
        # the whole name: the command line's parser would also take an
        # abbreviation, which a keyword must not be
        if name not in known or name == "help":
            raise InputError("%s: unknown keyword %r (the options of railwave %s, with - as "
                             "_; help(railwave.%s) lists them)" % (command, key, command,
                                                                   command))
        # two words, as typed on a command line, so a message quotes the
        # option as the program's does
        words += ["--" + name, _value(key, value)]
    return words


def profile(**options):
    """The steady-state profile under the vehicle (``railwave profile``).

    Returns a dict: the CSV's columns as numpy arrays (``xi_m``, ``w_mm``,
    ``moment_kNm``, ``foot_stress_MPa``, ``head_stress_MPa``,
    ``pressure_kN_per_m``), ``metrics`` (the JSON's metric keys, as floats at
    full precision), ``inputs`` (everything the computation used), ``model``
    and ``method``.
    """
    r = _railwave._profile(_words("profile", options))
    doc = _json.loads(r.pop("json"))
    r["inputs"] = doc["inputs"]
    r["model"] = doc["model"]
    r["method"] = doc["method"]
    return r


def run(**options):
    """A time-domain run along a track whose support varies (``railwave run``).

    Returns a dict with the CSV's columns as numpy arrays (``t_s``, ``x_m``,
    ``w_mm``: the deflection under the leading wheel; with ``model="vehicle"``
    also ``force_kN_1``..., ``wheel_z_mm_1``..., ``bogie_z_mm_*``,
    ``bogie_pitch_mrad_*``, ``body_z_mm_*``, ``body_pitch_mrad_*``) and
    ``model``, the sentence naming the model. With ``snapshot=T`` (s) it also
    holds ``snapshot``, the whole field at that time (``x_m``, ``w_mm``);
    ``snapshot=(T, FILE)`` writes it to FILE too, as ``--snapshot T FILE``
    does. ``out=FILE`` writes the CSV as well; ``summary=FILE`` writes the
    run's extremes as JSON and returns them as ``summary`` (a dict);
    ``png=FILE`` draws the contact forces and w against time, as
    ``--png`` does.
    """
    snapshot = options.pop("snapshot", None)
    t = f = None
    if _sequence(snapshot) is not None:
        if len(_sequence(snapshot)) != 2:
            raise InputError("--snapshot: expected T or (T, FILE)")
        t, f = _scalar(snapshot[0]), None if snapshot[1] is None else str(snapshot[1])
    elif snapshot is not None:
        t = _scalar(snapshot)
    r = _railwave._run(_words("run", options), t, f)
    if "summary" in r:
        r["summary"] = _json.loads(r["summary"])
    return r


def sweep(**options):
    """Metrics over vehicles x foundations x speeds (``railwave sweep``).

    Returns a dict of the CSV's columns, row k being case k: ``vehicle`` and
    ``season`` as lists of str, ``modulus_MPa``, ``speed_kmh`` and every
    metric key as numpy arrays (with ``model="vehicle"`` also
    ``max_force_kN``, ``min_force_kN``, ``dynamic_factor``,
    ``contact_loss_s``); and ``model`` and ``method``. ``png=FILE`` also
    draws the figure (it needs the renderer module).
    """
    r = _railwave._sweep(_words("sweep", options))
    return r


def _options_doc(command):
    return "\n\nThe options, as ``railwave %s --help`` gives them::\n\n" % command + "\n".join(
        "    " + line for line in _railwave._help(command).splitlines())


profile.__doc__ += _options_doc("profile")
run.__doc__ += _options_doc("run")
sweep.__doc__ += _options_doc("sweep")
