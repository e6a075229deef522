"""uvs: uncalibrated stereo visual servoing, with a Rust core.

Arrays in and out are float64 numpy arrays; shapes are checked and a wrong one raises
``ValueError`` naming the argument. Units are SI (m, rad). Transforms are 4x4 homogeneous
matrices named for their frames: ``base_T_cam`` maps camera-frame points to the base frame.
"""

from ._uvs import (
    Controller,
    IkResult,
    OnlineCalibrator,
    RobotModel,
    SimulationResult,
    StereoRig,
    TargetEkf,
    calibrate_extrinsics,
    capsule_distance,
    detect_markers,
    rigid_transform,
    simulate,
    triangulate,
)
from ._sweep import sweep, sweep_frame

__all__ = [
    "Controller",
    "IkResult",
    "OnlineCalibrator",
    "RobotModel",
    "SimulationResult",
    "StereoRig",
    "TargetEkf",
    "calibrate_extrinsics",
    "capsule_distance",
    "detect_markers",
    "rigid_transform",
    "simulate",
    "sweep",
    "sweep_frame",
    "triangulate",
]
