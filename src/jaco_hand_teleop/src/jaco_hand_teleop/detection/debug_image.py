"""Annotated rgb8 view of a depth image and its detection (for rviz / image_view)."""
import cv2
import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.hand_detector import Detection

NEAR, FAR = 0.4, 3.0          # [m] depth range mapped from white to black
HAND_TINT = np.array([0, 160, 255], np.uint8)
FINGER_TINT = np.array([255, 80, 0], np.uint8)
FOREARM_TINT = np.array([0, 200, 60], np.uint8)
AXIS_LENGTH = 0.08            # [m] drawn length of the finger axis


def debug_image(depth: np.ndarray, detection: Detection, intrinsics: CameraIntrinsics) -> np.ndarray:
    """uint8 HxWx3 RGB of ``depth`` (uint16 [mm] or float [m]): grey depth (holes dark blue), the hand's parts
    tinted, the palm disc, the finger axis and a status line."""
    metres = depth.astype(np.float32) * np.float32(0.001 if depth.dtype == np.uint16 else 1.0)
    hole = ~(metres > 0)
    grey = (255 * np.clip((FAR - np.nan_to_num(metres)) / (FAR - NEAR), 0, 1)).astype(np.uint8)
    image = np.repeat(grey[:, :, None], 3, axis=2)
    image[hole] = (0, 0, 60)
    parts, obs = detection.parts, detection.observation
    if parts is not None and obs.present:
        (r0, c0), k = parts.origin, parts.step
        view = image[r0:r0 + k * parts.mask.shape[0], c0:c0 + k * parts.mask.shape[1]]
        for select, tint in ((parts.mask, HAND_TINT), (parts.fingers, FINGER_TINT), (parts.forearm, FOREARM_TINT)):
            select = np.kron(select, np.ones((k, k), bool))[:view.shape[0], :view.shape[1]]  # crop px -> image px
            view[select] = (view[select] // 2 + tint // 2)
        cv2.circle(image, (obs.u, obs.v), int(parts.palm_radius), (255, 255, 0), 1)
        cv2.circle(image, (obs.u, obs.v), 3, (255, 0, 0), -1)
        tip = intrinsics.project(np.asarray(obs.position) + AXIS_LENGTH * detection.pose.finger_axis)
        if np.all(np.isfinite(tip)):
            cv2.line(image, (obs.u, obs.v), (int(tip[0]), int(tip[1])), (255, 0, 255), 2)
        text = (f"{'OPEN' if obs.is_open else 'FIST'} {obs.open_confidence:.2f}  z {obs.position[2]:.2f} m"
                f"{'  tracked' if detection.tracked else ''}")
    else:
        text = detection.status + (f": {detection.message}" if detection.message else "")
    cv2.putText(image, text[:80], (6, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 0), 1, cv2.LINE_AA)
    return image
