//! ChArUco calibration boards: `BOARD.toml`, the board itself (OpenCV's layout), and its
//! corners found in an image.
//!
//! ```toml
//! kind = "charuco"
//! squares_x = 7            # squares along the board's width
//! squares_y = 5            # squares along its height: odd (see below)
//! square_length_m = 0.04
//! marker_length_m = 0.03
//! dictionary = "DICT_4X4_50"
//! ```
//!
//! **Layout.** OpenCV's: the chessboard's top-left square (row 0, column 0 of the printed
//! image) is black, and the ArUco markers fill the white squares row by row from the top
//! left, ids 0, 1, 2, …. The chessboard's inner corners are numbered row by row from the top
//! left too, `(squares_x − 1) × (squares_y − 1)` of them; corner `k` is at
//! `((k mod (squares_x − 1)) + 1, (k div (squares_x − 1)) + 1) × square_length_m` from the
//! board's top-left corner, x along the width, y down the height (OpenCV's board frame; z into
//! the board). OpenCV 4.6 and 4.7+ lay out boards with an even `squares_y` differently (4.7
//! flipped the pattern of those), so uvs accepts odd `squares_y` only: a board printed by any
//! version then means the same corners.

use nalgebra::{Point3, Vector2};
use opencv::aruco;
use opencv::core::{Mat, Point2f, Ptr, Size, Vector};
use opencv::prelude::*;
use serde::Deserialize;

use crate::{Detection, Dictionary, VisionError};

/// `BOARD.toml`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoardFile {
    /// `"charuco"` (the only kind).
    pub kind: String,
    /// Squares along the width (≥ 3).
    pub squares_x: u32,
    /// Squares along the height (≥ 3, odd).
    pub squares_y: u32,
    /// Side of a chessboard square (m).
    pub square_length_m: f64,
    /// Side of a marker's black square (m), less than the square.
    pub marker_length_m: f64,
    /// ArUco dictionary by OpenCV name, with at least one marker per white square.
    pub dictionary: String,
}

/// A ChArUco board, checked.
pub struct Board {
    spec: BoardFile,
    dictionary: Dictionary,
    board: Ptr<aruco::CharucoBoard>,
}

impl std::fmt::Debug for Board {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Board").field("spec", &self.spec).finish()
    }
}

fn invalid(source: &str, key: &str, reason: impl Into<String>) -> VisionError {
    VisionError::BadFile {
        source_name: source.to_string(),
        key: key.to_string(),
        reason: reason.into(),
    }
}

impl Board {
    /// Parse and check a `BOARD.toml` (`source_name` names it in errors).
    ///
    /// # Errors
    /// [`VisionError::BadFile`] naming the key: unknown keys, wrong types, a kind other than
    /// `charuco`, too few or an even number of rows, sizes that are not positive, a marker no
    /// smaller than its square, an unknown dictionary or one with too few markers.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self, VisionError> {
        let spec: BoardFile = toml::from_str(text)
            .map_err(|e| invalid(source_name, "", e.to_string().trim_end().replace('\n', " ")))?;
        Self::new(spec, source_name)
    }

    /// Read and check the file at `path`.
    ///
    /// # Errors
    /// As [`Self::from_toml_str`], or the file cannot be read.
    pub fn load(path: &std::path::Path) -> Result<Self, VisionError> {
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| VisionError::Io {
            path: source.clone(),
            reason: e.to_string(),
        })?;
        Self::from_toml_str(&text, &source)
    }

    /// A board of `spec`, checked.
    ///
    /// # Errors
    /// As [`Self::from_toml_str`].
    pub fn new(spec: BoardFile, source_name: &str) -> Result<Self, VisionError> {
        let bad = |key: &str, reason: String| Err(invalid(source_name, key, reason));
        if spec.kind != "charuco" {
            return bad("kind", format!("{:?}: expected \"charuco\"", spec.kind));
        }
        if spec.squares_x < 3 {
            return bad(
                "squares_x",
                format!("{}: expected at least 3", spec.squares_x),
            );
        }
        if spec.squares_y < 3 || spec.squares_y % 2 == 0 {
            return bad(
                "squares_y",
                format!(
                    "{}: expected an odd number of at least 3 (OpenCV 4.6 and 4.7+ lay out \
                     boards with an even number of rows differently)",
                    spec.squares_y
                ),
            );
        }
        if !(spec.square_length_m.is_finite() && spec.square_length_m > 0.0) {
            return bad(
                "square_length_m",
                format!("{}: expected a positive length (m)", spec.square_length_m),
            );
        }
        if !(spec.marker_length_m.is_finite()
            && spec.marker_length_m > 0.0
            && spec.marker_length_m < spec.square_length_m)
        {
            return bad(
                "marker_length_m",
                format!(
                    "{}: expected a positive length less than square_length_m",
                    spec.marker_length_m
                ),
            );
        }
        let dictionary = Dictionary::by_name(&spec.dictionary)
            .map_err(|e| invalid(source_name, "dictionary", e.to_string()))?;
        let markers = (spec.squares_x * spec.squares_y / 2) as usize;
        if dictionary.len() < markers {
            return bad(
                "dictionary",
                format!(
                    "{} has {} markers, the board needs {markers}",
                    dictionary.name(),
                    dictionary.len()
                ),
            );
        }
        let board = aruco::CharucoBoard::create(
            spec.squares_x as i32,
            spec.squares_y as i32,
            spec.square_length_m as f32,
            spec.marker_length_m as f32,
            dictionary.opencv(),
        )?;
        Ok(Self {
            spec,
            dictionary,
            board,
        })
    }

    /// The file's values.
    pub fn spec(&self) -> &BoardFile {
        &self.spec
    }

    /// The dictionary of its markers.
    pub fn dictionary(&self) -> &Dictionary {
        &self.dictionary
    }

    /// Number of chessboard inner corners.
    pub fn corner_count(&self) -> usize {
        ((self.spec.squares_x - 1) * (self.spec.squares_y - 1)) as usize
    }

    /// Inner corner `k` in the board frame (m; origin at the board's top-left corner, x along
    /// the width, y down the height, z into the board: OpenCV's).
    pub fn corner(&self, k: usize) -> Option<Point3<f64>> {
        let per_row = (self.spec.squares_x - 1) as usize;
        if k >= self.corner_count() {
            return None;
        }
        let s = self.spec.square_length_m;
        Some(Point3::new(
            ((k % per_row) + 1) as f64 * s,
            ((k / per_row) + 1) as f64 * s,
            0.0,
        ))
    }

    /// Width and height of the board's squares (m).
    pub fn size_m(&self) -> (f64, f64) {
        (
            f64::from(self.spec.squares_x) * self.spec.square_length_m,
            f64::from(self.spec.squares_y) * self.spec.square_length_m,
        )
    }

    /// The board as OpenCV prints it, `px_per_square` pixels a square, no margin.
    ///
    /// # Errors
    /// OpenCV.
    pub fn image(&mut self, px_per_square: i32) -> Result<Mat, VisionError> {
        let size = Size::new(
            self.spec.squares_x as i32 * px_per_square,
            self.spec.squares_y as i32 * px_per_square,
        );
        let mut img = Mat::default();
        self.board.draw(size, &mut img, 0, 1)?;
        Ok(img)
    }

    /// The board's inner corners in `image` (8-bit), from the markers `markers` detected in it
    /// (OpenCV's interpolation, refined to sub-pixel): `(corner id, pixel)` pairs, sorted by id.
    ///
    /// # Errors
    /// OpenCV.
    pub fn corners_in(
        &self,
        image: &Mat,
        markers: &[Detection],
    ) -> Result<Vec<(usize, Vector2<f64>)>, VisionError> {
        let ours: Vec<&Detection> = markers
            .iter()
            .filter(|d| {
                usize::try_from(d.id)
                    .is_ok_and(|i| i < (self.spec.squares_x * self.spec.squares_y / 2) as usize)
            })
            .collect();
        if ours.is_empty() {
            return Ok(Vec::new());
        }
        let corners: Vector<Vector<Point2f>> = ours
            .iter()
            .map(|d| {
                d.corners
                    .iter()
                    .map(|c| Point2f::new(c.x as f32, c.y as f32))
                    .collect()
            })
            .collect();
        let ids: Vector<i32> = ours.iter().map(|d| d.id).collect();
        let mut charuco_corners = Vector::<Point2f>::new();
        let mut charuco_ids = Vector::<i32>::new();
        aruco::interpolate_corners_charuco(
            &corners,
            &ids,
            image,
            &self.board,
            &mut charuco_corners,
            &mut charuco_ids,
            &opencv::core::no_array(),
            &opencv::core::no_array(),
            2,
        )?;
        // OpenCV 4.6's interpolation leaves its refined corners half a pixel off in x and y
        // (measured on rendered boards against the projected truth: +0.49, +0.49 px; PyPI's
        // OpenCV 5.1 on the same images: −0.005, −0.009 px). A second sub-pixel refinement
        // from there converges on the chessboard's X junction itself.
        if !charuco_corners.is_empty() {
            let win = 3;
            opencv::imgproc::corner_sub_pix(
                image,
                &mut charuco_corners,
                Size::new(win, win),
                Size::new(-1, -1),
                opencv::core::TermCriteria::new(
                    opencv::core::TermCriteria_COUNT + opencv::core::TermCriteria_EPS,
                    50,
                    0.001,
                )?,
            )?;
        }
        let mut out: Vec<(usize, Vector2<f64>)> = charuco_ids
            .iter()
            .zip(charuco_corners.iter())
            .filter_map(|(id, p)| {
                usize::try_from(id)
                    .ok()
                    .map(|k| (k, Vector2::new(f64::from(p.x), f64::from(p.y))))
            })
            .collect();
        out.sort_by_key(|(k, _)| *k);
        Ok(out)
    }
}
