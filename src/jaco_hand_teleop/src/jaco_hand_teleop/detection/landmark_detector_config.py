"""Parameters of the landmark hand detector (declared once; the YAML is config/landmark_detector.yaml)."""
from dataclasses import dataclass

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class LandmarkDetectorConfig:
    """Every tunable of :class:`~jaco_hand_teleop.detection.landmark_detector.LandmarkDetector` and its model."""

    depth_image: bool = param(False, doc="node: also use a depth image registered to the colour image "
                                         "(/camera/depth/image_raw, remapped to e.g. an aligned_depth_to_color topic)")
    max_hands: int = param(1, low=1, high=4, doc="hands the model looks for; the largest one is reported")
    model_complexity: int = param(1, choices=(0, 1), doc="MediaPipe landmark model: 0 lite, 1 full")
    min_detection_confidence: float = param(0.5, low=0.0, high=1.0, doc="palm detector score to report a hand")
    min_tracking_confidence: float = param(0.5, low=0.0, high=1.0,
                                           doc="landmark presence score to keep tracking without a new detection")
    palm_length: float = param(0.095, unit="m", low=0.05, high=0.15,
                               doc="wrist to middle-finger knuckle of the user's hand: sets the metric depth "
                                   "when there is no depth image (depth error = relative error of this length)")
    extension_threshold: float = param(1.1, low=0.8, high=1.5,
                                       doc="tip-to-wrist / PIP-to-wrist ratio above which a finger is extended")
    extension_scale: float = param(0.05, low=0.005, high=0.5, doc="ratio margin that counts a finger 73 % extended")
    plane_rms_scale: float = param(0.01, unit="m", low=0.0001, high=0.1,
                                   doc="palm plane residual at which the orientation confidence halves")
    min_range: float = param(0.2, unit="m", low=0.0, doc="depth readings nearer than this are holes")
    max_range: float = param(4.0, unit="m", low=0.1, doc="depth readings farther than this are holes")
    depth_offset_open: float = param(0.016, unit="m", low=0.0, high=0.1,
                                     doc="palm centre behind the depth seen at it, open hand (half the palm)")
    depth_offset_closed: float = param(0.035, unit="m", low=0.0, high=0.1,
                                       doc="palm centre behind the depth seen at it, fist (curled fingers in front)")
    depth_disc: float = param(0.25, low=0.05, high=1.0,
                              doc="depth is the median in a disc of this radius [palm lengths] at the palm centre")
    depth_max_age: float = param(0.1, unit="s", low=0.0, high=5.0,
                                 doc="a depth image older or newer than this against the colour image is not used")

    def __post_init__(self):
        if self.min_range >= self.max_range:
            raise ValueError(f"min_range ({self.min_range} m) must be below max_range ({self.max_range} m)")
