//! The rig's cameras in rendered mode (`rig.camera = "rendered"`): each captured frame is drawn
//! as a pair of images from the true scene ([`uvs_vision::render`]: the markers through the
//! cameras' own model, the person's and the arm's capsules as occluders, blur, noise, motion
//! blur) and searched by the real ArUco detector; the detections become the controller's camera
//! frame through the cell's marker ids. Nothing here hands the controller a true corner.

use nalgebra::Isometry3;
use uvs_core::controller::CameraFrame;
use uvs_core::robot::Capsule;
use uvs_core::stereo::StereoRig;
use uvs_vision::opencv::core::Mat;
use uvs_vision::opencv::prelude::MatTraitConst;
use uvs_vision::render::{CameraRenderer, MarkerInView, Occluder, RenderSettings};
use uvs_vision::{
    Detection, DetectorSettings, Dictionary, MarkerDetector, MarkerIds, TrackingDetector,
    VisionError, camera_frame,
};

use crate::scenario::{MarkerSpec, RenderSpec};

/// Grey level of a person's clothes and skin in the images.
const PERSON_GREY: u8 = 105;
/// Grey level of the arm's paint.
const ROBOT_GREY: u8 = 190;
/// What carries a marker is drawn this far (m) behind it in the painter's order.
const CARRIER_BEHIND_M: f64 = 0.01;
/// Frames between two searches of a whole image (0.5 s at 30 Hz); in between, the detector
/// searches around the markers it found ([`TrackingDetector`]).
const FULL_SEARCH_EVERY: usize = 15;

/// A printed marker of the scene in base: its id, the side of its black square, and its pose
/// at the start and at the end of the exposure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedMarker {
    /// Its id.
    pub id: i32,
    /// Side of the black square (m).
    pub side_m: f64,
    /// `base_T_marker` when the exposure starts.
    pub start: Isometry3<f64>,
    /// `base_T_marker` when it ends.
    pub end: Isometry3<f64>,
}

/// What the cameras look at in one capture, in base (the truth).
#[derive(Debug, Clone, Copy)]
pub struct Scene<'a> {
    /// The left camera's true pose.
    pub base_T_cam: Isometry3<f64>,
    /// The target marker, if there is one.
    pub target: Option<PrintedMarker>,
    /// The end-effector marker's faces.
    pub ee_faces: &'a [PrintedMarker],
    /// The arm's capsules with their link, and the tip link (the one the marker block sits on).
    pub robot: &'a [(usize, Capsule)],
    /// The link the end-effector marker is mounted on.
    pub tip_link: usize,
    /// The person's capsules, and whether each holds the target.
    pub person: &'a [Capsule],
    /// Per person capsule: it holds the target (drawn behind it).
    pub holding: &'a [bool],
    /// Cameras blinded (a scripted occlusion): `[left, right]`.
    pub blind: [bool; 2],
}

/// The two rendered cameras and the detector.
pub struct RenderedRig {
    renderers: [CameraRenderer; 2],
    detectors: [TrackingDetector; 2],
    ids: MarkerIds,
    right_T_left: Isometry3<f64>,
    detections: [Vec<Detection>; 2],
    images: [Mat; 2],
    markers: Vec<MarkerInView>,
    occluders: Vec<Occluder>,
}

impl std::fmt::Debug for RenderedRig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RenderedRig")
            .field("ids", &self.ids)
            .field("detectors", &self.detectors)
            .finish()
    }
}

impl RenderedRig {
    /// The cameras of `rig` with the cell's `markers`, looking as `render` says; `seed` seeds
    /// the backgrounds and the noise.
    ///
    /// # Errors
    /// An unknown dictionary, ids that clash, a bad setting; OpenCV.
    pub fn new(
        rig: &StereoRig,
        markers: &MarkerSpec,
        render: &RenderSpec,
        seed: u64,
    ) -> Result<Self, VisionError> {
        let settings = |seed| RenderSettings {
            blur_sigma_px: render.blur_px,
            noise_sigma: render.image_noise,
            exposure_s: render.exposure_s,
            seed,
            ..RenderSettings::default()
        };
        let renderers = [
            CameraRenderer::new(
                *rig.left(),
                Dictionary::by_name(&markers.dictionary)?,
                settings(seed),
            )?,
            CameraRenderer::new(
                *rig.right(),
                Dictionary::by_name(&markers.dictionary)?,
                settings(seed.wrapping_add(1)),
            )?,
        ];
        Ok(Self {
            renderers,
            detectors: [
                TrackingDetector::new(
                    MarkerDetector::new(&markers.dictionary, DetectorSettings::default())?,
                    FULL_SEARCH_EVERY,
                )?,
                TrackingDetector::new(
                    MarkerDetector::new(&markers.dictionary, DetectorSettings::default())?,
                    FULL_SEARCH_EVERY,
                )?,
            ],
            ids: MarkerIds::new(markers.target_id, &markers.ee_face_ids)?,
            right_T_left: *rig.right_T_left(),
            detections: [Vec::new(), Vec::new()],
            images: [Mat::default(), Mat::default()],
            markers: Vec::new(),
            occluders: Vec::new(),
        })
    }

    /// The marker ids.
    pub fn ids(&self) -> &MarkerIds {
        &self.ids
    }

    /// Render both images of `scene` captured at `t_s`, detect the markers, and return the
    /// camera frame the controller gets. A blinded camera gives no image (an empty one).
    ///
    /// # Errors
    /// OpenCV.
    pub fn capture(&mut self, t_s: f64, scene: &Scene<'_>) -> Result<CameraFrame, VisionError> {
        let cam_T_base = scene.base_T_cam.inverse();
        for cam in 0..2 {
            self.detections[cam].clear();
            if scene.blind[cam] {
                self.images[cam] = Mat::default();
                continue;
            }
            let to_cam = if cam == 0 {
                cam_T_base
            } else {
                self.right_T_left * cam_T_base
            };
            let depth = |p: &Isometry3<f64>| (to_cam * p).translation.vector.z;
            self.markers.clear();
            let view = |m: &PrintedMarker| MarkerInView {
                id: m.id,
                side_m: m.side_m,
                cam_T_marker_start: to_cam * m.start,
                cam_T_marker_end: to_cam * m.end,
            };
            if let Some(t) = &scene.target {
                self.markers.push(view(t));
            }
            self.markers.extend(scene.ee_faces.iter().map(view));
            let target_depth = scene.target.as_ref().map(|t| depth(&t.start));
            let block_depth = scene
                .ee_faces
                .iter()
                .map(|f| depth(&f.start))
                .fold(f64::NEG_INFINITY, f64::max);
            self.occluders.clear();
            let to_cam_capsule = |c: &Capsule| Capsule {
                a: (to_cam * nalgebra::Point3::from(c.a)).coords,
                b: (to_cam * nalgebra::Point3::from(c.b)).coords,
                radius: c.radius,
            };
            for (link, c) in scene.robot {
                let carrier = *link == scene.tip_link && block_depth.is_finite();
                self.occluders.push(Occluder {
                    capsule: to_cam_capsule(c),
                    grey: ROBOT_GREY,
                    order_depth_m: carrier.then_some(block_depth + CARRIER_BEHIND_M),
                });
            }
            for (c, holds) in scene.person.iter().zip(scene.holding) {
                self.occluders.push(Occluder {
                    capsule: to_cam_capsule(c),
                    grey: PERSON_GREY,
                    order_depth_m: target_depth
                        .filter(|_| *holds)
                        .map(|d| d + CARRIER_BEHIND_M),
                });
            }
            let image = self.renderers[cam].render(&self.markers, &self.occluders)?;
            self.detections[cam] = self.detectors[cam].detect(image)?;
            image.copy_to(&mut self.images[cam])?;
        }
        Ok(camera_frame(
            t_s,
            &self.detections[0],
            &self.detections[1],
            &self.ids,
        ))
    }

    /// The images of the last capture, `[left, right]` (empty for a blinded camera).
    pub fn images(&self) -> [&Mat; 2] {
        [&self.images[0], &self.images[1]]
    }

    /// The detections of the last capture, `[left, right]`.
    pub fn detections(&self) -> [&[Detection]; 2] {
        [&self.detections[0], &self.detections[1]]
    }
}
