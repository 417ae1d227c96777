"""Exception hierarchy of the teleoperation stack. Messages name the problem and, where there is a choice, list
the valid choices, so that a node can print ``str(error)`` as its one-line explanation."""


class TeleopError(Exception):
    """Base class of every error this project raises on purpose."""


class ConfigError(TeleopError, ValueError):
    """A parameter is missing, unknown, of the wrong type or out of its allowed range."""


class ModelError(TeleopError, ValueError):
    """A robot description (URDF) cannot be used: malformed XML, missing link, unusable chain."""


class HardwareError(TeleopError, RuntimeError):
    """The arm or its API refused, failed or could not be reached."""
