//! Rendered camera images for the simulator: what a camera of the rig would see, drawn from the
//! true scene, so that the real detector ([`crate::MarkerDetector`]) finds the corners.
//!
//! Per camera, once ([`CameraRenderer::new`]): the map from every pixel of the distorted
//! image to the ideal (pinhole) canvas, through the camera's own distortion model (so the lens
//! is the one the controller is told about), and a plausible static background. Per frame
//! ([`CameraRenderer::render`]), in the ideal canvas, in depth order (painter's algorithm): the
//! capsules of people and of the arm as filled grey silhouettes, the printed markers as their
//! ArUco pattern warped by the homography of their true pose (a texture of the right
//! resolution: no aliasing), lit by their orientation, averaged over several poses when they
//! move during the exposure (motion blur); then the canvas is remapped through the distortion,
//! blurred (optics and demosaicing) and given sensor noise.
//!
//! Conventions: OpenCV's (pixel centres at integer coordinates), so a point that
//! [`uvs_core::camera::PinholeCamera::project`] puts at `(u, v)` is drawn at `(u, v)` and the
//! detector reports it there. Everything the renderer draws is in the camera's frame (m, z
//! forward). Nothing here reads corner positions back: the caller gets an image.

use std::collections::HashMap;

use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use opencv::core::{self, Mat, Point, Point2f, Rect, Scalar, Size, Vector};
use opencv::imgproc;
use opencv::prelude::*;
use uvs_core::camera::PinholeCamera;
use uvs_core::robot::Capsule;

use crate::{Dictionary, VisionError};

/// Nearest depth drawn (m): geometry closer to the camera is clipped.
const NEAR_M: f64 = 0.02;

/// Width of the white margin printed around a marker's black square, in cells of its pattern.
const QUIET_CELLS: i32 = 2;

/// How much larger (px, each axis) the noise buffer is than the image.
const NOISE_MARGIN: i32 = 64;

/// How the images look. Defaults in [`Default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderSettings {
    /// Standard deviation of the Gaussian blur of the optics (px, ≥ 0). Default 0.7.
    pub blur_sigma_px: f64,
    /// Standard deviation of the sensor noise (grey levels, ≥ 0). Default 2.
    pub noise_sigma: f64,
    /// Exposure time (s, ≥ 0): a marker that moves during it is blurred along its motion.
    /// Default 0.008 (indoor webcam).
    pub exposure_s: f64,
    /// Grey level of a marker's white paper facing the light (0–255). Default 215.
    pub paper_white: f64,
    /// Grey level of a marker's black ink (0–255). Default 30.
    pub ink_black: f64,
    /// Share of the light that does not depend on a face's orientation (0–1). Default 0.6.
    pub ambient: f64,
    /// Direction towards the light, in the camera frame (normalised when used). Default: above
    /// and behind the camera (camera y points down, z forward).
    pub light_dir_cam: Vector3<f64>,
    /// Seed of the background and of the noise.
    pub seed: u64,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            blur_sigma_px: 0.7,
            noise_sigma: 2.0,
            exposure_s: 0.008,
            paper_white: 215.0,
            ink_black: 30.0,
            ambient: 0.6,
            light_dir_cam: Vector3::new(0.2, -1.0, -0.6),
            seed: 1,
        }
    }
}

impl RenderSettings {
    /// Check every setting; the error names the first bad one.
    ///
    /// # Errors
    /// [`VisionError::BadSetting`].
    pub fn validate(&self) -> Result<(), VisionError> {
        let bad = |key, value, expected| {
            Err(VisionError::BadSetting {
                key,
                value,
                expected,
            })
        };
        for (key, value) in [
            ("blur_sigma_px", self.blur_sigma_px),
            ("noise_sigma", self.noise_sigma),
            ("exposure_s", self.exposure_s),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return bad(key, value, "a finite number >= 0");
            }
        }
        for (key, value) in [
            ("paper_white", self.paper_white),
            ("ink_black", self.ink_black),
        ] {
            if !(0.0..=255.0).contains(&value) {
                return bad(key, value, "a grey level in [0, 255]");
            }
        }
        if self.ink_black >= self.paper_white {
            return bad("ink_black", self.ink_black, "darker than paper_white");
        }
        if !(0.0..=1.0).contains(&self.ambient) {
            return bad("ambient", self.ambient, "a share in [0, 1]");
        }
        if !(self.light_dir_cam.iter().all(|v| v.is_finite()) && self.light_dir_cam.norm() > 0.0) {
            return bad("light_dir_cam", f64::NAN, "a finite non-zero direction");
        }
        Ok(())
    }
}

/// One printed square marker in the scene: its dictionary id, the side of its black square
/// (m), and its pose in the camera frame at the start and at the end of the exposure (marker
/// frame: x right, y up the printed square, z out of the paper, origin at its centre; the same
/// pose twice for a still marker).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerInView {
    /// Id in the renderer's dictionary.
    pub id: i32,
    /// Side of the black square (m); a white quiet zone of one cell surrounds it.
    pub side_m: f64,
    /// `cam_T_marker` when the exposure starts.
    pub cam_T_marker_start: Isometry3<f64>,
    /// `cam_T_marker` when it ends.
    pub cam_T_marker_end: Isometry3<f64>,
}

/// A capsule that hides what is behind it (a person's body segment, a robot link), in the
/// camera frame, with its grey level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Occluder {
    /// The capsule, camera frame (m).
    pub capsule: Capsule,
    /// Its grey level (0–255).
    pub grey: u8,
    /// The depth (m) it is drawn at in the painter's order; `None`: its centre's. What carries
    /// a marker (the hand that holds it, the flange under a marker block) is drawn just behind
    /// that marker, whatever its centre's depth.
    pub order_depth_m: Option<f64>,
}

/// A pattern at one resolution: the texture and a white image of the same size (the coverage
/// when warped).
struct Level {
    pattern: Mat,
    ones: Mat,
}

/// A pattern at a few resolutions (the one closest to the on-screen size is warped: no
/// aliasing from minifying a sharp texture).
struct Texture {
    levels: Vec<Level>,
}

/// Which pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum TextureKey {
    Marker(i32),
    Sheet(usize),
}

/// A printed sheet added with [`CameraRenderer::add_sheet`] (a calibration board).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SheetId(usize);

/// A printed sheet in the scene: its image (the whole sheet, margins included) is `width_m` ×
/// `height_m`, centred at the origin of its frame (x right along the image's rows, y up, z out
/// of the paper), at `cam_T_sheet`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SheetInView {
    /// The sheet.
    pub sheet: SheetId,
    /// Width of the printed image (m).
    pub width_m: f64,
    /// Height of the printed image (m).
    pub height_m: f64,
    /// Its pose in the camera frame.
    pub cam_T_sheet: Isometry3<f64>,
}

fn levels_of(full: &Mat) -> Result<Texture, VisionError> {
    let mut levels = Vec::new();
    let mut current = full.try_clone()?;
    loop {
        let ones = Mat::new_rows_cols_with_default(
            current.rows(),
            current.cols(),
            core::CV_8UC1,
            Scalar::all(255.0),
        )?;
        let (w, h) = (current.cols(), current.rows());
        levels.push(Level {
            pattern: current.try_clone()?,
            ones,
        });
        if w.min(h) < 32 {
            break;
        }
        let mut half = Mat::default();
        imgproc::resize(
            &current,
            &mut half,
            Size::new(w / 2, h / 2),
            0.0,
            0.0,
            imgproc::INTER_AREA,
        )?;
        current = half;
    }
    Ok(Texture { levels })
}

/// Renders the images of one camera. Build once per camera; [`Self::render`] per frame.
pub struct CameraRenderer {
    camera: PinholeCamera,
    settings: RenderSettings,
    dictionary: Dictionary,
    textures: HashMap<TextureKey, Texture>,
    sheets: usize,
    /// Offset of the ideal canvas's origin in ideal pixels (the canvas covers what the
    /// distorted image sees).
    offset: Vector2<f64>,
    /// The distortion map in OpenCV's fixed-point form (faster to remap with); `None` for a
    /// camera without distortion, whose image is a crop of the canvas.
    maps: Option<(Mat, Mat)>,
    background: Mat,
    canvas: Mat,
    image: Mat,
    blurred: Mat,
    /// Gaussian sensor noise, drawn once, larger than the image, as its positive and negative
    /// parts (8-bit, for saturating add and subtract): each frame adds a window of it at a
    /// random offset (drawing 300,000 normal numbers a frame cost more than the rest of the
    /// rendering).
    noise_up: Mat,
    noise_down: Mat,
    out: Mat,
    rng: core::RNG,
}

impl std::fmt::Debug for CameraRenderer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CameraRenderer")
            .field("camera", &self.camera)
            .field("settings", &self.settings)
            .field("dictionary", &self.dictionary)
            .finish()
    }
}

/// Something drawn in depth order.
enum Item<'a> {
    Marker(&'a MarkerInView),
    Occluder(&'a Occluder),
}

impl CameraRenderer {
    /// A renderer for `camera` drawing markers of `dictionary`.
    ///
    /// # Errors
    /// A bad setting (named); a distortion that cannot be inverted over the image; OpenCV.
    pub fn new(
        camera: PinholeCamera,
        dictionary: Dictionary,
        settings: RenderSettings,
    ) -> Result<Self, VisionError> {
        settings.validate()?;
        let (w, h) = (camera.width() as i32, camera.height() as i32);
        // Ideal pixel of every distorted pixel (OpenCV's convention: centres at integers).
        let mut ideal = vec![Vector2::zeros(); (w * h) as usize];
        let (mut lo, mut hi) = (
            Vector2::repeat(f64::INFINITY),
            Vector2::repeat(f64::NEG_INFINITY),
        );
        for v in 0..h {
            for u in 0..w {
                let px = Vector2::new(f64::from(u), f64::from(v));
                let p = camera
                    .undistort_pixel(&px)
                    .map_err(|e| VisionError::BadImage {
                        reason: format!(
                            "camera distortion cannot be inverted at pixel {px:?}: {e}"
                        ),
                    })?;
                lo = lo.inf(&p);
                hi = hi.sup(&p);
                ideal[(v * w + u) as usize] = p;
            }
        }
        let offset = Vector2::new((-lo.x).max(0.0).ceil() + 2.0, (-lo.y).max(0.0).ceil() + 2.0);
        let canvas_w = (hi.x + offset.x).ceil() as i32 + 3;
        let canvas_h = (hi.y + offset.y).ceil() as i32 + 3;
        let mut map_x = Mat::new_rows_cols_with_default(h, w, core::CV_32FC1, Scalar::all(0.0))?;
        let mut map_y = Mat::new_rows_cols_with_default(h, w, core::CV_32FC1, Scalar::all(0.0))?;
        for v in 0..h {
            let (row_x, row_y) = (map_x.at_row_mut::<f32>(v)?, map_y.at_row_mut::<f32>(v)?);
            for u in 0..w {
                let p = ideal[(v * w + u) as usize] + offset;
                row_x[u as usize] = p.x as f32;
                row_y[u as usize] = p.y as f32;
            }
        }
        let background = background(canvas_w, canvas_h, settings.seed)?;
        let maps = if camera.distortion().is_some() {
            let (mut map_xy, mut map_frac) = (Mat::default(), Mat::default());
            imgproc::convert_maps(
                &map_x,
                &map_y,
                &mut map_xy,
                &mut map_frac,
                core::CV_16SC2,
                false,
            )?;
            Some((map_xy, map_frac))
        } else {
            None
        };
        let mut rng = core::RNG::new(settings.seed ^ 0x005E_ED0F_1A6E)?;
        let mut noise = Mat::new_rows_cols_with_default(
            h + NOISE_MARGIN,
            w + NOISE_MARGIN,
            core::CV_16SC1,
            Scalar::all(0.0),
        )?;
        rng.fill(
            &mut noise,
            core::RNG_NORMAL,
            &Scalar::all(0.0),
            &Scalar::all(settings.noise_sigma),
            false,
        )?;
        // Split into the saturated positive and negative parts, 8-bit each.
        let (mut noise_up, mut noise_down) = (Mat::default(), Mat::default());
        noise.convert_to(&mut noise_up, core::CV_8U, 1.0, 0.0)?;
        let mut negated = Mat::default();
        noise.convert_to(&mut negated, core::CV_16S, -1.0, 0.0)?;
        negated.convert_to(&mut noise_down, core::CV_8U, 1.0, 0.0)?;
        Ok(Self {
            camera,
            settings,
            dictionary,
            textures: HashMap::new(),
            sheets: 0,
            offset,
            maps,
            canvas: background.try_clone()?,
            background,
            image: Mat::default(),
            blurred: Mat::default(),
            noise_up,
            noise_down,
            out: Mat::default(),
            rng,
        })
    }

    /// The camera.
    pub fn camera(&self) -> &PinholeCamera {
        &self.camera
    }

    /// The settings.
    pub fn settings(&self) -> &RenderSettings {
        &self.settings
    }

    /// The ideal-canvas pixel of a point in the camera frame (no distortion), if in front.
    fn canvas_px(&self, p: &Vector3<f64>) -> Option<Vector2<f64>> {
        if p.z < NEAR_M {
            return None;
        }
        let c = &self.camera;
        Some(Vector2::new(
            c.fx() * p.x / p.z + c.cx() + self.offset.x,
            c.fy() * p.y / p.z + c.cy() + self.offset.y,
        ))
    }

    /// Make sure the texture of `id` is in the cache; its cell count.
    fn texture(&mut self, id: i32) -> Result<i32, VisionError> {
        if !self.dictionary.contains(id) {
            return Err(VisionError::BadSetting {
                key: "marker id",
                value: f64::from(id),
                expected: "an id of the renderer's dictionary",
            });
        }
        let cells = self.dictionary.bits() as i32 + 2;
        if let std::collections::hash_map::Entry::Vacant(slot) =
            self.textures.entry(TextureKey::Marker(id))
        {
            // 64 px a cell, halved down to 2 px a cell.
            let px_per_cell = 64;
            let mut square = Mat::default();
            opencv::aruco::draw_marker(
                self.dictionary.opencv(),
                id,
                cells * px_per_cell,
                &mut square,
                1,
            )?;
            let mut with_zone = Mat::default();
            core::copy_make_border(
                &square,
                &mut with_zone,
                QUIET_CELLS * px_per_cell,
                QUIET_CELLS * px_per_cell,
                QUIET_CELLS * px_per_cell,
                QUIET_CELLS * px_per_cell,
                core::BORDER_CONSTANT,
                Scalar::all(255.0),
            )?;
            slot.insert(levels_of(&with_zone)?);
        }
        Ok(cells)
    }

    /// Add a printed sheet (8-bit grey image: black ink on white paper, e.g. a ChArUco board
    /// drawn by OpenCV) to draw with [`Self::render_with_sheets`].
    ///
    /// # Errors
    /// An image that is not 8-bit grey; OpenCV.
    pub fn add_sheet(&mut self, image: &Mat) -> Result<SheetId, VisionError> {
        if image.typ() != core::CV_8UC1 || image.empty() {
            return Err(VisionError::BadImage {
                reason: "a sheet must be a non-empty 8-bit grey image".into(),
            });
        }
        let id = SheetId(self.sheets);
        self.sheets += 1;
        self.textures
            .insert(TextureKey::Sheet(id.0), levels_of(image)?);
        Ok(id)
    }

    /// Render one frame of `markers` and `occluders` (camera frame). Returns the 8-bit grey
    /// image of the camera's size, valid until the next call.
    ///
    /// # Errors
    /// A marker id outside the dictionary, a non-finite pose; OpenCV.
    pub fn render(
        &mut self,
        markers: &[MarkerInView],
        occluders: &[Occluder],
    ) -> Result<&Mat, VisionError> {
        self.render_with_sheets(markers, &[], occluders)
    }

    /// [`Self::render`] with printed sheets too (drawn first: a board leans on nothing).
    ///
    /// # Errors
    /// As [`Self::render`]; a sheet this renderer does not have.
    pub fn render_with_sheets(
        &mut self,
        markers: &[MarkerInView],
        sheets: &[SheetInView],
        occluders: &[Occluder],
    ) -> Result<&Mat, VisionError> {
        self.background.copy_to(&mut self.canvas)?;
        for sheet in sheets {
            self.draw_sheet(sheet)?;
        }
        // Painter's order: far to near by the centre's depth; the occluders that carry a
        // marker first.
        let mut items: Vec<(f64, Item<'_>)> = Vec::with_capacity(markers.len() + occluders.len());
        for m in markers {
            let pose_ok = |p: &Isometry3<f64>| {
                p.translation.vector.iter().all(|v| v.is_finite())
                    && p.rotation.coords.iter().all(|v| v.is_finite())
            };
            let valid = pose_ok(&m.cam_T_marker_start)
                && pose_ok(&m.cam_T_marker_end)
                && m.side_m.is_finite()
                && m.side_m > 0.0;
            if !valid {
                return Err(VisionError::BadSetting {
                    key: "marker pose or side",
                    value: m.side_m,
                    expected: "a finite pose and a positive side",
                });
            }
            items.push((m.cam_T_marker_start.translation.vector.z, Item::Marker(m)));
        }
        for o in occluders {
            let c = &o.capsule;
            if !(c.a.iter().chain(c.b.iter()).all(|v| v.is_finite()) && c.radius.is_finite()) {
                continue;
            }
            let depth = o.order_depth_m.unwrap_or(0.5 * (c.a.z + c.b.z));
            items.push((depth, Item::Occluder(o)));
        }
        items.sort_by(|a, b| b.0.total_cmp(&a.0));
        for (_, item) in &items {
            match item {
                Item::Marker(m) => self.draw_marker(m)?,
                Item::Occluder(o) => self.draw_capsule(o)?,
            }
        }
        let (w, h) = (self.camera.width() as i32, self.camera.height() as i32);
        match &self.maps {
            Some((map_xy, map_frac)) => imgproc::remap(
                &self.canvas,
                &mut self.image,
                map_xy,
                map_frac,
                imgproc::INTER_LINEAR,
                core::BORDER_REPLICATE,
                Scalar::all(0.0),
            )?,
            None => {
                // No distortion: the image is the canvas at the offset (whole pixels).
                let crop = Rect::new(self.offset.x as i32, self.offset.y as i32, w, h);
                Mat::roi(&self.canvas, crop)?.copy_to(&mut self.image)?;
            }
        }
        let s = self.settings;
        let source = if s.blur_sigma_px > 0.0 {
            let k = 2 * (3.0 * s.blur_sigma_px).ceil() as i32 + 1;
            imgproc::gaussian_blur(
                &self.image,
                &mut self.blurred,
                Size::new(k, k),
                s.blur_sigma_px,
                s.blur_sigma_px,
                core::BORDER_REPLICATE,
            )?;
            &self.blurred
        } else {
            &self.image
        };
        if s.noise_sigma > 0.0 {
            let dx = self.rng.uniform(0, NOISE_MARGIN)?;
            let dy = self.rng.uniform(0, NOISE_MARGIN)?;
            let window = Rect::new(dx, dy, w, h);
            let mut brighter = Mat::default();
            core::add(
                source,
                &Mat::roi(&self.noise_up, window)?,
                &mut brighter,
                &core::no_array(),
                -1,
            )?;
            core::subtract(
                &brighter,
                &Mat::roi(&self.noise_down, window)?,
                &mut self.out,
                &core::no_array(),
                -1,
            )?;
            return Ok(&self.out);
        }
        Ok(source)
    }

    /// A capsule's silhouette: two discs and the band between them, at the depth of each end.
    fn draw_capsule(&mut self, o: &Occluder) -> Result<(), VisionError> {
        let c = &o.capsule;
        // Clip the axis at the near plane.
        let (mut a, mut b) = (c.a, c.b);
        if a.z < NEAR_M && b.z < NEAR_M {
            return Ok(());
        }
        if a.z < NEAR_M {
            a = a + (b - a) * ((NEAR_M - a.z) / (b.z - a.z));
        } else if b.z < NEAR_M {
            b = b + (a - b) * ((NEAR_M - b.z) / (a.z - b.z));
        }
        let f = self.camera.fx();
        let (Some(pa), Some(pb)) = (self.canvas_px(&a), self.canvas_px(&b)) else {
            return Ok(());
        };
        let (ra, rb) = (f * c.radius / a.z, f * c.radius / b.z);
        let limit = 4.0 * f64::from(self.canvas.cols().max(self.canvas.rows()));
        if !(pa.norm() < limit && pb.norm() < limit && ra < limit && rb < limit) {
            return Ok(());
        }
        let colour = Scalar::all(f64::from(o.grey));
        const SHIFT: i32 = 4;
        let fixed = |p: Vector2<f64>| {
            Point::new(
                (p.x * f64::from(1 << SHIFT)).round() as i32,
                (p.y * f64::from(1 << SHIFT)).round() as i32,
            )
        };
        for (p, r) in [(pa, ra), (pb, rb)] {
            imgproc::circle(
                &mut self.canvas,
                fixed(p),
                (r * f64::from(1 << SHIFT)).round() as i32,
                colour,
                -1,
                imgproc::LINE_AA,
                SHIFT,
            )?;
        }
        let axis = pb - pa;
        if axis.norm() > 1e-9 {
            let n = Vector2::new(-axis.y, axis.x) / axis.norm();
            let band: Vector<Point> = [pa + n * ra, pb + n * rb, pb - n * rb, pa - n * ra]
                .into_iter()
                .map(fixed)
                .collect();
            imgproc::fill_convex_poly(&mut self.canvas, &band, colour, imgproc::LINE_AA, SHIFT)?;
        }
        Ok(())
    }

    /// A marker's pattern, warped into the canvas at its pose(s), composited over what is there.
    fn draw_marker(&mut self, m: &MarkerInView) -> Result<(), VisionError> {
        // Outer corners of the marker with its quiet zone, in the marker frame.
        let cells = self.texture(m.id)?;
        let half_outer = 0.5 * m.side_m * f64::from(cells + 2 * QUIET_CELLS) / f64::from(cells);
        self.draw_quad(
            TextureKey::Marker(m.id),
            half_outer,
            half_outer,
            &m.cam_T_marker_start,
            &m.cam_T_marker_end,
        )
    }

    /// A printed sheet, still.
    fn draw_sheet(&mut self, sheet: &SheetInView) -> Result<(), VisionError> {
        if !self
            .textures
            .contains_key(&TextureKey::Sheet(sheet.sheet.0))
        {
            return Err(VisionError::BadSetting {
                key: "sheet",
                value: sheet.sheet.0 as f64,
                expected: "a sheet added to this renderer",
            });
        }
        self.draw_quad(
            TextureKey::Sheet(sheet.sheet.0),
            0.5 * sheet.width_m,
            0.5 * sheet.height_m,
            &sheet.cam_T_sheet,
            &sheet.cam_T_sheet,
        )
    }

    /// A texture printed on a rectangle of half extents `half_w` × `half_h` (m; its frame: x
    /// right, y up, z out of the paper), lit by its orientation, at the poses of the start and
    /// the end of the exposure (averaged over sub-poses: motion blur), composited over the
    /// canvas.
    fn draw_quad(
        &mut self,
        key: TextureKey,
        half_w: f64,
        half_h: f64,
        start_pose: &Isometry3<f64>,
        end_pose: &Isometry3<f64>,
    ) -> Result<(), VisionError> {
        let outer = [
            Vector3::new(-half_w, half_h, 0.0),
            Vector3::new(half_w, half_h, 0.0),
            Vector3::new(half_w, -half_h, 0.0),
            Vector3::new(-half_w, -half_h, 0.0),
        ];
        // Brightness from the face's orientation to the light (Lambert, with ambient).
        let s = self.settings;
        let normal = start_pose.rotation * Vector3::z();
        let to_camera = -start_pose.translation.vector;
        if normal.dot(&to_camera) <= 0.0 {
            return Ok(()); // seen from behind: the paper's back hides the pattern.
        }
        let light = s.light_dir_cam.normalize();
        let lit = s.ambient + (1.0 - s.ambient) * normal.dot(&light).max(0.0);
        let (white, black) = (s.paper_white * lit, s.ink_black * lit);
        // Sub-exposure poses: enough that the pattern moves at most ~1 px between them.
        let corners_at = |pose: &Isometry3<f64>, r: &Self| -> Option<[Vector2<f64>; 4]> {
            let mut out = [Vector2::zeros(); 4];
            for (o, c) in out.iter_mut().zip(&outer) {
                *o = r.canvas_px(&(pose * Point3::from(*c)).coords)?;
            }
            Some(out)
        };
        let (Some(start), Some(end)) = (corners_at(start_pose, self), corners_at(end_pose, self))
        else {
            return Ok(()); // partly behind the camera
        };
        let travel = start
            .iter()
            .zip(&end)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        let steps = if s.exposure_s > 0.0 {
            (travel.ceil() as usize).clamp(1, 16)
        } else {
            1
        };
        // Region of interest: every sub-pose's corners, clipped to the canvas.
        let (mut lo, mut hi) = (
            Vector2::repeat(f64::INFINITY),
            Vector2::repeat(f64::NEG_INFINITY),
        );
        for p in start.iter().chain(&end) {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let (cw, ch) = (self.canvas.cols(), self.canvas.rows());
        let x0 = (lo.x.floor() as i32 - 2).clamp(0, cw);
        let y0 = (lo.y.floor() as i32 - 2).clamp(0, ch);
        let x1 = (hi.x.ceil() as i32 + 2).clamp(0, cw);
        let y1 = (hi.y.ceil() as i32 + 2).clamp(0, ch);
        if x1 - x0 < 2 || y1 - y0 < 2 {
            return Ok(());
        }
        let roi = Rect::new(x0, y0, x1 - x0, y1 - y0);
        let mut value_sum = vec![0.0f32; (roi.width * roi.height) as usize];
        let mut cover_sum = vec![0.0f32; value_sum.len()];
        let mut warped = Mat::default();
        let mut cover = Mat::default();
        for k in 0..steps {
            let u = if steps == 1 {
                0.5
            } else {
                k as f64 / (steps - 1) as f64
            };
            let pose = start_pose.lerp_slerp(end_pose, u);
            let Some(corners) = corners_at(&pose, self) else {
                continue;
            };
            // The texture level whose width is nearest the on-screen width.
            let on_screen = (corners[1] - corners[0])
                .norm()
                .max((corners[2] - corners[3]).norm());
            let Some(level) = self.textures.get(&key).and_then(|t| {
                t.levels.iter().min_by(|a, b| {
                    (f64::from(a.pattern.cols()) / on_screen)
                        .ln()
                        .abs()
                        .total_cmp(&(f64::from(b.pattern.cols()) / on_screen).ln().abs())
                })
            }) else {
                continue;
            };
            let (tw, th) = (level.pattern.cols() as f32, level.pattern.rows() as f32);
            // Texture pixel edges (OpenCV centres at integers: the image spans −0.5 … n − 0.5).
            let src: Vector<Point2f> = [
                Point2f::new(-0.5, -0.5),
                Point2f::new(tw - 0.5, -0.5),
                Point2f::new(tw - 0.5, th - 0.5),
                Point2f::new(-0.5, th - 0.5),
            ]
            .into_iter()
            .collect();
            let dst: Vector<Point2f> = corners
                .iter()
                .map(|p| Point2f::new((p.x - f64::from(x0)) as f32, (p.y - f64::from(y0)) as f32))
                .collect();
            let h = imgproc::get_perspective_transform(&src, &dst, core::DECOMP_LU)?;
            // The pattern, and the coverage of its edge pixels (the same warp of all ones).
            for (from, to) in [(&level.pattern, &mut warped), (&level.ones, &mut cover)] {
                imgproc::warp_perspective(
                    from,
                    to,
                    &h,
                    roi.size(),
                    imgproc::INTER_LINEAR,
                    core::BORDER_CONSTANT,
                    Scalar::all(0.0),
                )?;
            }
            for r in 0..roi.height {
                let (wr, cr) = (warped.at_row::<u8>(r)?, cover.at_row::<u8>(r)?);
                let base = (r * roi.width) as usize;
                for c in 0..roi.width as usize {
                    let m = f32::from(cr[c]) / 255.0;
                    // The warped texture is premultiplied by the cover (black outside).
                    let t = f32::from(wr[c]) / 255.0;
                    value_sum[base + c] += black as f32 * m + (white - black) as f32 * t;
                    cover_sum[base + c] += m;
                }
            }
        }
        let inv = 1.0 / steps as f32;
        let mut target = Mat::roi_mut(&mut self.canvas, roi)?;
        for r in 0..roi.height {
            let row = target.at_row_mut::<u8>(r)?;
            let base = (r * roi.width) as usize;
            for c in 0..roi.width as usize {
                let m = (cover_sum[base + c] * inv).min(1.0);
                let v = value_sum[base + c] * inv;
                let out = f32::from(row[c]) * (1.0 - m) + v;
                row[c] = out.round().clamp(0.0, 255.0) as u8;
            }
        }
        Ok(())
    }
}

/// A static, plausible background: a lit wall with a few darker objects, smooth, seeded.
fn background(w: i32, h: i32, seed: u64) -> Result<Mat, VisionError> {
    let mut rng = core::RNG::new(seed)?;
    let mut img = Mat::new_rows_cols_with_default(h, w, core::CV_8UC1, Scalar::all(0.0))?;
    for v in 0..h {
        let row = img.at_row_mut::<u8>(v)?;
        let shade = 150.0 - 50.0 * f64::from(v) / f64::from(h.max(1));
        for (u, px) in row.iter_mut().enumerate() {
            *px = (shade + 10.0 * (u as f64 / f64::from(w.max(1)) - 0.5)) as u8;
        }
    }
    for _ in 0..14 {
        let x = rng.uniform(0, w)?;
        let y = rng.uniform(0, h)?;
        let bw = rng.uniform(w / 20 + 1, w / 4 + 2)?;
        let bh = rng.uniform(h / 20 + 1, h / 3 + 2)?;
        let grey = f64::from(rng.uniform(40, 190)?);
        imgproc::rectangle(
            &mut img,
            Rect::new(x, y, bw, bh),
            Scalar::all(grey),
            -1,
            imgproc::LINE_8,
            0,
        )?;
    }
    let mut smooth = Mat::default();
    imgproc::gaussian_blur(
        &img,
        &mut smooth,
        Size::new(0, 0),
        2.5,
        2.5,
        core::BORDER_REPLICATE,
    )?;
    Ok(smooth)
}
