"""What happened in a teleoperation session, from the streams a monitor records (pure: no rospy).

The monitor (scripts/session_report) feeds timestamped samples in; :meth:`SessionRecorder.summary` condenses
them into figures a person can check: detector error against the synthetic camera's truth, the regulator's
state changes, how closely the tool followed its target, the gripper's switches and whether the object rose."""
import bisect
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np

from jaco_hand_teleop.control.hand_input_timing import HandInputTiming
from jaco_hand_teleop.hand_observation import HandObservation

LIFT_SUCCESS = 0.10   # [m] the object counts as picked up when it rose this much above where it started
DROPOUT = 0.5         # [s] a hand_lost this short, back to the same state after it, counts as a dropout
ENGAGED = ("tracking", "joystick", "singularity", "joint_limit")   # states in which a loss is a hand_lost


@dataclass(frozen=True)
class SessionSummary:
    """Named figures of one session (lengths [m], times [s] since the session started)."""

    duration: float
    frames_truth: int                      # frames in which the synthetic person showed a hand
    frames_detected: int                   # of those, frames the detector reported a hand for
    false_detections: int                  # detector hands in frames without one
    palm_error_median: Optional[float]     # detected vs true palm centre
    palm_error_p90: Optional[float]
    open_agreement: Optional[float]        # [0..1] detected open/closed == truth
    states: Tuple[Tuple[float, str], ...]  # (time, state) at each change of the regulator's state, dropouts aside
    dropouts: int                          # brief hand_lost stops the session resumed from (see DROPOUT)
    tracking_error_median: Optional[float]  # tool to target distance while tracking
    tracking_error_max: Optional[float]
    tool_travel: float                     # path length of the tool
    gripper_switches: Tuple[Tuple[float, float, Tuple[float, ...]], ...]  # (time, command, tool xyz) per change
    object_rise: Optional[float]           # highest rise of the object above its start
    rates: Dict[str, float]                # [Hz] topic -> mean rate
    hand_latency_median: Optional[float]   # [s] image stamp -> detection received
    hand_latency_p99: Optional[float]
    hand_losses: int = 0                   # changes of the regulator's state to hand_lost
    hand_left: int = 0                     # the synthetic hand left the view (truth: shown -> not shown)
    hand_unseen: int = 0                   # stretches without a detected hand longer than the loss timeout
    loss_timeouts: Optional[Tuple[float, float]] = None   # [s] lowest, highest loss timeout those were judged by

    @property
    def engaged(self) -> bool:
        return any(state in ("tracking", "joystick") for _, state in self.states)

    @property
    def picked_up(self) -> bool:
        return self.object_rise is not None and self.object_rise >= LIFT_SUCCESS


def _median(values: List[float]) -> Optional[float]:
    return float(np.median(values)) if values else None


@dataclass
class SessionRecorder:
    """Collects samples; every ``t`` is [s] on the session's clock."""

    truth: Dict[int, HandObservation] = field(default_factory=dict)       # by image stamp [ns]
    detections: Dict[int, HandObservation] = field(default_factory=dict)  # by image stamp [ns]
    states: List[Tuple[float, str]] = field(default_factory=list)
    tool: List[Tuple[float, np.ndarray]] = field(default_factory=list)
    targets: List[Tuple[float, np.ndarray]] = field(default_factory=list)
    gripper: List[Tuple[float, float]] = field(default_factory=list)
    object_heights: List[float] = field(default_factory=list)
    topic_times: Dict[str, List[float]] = field(default_factory=dict)
    hand_latencies: List[float] = field(default_factory=list)   # [s]
    hand_arrivals: List[Tuple[float, bool]] = field(default_factory=list)   # (t, a hand detected) per /hand

    def tick(self, topic: str, t: float) -> None:
        self.topic_times.setdefault(topic, []).append(t)

    def add_state(self, t: float, state: str) -> None:
        if not self.states or self.states[-1][1] != state:
            self.states.append((t, state))

    def add_gripper(self, t: float, command: float) -> None:
        if not self.gripper or self.gripper[-1][1] != command:
            self.gripper.append((t, command))

    def _without_dropouts(self) -> Tuple[List[Tuple[float, str]], int]:
        """The state changes with every short hand_lost between two equal states folded away, and their count."""
        kept: List[Tuple[float, str]] = []
        dropouts = 0
        for i, (t, state) in enumerate(self.states):
            if state == "hand_lost" and 0 < i < len(self.states) - 1 and kept \
                    and self.states[i + 1][1] == kept[-1][1] and self.states[i + 1][0] - t < DROPOUT:
                dropouts += 1
                continue
            if kept and kept[-1][1] == state:
                continue
            kept.append((t, state))
        return kept, dropouts

    def _real_losses(self, end: float, timing: Optional[HandInputTiming]):
        """(times the true hand left the view, stretches between detected hands (or from the last one to
        ``end``) longer than the loss timeout in which the true hand did not leave, (lowest, highest) timeout
        [s] or None), each counted only when the regulator was engaged as it began: the losses a regulator
        should report. The loss timeout at each detected hand is ``timing``'s (the regulator's own measure of
        the camera period) after the arrivals so far. The truth is keyed by image stamp, the arrivals by
        receive time, both on the session's clock; a leave up to the timeout before a stretch began (the last
        image's latency) is that stretch's cause."""
        shown = [self.truth[stamp].present for stamp in sorted(self.truth)]
        leave_times = [stamp * 1e-9 for stamp, before, after in zip(sorted(self.truth)[1:], shown, shown[1:])
                       if before and not after]
        left = sum(1 for t in leave_times if self._state_at(t) in ENGAGED)
        if timing is None:
            return left, 0, None
        seen = []   # (arrival of a detected hand, the loss timeout then)
        for t, present in sorted(self.hand_arrivals):
            timing.arrived(t, t)
            if present:
                seen.append((t, timing.lost_after))
        unseen = 0
        for (a, limit), b in zip(seen, [t for t, _ in seen[1:]] + [end]):
            if b - a > limit and self._state_at(a) in ENGAGED and not any(a - limit <= t <= b for t in leave_times):
                unseen += 1
        limits = [limit for _, limit in seen]
        return left, unseen, (min(limits), max(limits)) if limits else None

    def _state_at(self, t: float) -> Optional[str]:
        index = bisect.bisect_right([s for s, _ in self.states], t) - 1
        return self.states[index][1] if index >= 0 else None

    def summary(self, start: float, end: float, timing: Optional[HandInputTiming] = None) -> SessionSummary:
        """The figures; ``timing``: a fresh HandInputTiming with the regulator's settings, to count the real
        losses by its loss timeout (None: misses are not counted)."""
        palm_errors, agree, detected, false = [], [], 0, 0
        for stamp, truth in self.truth.items():
            found = self.detections.get(stamp)
            if not truth.present:
                false += int(found is not None and found.present)
                continue
            if found is None or not found.present:
                continue
            detected += 1
            palm_errors.append(float(np.linalg.norm(found.position - truth.position)))
            agree.append(found.is_open == truth.is_open)
        tracking = []
        tool_times = [t for t, _ in self.tool]
        for t, target in self.targets:
            if self._state_at(t) != "tracking" or not self.tool:
                continue
            index = min(bisect.bisect_left(tool_times, t), len(self.tool) - 1)
            tracking.append(float(np.linalg.norm(self.tool[index][1] - target)))
        travel = float(sum(np.linalg.norm(b[1] - a[1]) for a, b in zip(self.tool, self.tool[1:])))

        def tool_at(t: float) -> Tuple[float, ...]:
            if not self.tool:
                return ()
            index = min(bisect.bisect_left(tool_times, t), len(self.tool) - 1)
            return tuple(float(v) for v in self.tool[index][1])
        heights = self.object_heights
        rates = {topic: (len(times) - 1) / (times[-1] - times[0]) for topic, times in self.topic_times.items()
                 if len(times) > 1 and times[-1] > times[0]}
        shown = sum(1 for o in self.truth.values() if o.present)
        states, dropouts = self._without_dropouts()
        left, unseen, loss_timeouts = self._real_losses(end, timing)
        losses = sum(1 for _, state in self.states if state == "hand_lost")   # add_state keeps changes only
        return SessionSummary(
            duration=end - start, frames_truth=shown, frames_detected=detected, false_detections=false,
            palm_error_median=_median(palm_errors),
            palm_error_p90=float(np.percentile(palm_errors, 90)) if palm_errors else None,
            open_agreement=float(np.mean(agree)) if agree else None,
            states=tuple((t - start, s) for t, s in states), dropouts=dropouts,
            tracking_error_median=_median(tracking), tracking_error_max=max(tracking) if tracking else None,
            tool_travel=travel, gripper_switches=tuple((t - start, g, tool_at(t)) for t, g in self.gripper),
            object_rise=(max(heights) - heights[0]) if heights else None, rates=rates,
            hand_latency_median=_median(self.hand_latencies),
            hand_latency_p99=float(np.percentile(self.hand_latencies, 99)) if self.hand_latencies else None,
            hand_losses=losses, hand_left=left, hand_unseen=unseen, loss_timeouts=loss_timeouts)


def _mm(value: Optional[float]) -> str:
    return "n/a" if value is None else f"{value * 1e3:.1f} mm"


def format_summary(s: SessionSummary) -> List[str]:
    """The summary as lines for a terminal."""
    lines = [f"session: {s.duration:.1f} s"]
    if s.frames_truth:
        lines.append(f"detector: hand found in {s.frames_detected}/{s.frames_truth} frames that showed one, "
                     f"{s.false_detections} false; palm error median {_mm(s.palm_error_median)}, "
                     f"p90 {_mm(s.palm_error_p90)}; open/closed right in "
                     + ("n/a" if s.open_agreement is None else f"{100 * s.open_agreement:.1f} %"))
    lines.append("regulator: " + (" -> ".join(f"{state} ({t:.1f} s)" for t, state in s.states) or "no status")
                 + (f"; {s.dropouts} brief hand dropouts (arm stopped, then resumed)" if s.dropouts else ""))
    timeouts = "" if s.loss_timeouts is None else \
        "-".join(sorted({f"{v * 1e3:.0f}" for v in s.loss_timeouts}, key=float))
    lines.append(f"hand losses: {s.hand_losses} (real: the hand left the view {s.hand_left} x"
                 + ("" if s.loss_timeouts is None else
                    f", unseen longer than the loss timeout ({timeouts} ms) {s.hand_unseen} x") + ")")
    lines.append(f"tool: travelled {s.tool_travel:.3f} m; distance to target while tracking median "
                 f"{_mm(s.tracking_error_median)}, max {_mm(s.tracking_error_max)}")
    lines.append("gripper: " + ("; ".join(f"{'closed' if g > 0.5 else 'open'} at {t:.1f} s"
                                          + (" with the tool at (" + ", ".join(f"{v:.3f}" for v in xyz) + ") m"
                                             if xyz else "")
                                          for t, g, xyz in s.gripper_switches) or "no command"))
    if s.object_rise is not None:
        lines.append(f"object: rose {s.object_rise * 1e3:.0f} mm -> "
                     + ("picked up" if s.picked_up else "not picked up"))
    lines.append("rates: " + ", ".join(f"{topic} {hz:.1f} Hz" for topic, hz in sorted(s.rates.items()))
                 + ("" if s.hand_latency_median is None else
                    f"; image -> /hand latency median {s.hand_latency_median * 1e3:.0f} ms, "
                    f"p99 {s.hand_latency_p99 * 1e3:.0f} ms"))
    return lines
