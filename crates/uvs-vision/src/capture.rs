//! Frames from real cameras, video files and image sequences, each with its capture time, and
//! the pairing of two unsynchronised cameras.
//!
//! A source is named by a string: digits are a V4L2 device index (`0` is `/dev/video0`), a
//! directory an image sequence (its image files sorted by name; capture times from a
//! `times.csv` beside them, one `file,t_s` line per image, else the frame index divided by the
//! frame rate), anything else a video file (its own timestamps).
//!
//! Capture times: a device's driver timestamp where it gives one (V4L2's buffer time), the
//! host clock at the grab minus the configured exposure latency otherwise.
//!
//! Two USB cameras are not synchronised: [`pair_frames`] pairs frames whose capture times are
//! within half a frame period, and hands any other frame on alone at its own capture time (the
//! target filter takes single-camera updates).

use std::path::{Path, PathBuf};
use std::time::Instant;

use opencv::core::Mat;
use opencv::imgcodecs;
use opencv::imgproc;
use opencv::prelude::*;
use opencv::videoio;

use crate::VisionError;

/// How frames are taken. Defaults in [`Default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaptureSettings {
    /// Frame rate (Hz) of an image sequence without `times.csv`, and the one asked of a
    /// device. Default 30.
    pub fps: f64,
    /// Time between the middle of the exposure and the grab, subtracted from the host clock
    /// when a device gives no timestamp (s). Default 0.03 (a USB webcam's frame of latency).
    pub exposure_latency_s: f64,
}

impl Default for CaptureSettings {
    fn default() -> Self {
        Self {
            fps: 30.0,
            exposure_latency_s: 0.03,
        }
    }
}

/// One frame: 8-bit grey, with its capture time and its index in the stream.
#[derive(Debug)]
pub struct Frame {
    /// Capture time (s): the stream's own clock (a file's, a device's, or the host's since the
    /// capture opened).
    pub t_s: f64,
    /// Index in the stream, from 0.
    pub index: usize,
    /// The image, grey.
    pub image: Mat,
}

enum Kind {
    Device(videoio::VideoCapture),
    Video(videoio::VideoCapture),
    Images {
        files: Vec<PathBuf>,
        times: Option<Vec<f64>>,
    },
}

/// A camera, a video file or an image sequence.
pub struct Capture {
    name: String,
    kind: Kind,
    settings: CaptureSettings,
    next: usize,
    opened: Instant,
    grey: Mat,
}

impl std::fmt::Debug for Capture {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Capture")
            .field("name", &self.name)
            .field("next", &self.next)
            .finish()
    }
}

/// `f` with OpenCV's own log silenced: opening a source that is not there makes each backend
/// OpenCV tries print its warnings; the caller's error says what matters in one line.
fn quietly<T>(f: impl FnOnce() -> opencv::Result<T>) -> opencv::Result<T> {
    use opencv::core::{LogLevel, set_log_level};
    let before = set_log_level(LogLevel::LOG_LEVEL_SILENT);
    let out = f();
    if let Ok(level) = before {
        let _ = set_log_level(level);
    }
    out
}

/// Image files the sequence reader takes.
const IMAGE_EXTENSIONS: [&str; 6] = ["png", "jpg", "jpeg", "bmp", "tif", "tiff"];

fn io(path: &str, reason: impl Into<String>) -> VisionError {
    VisionError::Io {
        path: path.to_string(),
        reason: reason.into(),
    }
}

impl Capture {
    /// Open `source` (see the module docs).
    ///
    /// # Errors
    /// [`VisionError::Io`] naming the source: a device that does not open, a video file that
    /// cannot be read, a directory without images, a `times.csv` that does not parse or does
    /// not list every image in order; [`VisionError::BadSetting`] for a rate that is not
    /// positive.
    pub fn open(source: &str, settings: CaptureSettings) -> Result<Self, VisionError> {
        if !(settings.fps.is_finite() && settings.fps > 0.0) {
            return Err(VisionError::BadSetting {
                key: "fps",
                value: settings.fps,
                expected: "a positive rate (Hz)",
            });
        }
        if !(settings.exposure_latency_s.is_finite() && settings.exposure_latency_s >= 0.0) {
            return Err(VisionError::BadSetting {
                key: "exposure_latency_s",
                value: settings.exposure_latency_s,
                expected: "a finite time >= 0 (s)",
            });
        }
        let path = Path::new(source);
        let kind = if !source.is_empty() && source.chars().all(|c| c.is_ascii_digit()) {
            let index: i32 = source
                .parse()
                .map_err(|_| io(source, "not a device index"))?;
            let mut cap = quietly(|| videoio::VideoCapture::new(index, videoio::CAP_V4L2))?;
            if !cap.is_opened()? {
                return Err(io(
                    &format!("camera {index} (/dev/video{index})"),
                    "does not open (no such device, or busy)",
                ));
            }
            let _ = cap.set(videoio::CAP_PROP_FPS, settings.fps);
            Kind::Device(cap)
        } else if path.is_dir() {
            let mut files: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| io(source, e.to_string()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.extension().and_then(|x| x.to_str()).is_some_and(|x| {
                        IMAGE_EXTENSIONS.contains(&x.to_ascii_lowercase().as_str())
                    })
                })
                .collect();
            files.sort();
            if files.is_empty() {
                return Err(io(
                    source,
                    format!(
                        "no images ({}) in the directory",
                        IMAGE_EXTENSIONS.join(", ")
                    ),
                ));
            }
            let times = read_times(path, &files)?;
            Kind::Images { files, times }
        } else if path.is_file() {
            let cap = quietly(|| videoio::VideoCapture::from_file(path, videoio::CAP_ANY))?;
            if !cap.is_opened()? {
                return Err(io(source, "cannot be read as a video"));
            }
            Kind::Video(cap)
        } else {
            return Err(io(
                source,
                "no such file, directory or device (a device is its index: 0 for /dev/video0)",
            ));
        };
        Ok(Self {
            name: source.to_string(),
            kind,
            settings,
            next: 0,
            opened: Instant::now(),
            grey: Mat::default(),
        })
    }

    /// The source's name, as given.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Frames in the stream, where it is known (an image sequence).
    pub fn len(&self) -> Option<usize> {
        match &self.kind {
            Kind::Images { files, .. } => Some(files.len()),
            _ => None,
        }
    }

    /// Whether a known-length stream is empty (never: opening refuses an empty directory).
    pub fn is_empty(&self) -> bool {
        self.len() == Some(0)
    }

    /// The next frame; `Ok(None)` at the end of a file or sequence, or when a device stops
    /// delivering (not an error: the controller then sees no frames).
    ///
    /// # Errors
    /// An image of the sequence that cannot be read (named); OpenCV.
    pub fn grab(&mut self) -> Result<Option<Frame>, VisionError> {
        let index = self.next;
        let (image, t_s) = match &mut self.kind {
            Kind::Images { files, times } => {
                let Some(file) = files.get(index) else {
                    return Ok(None);
                };
                let image = imgcodecs::imread(file, imgcodecs::IMREAD_GRAYSCALE)?;
                if image.empty() {
                    return Err(io(
                        &file.display().to_string(),
                        "cannot be read as an image",
                    ));
                }
                let t = times
                    .as_ref()
                    .and_then(|t| t.get(index).copied())
                    .unwrap_or(index as f64 / self.settings.fps);
                (image, t)
            }
            Kind::Video(cap) | Kind::Device(cap) => {
                let mut image = Mat::default();
                let host = self.opened.elapsed().as_secs_f64();
                if !cap.read(&mut image)? || image.empty() {
                    return Ok(None);
                }
                let stamp = cap.get(videoio::CAP_PROP_POS_MSEC).unwrap_or(0.0) / 1e3;
                let t = match &self.kind {
                    Kind::Video(_) => stamp,
                    _ if stamp > 0.0 => stamp,
                    _ => host - self.settings.exposure_latency_s,
                };
                (image, t)
            }
        };
        self.next += 1;
        let image = if image.channels() == 1 {
            image
        } else {
            imgproc::cvt_color(&image, &mut self.grey, imgproc::COLOR_BGR2GRAY, 0)?;
            self.grey.try_clone()?
        };
        Ok(Some(Frame { t_s, index, image }))
    }
}

/// The capture times of an image sequence from its `times.csv`, if there is one.
fn read_times(dir: &Path, files: &[PathBuf]) -> Result<Option<Vec<f64>>, VisionError> {
    let csv = dir.join("times.csv");
    let name = csv.display().to_string();
    let Ok(text) = std::fs::read_to_string(&csv) else {
        return Ok(None);
    };
    let mut times = Vec::with_capacity(files.len());
    for (line_no, line) in text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .enumerate()
    {
        let Some((file, t)) = line.split_once(',') else {
            return Err(io(
                &name,
                format!("line {}: expected `file,t_s`", line_no + 1),
            ));
        };
        let t: f64 = t.trim().parse().map_err(|_| {
            io(
                &name,
                format!("line {}: {t:?} is not a time (s)", line_no + 1),
            )
        })?;
        let expected = files
            .get(times.len())
            .and_then(|f| f.file_name())
            .and_then(|f| f.to_str())
            .unwrap_or("");
        if file.trim() != expected {
            return Err(io(
                &name,
                format!(
                    "line {}: {:?}, expected {expected:?} (one line per image, in name order)",
                    line_no + 1,
                    file.trim()
                ),
            ));
        }
        if !t.is_finite() || times.last().is_some_and(|prev| t < *prev) {
            return Err(io(
                &name,
                format!(
                    "line {}: time {t} is not finite or goes backwards",
                    line_no + 1
                ),
            ));
        }
        times.push(t);
    }
    if times.len() != files.len() {
        return Err(io(
            &name,
            format!("{} times for {} images", times.len(), files.len()),
        ));
    }
    Ok(Some(times))
}

/// What the pairing hands on.
#[derive(Debug)]
pub enum Delivery {
    /// Left and right captured within half a frame period of each other.
    Pair(Frame, Frame),
    /// A left frame with no right one close enough.
    Left(Frame),
    /// A right frame with no left one close enough.
    Right(Frame),
}

impl Delivery {
    /// The capture time the controller gets: the left frame's (the stereo frame is the left
    /// camera's), or the single frame's.
    pub fn t_s(&self) -> f64 {
        match self {
            Self::Pair(l, _) | Self::Left(l) => l.t_s,
            Self::Right(r) => r.t_s,
        }
    }
}

/// Pair the frames of two streams in capture-time order: the earliest of the two next frames
/// is paired with the other stream's next one when they are within `half_period_s`, and handed
/// on alone otherwise. Both streams must be in time order.
pub fn pair_frames(
    mut left: impl FnMut() -> Result<Option<Frame>, VisionError>,
    mut right: impl FnMut() -> Result<Option<Frame>, VisionError>,
    half_period_s: f64,
) -> impl FnMut() -> Result<Option<Delivery>, VisionError> {
    let mut next_left: Option<Frame> = None;
    let mut next_right: Option<Frame> = None;
    let (mut left_done, mut right_done) = (false, false);
    move || {
        if next_left.is_none() && !left_done {
            next_left = left()?;
            left_done = next_left.is_none();
        }
        if next_right.is_none() && !right_done {
            next_right = right()?;
            right_done = next_right.is_none();
        }
        Ok(match (next_left.take(), next_right.take()) {
            (None, None) => None,
            (Some(l), None) => Some(Delivery::Left(l)),
            (None, Some(r)) => Some(Delivery::Right(r)),
            (Some(l), Some(r)) => {
                if (l.t_s - r.t_s).abs() <= half_period_s {
                    Some(Delivery::Pair(l, r))
                } else if l.t_s < r.t_s {
                    next_right = Some(r);
                    Some(Delivery::Left(l))
                } else {
                    next_left = Some(l);
                    Some(Delivery::Right(r))
                }
            }
        })
    }
}
