"""Fault injection into Regulator.step with a 30 Hz camera and a perfect actuator (q integrated from the commands):
every input fault (input lost, zero or non-unit quaternion, palm outside the camera's range or view, a jump, NaN)
brings the tool to rest within 150 ms with at most 10 mm of drift from 0.15 m/s, on the Jaco and on the Jaco with
fast joints; short gaps slow down without a state change; every restart ramps from the measured velocity."""
import numpy as np
import pytest

from control_arms import JACO_HOME, fast_jaco_chain, jaco_chain
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.regulator import ARM_LAG
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.control.teleop_status import TeleopState
from test_control_regulator import PALM0, hand, mounted_regulator

DT = 0.01              # [s] regulator period (100 Hz)
CAMERA = 1.0 / 30.0    # [s] camera period
LATENCY = 0.02         # [s] image stamp -> arrival at the regulator
PALM_SPEED = 0.4       # [m/s] palm speed while moving: x motion_scale 0.5 = 0.2 m/s asked of the tool (> the cap)
MOVE_START = 0.8       # [s] the palm starts moving (engaged at about 0.5 s) ...
STROKE = 0.6           # [s] ... out for this long and back as long, again and again (0.24 m, within the clutch)
DIRECTION = np.array([-1.0, -1.0, 0.0]) / np.sqrt(2.0)   # [optical] to the user's right and up

ARMS = {"jaco": jaco_chain, "jaco_fast_joints": fast_jaco_chain}


CHAINS = {name: make() for name, make in ARMS.items()}


@pytest.fixture(params=sorted(ARMS))
def arm(request):
    return CHAINS[request.param]


def palm_at(t):
    phase = max(0.0, t - MOVE_START) % (2 * STROKE)
    return PALM0 + DIRECTION * PALM_SPEED * min(phase, 2 * STROKE - phase)


def faulty(kind, obs):
    """``obs`` as the faulty source sends it."""
    fields = dict(received=obs.received, position=obs.position)
    if kind in ("zero_quaternion", "tiny_quaternion", "non_unit_quaternion"):
        q = {"zero_quaternion": [0.0, 0.0, 0.0, 0.0], "tiny_quaternion": [0.0, 0.0, 0.0, 1e-200],
             "non_unit_quaternion": [0.0, 0.0, 0.0, 2.0]}[kind]
        return hand(obs.stamp, orientation=np.array(q), orientation_confidence=1.0, **fields)
    position = {"far": [0.0, 0.0, 1e6], "farthest": [0.0, 0.0, 1e308], "behind": [0.0, 0.0, -0.8],
                "outside_view": [3.0, 0.0, 0.8], "jump": obs.position + [0.0, 0.5, 0.0],
                "nan": [np.nan, 0.0, 0.8]}[kind]
    fields["position"] = np.array(position)
    return hand(obs.stamp, **fields)


class Session:
    """The regulator at 100 Hz, the hand from a 30 Hz camera arriving LATENCY after its stamp, q integrated."""

    def __init__(self, chain, cfg=None):
        self.chain = chain
        self.reg = mounted_regulator(chain, cfg or load_config(RegulatorConfig, {}))
        self.q = JACO_HOME.copy()
        self.t = 0.0
        self.velocity = np.zeros(chain.dof)     # [rad/s] what the arm does (the last command)
        self.log = []                           # (t, command, state, message, tool position)

    def camera(self, t, source):
        """The latest observation that has arrived by ``t``: ``source(k, obs)`` may change frame k or drop it
        (None); one that has not arrived by ``t`` (received later) hides the older ones, as on a ROS topic."""
        k = int(np.floor((t - LATENCY) / CAMERA + 1e-9))
        while k >= 0:
            obs = hand(k * CAMERA, palm_at(k * CAMERA), received=k * CAMERA + LATENCY,
                       orientation=np.array([0.0, 0.0, 0.0, 1.0]), orientation_confidence=0.9)
            obs = source(k, obs)
            if obs is not None and obs.received <= t + 1e-9:
                return obs
            k -= 1
        return None

    def run(self, until, source=lambda k, obs: obs, measured=True):
        while self.t < until - 1e-9:
            out = self.reg.step(self.q, self.camera(self.t, source), self.t,
                                self.velocity if measured else None)
            self.log.append((self.t, out.joint_velocity, out.state, out.message, self.chain.fk(self.q)[:3, 3]))
            self.velocity = out.joint_velocity
            self.q = self.q + out.joint_velocity * DT
            self.t += DT

    def tool_speed(self):
        return float(np.linalg.norm(self.chain.jacobian(self.q)[:3] @ self.velocity))

    def stop_after(self, t_fault):
        """(time to rest [s], tool drift [m]) from ``t_fault``; drift from the tool position at t_fault."""
        times = np.array([e[0] for e in self.log])
        tools = np.array([e[4] for e in self.log])
        i = np.searchsorted(times, t_fault, side="right") - 1
        speeds = np.array([np.max(np.abs(e[1])) for e in self.log])
        rest = next(j for j in range(i, len(times)) if speeds[j] == 0.0)
        frac = (t_fault - times[i]) / DT      # tool at the fault: inside step i, moving at that step's command
        at_fault = tools[i] + frac * (tools[i + 1] - tools[i])
        return times[rest] - t_fault, float(np.linalg.norm(tools[rest] - at_fault))

    def max_acceleration(self):
        commands = np.array([e[1] for e in self.log])
        return float(np.max(np.abs(np.diff(commands, axis=0)))) / DT


def moving(chain):
    s = Session(chain)
    s.run(MOVE_START + 0.6)
    assert s.log[-1][2] == TeleopState.TRACKING
    assert s.tool_speed() > 0.14         # the fault comes at (nearly) the full 0.15 m/s
    return s


FAULTS = ["zero_quaternion", "tiny_quaternion", "non_unit_quaternion", "far", "farthest", "behind", "outside_view",
          "jump", "nan"]
ON_BOTH_ARMS = {"zero_quaternion", "non_unit_quaternion", "far", "outside_view", "jump", "nan"}


@pytest.mark.parametrize("arm_name, kind, phase",
                         [(a, "lost", p) for a in sorted(ARMS) for p in (0.0, 0.5, 0.99)] +
                         [("jaco", k, 0.5) for k in FAULTS] +
                         [("jaco_fast_joints", k, 0.5) for k in FAULTS if k in ON_BOTH_ARMS])
def test_every_input_fault_stops_within_150_ms_and_10_mm(arm_name, kind, phase):
    """The fault starts ``phase`` camera periods after a frame (it matters when input is lost: the loss shows
    only when the next frame is late)."""
    s = moving(CHAINS[arm_name])
    t_kill = s.t + phase * CAMERA                # the fault starts between two frames
    first_bad = int(np.ceil((t_kill - LATENCY) / CAMERA))   # first frame arriving after t_kill

    def source(k, obs):
        if k < first_bad:
            return obs
        return None if kind == "lost" else faulty(kind, obs)

    s.run(s.t + 0.45, source)
    t_fault = t_kill if kind == "lost" else first_bad * CAMERA + LATENCY
    rest, drift = s.stop_after(t_fault)
    states = {e[2] for e in s.log if e[0] > t_fault + 0.3}
    assert rest <= 0.150, f"{kind}: at rest after {rest * 1e3:.0f} ms"
    assert drift <= 0.010, f"{kind}: drift {drift * 1e3:.1f} mm"
    assert s.max_acceleration() <= s.reg.config.stop_deceleration * (1 + 1e-9)
    expected = {"lost": TeleopState.HAND_LOST, "jump": TeleopState.ENGAGING}.get(kind, TeleopState.ERROR)
    assert states == {expected}     # a jumped hand that stays consistent is a new hand: it must engage afresh


@pytest.mark.parametrize("kind, message", [
    ("zero_quaternion", "hand quaternion norm 0.00: observation refused"),
    ("tiny_quaternion", "hand quaternion norm 0.00: observation refused"),
    ("non_unit_quaternion", "hand quaternion norm 2.00: observation refused"),
    ("far", "hand at 1e+06 m depth, outside the camera's range 0.2-5 m: observation refused"),
    ("farthest", "hand at 1e+308 m depth, outside the camera's range 0.2-5 m: observation refused"),
    ("behind", "hand at -0.8 m depth, outside the camera's range 0.2-5 m: observation refused"),
    ("outside_view", "hand 1.31 rad off the optical axis horizontally, outside the field of view (0.80 rad): "
                     "observation refused"),
])
@pytest.mark.parametrize("track_orientation", [False, True])
def test_constant_absurd_input_never_engages_and_says_why(kind, message, track_orientation):
    chain = CHAINS["jaco"]
    s = Session(chain, load_config(RegulatorConfig, {"track_orientation": track_orientation}))
    s.run(1.0, lambda k, obs: faulty(kind, obs))      # a valid hand engages after 0.5 s
    assert all(not e[1].any() for e in s.log)
    assert {e[2] for e in s.log[10:]} == {TeleopState.ERROR}
    assert s.log[-1][3] == message


def test_a_jump_is_refused_and_the_hand_must_engage_again():
    s = Session(CHAINS["jaco"])
    s.run(1.0)
    assert s.log[-1][2] == TeleopState.TRACKING
    jumped = lambda k, obs: obs if k * CAMERA < 1.0 else hand(obs.stamp, palm_at(1.0) + [0.0, 0.5, 0.0],
                                                             received=obs.received)
    s.run(1.2, jumped)
    assert any(e[3].startswith("hand jumped 49") and e[3].endswith("mm in 33 ms (more than 3 m/s): observation "
                                                                   "refused") for e in s.log)
    s.run(2.5, jumped)          # the hand stays at the new place: a fresh engagement (dwell), then tracking
    states = [e[2] for e in s.log if e[0] > 1.0]
    assert TeleopState.ENGAGING in states and states[-1] == TeleopState.TRACKING


def test_late_and_missing_frames_slow_down_without_a_state_change():
    """Frames arriving 10-60 ms late and single frames missing (a busy machine) never change the state from
    tracking and never re-engage; the arm slows during each gap and picks up again."""
    rng = np.random.default_rng(3)
    arrivals = np.maximum.accumulate(np.arange(200) * CAMERA + LATENCY + rng.uniform(0.0, 0.06, 200))
    dropped = set(rng.choice(np.arange(30, 200), 15, replace=False))
    s = Session(CHAINS["jaco"])
    s.run(2.5, lambda k, obs: None if k in dropped else hand(obs.stamp, obs.position, received=arrivals[k]))
    states = [e[2] for e in s.log if e[0] > MOVE_START]
    assert set(states) == {TeleopState.TRACKING}
    assert any("slowing down" in e[3] for e in s.log)          # the gaps did slow it down
    assert s.max_acceleration() <= s.reg.config.stop_deceleration * (1 + 1e-9)


def test_a_real_loss_is_one_state_change():
    s = Session(CHAINS["jaco"])
    s.run(MOVE_START + 0.5)
    s.run(MOVE_START + 1.5, lambda k, obs: obs if k * CAMERA < MOVE_START + 0.5 else None)
    changes = [(a[2], b[2]) for a, b in zip(s.log, s.log[1:]) if a[2] != b[2] and a[0] > MOVE_START]
    assert changes == [(TeleopState.TRACKING, TeleopState.HAND_LOST)]
    lost_at = next(e[0] for e in s.log if e[2] == TeleopState.HAND_LOST)
    last_arrival = (np.ceil((MOVE_START + 0.5) / CAMERA - 1e-9) - 1) * CAMERA + LATENCY
    assert lost_at - last_arrival == pytest.approx(6 * CAMERA, abs=DT)   # 6 camera periods after the last frame


@pytest.mark.parametrize("offset", [0.06, -0.15])
def test_a_clock_offset_between_hosts_does_not_stop_teleoperation(offset):
    """Stamps from a camera host whose clock is ``offset`` [s] ahead: ages use the arrival time."""
    s = Session(CHAINS["jaco"])
    s.run(MOVE_START + 0.6, lambda k, obs: hand(obs.stamp + offset, obs.position, received=obs.received))
    assert s.log[-1][2] == TeleopState.TRACKING and s.tool_speed() > 0.1


def test_stamps_far_off_the_local_clock_are_refused():
    s = Session(CHAINS["jaco"])
    s.run(1.0, lambda k, obs: hand(obs.stamp - 2.0, obs.position, received=obs.received))
    assert s.log[-1][2] == TeleopState.ERROR and "clocks not synchronised" in s.log[-1][3]
    assert all(not e[1].any() for e in s.log)


def test_an_observation_much_later_than_usual_counts_as_none():
    """A frame that spent 300 ms in the pipeline (usual: 20 ms) is not used: the arm slows as in a gap."""
    s = Session(CHAINS["jaco"])
    s.run(MOVE_START + 0.5)
    k_late = int((MOVE_START + 0.5) / CAMERA) + 1
    only_late = lambda k, obs: None if k > k_late else (
        hand(obs.stamp, obs.position, received=obs.received + 0.3) if k == k_late else obs)
    s.run(MOVE_START + 1.2, only_late)
    after = [e for e in s.log if e[0] > k_late * CAMERA + LATENCY + 0.3]
    assert after and not after[-1][1].any()
    assert after[-1][2] == TeleopState.HAND_LOST


@pytest.mark.parametrize("measured", [True, False])
def test_after_a_stall_the_command_ramps_from_the_measured_velocity(arm, measured):
    """The regulator process stops for 2 s (SIGSTOP) while the tool moves; the hardware watchdog stops the arm.
    After SIGCONT the command starts from the measured velocity (0) and rises at the acceleration limit."""
    s = moving(arm)
    s.t += 2.0                            # stalled: no steps, the arm stopped by its watchdog
    s.velocity = np.zeros(arm.dof)
    before = len(s.log)
    s.run(s.t + 0.6, measured=measured)
    commands = np.array([np.zeros(arm.dof)] + [e[1] for e in s.log[before:]])
    jumps = np.max(np.abs(np.diff(commands, axis=0)), axis=1) / DT
    limit = s.reg.config.joint_acceleration_limit
    if measured:
        assert np.max(jumps) <= limit * (1 + 1e-9)
        assert np.linalg.norm(commands[-1]) > 0.1     # and it moves again
    else:      # without a measured velocity the restart trusts the old command: the jump the fix removes
        assert np.max(jumps) > limit


def test_after_nan_input_the_restart_ramps_within_the_acceleration_limit(arm):
    """0.3 s of NaN palms, then the hand holds still (it must engage afresh) and moves on."""
    s = moving(arm)
    t_nan = s.t
    t_back = t_nan + 0.3
    after = lambda t: palm_at(t_nan) + DIRECTION * PALM_SPEED * np.clip(t - t_back - 0.7, 0.0, 0.5)

    def nan_for(k, obs):
        if k * CAMERA < t_nan:
            return obs
        return faulty("nan", obs) if k * CAMERA < t_back else hand(obs.stamp, after(obs.stamp),
                                                                  received=obs.received)

    s.run(t_back + 1.2, nan_for)
    commands = np.array([e[1] for e in s.log if e[0] >= t_nan])
    speeding_up = np.abs(commands[1:]) > np.abs(commands[:-1])
    accel = np.abs(np.diff(commands, axis=0)) / DT
    assert np.max(accel[speeding_up]) <= s.reg.config.joint_acceleration_limit * (1 + 1e-9)
    assert s.log[-1][2] == TeleopState.TRACKING and s.tool_speed() > 0.1    # re-engaged after the NaN, moving
    assert s.max_acceleration() <= s.reg.config.stop_deceleration * (1 + 1e-9)


def test_an_arm_that_does_not_follow_restarts_from_what_it_does():
    """hw_interface holds the arm (measured velocity 0) while the regulator commands: the command stays within
    the acceleration limit of the measured velocity instead of running away from it."""
    chain = CHAINS["jaco"]
    s = moving(chain)
    reg = s.reg
    held = np.zeros(chain.dof)
    commands = []
    for i in range(20):
        out = reg.step(s.q, s.camera(s.t, lambda k, obs: obs), s.t, held)
        commands.append(out.joint_velocity)
        s.t += DT
    accel = reg.config.joint_acceleration_limit
    assert max(np.max(np.abs(c)) for c in commands) <= (ARM_LAG + DT) * accel * (1 + 1e-9)


def test_a_joint_state_gap_stops_and_resumes_without_a_state_change():
    """hw_interface's /joint_states stop for 0.3 s (a busy machine) while the tool moves: the arm stops (the
    commands decelerate), the state stays tracking, and tracking resumes within the acceleration limit."""
    s = moving(CHAINS["jaco"])
    reg, t_gap = s.reg, s.t
    for _ in range(30):
        out = reg.step(None, s.camera(s.t, lambda k, obs: obs), s.t, None)
        s.log.append((s.t, out.joint_velocity, out.state, out.message, s.chain.fk(s.q)[:3, 3]))
        s.velocity = out.joint_velocity
        s.q = s.q + out.joint_velocity * DT
        s.t += DT
    s.run(s.t + 0.5)
    after = [e for e in s.log if e[0] >= t_gap]
    assert {e[2] for e in after} == {TeleopState.TRACKING}
    assert any(not e[1].any() for e in after)                           # it stopped ...
    assert np.max(np.abs(after[-1][1])) > 0.1                           # ... and moves again
    commands = np.array([e[1] for e in after])
    speeding_up = np.abs(commands[1:]) > np.abs(commands[:-1])
    assert np.max((np.abs(np.diff(commands, axis=0)) / DT)[speeding_up]) <= \
        reg.config.joint_acceleration_limit * (1 + 1e-9)
    assert s.max_acceleration() <= reg.config.stop_deceleration * (1 + 1e-9)
