from os import PathLike
from typing import Literal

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
