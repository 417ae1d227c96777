"""Load a parameter mapping (YAML / ROS parameters) into a frozen dataclass, validating it once.

Declare parameters as dataclass fields with :func:`param`, giving the default, the unit and the allowed range or
choices. :func:`load_config` then rejects unknown keys (listing the known ones), wrong types and out-of-range
values with a :class:`~jaco_hand_teleop.errors.ConfigError` that names the key and what is allowed::

    @dataclass(frozen=True)
    class FilterConfig:
        min_cutoff: float = param(1.0, unit="Hz", low=0.0, low_open=True)
        mode: str = param("tracking", choices=("tracking", "joystick"))

    cfg = load_config(FilterConfig, {"min_cutoff": 2.0}, section="regulator")
"""
import dataclasses
import math
import typing
from typing import Any, Mapping, Optional, Sequence, Type, TypeVar

import yaml

from jaco_hand_teleop.errors import ConfigError

T = TypeVar("T")


def param(default: Any, *, unit: str = "", low: Optional[float] = None, high: Optional[float] = None,
          low_open: bool = False, high_open: bool = False, choices: Optional[Sequence[Any]] = None,
          length: Optional[int] = None, doc: str = "") -> Any:
    """A dataclass field with validation metadata. ``length`` fixes the size of a list value; ``low``/``high``
    then bound every element. Mutable defaults (lists) are copied per instance (stored as tuples)."""
    meta = dict(unit=unit, low=low, high=high, low_open=low_open, high_open=high_open, choices=choices,
                length=length, doc=doc)
    if isinstance(default, (list, tuple)):
        frozen = tuple(default)
        return dataclasses.field(default_factory=lambda: frozen, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def _allowed(meta: Mapping[str, Any]) -> str:
    if meta.get("choices") is not None:
        return "one of " + ", ".join(repr(c) for c in meta["choices"])
    lo = "(" if meta.get("low_open") else "["
    hi = ")" if meta.get("high_open") else "]"
    low = "-inf" if meta.get("low") is None else repr(meta["low"])
    high = "inf" if meta.get("high") is None else repr(meta["high"])
    unit = f" {meta['unit']}" if meta.get("unit") else ""
    return f"{lo}{low}, {high}{hi}{unit}"


def _check_number(key: str, value: Any, meta: Mapping[str, Any], want_int: bool) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{key}: expected a number in {_allowed(meta)}, got {value!r}")
    if want_int and not float(value).is_integer():
        raise ConfigError(f"{key}: expected an integer in {_allowed(meta)}, got {value!r}")
    if not math.isfinite(value) and not (math.isinf(value) and meta.get("high") is None and value > 0):
        raise ConfigError(f"{key}: expected a finite number in {_allowed(meta)}, got {value!r}")
    low, high = meta.get("low"), meta.get("high")
    bad = (low is not None and (value < low or (meta.get("low_open") and value == low))) or \
          (high is not None and (value > high or (meta.get("high_open") and value == high)))
    if bad:
        raise ConfigError(f"{key}: {value!r} is out of range, allowed {_allowed(meta)}")
    return int(value) if want_int else float(value)


def _convert(key: str, value: Any, field: dataclasses.Field, kind: Any) -> Any:
    meta = field.metadata
    kind = typing.get_origin(kind) or kind
    if meta.get("choices") is not None and not isinstance(value, (list, tuple)):
        if value not in meta["choices"]:
            raise ConfigError(f"{key}: {value!r} is not allowed, use {_allowed(meta)}")
        return value
    if kind is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{key}: expected true or false, got {value!r}")
        return value
    if kind in (int, float):
        return _check_number(key, value, meta, kind is int)
    if kind is str:
        if not isinstance(value, str):
            raise ConfigError(f"{key}: expected a string, got {value!r}")
        return value
    if kind is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{key}: expected a list, got {value!r}")
        if meta.get("length") is not None and len(value) != meta["length"]:
            raise ConfigError(f"{key}: expected a list of {meta['length']} values, got {len(value)}")
        if meta.get("low") is not None or meta.get("high") is not None or meta.get("unit"):
            return tuple(_check_number(f"{key}[{i}]", v, meta, False) for i, v in enumerate(value))
        return tuple(value)
    return value


def load_config(cls: Type[T], values: Optional[Mapping[str, Any]] = None, section: str = "") -> T:
    """Build ``cls`` from ``values`` (missing keys take their defaults), validating every key once.

    Raises ConfigError naming ``section.key`` and the allowed range or choices."""
    if values is not None and not isinstance(values, Mapping):  # e.g. `rosparam set /node 5`
        raise ConfigError(f"{section or cls.__name__}: expected a mapping of parameters, got {values!r}")
    values = dict(values or {})
    prefix = f"{section}." if section else ""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    unknown = sorted(set(values) - set(fields))
    if unknown:
        raise ConfigError(f"{prefix}{unknown[0]}: unknown parameter; known parameters are "
                          + ", ".join(sorted(fields)))
    kwargs = {}
    for name, field in fields.items():
        if name in values:
            kwargs[name] = _convert(prefix + name, values[name], field, hints[name])
    try:
        cfg = cls(**kwargs)
    except ConfigError:
        raise
    except (TypeError, ValueError) as exc:  # a __post_init__ cross-check
        raise ConfigError(f"{section or cls.__name__}: {exc}") from None
    for name, field in fields.items():  # defaults are validated too, so a wrong default cannot slip through
        if name not in values:
            _convert(prefix + name, getattr(cfg, name), field, hints[name])
    return cfg


def load_yaml_section(path: str, section: str) -> Mapping[str, Any]:
    """The mapping under top-level key ``section`` of the YAML file at ``path`` (empty if absent)."""
    try:
        with open(path, encoding="utf-8") as stream:
            data = yaml.safe_load(stream) or {}
    except OSError as exc:
        raise ConfigError(f"cannot read parameter file {path}: {exc.strerror}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"parameter file {path} is not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"parameter file {path}: expected a mapping of sections at top level")
    section_values = data.get(section, {}) or {}
    if not isinstance(section_values, dict):
        raise ConfigError(f"{path}: section {section!r} must be a mapping of parameters")
    return section_values
