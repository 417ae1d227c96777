"""4x4 poses <-> geometry_msgs/TransformStamped (tf messages) and geometry_msgs/Pose, for the nodes."""
import numpy as np
import rospy
from geometry_msgs.msg import TransformStamped
from scipy.spatial.transform import Rotation


def transform_msg(parent: str, child: str, pose: np.ndarray, stamp: rospy.Time) -> TransformStamped:
    """The tf message placing ``child`` at ``pose`` (4x4, translation [m]) in ``parent``."""
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = (float(v) for v in pose[:3, 3])
    r = t.transform.rotation
    r.x, r.y, r.z, r.w = (float(v) for v in Rotation.from_matrix(pose[:3, :3]).as_quat())
    return t


def pose_from_msg(t: TransformStamped) -> np.ndarray:
    """The 4x4 pose a tf message describes (child in parent)."""
    pose = np.eye(4)
    r, p = t.transform.rotation, t.transform.translation
    pose[:3, :3] = Rotation.from_quat([r.x, r.y, r.z, r.w]).as_matrix()
    pose[:3, 3] = (p.x, p.y, p.z)
    return pose


def pose_msg_to_matrix(pose) -> np.ndarray:
    """The 4x4 pose of a geometry_msgs/Pose. Raises ValueError for a quaternion far from unit length (> 1 %)."""
    o, p = pose.orientation, pose.position
    quaternion = np.array([o.x, o.y, o.z, o.w], float)
    norm = float(np.linalg.norm(quaternion))
    if not np.all(np.isfinite(quaternion)) or abs(norm - 1.0) > 0.01:
        raise ValueError(f"orientation quaternion has norm {norm:.3g}, not 1")
    matrix = np.eye(4)
    matrix[:3, :3] = Rotation.from_quat(quaternion / norm).as_matrix()
    matrix[:3, 3] = (p.x, p.y, p.z)
    return matrix
