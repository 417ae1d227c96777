"""Annotated rgb8 view of a colour image and its landmark detection (for rviz / image_view)."""
import cv2
import numpy as np

from jaco_hand_teleop.detection.landmark_detector import LandmarkDetection

# the hand's bones as landmark pairs: thumb, then each finger from the wrist
BONES = ((0, 1), (1, 2), (2, 3), (3, 4), (0, 5), (5, 6), (6, 7), (7, 8), (5, 9), (9, 10), (10, 11), (11, 12),
         (9, 13), (13, 14), (14, 15), (15, 16), (13, 17), (0, 17), (17, 18), (18, 19), (19, 20))
BONE_COLOUR = (0, 200, 255)
JOINT_COLOUR = (255, 80, 0)
CENTRE_COLOUR = (255, 0, 255)


def landmark_debug_image(rgb: np.ndarray, detection: LandmarkDetection) -> np.ndarray:
    """uint8 HxWx3 RGB copy of ``rgb`` with the reported hand's bones and joints, its palm centre and a status
    line (open/closed, depth and where the depth came from)."""
    image = np.array(rgb, np.uint8, copy=True)
    obs = detection.observation
    if obs.present and detection.landmarks is not None:
        points = np.rint(detection.landmarks.pixels).astype(int)
        for a, b in BONES:
            cv2.line(image, tuple(points[a]), tuple(points[b]), BONE_COLOUR, 2, cv2.LINE_AA)
        for point in points:
            cv2.circle(image, tuple(point), 3, JOINT_COLOUR, -1)
        cv2.circle(image, (obs.u, obs.v), 6, CENTRE_COLOUR, -1)
        text = (f"{'OPEN' if obs.is_open else 'FIST'} {obs.open_confidence:.2f}  z {obs.position[2]:.2f} m "
                f"({detection.depth_source})")
    else:
        text = detection.status + (f": {detection.message}" if detection.message else "")
    cv2.putText(image, text[:80], (6, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 0), 1, cv2.LINE_AA)
    return image
