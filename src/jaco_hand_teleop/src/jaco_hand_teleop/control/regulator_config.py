"""Every parameter of the regulator node, declared once (defaults, units, ranges); values in config/regulator.yaml."""
from dataclasses import dataclass
from typing import Tuple

from jaco_hand_teleop.config_loading import param
from jaco_hand_teleop.control.controllers import CONTROLLER_CHOICES
from jaco_hand_teleop.control.hand_plausibility import HandPlausibilityLimits
from jaco_hand_teleop.control.velocity_ik import VelocityIkSettings

MODE_CHOICES = ("tracking", "joystick")


@dataclass(frozen=True)
class RegulatorConfig:
    """Regulator parameters; see config/regulator.yaml for what each one means."""

    # robot model
    urdf: str = param("j2n6s300", doc="robot_description (the parameter), a jaco_description variant name or "
                                      "a URDF file path")
    base_link: str = param("j2n6s300_link_base")
    tip_link: str = param("j2n6s300_end_effector")
    # loop
    rate_hz: float = param(100.0, unit="Hz", low=10.0, high=1000.0)
    mode: str = param("tracking", choices=MODE_CHOICES)
    controller: str = param("p", choices=CONTROLLER_CHOICES)
    p_gain: float = param(0.04, unit="per step", low=0.0, high=1.0, low_open=True)
    pi_k_i: float = param(-0.2154, unit="per step", low=-1.0, high=1.0)
    pi_k_p: float = param(0.3197, unit="per step", low=0.0, high=1.0, low_open=True)
    track_orientation: bool = param(False)
    feedforward: bool = param(True, doc="add the palm's filtered velocity to the tracking command")
    feedforward_cutoff: float = param(5.0, unit="Hz", low=0.0, high=15.0, low_open=True)
    # camera -> robot base: looked up in tf (base_link -> the observation's frame) by the node
    motion_scale: float = param(0.5, unit="1", low=0.0, high=5.0, low_open=True)
    # hand input
    hand_period_range: Tuple[float, ...] = param((0.01, 0.1), unit="s", length=2, low=0.001, high=1.0)
    hand_gap_periods: float = param(1.25, unit="periods", low=1.0, high=10.0)
    hand_lost_periods: float = param(6.0, unit="periods", low=1.0, high=50.0)
    hand_stamp_tolerance: float = param(0.5, unit="s", low=0.0, high=10.0, low_open=True)
    hand_depth_range: Tuple[float, ...] = param((0.2, 5.0), unit="m", length=2, low=0.0, high=100.0)
    hand_max_off_axis: Tuple[float, ...] = param((0.8, 0.65), unit="rad", length=2, low=0.0, high=1.57,
                                                 low_open=True)
    hand_max_speed: float = param(3.0, unit="m/s", low=0.0, high=20.0, low_open=True)
    hand_position_noise: float = param(0.03, unit="m", low=0.0, high=1.0)
    quaternion_tolerance: float = param(0.05, unit="1", low=0.0, high=0.5, low_open=True)
    joint_state_timeout: float = param(0.1, unit="s", low=0.0, high=2.0, low_open=True)
    joint_state_lost_after: float = param(0.5, unit="s", low=0.0, high=10.0)
    min_confidence: float = param(0.3, unit="1", low=0.0, high=1.0)
    orientation_min_confidence: float = param(0.5, unit="1", low=0.0, high=1.0)
    filter_min_cutoff: float = param(1.0, unit="Hz", low=0.0, low_open=True)
    filter_beta: float = param(5.0, unit="Hz per m/s", low=0.0)
    filter_d_cutoff: float = param(1.0, unit="Hz", low=0.0, low_open=True)
    orientation_filter_min_cutoff: float = param(1.0, unit="Hz", low=0.0, low_open=True)
    orientation_filter_beta: float = param(0.5, unit="Hz per rad/s", low=0.0)
    gripper_switch_frames: int = param(3, unit="frames", low=1, high=100)
    gripper_open_value: float = param(0.0, unit="1", low=0.0, high=1.0)
    gripper_closed_value: float = param(1.0, unit="1", low=0.0, high=1.0)
    # engage and clutch
    engage_dwell: float = param(0.5, unit="s", low=0.0, high=10.0)
    engage_still_radius: float = param(0.02, unit="m", low=0.0, high=0.5, low_open=True)
    disengage_distance: float = param(0.35, unit="m", low=0.0, high=5.0)
    reacquire_time: float = param(0.5, unit="s", low=0.0, high=5.0)
    # joystick
    joystick_radius: float = param(0.05, unit="m", low=0.0, high=1.0)
    joystick_ramp: float = param(0.10, unit="m", low=0.0, high=1.0, low_open=True)
    joystick_max_speed: float = param(0.10, unit="m/s", low=0.0, high=0.25)
    # limits
    tool_speed_cap: float = param(0.15, unit="m/s", low=0.0, high=0.25, low_open=True)
    tool_angular_speed_cap: float = param(1.0, unit="rad/s", low=0.0, high=3.0, low_open=True)
    joint_acceleration_limit: float = param(2.0, unit="rad/s^2", low=0.0, high=50.0, low_open=True)
    stop_deceleration: float = param(12.0, unit="rad/s^2", low=0.0, high=50.0, low_open=True)
    joint_velocity_fraction: float = param(1.0, unit="1", low=0.0, high=1.0, low_open=True)
    joint_limit_margin: float = param(0.05, unit="rad", low=0.0, high=0.5)
    # velocity IK
    orientation_length: float = param(0.2, unit="m", low=0.0, high=2.0, low_open=True)
    singular_band: float = param(0.08, unit="1", low=0.0, high=1.0, low_open=True)
    damping_max: float = param(0.02, unit="1", low=0.0, high=1.0, low_open=True)
    null_space_gain: float = param(0.3, unit="rad/s", low=0.0, high=5.0)
    # go to pose (the ~go_to_pose service)
    go_to_pose_speed_fraction: float = param(0.3, unit="1", low=0.0, high=1.0, low_open=True)
    go_to_pose_time_budget: float = param(0.2, unit="s", low=0.001, high=5.0)
    # outputs
    status_rate_hz: float = param(2.0, unit="Hz", low=0.1, high=100.0)
    marker_rate_hz: float = param(10.0, unit="Hz", low=0.0, high=100.0)

    def __post_init__(self):
        for key in ("hand_period_range", "hand_depth_range"):
            low, high = getattr(self, key)
            if low >= high:
                raise ValueError(f"{key}: the first value ({low}) must be below the second ({high})")

    def plausibility_limits(self) -> HandPlausibilityLimits:
        """The hand-plausibility part of this config."""
        return HandPlausibilityLimits(depth_range=self.hand_depth_range, max_off_axis=self.hand_max_off_axis,
                                      max_speed=self.hand_max_speed, position_noise=self.hand_position_noise,
                                      quaternion_tolerance=self.quaternion_tolerance,
                                      orientation_min_confidence=self.orientation_min_confidence)

    def ik_settings(self) -> VelocityIkSettings:
        """The velocity-IK part of this config."""
        return VelocityIkSettings(orientation_length=self.orientation_length, singular_band=self.singular_band,
                                  damping_max=self.damping_max, null_space_gain=self.null_space_gain)
