"""Parameters of the Cartesian keep-out zones, declared once for the regulator and the hardware interface (each
node's YAML has a ``keep_out`` group; the zones are the same, the braking is each layer's own)."""
from dataclasses import dataclass
from typing import Any, Mapping, Tuple

from jaco_hand_teleop.config_loading import load_config, param
from jaco_hand_teleop.errors import ConfigError


@dataclass(frozen=True)
class KeepOutConfig:
    """Zones in the base link's frame that the chosen points (link origins) never enter; see the YAMLs."""

    enabled: bool = param(True, doc="false = no keep-out zones")
    base_link: str = param("j2n6s300_link_base", doc="the zones' frame: the arm's base link")
    points: Tuple[str, ...] = param(("j2n6s300_end_effector", "j2n6s300_link_5"),
                                    doc="links whose origins stay out of the zones; the first is the tool")
    table_top: float = param(0.0, unit="m", low=-10.0, high=10.0, doc="height of the table plane")
    table_margin: float = param(0.005, unit="m", low=0.0, high=1.0, doc="the points stay this far above it")
    base_radius: float = param(0.12, unit="m", low=0.0, high=5.0, doc="cylinder round the base's z axis ...")
    base_height: float = param(0.35, unit="m", low=-10.0, high=10.0, doc="... up to this height")
    box_min: Tuple[float, ...] = param((-0.95, -0.95, -0.5), unit="m", length=3, low=-100.0, high=100.0,
                                       doc="workspace box the points stay inside: lowest corner")
    box_max: Tuple[float, ...] = param((0.95, 0.95, 1.25), unit="m", length=3, low=-100.0, high=100.0,
                                       doc="highest corner")
    deceleration: float = param(0.5, unit="m/s^2", low=0.01, high=100.0,
                                doc="a point heading for a zone is braked at this")
    stop_distance: float = param(0.002, unit="m", low=0.0, high=0.1,
                                 doc="the approach stops this far outside a zone")

    def __post_init__(self):
        if not self.points:
            raise ValueError("points: at least one link is needed")
        if any(low >= high for low, high in zip(self.box_min, self.box_max)):
            raise ValueError(f"box_min {self.box_min} must be below box_max {self.box_max} on every axis")


def split_keep_out(params: Mapping[str, Any], section: str) -> Tuple[dict, KeepOutConfig]:
    """(the node's parameters without ``keep_out``, the loaded :class:`KeepOutConfig`). Raises ConfigError."""
    if not isinstance(params, Mapping):
        raise ConfigError(f"{section}: expected a mapping of parameters, got {params!r}")
    rest = dict(params)
    return rest, load_config(KeepOutConfig, rest.pop("keep_out", None) or {}, section=f"{section}.keep_out")
