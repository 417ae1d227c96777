"""The registry of hardware backends: a ``type`` name -> a :class:`~jaco_hw_interface.robot_hw.RobotHW` subclass.

Adding an arm's API means writing one backend class decorated with ``@register_backend("name")`` in a module
listed in ``BUILTIN_MODULES`` (or imported before :func:`backend_class` is called)."""
import importlib
from typing import Dict, Tuple, Type

from jaco_hand_teleop.errors import ConfigError
from jaco_hw_interface.robot_hw import RobotHW

BUILTIN_MODULES = ("jaco_hw_interface.pybullet_backend", "jaco_hw_interface.kinova_backend",
                   "jaco_hw_interface.kinova_ros_backend")

_BACKENDS: Dict[str, Type[RobotHW]] = {}


def register_backend(name: str):
    """Class decorator: make the backend available as ``type: name``. The class must set ``Config``."""
    def decorate(cls: Type[RobotHW]) -> Type[RobotHW]:
        if not (isinstance(cls, type) and issubclass(cls, RobotHW)) or cls.Config is None:
            raise TypeError(f"backend {name!r}: {cls!r} must subclass RobotHW and set Config")
        if _BACKENDS.get(name, cls) is not cls:
            raise ValueError(f"backend type {name!r} is already registered by {_BACKENDS[name].__name__}")
        _BACKENDS[name] = cls
        return cls
    return decorate


def _load_builtins() -> None:
    for module in BUILTIN_MODULES:
        importlib.import_module(module)


def known_backends() -> Tuple[str, ...]:
    """The registered type names, sorted."""
    _load_builtins()
    return tuple(sorted(_BACKENDS))


def backend_class(name: str) -> Type[RobotHW]:
    """The backend class for ``type: name``; ConfigError listing the known types when there is none."""
    _load_builtins()
    if name not in _BACKENDS:
        raise ConfigError(f"type: unknown hardware backend {name!r}; known backends are: "
                          + ", ".join(sorted(_BACKENDS)))
    return _BACKENDS[name]
