from os import PathLike
from typing import Any, Iterable, Literal

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
F64 = npt.NDArray[np.float64]

class IkResult:
    """Outcome of ``RobotModel.ik``."""

    q: F64
    """Joint configuration found, (dof,); always within the joint limits."""
    status: Literal["converged", "max_iterations", "unreachable"]
    iterations: int
    position_error: float
    """Tip position error at ``q`` (m)."""
    rotation_error: float
    """Tip rotation error at ``q`` (rad)."""

class RobotModel:
    """An immutable serial-chain robot model with forward and inverse kinematics."""

    @staticmethod
    def from_urdf(
        path: str | PathLike[str], base: str | None = None, tip: str | None = None
    ) -> RobotModel:
        """Load the chain from ``base`` to ``tip`` of a URDF file."""
    @staticmethod
    def tx90() -> RobotModel:
        """The Staubli TX90 shipped with uvs (base ``base_link``, tip ``flange``)."""
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def link_names(self) -> list[str]: ...
    @property
    def limits(self) -> F64:
        """(dof, 2): lower and upper position limits."""
    @property
    def velocity_limits(self) -> F64:
        """(dof,): velocity limits."""
    def fk(self, q: ArrayLike) -> F64:
        """(4, 4) tip pose in the base frame."""
    def link_poses(self, q: ArrayLike) -> F64:
        """(L, 4, 4) pose of every link of the chain in the base frame."""
    def jacobian(self, q: ArrayLike) -> F64:
        """(6, dof) tip Jacobian: rows linear then angular velocity, base frame."""
    def ik(
        self,
        T: ArrayLike,
        q0: ArrayLike,
        *,
        max_iterations: int | None = None,
        position_tolerance: float | None = None,
        rotation_tolerance: float | None = None,
        position_weight: float | None = None,
        rotation_weight: float | None = None,
    ) -> IkResult:
        """Damped-least-squares IK towards the (4, 4) pose ``T`` from the seed ``q0``."""
    def capsules(self, q: ArrayLike) -> list[tuple[str, F64, F64, float]]:
        """Collision capsules in the base frame at ``q``: ``(link_name, a (3,), b (3,), radius)``."""
    def distances(
        self,
        q: ArrayLike,
        *,
        capsules: list[tuple[ArrayLike, ArrayLike, float]] | None = None,
        boxes: list[tuple[ArrayLike, ArrayLike]] | None = None,
        table_height: float | None = None,
        influence: float = 0.3,
        self_collision: bool = True,
    ) -> list[dict[str, object]]:
        """uvs-core's distance query: pairs closer than ``influence`` as dicts with ``link``,
        ``other`` (``("capsule", i)``, ``("box", i)``, ``("table", 0)``, ``("link", name)``),
        ``distance``, ``p_robot``, ``p_other``, ``normal`` (from the other towards the robot)."""

class StereoRig:
    """Two calibrated cameras; a left-camera point X is ``R_lr @ X + t_lr`` in the right one."""

    def __init__(
        self,
        K_left: ArrayLike,
        K_right: ArrayLike,
        R_lr: ArrayLike,
        t_lr: ArrayLike,
        size: tuple[int, int],
        distortion: ArrayLike | None = None,
    ) -> None: ...
    @staticmethod
    def from_file(path: str | PathLike[str]) -> StereoRig:
        """The rig of a ``RIG.toml`` (``uvs-cli calibrate-rig``): intrinsics, distortion and the
        stereo extrinsics of both cameras. ``OSError`` if unreadable, ``ValueError`` naming the
        key of a bad file."""
    @property
    def baseline(self) -> float: ...
    def project(self, p_cam: ArrayLike) -> tuple[F64, F64]:
        """(N, 2) raw pixels in the left and right images; NaN rows behind a camera."""
    def projection_matrices(self) -> tuple[F64, F64]:
        """(3, 4) projection matrices of undistorted pixels."""

class TargetEkf:
    """The target filter in the left-camera frame (stereo pixel updates at capture time)."""

    def __init__(
        self,
        rig: StereoRig,
        *,
        pixel_sigma: float | None = None,
        acceleration_psd: float | None = None,
        gate_probability: float | None = None,
        lost_after: float | None = None,
        constant_acceleration: bool = False,
    ) -> None: ...
    def predict_to(self, t: float) -> str:
        """Advance the clock to ``t`` (s); returns the track status."""
    def update(self, t_capture: float, left: ArrayLike | None = None, right: ArrayLike | None = None) -> str:
        """Update with raw pixels captured at ``t_capture``; returns the outcome."""
    def estimate(self) -> dict[str, object] | None:
        """``t``, ``p_cam`` (3,), ``v_cam`` (3,), ``cov_p_cam`` (3, 3), ``status``, ``since_update``."""
    def counters(self) -> dict[str, int]: ...

def calibrate_extrinsics(
    rig: StereoRig,
    p_base: ArrayLike,
    x_left: ArrayLike,
    x_right: ArrayLike,
    method: Literal["ml", "svd"] = "ml",
    pixel_sigma: float = 0.3,
) -> tuple[F64, dict[str, object]]:
    """Batch camera-to-base calibration: ``(base_T_cam (4, 4), report)``."""

def triangulate(P_left: ArrayLike, P_right: ArrayLike, x_left: ArrayLike, x_right: ArrayLike) -> F64:
    """(N, 3) points from (3, 4) projection matrices and (N, 2) undistorted pixels."""

def rigid_transform(A: ArrayLike, B: ArrayLike) -> tuple[F64, F64]:
    """``(R, t)`` with ``B ≈ R·A + t`` for (N, 3) point sets (least squares)."""

CalibrationState = Literal["uncalibrated", "collecting", "calibrated", "suspect", "recalibrating"]

class OnlineCalibrator:
    """Online camera-to-base calibration, fed per camera frame (the Rust ``OnlineCalibrator``).

    Corner pixels are (4, 2) raw pixels in OpenCV's corner order, a NaN row for a corner not
    seen; a corner is used when it is seen in both images.
    """

    def __init__(
        self,
        rig: StereoRig,
        model: RobotModel,
        *,
        marker_side: float = 0.06,
        flange_T_marker: ArrayLike | None = None,
        pixel_sigma: float | None = None,
        estimate_offset: bool | None = None,
        capacity: int | None = None,
        min_pairs: int | None = None,
        min_spread: float | None = None,
        min_rotation_spread: float | None = None,
        false_alarm_probability: float | None = None,
        consecutive_failures: int | None = None,
        confirm_frames: int | None = None,
        history_len: int = 1000,
    ) -> None:
        """``flange_T_marker`` (4, 4): the marker's pose on the flange (None: the flange frame)."""
    def push_joints(self, t: float, q: ArrayLike) -> None:
        """Record the measured joints (dof,) at ``t`` (s, increasing)."""
    def observe(self, t_capture: float, left: ArrayLike | None = None, right: ArrayLike | None = None) -> dict[str, object]:
        """One frame; the flange pose is FK of the joints interpolated at ``t_capture``.

        Returns ``state``, ``transition`` (``(t, from, to)`` or None), ``frame_test`` (dict with
        ``statistic``, ``dof``, ``threshold``, ``consistent``, or None), ``pair`` (``"added"``,
        ``"replaced"``, ``"near_duplicate"``, ``"would_lose_spread"``, ``"no_corners"``,
        ``"not_offered"``), ``reestimation`` (``"candidate"``, ``"refined"``,
        ``"fit_inconsistent"``, ``"unstable"``, ``"failed:<status>"`` or None), ``conditioning``.
        """
    def observe_pose(
        self, base_T_flange: ArrayLike, t_capture: float, left: ArrayLike | None = None, right: ArrayLike | None = None
    ) -> dict[str, object]:
        """As ``observe`` with the (4, 4) flange pose at the capture time given directly."""
    def reset(self, t: float) -> None:
        """Forget pairs and estimate; back to ``"uncalibrated"`` (the joint history is kept)."""
    @property
    def state(self) -> CalibrationState: ...
    @property
    def state_since(self) -> float:
        """Time (s) of the transition into the current state (-inf before the first)."""
    @property
    def base_T_cam(self) -> F64 | None:
        """(4, 4) estimate in ``"calibrated"`` and ``"suspect"``, else None."""
    def estimate(self) -> dict[str, object] | None:
        """``base_T_cam``, ``status``, ``rotation_std_deg`` (3,), ``translation_std_mm`` (3,),
        ``offset_flange`` (3,), ``offset_std_mm`` (3,), ``offset_status``, ``covariance`` (9, 9),
        ``rms_reprojection_px``, ``robust_sigma_px``, ``sigma_used_px``, ``pairs_used``,
        ``corners_used``; or None."""
    @property
    def pair_count(self) -> int: ...
    def conditioning(self) -> dict[str, object]:
        """``pairs``, ``spread_m`` (3,), ``rotation_spread_rad``, ``well_conditioned``."""
    @property
    def needs_exploration(self) -> bool: ...
    @property
    def transitions(self) -> list[tuple[float, CalibrationState, CalibrationState]]:
        """Logged transitions ``(t, from, to)``, oldest first."""
    @property
    def transitions_total(self) -> int: ...

Mode = Literal["uncalibrated", "calibrating", "tracking", "suspect", "recalibrating", "holding", "stopped"]

class Controller:
    """The whole controller (the Rust ``Controller``), one tick per ``step``.

    ``config`` keys (all optional): ``dt`` (s), ``fixed_base_T_cam`` (4, 4; None: calibrate
    online), ``protective_distance`` (m), ``resume_hysteresis`` (m), ``safety_filter``
    (``"qp"`` or ``"none"``), ``table_height`` (m; None: no table), ``max_flange_speed`` (m/s),
    ``pixel_sigma`` (px), ``marker_side`` (m), ``flange_T_marker`` (4, 4), ``target_side`` (m),
    ``max_people``, ``tracking_standoff`` (m: the flange tracks this far in front of the marker,
    along its normal), ``verify_timeout`` (s, 10; ``inf``: never: an online calibration no
    marker frame confirmed for this long stops the chase, mode ``"suspect"``, and the arm goes
    back to the configuration the first calibration started from, to look). Unknown keys
    raise ``ValueError``.
    """

    def __init__(self, model: RobotModel, rig: StereoRig, config: dict[str, object] | None = None) -> None: ...
    def step(
        self,
        t: float,
        q: ArrayLike,
        camera: dict[str, object] | None = None,
        skeleton: tuple[float, list[ArrayLike]] | None = None,
    ) -> dict[str, object]:
        """One tick at ``t`` (s) with the measured joints ``q`` (dof,).

        ``camera``: ``{"t_capture": float, "target_left"|"target_right": (4, 2),
        "marker_left"|"marker_right": (K, 2)}`` raw corner pixels, NaN rows for corners not
        detected; K is the end-effector marker's corner count (20 for the default marker cube,
        face k at rows 4k..4k+4; 4 for a single square set by ``marker_side``).
        ``skeleton``: ``(t_capture, [(25, 3) Kinect v2 joints in base, ...])``.
        Returns ``q_cmd``, ``qdot_cmd`` (dof,; None before the first valid joint reading: there
        is nothing to command from, and ``fault`` says why), ``mode``, ``calibration``,
        ``fault``, ``untracked_joints``, ``unplaced_people`` (of the latest skeleton frame; an
        unplaced person stops the arm), ``flange`` (4, 4), ``base_T_cam``, ``target_base``, ``target_velocity_base``, ``target_cam``,
        ``target_status``, ``mass_goal``, ``mass_position``, ``min_human_distance``,
        ``min_table_distance``, ``min_self_distance``, ``tracking_error``, ``pairs``,
        ``filter_status``, ``calibration_update``.
        """
    @property
    def mode(self) -> Mode: ...
    @property
    def base_T_cam(self) -> F64 | None: ...
    @property
    def calibration_state(self) -> CalibrationState: ...
    @property
    def dt(self) -> float: ...

def capsule_distance(
    a0: ArrayLike, a1: ArrayLike, ra: float, b0: ArrayLike, b1: ArrayLike, rb: float
) -> tuple[float, F64, F64, F64]:
    """Signed distance of capsule A (axis ``a0``-``a1``, radius ``ra``) to capsule B:
    ``(distance, p_a (3,), p_b (3,), normal (3,) from B towards A)``; negative = penetration."""

def detect_markers(
    image: npt.NDArray[np.uint8], dictionary: str = "DICT_4X4_50"
) -> tuple[npt.NDArray[np.int64], F64]:
    """ArUco markers in ``image`` (uint8, (H, W) grey or (H, W, 3) BGR): ``(ids (N,), corners
    (N, 4, 2))``, sorted by id, corners in raw pixels in OpenCV's order (top-left, top-right,
    bottom-right, bottom-left; pixel centres at integers), sub-pixel refined. ``dictionary``: an
    OpenCV name. A wrong dtype or shape, or an unknown dictionary, is a ``ValueError`` naming the
    argument."""

class SimulationResult:
    """Outcome of ``simulate``: the episode's summary and the ground truth of every
    ``keep_every``-th 1 ms tick (N ticks kept, one row each)."""

    summary: dict[str, object]
    """uvs-sim's ``Summary``, exactly as ``summary.json`` holds it: ``scenario``, ``seed``,
    ``duration_s``, ``ticks``, ``tracking``, ``calibration``, ``rig_moves``, ``safety``,
    ``timing``, ``modes`` (seconds in each mode, every mode listed). Missing values are None."""
    t: F64
    """Simulated time of each tick (s), (N,): 0, 0.001, ..."""
    q: F64
    """True joint angles at the start of each tick (rad), (N, dof)."""
    q_cmd: F64
    """The controller's joint command of each tick (rad), (N, dof); NaN rows on ticks without
    a command."""
    flange: F64
    """True flange position in base (m), (N, 3)."""
    target: F64
    """True target position in base (m), (N, 3)."""
    mode: npt.NDArray[np.str_]
    """The controller's mode at each tick (a ``Mode`` name), numpy array of str, (N,)."""
    min_human_distance: F64
    """True smallest arm-person distance (m), (N,); inf when there is no person."""

def simulate(
    scenario: str | PathLike[str] = "default",
    seed: int | None = None,
    duration: float | None = None,
    out: str | PathLike[str] | None = None,
    keep_every: int = 1,
) -> SimulationResult:
    """Run uvs-sim's episode runner: ``scenario`` played against the controller at 1 kHz.

    ``scenario``: a built-in name (``"default"``, ``"track"``, ``"human-avoid"``, ``"table"``,
    ``"self-collision"``, ``"singularity"``, ``"rig-move"``, ``"occlusion"``, ``"stress"``) or
    the path of a scenario ``.toml`` (``str`` or path-like). ``seed`` (0 to 2^64 - 1) and
    ``duration`` (s, up to 86400) override the scenario's ``seed_default`` and ``duration_s``.
    Runs with the GIL released. ``keep_every``: keep the ground truth of every n-th tick
    (default 1; 0 keeps none, for the summary alone): about 160 bytes a kept tick.

    ``out``: a directory (created if needed) where only ``summary.json`` is written; MCAP logs
    are the CLI's job.

    Raises ``ValueError`` for an unknown scenario name, a scenario file that cannot be read or
    is invalid, or an option out of range (named); ``OSError`` when
    ``out`` cannot be created or written.
    """

def sweep(
    scenario: str | PathLike[str],
    seeds: Iterable[int],
    *,
    duration: float | None = None,
    backend: Literal["local", "ray"] = "local",
    jobs: int | None = None,
) -> list[dict[str, Any]]:
    """Run ``scenario`` once per seed; the summary dicts (as ``summary.json``), in seed order.

    ``backend="local"``: ``jobs`` threads of this process (default: the cores), the GIL
    released. ``backend="ray"``: one Ray task (one CPU) per chunk of seeds on the cluster
    ``ray.init`` connected to (a local Ray when none was); ``jobs`` is the number of chunks
    (default: four per CPU of the cluster). A seed's summary equals ``simulate(scenario, seed,
    duration).summary`` field for field, timing aside.
    """

def sweep_frame(
    scenario: str | PathLike[str],
    seeds: Iterable[int],
    *,
    duration: float | None = None,
    backend: Literal["local", "ray"] = "local",
    jobs: int | None = None,
) -> Any:
    """``sweep`` as a pandas DataFrame indexed by seed, one column per numeric summary field
    (named as in ``uvs-cli sweep``'s ``results.csv``). Needs pandas."""
