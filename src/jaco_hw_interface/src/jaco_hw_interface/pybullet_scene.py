"""The simulated workspace around the arm: a table under the arm's base and one small graspable box on it."""
from dataclasses import dataclass
from typing import Sequence


@dataclass(frozen=True)
class SceneBodies:
    """PyBullet body ids of the scene."""

    table: int
    graspable: int


def build_scene(client, table_center: Sequence[float], table_size: Sequence[float], table_top: float,
                object_position: Sequence[float], object_size: float, object_mass: float,
                friction: float) -> SceneBodies:
    """Create, in the PyBullet ``client``, a static table whose top is at height ``table_top`` [m] (world frame =
    arm base frame), centred at ``table_center`` (x, y) [m] with ``table_size`` (x, y, thickness) [m], and a cube
    of edge ``object_size`` [m] and ``object_mass`` [kg] resting on it at ``object_position`` (x, y) [m]."""
    half = [table_size[0] / 2, table_size[1] / 2, table_size[2] / 2]
    table = client.createMultiBody(
        baseMass=0.0,
        baseCollisionShapeIndex=client.createCollisionShape(client.GEOM_BOX, halfExtents=half),
        baseVisualShapeIndex=client.createVisualShape(client.GEOM_BOX, halfExtents=half,
                                                      rgbaColor=[0.55, 0.4, 0.25, 1]),
        basePosition=[table_center[0], table_center[1], table_top - half[2]])
    edge = [object_size / 2] * 3
    graspable = client.createMultiBody(
        baseMass=object_mass,
        baseCollisionShapeIndex=client.createCollisionShape(client.GEOM_BOX, halfExtents=edge),
        baseVisualShapeIndex=client.createVisualShape(client.GEOM_BOX, halfExtents=edge, rgbaColor=[0.9, 0.2, 0.1, 1]),
        basePosition=[object_position[0], object_position[1], table_top + object_size / 2])
    for body in (table, graspable):
        client.changeDynamics(body, -1, lateralFriction=friction, spinningFriction=0.001, rollingFriction=0.0001)
    return SceneBodies(table=table, graspable=graspable)
