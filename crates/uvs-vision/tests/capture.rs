//! Capture from image sequences and video files, and the pairing of two unsynchronised
//! cameras from recorded sequences whose timestamps are skewed.

use std::path::{Path, PathBuf};

use uvs_vision::VisionError;
use uvs_vision::capture::{Capture, CaptureSettings, Delivery, pair_frames};
use uvs_vision::opencv::core::{Mat, Scalar, Size, Vector};
use uvs_vision::opencv::prelude::*;
use uvs_vision::opencv::{core, imgcodecs, videoio};

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uvs-capture-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// A grey image whose level encodes `k`, so that a frame can be told from another.
fn image(k: usize) -> Mat {
    Mat::new_rows_cols_with_default(48, 64, core::CV_8UC1, Scalar::all((10 * k) as f64))
        .expect("image")
}

/// `times[k]` = capture time of image k (`None`: the image is missing from this camera).
fn sequence(dir: &Path, times: &[Option<f64>]) {
    std::fs::create_dir_all(dir).expect("dir");
    let mut csv = String::new();
    for (k, t) in times.iter().enumerate() {
        let Some(t) = t else { continue };
        let name = format!("frame-{k:03}.png");
        assert!(
            imgcodecs::imwrite(
                dir.join(&name).to_string_lossy().as_ref(),
                &image(k),
                &Vector::new()
            )
            .expect("write")
        );
        csv.push_str(&format!("{name},{t}\n"));
    }
    std::fs::write(dir.join("times.csv"), csv).expect("times.csv");
}

fn level(m: &Mat) -> u8 {
    *m.at_2d::<u8>(0, 0).expect("pixel")
}

#[test]
fn skewed_unsynchronised_sequences_pair_within_half_a_period() {
    let dir = temp_dir("skew");
    let period = 1.0 / 30.0;
    // Left at k/30; right 9 ms late and drifting 0.5 ms a frame, frame 4 missing, and frames
    // 7 onwards 25 ms late: beyond half a period of their own left frame, within it of the next.
    let left: Vec<Option<f64>> = (0..10).map(|k| Some(k as f64 * period)).collect();
    let right: Vec<Option<f64>> = (0..10)
        .map(|k| {
            let skew = if k >= 7 {
                0.025
            } else {
                0.009 + 0.0005 * k as f64
            };
            (k != 4).then_some(k as f64 * period + skew)
        })
        .collect();
    sequence(&dir.join("left"), &left);
    sequence(&dir.join("right"), &right);
    let open = |side: &str| {
        Capture::open(
            dir.join(side).to_str().expect("utf-8"),
            CaptureSettings::default(),
        )
        .expect("opens")
    };
    let (mut l, mut r) = (open("left"), open("right"));
    assert_eq!((l.len(), r.len()), (Some(10), Some(9)));
    let mut next = pair_frames(|| l.grab(), || r.grab(), 0.5 * period);
    let mut got = Vec::new();
    let mut pairs = Vec::new();
    while let Some(d) = next().expect("delivery") {
        got.push(match d {
            Delivery::Pair(a, b) => {
                assert!((a.t_s - b.t_s).abs() <= 0.5 * period);
                pairs.push((level(&a.image), level(&b.image)));
                ('P', a.t_s)
            }
            Delivery::Left(a) => ('L', a.t_s),
            Delivery::Right(b) => ('R', b.t_s),
        });
    }
    let kinds: String = got.iter().map(|(k, _)| *k).collect();
    // 0-3 paired, left 4 alone (right 4 missing), 5-6 paired, left 7 alone (right 7 is 25 ms
    // late), right 7 with left 8 and right 8 with left 9 (8 ms apart: the nearest instants),
    // right 9 alone at the end.
    assert_eq!(kinds, "PPPPLPPLPPR", "{got:?}");
    let frame_pairs: Vec<(u8, u8)> = [
        (0, 0),
        (1, 1),
        (2, 2),
        (3, 3),
        (5, 5),
        (6, 6),
        (8, 7),
        (9, 8),
    ]
    .iter()
    .map(|&(a, b)| (10 * a, 10 * b))
    .collect();
    assert_eq!(pairs, frame_pairs);
    for w in got.windows(2) {
        assert!(w[0].1 <= w[1].1, "deliveries out of time order: {got:?}");
    }
    assert!((got[4].1 - 4.0 * period).abs() < 1e-9);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sequence_without_times_is_stamped_by_its_rate() {
    let dir = temp_dir("rate");
    sequence(&dir, &[Some(0.0), Some(1.0), Some(2.0)]);
    std::fs::remove_file(dir.join("times.csv")).expect("rm");
    let mut c = Capture::open(
        dir.to_str().expect("utf-8"),
        CaptureSettings {
            fps: 20.0,
            ..CaptureSettings::default()
        },
    )
    .expect("opens");
    let times: Vec<f64> = std::iter::from_fn(|| c.grab().expect("grab").map(|f| f.t_s)).collect();
    assert_eq!(times.len(), 3);
    for (k, t) in times.iter().enumerate() {
        assert!((t - k as f64 / 20.0).abs() < 1e-12, "{times:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_video_file_is_read_frame_by_frame() {
    let dir = temp_dir("video");
    let path = dir.join("clip.avi");
    let fourcc = videoio::VideoWriter::fourcc('M', 'J', 'P', 'G').expect("fourcc");
    let mut w = videoio::VideoWriter::new(
        path.to_str().expect("utf-8"),
        fourcc,
        25.0,
        Size::new(64, 48),
        false,
    )
    .expect("writer");
    assert!(
        w.is_opened().expect("opened"),
        "no MJPG writer in this OpenCV"
    );
    for k in 0..12 {
        w.write(&image(k)).expect("frame");
    }
    drop(w);
    let mut c =
        Capture::open(path.to_str().expect("utf-8"), CaptureSettings::default()).expect("opens");
    let frames: Vec<_> = std::iter::from_fn(|| c.grab().expect("grab")).collect();
    assert_eq!(frames.len(), 12);
    for (k, f) in frames.iter().enumerate() {
        assert_eq!(f.index, k);
        assert_eq!((f.image.cols(), f.image.rows()), (64, 48));
        assert!(
            (i32::from(level(&f.image)) - 10 * k as i32).abs() <= 3,
            "frame {k}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sources_that_do_not_open_are_named() {
    let dir = temp_dir("bad");
    let err = |source: &str| match Capture::open(source, CaptureSettings::default()) {
        Err(e @ VisionError::Io { .. }) => e.to_string(),
        Err(e) => panic!("{source}: unexpected {e}"),
        Ok(_) => panic!("{source}: opened"),
    };
    let missing = dir.join("missing");
    assert!(err(missing.to_str().expect("utf-8")).contains("no such file"));
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).expect("dir");
    assert!(err(empty.to_str().expect("utf-8")).contains("no images"));
    let junk = dir.join("junk.avi");
    std::fs::write(&junk, b"not a video").expect("write");
    assert!(err(junk.to_str().expect("utf-8")).contains("cannot be read as a video"));
    assert!(err("97").contains("/dev/video97"));
    // A times.csv that does not list every image.
    let seq = dir.join("seq");
    sequence(&seq, &[Some(0.0), Some(0.1)]);
    std::fs::write(seq.join("times.csv"), "frame-000.png,0.0\n").expect("csv");
    assert!(err(seq.to_str().expect("utf-8")).contains("times"));
    // A rate that is not positive.
    assert!(matches!(
        Capture::open(
            seq.to_str().expect("utf-8"),
            CaptureSettings {
                fps: 0.0,
                ..CaptureSettings::default()
            }
        ),
        Err(VisionError::BadSetting { key: "fps", .. })
    ));
    let _ = std::fs::remove_dir_all(&dir);
}
