//! Detections to the controller's camera frame: which marker id is the target and which ids are
//! the faces of the end-effector marker (configuration, not a convention of the code).

use uvs_core::calibration::MAX_MARKER_FACES;
use uvs_core::controller::CameraFrame;

use crate::{Detection, VisionError};

/// The marker ids of a cell: the target's, and the end-effector marker's faces in the order of
/// its model (face `k`'s corners are the model's points `4k..4k + 4`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MarkerIds {
    /// The target marker's id.
    pub target: i32,
    /// The end-effector marker's face ids, in the model's face order.
    pub ee_faces: Vec<i32>,
}

impl MarkerIds {
    /// Ids that tell the markers apart.
    ///
    /// # Errors
    /// [`VisionError::BadSetting`] for a negative id, an id used twice, no face or more faces
    /// than a marker model holds.
    pub fn new(target: i32, ee_faces: &[i32]) -> Result<Self, VisionError> {
        if ee_faces.is_empty() || ee_faces.len() > MAX_MARKER_FACES {
            return Err(VisionError::BadSetting {
                key: "ee_face_ids",
                value: ee_faces.len() as f64,
                expected: "1 to 5 face ids",
            });
        }
        for (k, id) in std::iter::once(&target).chain(ee_faces).enumerate() {
            if *id < 0 {
                return Err(VisionError::BadSetting {
                    key: "marker id",
                    value: f64::from(*id),
                    expected: "an id >= 0",
                });
            }
            if std::iter::once(&target)
                .chain(ee_faces)
                .take(k)
                .any(|o| o == id)
            {
                return Err(VisionError::BadSetting {
                    key: "marker id",
                    value: f64::from(*id),
                    expected: "ids used once (the target and every face differ)",
                });
            }
        }
        Ok(Self {
            target,
            ee_faces: ee_faces.to_vec(),
        })
    }
}

/// The camera frame of one stereo pair of detections captured at `t_capture_s`: the target's
/// corners and each end-effector face's corners where they were detected, `None` elsewhere
/// (the controller's "not seen"). Markers of other ids are ignored; a camera without an image
/// gives an empty slice.
pub fn camera_frame(
    t_capture_s: f64,
    left: &[Detection],
    right: &[Detection],
    ids: &MarkerIds,
) -> CameraFrame {
    let mut frame = CameraFrame {
        t_capture_s,
        ..CameraFrame::default()
    };
    for (detections, is_left) in [(left, true), (right, false)] {
        for d in detections {
            let corners = d.corners.map(Some);
            if d.id == ids.target {
                if is_left {
                    frame.target_left = corners;
                } else {
                    frame.target_right = corners;
                }
            } else if let Some(k) = ids.ee_faces.iter().position(|id| *id == d.id) {
                let slots = if is_left {
                    &mut frame.marker_left
                } else {
                    &mut frame.marker_right
                };
                slots[4 * k..4 * k + 4].copy_from_slice(&corners);
            }
        }
    }
    frame
}
