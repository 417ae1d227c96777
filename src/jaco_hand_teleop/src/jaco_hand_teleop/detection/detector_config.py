"""Parameters of the hand detector (declared once; the YAML is config/detector.yaml)."""
from dataclasses import dataclass

import numpy as np

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class DetectorConfig:
    """Every tunable of :class:`~jaco_hand_teleop.detection.hand_detector.HandDetector`.

    The palm offsets are calibrated on synthetic_camera scenes (see config/detector.yaml)."""

    min_range: float = param(0.4, unit="m", low=0.0, doc="readings nearer than this are treated as holes")
    max_range: float = param(4.0, unit="m", low=0.1, doc="readings farther than this are treated as holes")
    coarse_spacing: float = param(0.0069, unit="rad", low=0.001, high=0.03,
                                  doc="angle between the samples of the coarse search image (4 px of a 580 px "
                                      "focal length): the same in metres at any resolution")
    dense_fraction: float = param(0.6, low=0.0, high=1.0,
                                  doc="an image with fewer readings than this share of the pixels near readings is "
                                      "sparse (active stereo at range): its holes are filled first")
    hole_fill: float = param(0.02, unit="m", low=0.0, high=0.05,
                             doc="in a sparse image, gaps up to about twice this wide (at 1 m) inside a surface are "
                                 "filled with the nearer side's depth")
    jump_base: float = param(0.02, unit="m", low=0.001, high=0.5,
                             doc="depth step between neighbouring coarse pixels that separates two objects")
    jump_per_m2: float = param(0.01, unit="1/m", low=0.0, high=0.5,
                               doc="growth of that step with depth squared (the Kinect's quantisation)")
    max_hand_distance: float = param(2.0, unit="m", low=0.5, high=10.0,
                                     doc="the user's hand is nearer than this (farther objects are background)")
    min_hand_area: float = param(0.003, unit="m^2", low=0.0, doc="smallest visible hand (+forearm) area")
    max_hand_area: float = param(0.06, unit="m^2", low=0.001,
                                 doc="larger components are cut to a depth band from their nearest point")
    hand_depth_band: float = param(0.2, unit="m", low=0.02, high=1.0,
                                   doc="depth band kept behind the nearest point of an oversized component")
    min_free_outline: float = param(0.5, low=0.0, high=1.0,
                                    doc="share of a hand's outline that must border holes or farther objects")
    min_palm_radius: float = param(0.02, unit="m", low=0.0, doc="smallest inscribed palm radius of a hand")
    max_palm_radius: float = param(0.065, unit="m", low=0.01, doc="largest inscribed palm radius of a hand")
    arm_prior: str = param("silhouette", choices=("silhouette", "below", "none"),
                           doc="silhouette: a free-standing silhouette's arm leaves it where it runs out of the "
                               "image (any side), else downwards; below: always downwards in the image; none: no "
                               "prior")
    thick_radius: float = param(0.03, unit="m", low=0.005, high=0.1,
                                doc="parts with a larger inscribed radius are palm or arm, never a finger")
    palm_search_radius: float = param(0.09, unit="m", low=0.01, high=0.5,
                                      doc="the palm centre is looked for this far from the palm's top")
    palm_choice_prior: float = param(2.71, low=0.0, high=100.0,
                                     doc="score of the arm prior's palm among the silhouette's width maxima")
    palm_choice_depth: float = param(9.71, unit="1/m", low=0.0, high=1000.0,
                                     doc="score lost per metre a width maximum lies behind the object's nearest point")
    palm_choice_height: float = param(14.53, unit="1/m", low=0.0, high=1000.0,
                                      doc="score lost per metre a width maximum lies below the object's top")
    palm_model: str = param("builtin", doc="learned palm choice among the width maxima: builtin (the shipped "
                                           "model), none (the scored choice alone) or the path of a .npz model")
    finger_width_ratio: float = param(0.5, low=0.05, high=0.95,
                                      doc="parts thinner than this fraction of the palm radius are fingers")
    forearm_distance_ratio: float = param(1.7, low=1.0, high=5.0,
                                          doc="thick parts farther than this many palm radii are forearm")
    hand_reach_ratio: float = param(3.6, low=1.5, high=8.0,
                                    doc="fingers are looked for within this many palm radii of the centre")
    open_reach: float = param(0.0867, unit="m", low=0.0, high=0.5,
                              doc="hand reaching farther than this beyond the palm centre is open")
    open_reach_scale: float = param(0.01, unit="m", low=0.0001, high=0.2,
                                    doc="reach distance from the threshold that gives 73 % confidence")
    open_finger_area: float = param(0.94, unit="palm radii^2", low=0.0, high=10.0,
                                    doc="a hand reaching beyond open_reach is open only with this much finger area")
    open_plane_rms: float = param(0.0022, unit="m", low=0.0, high=0.05,
                                  doc="a hand cut by the image border and not clearly open (short reach or no "
                                      "fingers) is open when its palm plane fit residual is below this")
    open_plane_rms_scale: float = param(0.001, unit="m", low=0.0001, high=0.05,
                                        doc="residual distance from open_plane_rms that gives 73 % confidence")
    openness_model: str = param("builtin", doc="learned open/closed decision: builtin (the shipped model), none "
                                               "(the rule alone) or the path of a .npz model")
    palm_offset_open: float = param(0.0161, unit="m", low=-0.1, high=0.1,
                                    doc="palm centre behind the palm disc's visible surface along the viewing ray, open")
    palm_offset_closed: float = param(0.0520, unit="m", low=-0.1, high=0.1,
                                      doc="palm centre behind the palm disc's visible surface along the viewing ray, fist")
    fist_front_weight: float = param(0.799, low=0.0, high=1.5,
                                     doc="share of the palm disc's depth behind a fist's front taken off its offset")
    plane_rms_scale: float = param(0.006, unit="m", low=0.0001, high=0.1,
                                   doc="palm plane fit residual at which orientation confidence halves")
    track_window: float = param(0.25, unit="m", low=0.02, high=2.0,
                                doc="half-width of the search window around the predicted hand")
    track_depth_window: float = param(0.2, unit="m", low=0.02, high=2.0,
                                      doc="depth half-range searched around the predicted hand")
    track_max_jump: float = param(0.2, unit="m", low=0.01, high=2.0,
                                  doc="a hand farther than this from the prediction starts a new track")
    track_timeout: float = param(0.5, unit="s", low=0.0, high=10.0,
                                 doc="after this long without a hand the track is dropped (full search)")

    def coarse_step(self, focal: float) -> int:
        """[px] sub-sampling of the coarse search image for a camera of focal length ``focal`` [px]."""
        return int(np.clip(round(self.coarse_spacing * focal), 1, 16))

    def hole_fill_px(self, focal: float) -> int:
        """[px] half-width of the hole filling window for a camera of focal length ``focal`` [px]."""
        return int(round(0.5 * self.hole_fill * focal))

    def __post_init__(self):
        if self.max_range <= self.min_range:
            raise ValueError(f"max_range ({self.max_range} m) must exceed min_range ({self.min_range} m)")
        if self.max_palm_radius <= self.min_palm_radius:
            raise ValueError(f"max_palm_radius ({self.max_palm_radius} m) must exceed min_palm_radius "
                             f"({self.min_palm_radius} m)")
        if self.max_hand_area <= self.min_hand_area:
            raise ValueError(f"max_hand_area ({self.max_hand_area} m^2) must exceed min_hand_area "
                             f"({self.min_hand_area} m^2)")
