//! ArUco marker detection: image in, per marker its id and four corners in raw (distorted)
//! pixels, in OpenCV's order (top-left, top-right, bottom-right, bottom-left of the printed
//! square; the calibrator and the target filter take them so).

use nalgebra::Vector2;
use opencv::aruco;
use opencv::core::{Mat, Point2f, Ptr, Rect, Vector};
use opencv::prelude::*;

use crate::{Dictionary, VisionError};

/// The detector's parameters, with their defaults in one place ([`Default`]). The names are
/// OpenCV's (`cv::aruco::DetectorParameters`), in snake case; the defaults are OpenCV's but for
/// the corner refinement, which OpenCV leaves off (about 1 px of corner noise instead of
/// 0.1–0.3 px).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetectorSettings {
    /// Smallest adaptive-threshold window (px, odd, ≥ 3). Default 3.
    pub adaptive_thresh_win_size_min: i32,
    /// Largest adaptive-threshold window (px). Default 23.
    pub adaptive_thresh_win_size_max: i32,
    /// Step between windows (px, > 0). Default 10: windows 3, 13, 23.
    pub adaptive_thresh_win_size_step: i32,
    /// Constant subtracted from the local mean (grey levels). Default 7.
    pub adaptive_thresh_constant: f64,
    /// Smallest marker perimeter, as a fraction of the image's larger side. Default 0.03.
    pub min_marker_perimeter_rate: f64,
    /// Largest marker perimeter, as a fraction of the image's larger side. Default 4.
    pub max_marker_perimeter_rate: f64,
    /// Polygon approximation accuracy, as a fraction of the perimeter. Default 0.03.
    pub polygonal_approx_accuracy_rate: f64,
    /// Corners closer to the image border than this are refused (px). Default 3.
    pub min_distance_to_border: i32,
    /// Sub-pixel refinement of the corners (`cornerSubPix`). Default on.
    pub subpixel_refinement: bool,
    /// Half window of the corner refinement (px). Default 3 (OpenCV: 5): webcam markers are
    /// often 20–40 px on a side, 4–7 px a cell, and a window reaching into the pattern's inner
    /// cells pulls the corner towards them (measured on rendered markers of 20–40 px: 0.33 px
    /// RMS with 3, 0.61 px with 5).
    pub corner_refinement_win_size: i32,
    /// Most iterations of the corner refinement. Default 30.
    pub corner_refinement_max_iterations: i32,
    /// The refinement stops when a corner moves less than this (px). Default 0.01.
    pub corner_refinement_min_accuracy: f64,
    /// Fraction of the dictionary's correction capacity used. Default 0.6.
    pub error_correction_rate: f64,
}

impl Default for DetectorSettings {
    fn default() -> Self {
        Self {
            adaptive_thresh_win_size_min: 3,
            adaptive_thresh_win_size_max: 23,
            adaptive_thresh_win_size_step: 10,
            adaptive_thresh_constant: 7.0,
            min_marker_perimeter_rate: 0.03,
            max_marker_perimeter_rate: 4.0,
            polygonal_approx_accuracy_rate: 0.03,
            min_distance_to_border: 3,
            subpixel_refinement: true,
            corner_refinement_win_size: 3,
            corner_refinement_max_iterations: 30,
            corner_refinement_min_accuracy: 0.01,
            error_correction_rate: 0.6,
        }
    }
}

impl DetectorSettings {
    /// Check every setting; the error names the first bad one.
    ///
    /// # Errors
    /// [`VisionError::BadSetting`].
    pub fn validate(&self) -> Result<(), VisionError> {
        let bad = |key, value: f64, expected| {
            Err(VisionError::BadSetting {
                key,
                value,
                expected,
            })
        };
        if self.adaptive_thresh_win_size_min < 3 {
            return bad(
                "adaptive_thresh_win_size_min",
                f64::from(self.adaptive_thresh_win_size_min),
                "at least 3",
            );
        }
        if self.adaptive_thresh_win_size_max < self.adaptive_thresh_win_size_min {
            return bad(
                "adaptive_thresh_win_size_max",
                f64::from(self.adaptive_thresh_win_size_max),
                "at least adaptive_thresh_win_size_min",
            );
        }
        if self.adaptive_thresh_win_size_step < 1 {
            return bad(
                "adaptive_thresh_win_size_step",
                f64::from(self.adaptive_thresh_win_size_step),
                "at least 1",
            );
        }
        for (key, value) in [
            ("adaptive_thresh_constant", self.adaptive_thresh_constant),
            ("min_marker_perimeter_rate", self.min_marker_perimeter_rate),
            ("max_marker_perimeter_rate", self.max_marker_perimeter_rate),
            (
                "polygonal_approx_accuracy_rate",
                self.polygonal_approx_accuracy_rate,
            ),
            (
                "corner_refinement_min_accuracy",
                self.corner_refinement_min_accuracy,
            ),
            ("error_correction_rate", self.error_correction_rate),
        ] {
            if !value.is_finite() || value < 0.0 {
                return bad(key, value, "a finite number >= 0");
            }
        }
        if self.max_marker_perimeter_rate <= self.min_marker_perimeter_rate {
            return bad(
                "max_marker_perimeter_rate",
                self.max_marker_perimeter_rate,
                "more than min_marker_perimeter_rate",
            );
        }
        if self.min_distance_to_border < 0 {
            return bad(
                "min_distance_to_border",
                f64::from(self.min_distance_to_border),
                "an integer >= 0",
            );
        }
        for (key, value) in [
            (
                "corner_refinement_win_size",
                self.corner_refinement_win_size,
            ),
            (
                "corner_refinement_max_iterations",
                self.corner_refinement_max_iterations,
            ),
        ] {
            if value < 1 {
                return bad(key, f64::from(value), "a positive integer");
            }
        }
        Ok(())
    }
}

/// One detected marker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Detection {
    /// Its id in the dictionary.
    pub id: i32,
    /// Its corners in raw (distorted) pixels, OpenCV's order.
    pub corners: [Vector2<f64>; 4],
}

/// Finds the markers of one dictionary in images.
pub struct MarkerDetector {
    dictionary: Dictionary,
    settings: DetectorSettings,
    parameters: Ptr<aruco::DetectorParameters>,
    corners: Vector<Vector<Point2f>>,
    ids: Vector<i32>,
    rejected: Vector<Vector<Point2f>>,
}

impl std::fmt::Debug for MarkerDetector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MarkerDetector")
            .field("dictionary", &self.dictionary)
            .field("settings", &self.settings)
            .finish()
    }
}

impl MarkerDetector {
    /// A detector of the dictionary named `dictionary` (OpenCV's name) with `settings`.
    ///
    /// # Errors
    /// An unknown dictionary, a bad setting (named).
    pub fn new(dictionary: &str, settings: DetectorSettings) -> Result<Self, VisionError> {
        Self::with_dictionary(Dictionary::by_name(dictionary)?, settings)
    }

    /// A detector of `dictionary` with `settings`.
    ///
    /// # Errors
    /// A bad setting (named).
    pub fn with_dictionary(
        dictionary: Dictionary,
        settings: DetectorSettings,
    ) -> Result<Self, VisionError> {
        settings.validate()?;
        let mut p = aruco::DetectorParameters::create()?;
        let s = &settings;
        p.set_adaptive_thresh_win_size_min(s.adaptive_thresh_win_size_min);
        p.set_adaptive_thresh_win_size_max(s.adaptive_thresh_win_size_max);
        p.set_adaptive_thresh_win_size_step(s.adaptive_thresh_win_size_step);
        p.set_adaptive_thresh_constant(s.adaptive_thresh_constant);
        p.set_min_marker_perimeter_rate(s.min_marker_perimeter_rate);
        p.set_max_marker_perimeter_rate(s.max_marker_perimeter_rate);
        p.set_polygonal_approx_accuracy_rate(s.polygonal_approx_accuracy_rate);
        p.set_min_distance_to_border(s.min_distance_to_border);
        p.set_corner_refinement_method(if s.subpixel_refinement {
            aruco::CORNER_REFINE_SUBPIX
        } else {
            aruco::CORNER_REFINE_NONE
        });
        p.set_corner_refinement_win_size(s.corner_refinement_win_size);
        p.set_corner_refinement_max_iterations(s.corner_refinement_max_iterations);
        p.set_corner_refinement_min_accuracy(s.corner_refinement_min_accuracy);
        p.set_error_correction_rate(s.error_correction_rate);
        Ok(Self {
            dictionary,
            settings,
            parameters: p,
            corners: Vector::new(),
            ids: Vector::new(),
            rejected: Vector::new(),
        })
    }

    /// The dictionary.
    pub fn dictionary(&self) -> &Dictionary {
        &self.dictionary
    }

    /// The settings.
    pub fn settings(&self) -> &DetectorSettings {
        &self.settings
    }

    /// The markers in `image` (8-bit, grey or BGR), sorted by id.
    ///
    /// # Errors
    /// An image that is not 8-bit with 1 or 3 channels, or empty; OpenCV's failure.
    pub fn detect(
        &mut self,
        image: &(impl MatTraitConst + opencv::core::ToInputArray),
    ) -> Result<Vec<Detection>, VisionError> {
        self.detect_scaled(image, 1.0)
    }

    /// [`Self::detect`] on a part of a larger image, whose larger side is `scale` times this
    /// part's: the perimeter limits, which OpenCV takes relative to the image searched, keep
    /// their size in pixels (in a small window they would let thousands of specks of noise
    /// through as candidates).
    fn detect_scaled(
        &mut self,
        image: &(impl MatTraitConst + opencv::core::ToInputArray),
        scale: f64,
    ) -> Result<Vec<Detection>, VisionError> {
        check_image(image)?;
        self.parameters
            .set_min_marker_perimeter_rate(self.settings.min_marker_perimeter_rate * scale);
        self.parameters
            .set_max_marker_perimeter_rate(self.settings.max_marker_perimeter_rate * scale);
        self.corners.clear();
        self.ids.clear();
        self.rejected.clear();
        aruco::detect_markers(
            image,
            self.dictionary.opencv(),
            &mut self.corners,
            &mut self.ids,
            &self.parameters,
            &mut self.rejected,
        )?;
        let mut out = Vec::with_capacity(self.ids.len());
        for (id, c) in self.ids.iter().zip(self.corners.iter()) {
            if c.len() != 4 {
                continue;
            }
            let mut corners = [Vector2::zeros(); 4];
            for (dst, p) in corners.iter_mut().zip(c.iter()) {
                *dst = Vector2::new(f64::from(p.x), f64::from(p.y));
            }
            out.push(Detection { id, corners });
        }
        out.sort_by_key(|d| d.id);
        Ok(out)
    }
}

/// An 8-bit image with 1 (grey) or 3 (BGR) channels, not empty.
///
/// # Errors
/// [`VisionError::BadImage`] saying what it is instead.
pub fn check_image(image: &impl MatTraitConst) -> Result<(), VisionError> {
    if image.empty() {
        return Err(VisionError::BadImage {
            reason: "empty image".into(),
        });
    }
    let depth = image.depth();
    let channels = image.channels();
    if depth != opencv::core::CV_8U || !(channels == 1 || channels == 3) {
        return Err(VisionError::BadImage {
            reason: format!(
                "expected 8-bit grey or BGR, got depth {depth} with {channels} channels"
            ),
        });
    }
    Ok(())
}

/// A detector for a video stream: after a search of the whole image it searches only around
/// the markers it found (their boxes grown by their own size, at least `margin_px`), and the
/// whole image again every `full_search_every` frames, or at once when a marker it looked for
/// was not found. A marker that enters the view is found by the next full search.
///
/// One per camera (the boxes are an image's). Deterministic: the same images give the same
/// detections.
#[derive(Debug)]
pub struct TrackingDetector {
    detector: MarkerDetector,
    /// Frames between two searches of the whole image (≥ 1; 1: always the whole image).
    full_search_every: usize,
    /// Least growth of a box (px).
    margin_px: i32,
    frame: usize,
    lost: bool,
    boxes: Vec<Rect>,
}

impl TrackingDetector {
    /// A tracking detector around `detector`.
    ///
    /// # Errors
    /// [`VisionError::BadSetting`] for `full_search_every` = 0.
    pub fn new(detector: MarkerDetector, full_search_every: usize) -> Result<Self, VisionError> {
        if full_search_every == 0 {
            return Err(VisionError::BadSetting {
                key: "full_search_every",
                value: 0.0,
                expected: "at least 1 frame",
            });
        }
        Ok(Self {
            detector,
            full_search_every,
            margin_px: 24,
            frame: 0,
            lost: true,
            boxes: Vec::new(),
        })
    }

    /// The detector inside.
    pub fn detector(&self) -> &MarkerDetector {
        &self.detector
    }

    /// The markers in the next frame of the stream (as [`MarkerDetector::detect`]).
    ///
    /// # Errors
    /// As [`MarkerDetector::detect`].
    pub fn detect(&mut self, image: &Mat) -> Result<Vec<Detection>, VisionError> {
        check_image(image)?;
        let full = self.lost || self.boxes.is_empty() || self.frame % self.full_search_every == 0;
        self.frame += 1;
        let found = if full {
            self.detector.detect(image)?
        } else {
            let (w, h) = (image.cols(), image.rows());
            // Grown boxes, merged while any two overlap.
            let mut rois: Vec<Rect> = self
                .boxes
                .iter()
                .map(|b| {
                    let grow = self.margin_px.max(b.width.max(b.height));
                    clip(
                        Rect::new(
                            b.x - grow,
                            b.y - grow,
                            b.width + 2 * grow,
                            b.height + 2 * grow,
                        ),
                        w,
                        h,
                    )
                })
                .collect();
            loop {
                let mut merged = false;
                'outer: for i in 0..rois.len() {
                    for j in i + 1..rois.len() {
                        if overlap(&rois[i], &rois[j]) {
                            rois[i] = union(&rois[i], &rois[j]);
                            rois.swap_remove(j);
                            merged = true;
                            break 'outer;
                        }
                    }
                }
                if !merged {
                    break;
                }
            }
            let mut found: Vec<Detection> = Vec::new();
            for roi in rois.iter().filter(|r| r.width > 8 && r.height > 8) {
                let sub = Mat::roi(image, *roi)?;
                let scale = f64::from(w.max(h)) / f64::from(roi.width.max(roi.height));
                for mut d in self.detector.detect_scaled(&sub, scale)? {
                    for c in &mut d.corners {
                        c.x += f64::from(roi.x);
                        c.y += f64::from(roi.y);
                    }
                    if !found.iter().any(|f| f.id == d.id) {
                        found.push(d);
                    }
                }
            }
            found.sort_by_key(|d| d.id);
            found
        };
        // Looked for a marker and did not find it: search the whole next image.
        self.lost = !full && found.len() < self.boxes.len();
        self.boxes = found.iter().map(bounding_box).collect();
        Ok(found)
    }
}

fn bounding_box(d: &Detection) -> Rect {
    let (mut lo, mut hi) = (d.corners[0], d.corners[0]);
    for c in &d.corners {
        lo = lo.inf(c);
        hi = hi.sup(c);
    }
    Rect::new(
        lo.x.floor() as i32,
        lo.y.floor() as i32,
        (hi.x - lo.x).ceil() as i32 + 1,
        (hi.y - lo.y).ceil() as i32 + 1,
    )
}

fn clip(r: Rect, w: i32, h: i32) -> Rect {
    let x0 = r.x.clamp(0, w);
    let y0 = r.y.clamp(0, h);
    let x1 = (r.x + r.width).clamp(0, w);
    let y1 = (r.y + r.height).clamp(0, h);
    Rect::new(x0, y0, x1 - x0, y1 - y0)
}

fn overlap(a: &Rect, b: &Rect) -> bool {
    a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height
}

fn union(a: &Rect, b: &Rect) -> Rect {
    let x0 = a.x.min(b.x);
    let y0 = a.y.min(b.y);
    let x1 = (a.x + a.width).max(b.x + b.width);
    let y1 = (a.y + a.height).max(b.y + b.height);
    Rect::new(x0, y0, x1 - x0, y1 - y0)
}
