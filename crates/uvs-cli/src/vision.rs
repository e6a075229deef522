//! The camera commands: `calibrate-rig` (a stereo rig's intrinsics and extrinsics from views of
//! a ChArUco board), `render-board` (such views rendered for a known rig, to try the calibration
//! without cameras) and `detect` (the marker detector on two cameras, video files or image
//! sequences, with an MCAP log to look at in Foxglove).

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use serde_json::json;
use uvs_core::stereo::StereoRig;
use uvs_vision::board::Board;
use uvs_vision::capture::{Capture, CaptureSettings, Delivery, Frame, pair_frames};
use uvs_vision::opencv::core::Vector;
use uvs_vision::opencv::imgcodecs;
use uvs_vision::opencv::prelude::*;
use uvs_vision::rig_calibration::{self, BoardView};
use uvs_vision::rig_file::RigFile;
use uvs_vision::{Detection, DetectorSettings, MarkerDetector};

use crate::log::{
    Quat, Xyz, close, compressed_image_of, image_annotations, schema_of, stamp, write_message,
};

/// `uvs-cli calibrate-rig`.
#[derive(Args, Debug)]
pub struct CalibrateRigArgs {
    /// Left camera's views: a directory of images (sorted by name) or a video file.
    #[arg(long)]
    pub left: String,
    /// Right camera's views, paired with the left ones by order.
    #[arg(long)]
    pub right: String,
    /// The ChArUco board (`BOARD.toml`).
    #[arg(long)]
    pub board: PathBuf,
    /// Where to write the rig (`RIG.toml`).
    #[arg(long)]
    pub out: PathBuf,
    /// Replace `--out` if it exists.
    #[arg(long)]
    pub force: bool,
}

/// `uvs-cli render-board`.
#[derive(Args, Debug)]
pub struct RenderBoardArgs {
    /// The ChArUco board (`BOARD.toml`).
    #[arg(long)]
    pub board: PathBuf,
    /// The rig to render for (`RIG.toml`): its intrinsics, distortion and extrinsics are the
    /// truth the calibration should recover.
    #[arg(long)]
    pub rig: PathBuf,
    /// Number of stereo views, 1 to 1000.
    #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub views: u32,
    /// Seed of the board poses and the sensor noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output directory: `left/` and `right/` PNGs and `rig-truth.toml`.
    #[arg(long)]
    pub out: PathBuf,
    /// Replace `--out` if it holds files.
    #[arg(long)]
    pub force: bool,
}

/// `uvs-cli detect`.
#[derive(Args, Debug)]
pub struct DetectArgs {
    /// Left camera: a V4L2 device index (`0`), a video file or a directory of images.
    #[arg(long)]
    pub left: String,
    /// Right camera, the same kinds.
    #[arg(long)]
    pub right: String,
    /// The calibrated rig (`RIG.toml`): markers seen by both cameras are triangulated and
    /// logged as poses on `/tf`.
    #[arg(long)]
    pub rig: Option<PathBuf>,
    /// ArUco dictionary, by OpenCV name.
    #[arg(long, default_value = "DICT_4X4_50")]
    pub dictionary: String,
    /// Side of the markers' black square (m), for their poses' scale check (with `--rig`).
    #[arg(long, default_value_t = 0.08)]
    pub marker_length_m: f64,
    /// Output directory for `detect.mcap` (images, detections and, with `--rig`, poses).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace `detect.mcap` in `--out` if it exists.
    #[arg(long)]
    pub force: bool,
    /// Stop after this many deliveries (pairs or single frames); default: the end of the
    /// sources, or Ctrl-C for cameras.
    #[arg(long)]
    pub frames: Option<u64>,
    /// Frame rate (Hz) asked of devices and assumed for image sequences without `times.csv`;
    /// frames within half a period of each other are paired.
    #[arg(long, default_value_t = 30.0)]
    pub fps: f64,
    /// Camera images logged per second in `--out` (0: none; detections are logged for every
    /// frame).
    #[arg(long, default_value_t = 5.0)]
    pub image_rate: f64,
}

fn open(source: &str, fps: f64) -> Result<Capture> {
    Ok(Capture::open(
        source,
        CaptureSettings {
            fps,
            ..CaptureSettings::default()
        },
    )?)
}

/// Refuse to overwrite `path` without `--force`.
fn check_writable(path: &Path, force: bool, what: &str) -> Result<()> {
    if path.exists() && !force {
        bail!(
            "{}: {what} is already there; pass --force to replace it",
            path.display()
        );
    }
    Ok(())
}

/// `uvs-cli calibrate-rig`: read both sequences, find the board in every pair, calibrate, write
/// the rig file whole (or nothing).
///
/// # Errors
/// A source that does not open, sequences of different lengths or image sizes, a bad board
/// file, a refused calibration (too few views, unobservable intrinsics), the file cannot be
/// written.
pub fn calibrate_rig(args: &CalibrateRigArgs) -> Result<()> {
    check_writable(&args.out, args.force, "a rig file")?;
    let board = Board::load(&args.board)?;
    let mut left = open(&args.left, CaptureSettings::default().fps)?;
    let mut right = open(&args.right, CaptureSettings::default().fps)?;
    if let (Some(l), Some(r)) = (left.len(), right.len())
        && l != r
    {
        bail!(
            "--left {} has {l} images, --right {} has {r}: the views are paired by order, \
             expected the same number",
            args.left,
            args.right
        );
    }
    let mut detector = MarkerDetector::new(&board.spec().dictionary, DetectorSettings::default())?;
    let mut views = Vec::new();
    let mut size: Option<(i32, i32)> = None;
    let started = Instant::now();
    loop {
        let (l, r) = (left.grab()?, right.grab()?);
        let (l, r) = match (l, r) {
            (None, None) => break,
            (Some(l), Some(r)) => (l, r),
            (l, _) => bail!(
                "--{} ended after {} frames and --{} did not: the views are paired by order, \
                 expected sequences of the same length",
                if l.is_none() { "left" } else { "right" },
                views.len(),
                if l.is_none() { "right" } else { "left" },
            ),
        };
        for (frame, name) in [(&l, "left"), (&r, "right")] {
            let this = (frame.image.cols(), frame.image.rows());
            match size {
                None => size = Some(this),
                Some(s) if s != this => bail!(
                    "--{name} frame {}: {} × {} px, the first frame was {} × {} px: expected \
                     every image of the same size",
                    frame.index,
                    this.0,
                    this.1,
                    s.0,
                    s.1
                ),
                Some(_) => {}
            }
        }
        views.push(rig_calibration::board_view(
            &board,
            &mut detector,
            &l.image,
            &r.image,
        )?);
    }
    let Some((w, h)) = size else {
        bail!("--left {}: no images", args.left);
    };
    let found = |f: fn(&BoardView) -> usize| views.iter().filter(|v| f(v) > 0).count();
    out!(
        "calibrate-rig: {} view pairs read in {:.1} s; board corners found in {} left, {} right images",
        views.len(),
        started.elapsed().as_secs_f64(),
        found(|v| v.left.len()),
        found(|v| v.right.len()),
    );
    let calibration = rig_calibration::calibrate_rig(&board, &views, (w as u32, h as u32))?;
    for warning in &calibration.warnings {
        eprintln!("warning: {warning}");
    }
    let file = calibration.file();
    file.save(&args.out)?;
    let q = &calibration.quality;
    let rig = &calibration.rig;
    out!(
        "calibrate-rig: {} views with the board in both images; reprojection RMS left {:.3} px, \
         right {:.3} px, stereo {:.3} px",
        q.views,
        q.left_rms_px,
        q.right_rms_px,
        q.stereo_rms_px
    );
    for (name, c) in [("left", rig.left()), ("right", rig.right())] {
        let d = c.distortion().copied().unwrap_or_default();
        out!(
            "  {name:5} fx {:.2} fy {:.2} cx {:.2} cy {:.2} px; k1 {:.4} k2 {:.4} p1 {:.5} p2 {:.5}",
            c.fx(),
            c.fy(),
            c.cx(),
            c.cy(),
            d.k1,
            d.k2,
            d.p1,
            d.p2
        );
    }
    let t = rig.right_T_left();
    out!(
        "  baseline {:.4} m, t_lr [{:.4}, {:.4}, {:.4}] m, R_lr {:.3}°",
        rig.baseline_m(),
        t.translation.vector.x,
        t.translation.vector.y,
        t.translation.vector.z,
        t.rotation.angle().to_degrees()
    );
    out!("calibrate-rig: wrote {}", args.out.display());
    Ok(())
}

/// `uvs-cli render-board`: the board in `--views` poses as the rig sees it, written as image
/// sequences `calibrate-rig` reads, and the rig itself as the truth to compare with.
///
/// # Errors
/// A bad board or rig file, `--out` holds files (without `--force`), an image cannot be written.
pub fn render_board(args: &RenderBoardArgs) -> Result<()> {
    let mut board = Board::load(&args.board)?;
    let rig_file = RigFile::load(&args.rig)?;
    let rig = rig_file.rig(&args.rig.display().to_string())?;
    if args.out.is_dir()
        && std::fs::read_dir(&args.out)
            .with_context(|| format!("--out {}", args.out.display()))?
            .next()
            .is_some()
        && !args.force
    {
        bail!(
            "--out {}: the directory holds files; pass --force to replace them",
            args.out.display()
        );
    }
    let poses = rig_calibration::board_poses(&rig, board.size_m(), args.views as usize, args.seed)?;
    let started = Instant::now();
    let images = rig_calibration::render_board_views(&mut board, &rig, &poses, args.seed)?;
    // Written beside the output, then moved in place: the directory is whole or absent.
    let partial = args.out.with_extension("partial");
    let _ = std::fs::remove_dir_all(&partial);
    let write = || -> Result<()> {
        for side in ["left", "right"] {
            std::fs::create_dir_all(partial.join(side))
                .with_context(|| format!("{}", partial.join(side).display()))?;
        }
        for (k, (l, r)) in images.iter().enumerate() {
            for (side, image) in [("left", l), ("right", r)] {
                let path = partial.join(side).join(format!("view-{k:04}.png"));
                let ok = imgcodecs::imwrite(path.to_string_lossy().as_ref(), image, &Vector::new())
                    .with_context(|| format!("{}", path.display()))?;
                if !ok {
                    bail!("{}: OpenCV could not write the image", path.display());
                }
            }
        }
        RigFile::of(&rig, None).save(&partial.join("rig-truth.toml"))?;
        Ok(())
    };
    if let Err(e) = write() {
        let _ = std::fs::remove_dir_all(&partial);
        return Err(e);
    }
    if args.out.exists() {
        std::fs::remove_dir_all(&args.out)
            .with_context(|| format!("--out {}: cannot replace it", args.out.display()))?;
    }
    std::fs::rename(&partial, &args.out)
        .with_context(|| format!("--out {}", args.out.display()))?;
    out!(
        "render-board: {} views of the {}×{} board rendered in {:.1} s; wrote {}/left, {}/right \
         and {}/rig-truth.toml",
        images.len(),
        board.spec().squares_x,
        board.spec().squares_y,
        started.elapsed().as_secs_f64(),
        args.out.display(),
        args.out.display(),
        args.out.display()
    );
    Ok(())
}

/// A marker's pose in the left-camera frame from its four triangulated corners (OpenCV's
/// order: top left, top right, bottom right, bottom left; marker frame x right, y up, z out of
/// the paper): the centre, and the axes from the corners' edges, orthonormalised. `None` when
/// the corners are degenerate.
pub fn marker_pose(corners: &[Vector3<f64>; 4]) -> Option<nalgebra::Isometry3<f64>> {
    let [c0, c1, c2, c3] = corners;
    let centre = (c0 + c1 + c2 + c3) / 4.0;
    let x = ((c1 - c0) + (c2 - c3)) / 2.0;
    let y = ((c0 - c3) + (c1 - c2)) / 2.0;
    let x = x.try_normalize(1e-9)?;
    let z = x.cross(&y).try_normalize(1e-9)?;
    let y = z.cross(&x);
    let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
    Some(nalgebra::Isometry3::from_parts(
        centre.into(),
        UnitQuaternion::from_rotation_matrix(&rotation),
    ))
}

/// Triangulated poses of the markers both images of a pair saw (left-camera frame), with the
/// mean side length of each (m).
fn triangulate_markers(
    rig: &StereoRig,
    left: &[Detection],
    right: &[Detection],
) -> Vec<(i32, nalgebra::Isometry3<f64>, f64)> {
    let mut out = Vec::new();
    for l in left {
        let Some(r) = right.iter().find(|r| r.id == l.id) else {
            continue;
        };
        let mut corners = [Vector3::zeros(); 4];
        let mut ok = true;
        for (k, c) in corners.iter_mut().enumerate() {
            match rig.triangulate(&l.corners[k], &r.corners[k], 0.5) {
                Ok(p) => *c = p.p,
                Err(_) => ok = false,
            }
        }
        if !ok {
            continue;
        }
        let side = (0..4)
            .map(|k| (corners[(k + 1) % 4] - corners[k]).norm())
            .sum::<f64>()
            / 4.0;
        if let Some(pose) = marker_pose(&corners) {
            out.push((l.id, pose, side));
        }
    }
    out
}

/// `detect.mcap`, written as `detect.mcap.partial` and renamed when finished: an error or a
/// panic mid-run leaves no file behind (the partial one is removed on drop).
struct DetectLog {
    writer: Option<mcap::Writer<BufWriter<File>>>,
    sequence: u32,
    images: [u16; 2],
    annotations: [u16; 2],
    tf: u16,
    path: PathBuf,
    partial: PathBuf,
}

impl DetectLog {
    fn create(dir: &Path, force: bool) -> Result<Self> {
        std::fs::create_dir_all(dir).with_context(|| format!("--out {}", dir.display()))?;
        let path = dir.join("detect.mcap");
        check_writable(&path, force, "a detection log")?;
        let partial = dir.join("detect.mcap.partial");
        let file = File::create(&partial).with_context(|| format!("{}", partial.display()))?;
        let mut writer = mcap::WriteOptions::new()
            .compression(Some(mcap::Compression::Zstd))
            .compression_level(1)
            .create(BufWriter::new(file))?;
        let mut add = |topic: &str, schema: &str| -> Result<u16> {
            let text = serde_json::to_vec(&schema_of(schema))?;
            let sid = writer.add_schema(schema, "jsonschema", &text)?;
            Ok(writer.add_channel(sid, topic, "json", &BTreeMap::new())?)
        };
        Ok(Self {
            images: [
                add("/camera/left/image", "foxglove.CompressedImage")?,
                add("/camera/right/image", "foxglove.CompressedImage")?,
            ],
            annotations: [
                add("/camera/left/annotations", "foxglove.ImageAnnotations")?,
                add("/camera/right/annotations", "foxglove.ImageAnnotations")?,
            ],
            tf: add("/tf", "foxglove.FrameTransforms")?,
            writer: Some(writer),
            sequence: 0,
            path,
            partial,
        })
    }

    fn write(&mut self, channel: u16, t_s: f64, value: &serde_json::Value) -> Result<()> {
        let Some(writer) = self.writer.as_mut() else {
            bail!("{}: the log is already finished", self.partial.display());
        };
        write_message(
            writer,
            &mut self.sequence,
            channel,
            t_s,
            &serde_json::to_vec(value)?,
        )?;
        Ok(())
    }

    fn finish(mut self) -> Result<PathBuf> {
        let Some(writer) = self.writer.take() else {
            bail!("{}: the log is already finished", self.partial.display());
        };
        close(writer).with_context(|| format!("{}", self.partial.display()))?;
        std::fs::rename(&self.partial, &self.path)
            .with_context(|| format!("{}", self.path.display()))?;
        Ok(self.path.clone())
    }
}

impl Drop for DetectLog {
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.partial);
        }
    }
}

/// Markers seen per camera, and counters, for the status line and the end.
#[derive(Default)]
struct Tally {
    deliveries: u64,
    pairs: u64,
    frames: [u64; 2],
    seen: [BTreeMap<i32, u64>; 2],
    last_ids: [Vec<i32>; 2],
    triangulated: u64,
}

fn ids(d: &[Detection]) -> Vec<i32> {
    let mut v: Vec<i32> = d.iter().map(|d| d.id).collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// `uvs-cli detect`: detect markers in both sources, frame by frame, pairing frames by capture
/// time; a status line every second; with `--out`, an MCAP log.
///
/// # Errors
/// A source that does not open or stops with an error, a bad rig file or dictionary, the log
/// cannot be written. A source that ends is not an error: the other goes on alone.
pub fn detect(args: &DetectArgs) -> Result<()> {
    if !(args.fps.is_finite() && args.fps > 0.0 && args.fps <= 1000.0) {
        bail!("--fps {}: expected a rate in (0, 1000] Hz", args.fps);
    }
    if !(args.image_rate.is_finite() && (0.0..=1000.0).contains(&args.image_rate)) {
        bail!(
            "--image-rate {}: expected a rate in [0, 1000] Hz",
            args.image_rate
        );
    }
    if !(args.marker_length_m.is_finite() && args.marker_length_m > 0.0) {
        bail!(
            "--marker-length-m {}: expected a positive length (m)",
            args.marker_length_m
        );
    }
    let rig = match &args.rig {
        Some(p) => Some(RigFile::load(p)?.rig(&p.display().to_string())?),
        None => None,
    };
    let mut detector = MarkerDetector::new(&args.dictionary, DetectorSettings::default())?;
    let mut left = open(&args.left, args.fps)?;
    let mut right = open(&args.right, args.fps)?;
    let mut log = match &args.out {
        Some(dir) => Some(DetectLog::create(dir, args.force)?),
        None => None,
    };
    let interrupt = crate::simulate::interrupt_flag();
    let mut next = pair_frames(|| left.grab(), || right.grab(), 0.5 / args.fps);
    let mut tally = Tally::default();
    let started = Instant::now();
    let (mut last_status, mut last_count) = (Instant::now(), 0u64);
    let mut next_image_s = f64::NEG_INFINITY;
    while args.frames.is_none_or(|n| tally.deliveries < n) && !interrupt.load(Ordering::SeqCst) {
        let Some(delivery) = next()? else {
            break;
        };
        tally.deliveries += 1;
        let t_s = delivery.t_s();
        let frames: [Option<&Frame>; 2] = match &delivery {
            Delivery::Pair(l, r) => [Some(l), Some(r)],
            Delivery::Left(l) => [Some(l), None],
            Delivery::Right(r) => [None, Some(r)],
        };
        let mut found: [Vec<Detection>; 2] = [Vec::new(), Vec::new()];
        let log_image = args.image_rate > 0.0 && t_s >= next_image_s;
        for (k, frame) in frames.iter().enumerate() {
            let Some(frame) = frame else {
                continue;
            };
            tally.frames[k] += 1;
            found[k] = detector.detect(&frame.image)?;
            tally.last_ids[k] = ids(&found[k]);
            for id in &tally.last_ids[k] {
                *tally.seen[k].entry(*id).or_default() += 1;
            }
            if let Some(log) = log.as_mut() {
                if log_image {
                    let value = compressed_image_of(
                        &frame.image,
                        frame.t_s,
                        ["camera_left", "camera_right"][k],
                    )?;
                    log.write(log.images[k], frame.t_s, &value)?;
                }
                let value = image_annotations(frame.t_s, &found[k], -1);
                log.write(log.annotations[k], frame.t_s, &value)?;
            }
        }
        if log_image {
            next_image_s = t_s + 1.0 / args.image_rate.max(1e-9);
        }
        if let (Some(rig), Delivery::Pair(..)) = (&rig, &delivery) {
            tally.pairs += 1;
            let markers = triangulate_markers(rig, &found[0], &found[1]);
            tally.triangulated += markers.len() as u64;
            if let Some(log) = log.as_mut()
                && !markers.is_empty()
            {
                let transforms: Vec<_> = markers
                    .iter()
                    .map(|(id, pose, side)| {
                        json!({
                            "timestamp": stamp(t_s),
                            "parent_frame_id": "camera_left",
                            "child_frame_id": format!("marker_{id}"),
                            "translation": Xyz::from(&pose.translation.vector),
                            "rotation": Quat::from(&pose.rotation),
                            // Not part of foxglove's schema; readers ignore it.
                            "side_m": side,
                        })
                    })
                    .collect();
                log.write(log.tf, t_s, &json!({ "transforms": transforms }))?;
            }
            for (id, pose, side) in &markers {
                if (side / args.marker_length_m - 1.0).abs() > 0.2 && tally.pairs == 1 {
                    eprintln!(
                        "warning: marker {id} measures {side:.4} m a side at {:.2} m, \
                         --marker-length-m is {}: is the rig file this rig's?",
                        pose.translation.vector.norm(),
                        args.marker_length_m
                    );
                }
            }
        } else if matches!(delivery, Delivery::Pair(..)) {
            tally.pairs += 1;
        }
        if last_status.elapsed().as_secs_f64() >= 1.0 {
            let dt = last_status.elapsed().as_secs_f64();
            eprintln!(
                "detect: t {t_s:.2} s, {:.1} deliveries/s, left {:?}, right {:?}",
                (tally.deliveries - last_count) as f64 / dt,
                tally.last_ids[0],
                tally.last_ids[1]
            );
            last_status = Instant::now();
            last_count = tally.deliveries;
        }
    }
    let wall = started.elapsed().as_secs_f64();
    let path = match log {
        Some(log) => Some(log.finish()?),
        None => None,
    };
    let seen = |k: usize| -> String {
        let v: Vec<String> = tally.seen[k]
            .iter()
            .map(|(id, n)| format!("{id}×{n}"))
            .collect();
        if v.is_empty() {
            "none".into()
        } else {
            v.join(" ")
        }
    };
    out!(
        "detect: {} deliveries ({} pairs) in {wall:.1} s ({:.1}/s); frames left {}, right {}",
        tally.deliveries,
        tally.pairs,
        tally.deliveries as f64 / wall.max(1e-9),
        tally.frames[0],
        tally.frames[1]
    );
    out!("  markers left (id×frames): {}", seen(0));
    out!("  markers right (id×frames): {}", seen(1));
    if rig.is_some() {
        out!("  marker poses triangulated: {}", tally.triangulated);
    }
    if let Some(path) = path {
        out!("detect: wrote {}", path.display());
    }
    if interrupt.load(Ordering::SeqCst) {
        eprintln!("detect: interrupted; the log covers the frames read");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::marker_pose;
    use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

    #[test]
    fn marker_pose_recovers_a_known_pose() {
        let truth = Isometry3::from_parts(
            Translation3::new(0.1, -0.2, 1.3),
            UnitQuaternion::from_euler_angles(0.3, -0.5, 1.1),
        );
        let h = 0.04;
        // OpenCV's corner order in the marker frame (x right, y up).
        let local = [
            Vector3::new(-h, h, 0.0),
            Vector3::new(h, h, 0.0),
            Vector3::new(h, -h, 0.0),
            Vector3::new(-h, -h, 0.0),
        ];
        let corners = local
            .map(|p| truth * nalgebra::Point3::from(p))
            .map(|p| p.coords);
        let pose = marker_pose(&corners).expect("pose");
        assert!((pose.translation.vector - truth.translation.vector).norm() < 1e-12);
        assert!(pose.rotation.angle_to(&truth.rotation) < 1e-9);
        assert!(marker_pose(&[Vector3::zeros(); 4]).is_none());
    }
}
