"""A command's TOML config file (``--config FILE.toml``): its parameters and its options.

    model = "strip"                      # any option of the command, by its long name
    modes = 6                            # (n_max or n-max for --n-max; true/false for a flag)
    vary = ["viscosity=0.01:1:20:log"]   # a repeatable option: a list, or one string

    E = 169e9                            # parameters at the top level ...
    [fluid]                              # ... or in the tables of SECTIONS
    rho_fluid = 997
    viscosity = 8.9e-4

The command line wins over the file, and the file over the defaults. Every key is checked: a
name that is neither a parameter nor an option of the command, a value of the wrong kind or a
table of another name is refused in one line (exit 2) that says what is known.
"""

from __future__ import annotations

import argparse
import tomllib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .parameters import UNITS, ParameterError

SECTIONS = ("parameters", "beam", "fluid", "tank")  # tables whose keys are parameters, for grouping
NOT_IN_A_FILE = ("help", "config", "set")  # options a config file does not hold: --set is its parameters


def read(path: Path) -> dict[str, Any]:
    """The TOML document, or ParameterError in one line."""
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ParameterError(f"--config {path}: cannot read it ({exc.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError(f"--config {path}: not valid TOML ({exc})") from None


def _key(action: argparse.Action) -> str:
    """The option's name in a file: its long option without dashes, '-' as '_' (--n-max: n_max)."""
    return next(o for o in action.option_strings if o.startswith("--"))[2:].replace("-", "_")


def _value(path: Path, key: str, value: Any, action: argparse.Action) -> Any:
    """``value`` as the command line's parser would have made it, or ParameterError."""
    def wrong(kind: str) -> ParameterError:
        return ParameterError(f"--config {path}: {key} must be {kind}, got {value!r}")

    if action.nargs == 0 or isinstance(action, argparse.BooleanOptionalAction):  # a flag
        if not isinstance(value, bool):
            raise wrong("true or false")
        return value if action.const is not False else not value
    if isinstance(action.default, list):  # repeatable (--vary, --resonance): a list of strings, or one
        items = value if isinstance(value, list) else [value]
        if not all(isinstance(item, str) for item in items):
            raise wrong("a string or a list of strings")
        return items
    if action.type is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise wrong("an integer")
    elif action.type is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise wrong("a number")
        value = float(value)
    elif action.type is Path:
        if not isinstance(value, str):
            raise wrong("a file name")
        value = Path(value)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        value = str(value)  # --target 633, --model given as a string
    elif not isinstance(value, str):
        raise wrong("a string")
    if action.choices is not None and value not in action.choices:
        raise wrong(f"one of {', '.join(map(str, action.choices))}")
    return value


def _parameter(path: Path, where: str, name: str, value: Any) -> float:
    if name not in UNITS:
        raise ParameterError(f"--config {path}: {where}{name!r} is not a parameter; known: {', '.join(UNITS)}")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"--config {path}: {where}{name} must be a number ({UNITS[name][0]}), got {value!r}")
    return float(value)


def split(path: Path, data: dict[str, Any], command: str,
          actions: Sequence[argparse.Action]) -> tuple[dict[str, float], dict[str, Any]]:
    """The file's parameters (name -> value) and options (dest -> value) for ``command``,
    whose parser has ``actions``; every key checked."""
    options = {_key(a): a for a in actions if any(o.startswith("--") for o in a.option_strings)
               and a.dest not in NOT_IN_A_FILE}
    parameters: dict[str, float] = {}
    chosen: dict[str, Any] = {}
    for raw, value in data.items():
        key = raw.replace("-", "_")
        if isinstance(value, dict):
            if key not in SECTIONS:
                raise ParameterError(f"--config {path}: [{raw}] is not a table of parameters; "
                                     f"use {', '.join(f'[{s}]' for s in SECTIONS)}, or top-level NAME = VALUE")
            for name, number in value.items():
                if name in parameters:
                    raise ParameterError(f"--config {path}: {name} is given twice")
                parameters[name] = _parameter(path, f"[{raw}] ", name, number)
        elif key in UNITS:
            if key in parameters:
                raise ParameterError(f"--config {path}: {key} is given twice")
            parameters[key] = _parameter(path, "", key, value)
        elif key in options:
            chosen[options[key].dest] = _value(path, key, value, options[key])
        else:
            raise ParameterError(f"--config {path}: unknown key {raw!r}: not a parameter ({', '.join(UNITS)}) "
                                 f"nor an option of {command} ({', '.join(sorted(options))})")
    return parameters, chosen


def with_config(command: argparse.ArgumentParser, name: str, argv: Sequence[str],
                args: argparse.Namespace) -> argparse.Namespace:
    """``args`` of the command ``name`` parsed again from ``argv`` (the words after the command)
    over the options of the file ``args.config``, its parameters in ``config_parameters``."""
    parameters, options = split(args.config, read(args.config), name, command._actions)
    # argparse leaves alone what the namespace already holds, and fills in the rest with the
    # defaults: so the file's options stand where the command line gives none
    merged = command.parse_args(list(argv), namespace=argparse.Namespace(**options))
    merged.command, merged.config_parameters = name, parameters
    return merged


__all__ = ["SECTIONS", "read", "split", "with_config"]
