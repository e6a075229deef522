//! Live sensors for `uvs-cli run`: the stereo cameras (two devices, video files or image
//! sequences, through `uvs-vision`) and a skeleton tracker (JSON over UDP, or a file of the
//! same messages replayed). Each runs on a thread of its own and hands the episode its readings
//! through a bounded channel ([`Feed`]); the 1 kHz loop only polls, it never waits for a camera,
//! and a tick is never handed a reading captured after its own time.
//!
//! Times: every reading reaches the controller with its capture time on the episode's clock
//! (seconds since `run`'s t = 0, the `epoch` [`Instant`]):
//! - a device frame: the capture time the camera gives, shifted so that the first frame was
//!   captured `exposure_latency_s` before it was grabbed;
//! - files (video, image sequence): replayed at their own pace from the moment they open, each
//!   frame handed on `exposure_latency_s` after its (shifted) capture time;
//! - a UDP skeleton message: its `t_s` read as UNIX time (the sender's clock, which must agree
//!   with this host's, e.g. by NTP; a message more than [`SKELETON_CLOCK_TOLERANCE_S`] from
//!   its arrival is refused and counted), or, without `t_s`, its arrival minus `latency_s`;
//! - a skeleton file (one message per line): replayed at the pace of its `t_s`.

use std::io::{BufRead, BufReader};
use std::net::{SocketAddr, UdpSocket};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use anyhow::{Result, anyhow, bail};
use nalgebra::Vector3;
use serde::Deserialize;
use uvs_core::controller::CameraFrame;
use uvs_sim::episode::Feed;
use uvs_sim::scenario::KINECT_V2_JOINTS;
use uvs_sim::sensor::SkeletonReading;
use uvs_vision::capture::{Capture, CaptureSettings, Delivery, pair_frames};
use uvs_vision::{DetectorSettings, MarkerDetector, MarkerIds, TrackingDetector, camera_frame};

/// Readings in flight between a sensor thread and the loop; more waiting than this are
/// dropped (and counted): the controller wants the newest, not a backlog.
const FEED_QUEUE: usize = 8;

/// A UDP skeleton message whose capture time is further than this from its arrival (s) is
/// refused: the sender's clock is not this host's.
pub const SKELETON_CLOCK_TOLERANCE_S: f64 = 1.0;

/// Largest skeleton datagram read (bytes); a longer one is refused.
const MAX_DATAGRAM: usize = 16 * 1024;

/// Farthest a reported joint may be from the robot's base (m).
const MAX_JOINT_RANGE_M: f64 = 20.0;

/// Counters of a feed, shared with its thread.
#[derive(Debug, Default)]
pub struct FeedCounters {
    /// Readings handed to the loop.
    pub delivered: AtomicU64,
    /// Camera deliveries that were stereo pairs (the rest were one camera's frame alone).
    pub pairs: AtomicU64,
    /// Readings dropped because the loop had not taken the earlier ones.
    pub dropped: AtomicU64,
    /// Messages refused: not JSON of the documented form, a joint not finite or out of range.
    pub refused: AtomicU64,
    /// Skeleton messages refused for a capture time far from their arrival.
    pub refused_clock: AtomicU64,
    /// Whether the source ended (a file's last frame or line).
    pub ended: AtomicBool,
}

impl FeedCounters {
    /// The counters as JSON for `summary.json`.
    pub fn json(&self, source: &str) -> serde_json::Value {
        let n = |c: &AtomicU64| c.load(Ordering::Relaxed);
        serde_json::json!({
            "source": source,
            "delivered": n(&self.delivered),
            "pairs": n(&self.pairs),
            "dropped": n(&self.dropped),
            "refused": n(&self.refused),
            "refused_clock": n(&self.refused_clock),
            "ended": self.ended.load(Ordering::Relaxed),
        })
    }
}

/// A reading with a capture time on the episode's clock.
pub trait Stamped {
    /// Capture time (s).
    fn t_capture_s(&self) -> f64;
}

impl Stamped for CameraFrame {
    fn t_capture_s(&self) -> f64 {
        self.t_capture_s
    }
}

impl Stamped for SkeletonReading {
    fn t_capture_s(&self) -> f64 {
        self.t_capture_s
    }
}

/// A sensor thread and the loop's end of its channel. Dropping it stops the thread.
pub struct ThreadFeed<T> {
    rx: Receiver<T>,
    /// A reading taken from the channel but captured after the tick that polled: a loop
    /// running late must not see a frame from its future.
    pending: Option<T>,
    counters: Arc<FeedCounters>,
    stop: Arc<AtomicBool>,
    error: Arc<Mutex<Option<String>>>,
    thread: Option<JoinHandle<()>>,
}

impl<T> ThreadFeed<T> {
    /// Its counters.
    pub fn counters(&self) -> Arc<FeedCounters> {
        self.counters.clone()
    }

    /// The error that ended the thread, if one did; shared so that `run` can report it after
    /// the episode has taken the feed.
    pub fn error(&self) -> Arc<Mutex<Option<String>>> {
        self.error.clone()
    }
}

impl<T: Send + Stamped> Feed<T> for ThreadFeed<T> {
    fn poll(&mut self, t_s: f64) -> Option<T> {
        if self.pending.is_none() {
            self.pending = self.rx.try_recv().ok();
        }
        if self.pending.as_ref()?.t_capture_s() <= t_s {
            self.pending.take()
        } else {
            None
        }
    }
}

impl<T> Drop for ThreadFeed<T> {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// What a sensor thread gets: where to send, what to count, when to stop.
struct Sink<T> {
    tx: SyncSender<T>,
    counters: Arc<FeedCounters>,
    stop: Arc<AtomicBool>,
    epoch: Instant,
}

impl<T> Sink<T> {
    fn send(&self, reading: T) {
        match self.tx.try_send(reading) {
            Ok(()) => {
                self.counters.delivered.fetch_add(1, Ordering::Relaxed);
            }
            Err(TrySendError::Full(_)) => {
                self.counters.dropped.fetch_add(1, Ordering::Relaxed);
            }
            Err(TrySendError::Disconnected(_)) => self.stop.store(true, Ordering::Relaxed),
        }
    }

    fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// Seconds since the episode's t = 0.
    fn now_s(&self) -> f64 {
        self.epoch.elapsed().as_secs_f64()
    }

    /// Sleep until the episode time `t_s` (in steps, so that a stop is seen); whether it was
    /// reached without a stop.
    fn sleep_until(&self, t_s: f64) -> bool {
        loop {
            if self.stopped() {
                return false;
            }
            let left = t_s - self.now_s();
            if left <= 0.0 {
                return true;
            }
            std::thread::sleep(Duration::from_secs_f64(left.min(0.05)));
        }
    }
}

/// Start a sensor thread: `open` runs on it first (its error is returned here, so a source
/// that does not open fails `run` before the robot moves), then `body` until it returns or the
/// feed is dropped.
fn spawn<T: Send + 'static, S: 'static>(
    name: &str,
    epoch: Instant,
    open: impl FnOnce() -> Result<S> + Send + 'static,
    body: impl FnOnce(S, &Sink<T>) -> Result<()> + Send + 'static,
) -> Result<ThreadFeed<T>> {
    let (tx, rx) = sync_channel(FEED_QUEUE);
    let counters = Arc::new(FeedCounters::default());
    let stop = Arc::new(AtomicBool::new(false));
    let error = Arc::new(Mutex::new(None));
    let (opened_tx, opened_rx) = sync_channel::<Result<(), String>>(1);
    let sink = Sink {
        tx,
        counters: counters.clone(),
        stop: stop.clone(),
        epoch,
    };
    let thread_error = error.clone();
    let thread = std::thread::Builder::new()
        .name(name.into())
        .spawn(move || {
            let state = match open() {
                Ok(s) => {
                    let _ = opened_tx.send(Ok(()));
                    s
                }
                Err(e) => {
                    let _ = opened_tx.send(Err(format!("{e:#}")));
                    return;
                }
            };
            if let Err(e) = body(state, &sink) {
                *thread_error
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(format!("{e:#}"));
            }
            sink.counters.ended.store(true, Ordering::Relaxed);
        })
        .map_err(|e| anyhow!("cannot start the {name} thread: {e}"))?;
    match opened_rx.recv() {
        Ok(Ok(())) => {}
        Ok(Err(e)) => {
            let _ = thread.join();
            bail!(e);
        }
        Err(_) => bail!("the {name} thread ended before it opened its source"),
    }
    Ok(ThreadFeed {
        rx,
        pending: None,
        counters,
        stop,
        error,
        thread: Some(thread),
    })
}

/// The live cameras of a cell.
#[derive(Debug, Clone)]
pub struct CameraFeedConfig {
    /// Left camera: a V4L2 device index, a video file or a directory of images.
    pub left: String,
    /// Right camera, the same kinds.
    pub right: String,
    /// Whether the sources are files, replayed at their own pace (else devices).
    pub files: bool,
    /// Frame rate (Hz) asked of devices and assumed for image sequences without `times.csv`.
    pub fps: f64,
    /// Time from the middle of the exposure to the grab (s).
    pub exposure_latency_s: f64,
    /// ArUco dictionary (OpenCV name).
    pub dictionary: String,
    /// The target's and the end-effector marker's ids.
    pub ids: MarkerIds,
}

/// Open both cameras and start detecting: each delivery (a stereo pair, or one camera's frame
/// alone when the other has none within half a frame period) becomes one camera frame.
///
/// # Errors
/// A source that does not open (named), a bad dictionary or rate.
pub fn camera_feed(config: CameraFeedConfig, epoch: Instant) -> Result<ThreadFeed<CameraFrame>> {
    let settings = CaptureSettings {
        fps: config.fps,
        exposure_latency_s: config.exposure_latency_s,
    };
    let open_config = config.clone();
    spawn(
        "cameras",
        epoch,
        move || {
            let c = open_config;
            let left =
                Capture::open(&c.left, settings).map_err(|e| anyhow!("cameras.left: {e}"))?;
            let right =
                Capture::open(&c.right, settings).map_err(|e| anyhow!("cameras.right: {e}"))?;
            let detector = || -> Result<TrackingDetector> {
                let d = MarkerDetector::new(&c.dictionary, DetectorSettings::default())
                    .map_err(|e| anyhow!("markers.dictionary: {e}"))?;
                Ok(TrackingDetector::new(d, 10)?)
            };
            Ok((left, right, [detector()?, detector()?]))
        },
        move |(mut left, mut right, mut detectors), sink| {
            let latency = config.exposure_latency_s;
            let mut next = pair_frames(move || left.grab(), move || right.grab(), 0.5 / config.fps);
            // Episode time = stream time + offset, fixed at the first delivery.
            let mut offset: Option<f64> = None;
            let none: Vec<uvs_vision::Detection> = Vec::new();
            while !sink.stopped() {
                let Some(delivery) = next()? else {
                    return Ok(());
                };
                let t_stream = delivery.t_s();
                let t_capture = if config.files {
                    let off = *offset.get_or_insert_with(|| sink.now_s() - t_stream);
                    let t = t_stream + off;
                    if !sink.sleep_until(t + latency) {
                        return Ok(());
                    }
                    t
                } else {
                    let off = *offset.get_or_insert_with(|| sink.now_s() - latency - t_stream);
                    t_stream + off
                };
                let (l, r) = match &delivery {
                    Delivery::Pair(l, r) => {
                        sink.counters.pairs.fetch_add(1, Ordering::Relaxed);
                        (
                            detectors[0].detect(&l.image)?,
                            detectors[1].detect(&r.image)?,
                        )
                    }
                    Delivery::Left(l) => (detectors[0].detect(&l.image)?, none.clone()),
                    Delivery::Right(r) => (none.clone(), detectors[1].detect(&r.image)?),
                };
                sink.send(camera_frame(t_capture, &l, &r, &config.ids));
            }
            Ok(())
        },
    )
}

/// One skeleton message: a person's 25 Kinect v2 joints (m, in the robot's base frame, in the
/// Kinect v2 `JointType` order) and their capture time.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SkeletonMessage {
    /// Capture time (s): UNIX time over UDP, any clock in a file.
    t_s: Option<f64>,
    joints: Vec<[f64; 3]>,
}

fn parse_skeleton(text: &[u8]) -> Option<(Option<f64>, [Vector3<f64>; KINECT_V2_JOINTS])> {
    let m: SkeletonMessage = serde_json::from_slice(text).ok()?;
    if m.joints.len() != KINECT_V2_JOINTS || m.t_s.is_some_and(|t| !t.is_finite()) {
        return None;
    }
    let mut joints = [Vector3::zeros(); KINECT_V2_JOINTS];
    for (dst, p) in joints.iter_mut().zip(&m.joints) {
        let v = Vector3::from(*p);
        if !(v.iter().all(|x| x.is_finite()) && v.norm() <= MAX_JOINT_RANGE_M) {
            return None;
        }
        *dst = v;
    }
    Some((m.t_s, joints))
}

/// Where a live skeleton comes from.
#[derive(Debug, Clone)]
pub enum SkeletonSource {
    /// JSON datagrams on this address.
    Udp(SocketAddr),
    /// A file of the same messages, one per line, replayed at the pace of their `t_s`.
    File(PathBuf),
}

/// Start receiving skeletons. `latency_s` is the tracker's capture-to-send latency, assumed
/// for messages without a capture time.
///
/// # Errors
/// The socket cannot be bound, the file cannot be read.
pub fn skeleton_feed(
    source: SkeletonSource,
    latency_s: f64,
    epoch: Instant,
) -> Result<ThreadFeed<SkeletonReading>> {
    match source {
        SkeletonSource::Udp(addr) => spawn(
            "skeleton",
            epoch,
            move || {
                let socket = UdpSocket::bind(addr)
                    .map_err(|e| anyhow!("skeleton: cannot bind UDP {addr}: {e}"))?;
                socket.set_read_timeout(Some(Duration::from_millis(50)))?;
                Ok(socket)
            },
            move |socket, sink| {
                let mut buf = vec![0u8; MAX_DATAGRAM + 1];
                // The episode's t = 0 in UNIX time.
                let unix = SystemTime::now()
                    .duration_since(UNIX_EPOCH)
                    .map_or(0.0, |d| d.as_secs_f64());
                let epoch_unix = unix - sink.now_s();
                while !sink.stopped() {
                    let n = match socket.recv_from(&mut buf) {
                        Ok((n, _)) => n,
                        Err(e)
                            if matches!(
                                e.kind(),
                                std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                            ) =>
                        {
                            continue;
                        }
                        Err(e) => return Err(anyhow!("skeleton: UDP {addr}: {e}")),
                    };
                    let arrival = sink.now_s();
                    let Some((t, joints)) = (n <= MAX_DATAGRAM)
                        .then(|| parse_skeleton(&buf[..n]))
                        .flatten()
                    else {
                        sink.counters.refused.fetch_add(1, Ordering::Relaxed);
                        continue;
                    };
                    let t_capture = match t {
                        Some(t) => t - epoch_unix,
                        None => arrival - latency_s,
                    };
                    if (t_capture - arrival).abs() > SKELETON_CLOCK_TOLERANCE_S {
                        sink.counters.refused_clock.fetch_add(1, Ordering::Relaxed);
                        continue;
                    }
                    sink.send(SkeletonReading {
                        t_capture_s: t_capture,
                        joints,
                    });
                }
                Ok(())
            },
        ),
        SkeletonSource::File(path) => spawn(
            "skeleton",
            epoch,
            move || {
                let file = std::fs::File::open(&path)
                    .map_err(|e| anyhow!("skeleton.file {}: {e}", path.display()))?;
                Ok((BufReader::new(file), path))
            },
            move |(reader, path), sink| {
                let mut offset: Option<f64> = None;
                let mut last_t = f64::NEG_INFINITY;
                for (i, line) in reader.lines().enumerate() {
                    let line =
                        line.map_err(|e| anyhow!("skeleton.file {}: {e}", path.display()))?;
                    if line.trim().is_empty() {
                        continue;
                    }
                    let Some((Some(t), joints)) = parse_skeleton(line.as_bytes()) else {
                        bail!(
                            "skeleton.file {}: line {}: expected {{\"t_s\": s, \"joints\": [[x, y, z] x {KINECT_V2_JOINTS}]}} with finite joints",
                            path.display(),
                            i + 1
                        );
                    };
                    if t < last_t {
                        bail!(
                            "skeleton.file {}: line {}: t_s {t} goes backwards",
                            path.display(),
                            i + 1
                        );
                    }
                    last_t = t;
                    let off = *offset.get_or_insert_with(|| sink.now_s() - t);
                    let t_capture = t + off;
                    if !sink.sleep_until(t_capture + latency_s) {
                        return Ok(());
                    }
                    sink.send(SkeletonReading {
                        t_capture_s: t_capture,
                        joints,
                    });
                }
                Ok(())
            },
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(t: Option<f64>, joints: usize, x: f64) -> String {
        let joints: Vec<[f64; 3]> = (0..joints).map(|i| [x, 0.1 * i as f64, 1.0]).collect();
        serde_json::json!({"t_s": t, "joints": joints}).to_string()
    }

    #[test]
    fn skeleton_messages_are_checked() {
        let (t, j) = parse_skeleton(message(Some(3.5), 25, 1.2).as_bytes()).expect("valid");
        assert_eq!(t, Some(3.5));
        assert_eq!(j[4], Vector3::new(1.2, 0.4, 1.0));
        assert!(parse_skeleton(message(None, 25, 1.2).as_bytes()).is_some());
        // Wrong joint count, out of range, not JSON, unknown keys.
        assert!(parse_skeleton(message(Some(1.0), 20, 1.2).as_bytes()).is_none());
        assert!(parse_skeleton(message(Some(1.0), 25, 50.0).as_bytes()).is_none());
        assert!(parse_skeleton(b"{\"t_s\": 1.0, \"joints\": [[1, 2").is_none());
        assert!(parse_skeleton(b"\xff\xfe").is_none());
        let extra = r#"{"t_s": 1.0, "joints": [], "people": 2}"#;
        assert!(parse_skeleton(extra.as_bytes()).is_none());
    }

    #[test]
    fn udp_skeletons_arrive_on_the_episode_clock() {
        let epoch = Instant::now();
        let socket = UdpSocket::bind("127.0.0.1:0").expect("probe");
        let addr = socket.local_addr().expect("addr");
        drop(socket);
        let mut feed =
            skeleton_feed(SkeletonSource::Udp(addr), 0.05, epoch).expect("bound on loopback");
        let sender = UdpSocket::bind("127.0.0.1:0").expect("sender");
        let unix = |dt: f64| {
            SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .expect("clock")
                .as_secs_f64()
                + dt
        };
        // One with a UNIX capture time 30 ms ago, one without, one from a wrong clock, garbage.
        let sent_at = epoch.elapsed().as_secs_f64();
        for m in [
            message(Some(unix(-0.03)), 25, 1.0),
            message(None, 25, 2.0),
            message(Some(12.0), 25, 3.0),
            "not json".to_string(),
        ] {
            sender.send_to(m.as_bytes(), addr).expect("send");
        }
        let until = Instant::now() + Duration::from_secs(5);
        let mut got = Vec::new();
        while got.len() < 2 && Instant::now() < until {
            if let Some(r) = feed.poll(f64::INFINITY) {
                got.push(r);
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        let c = feed.counters();
        while c.refused.load(Ordering::Relaxed) + c.refused_clock.load(Ordering::Relaxed) < 2
            && Instant::now() < until
        {
            std::thread::sleep(Duration::from_millis(2));
        }
        assert_eq!(got.len(), 2, "two valid skeletons");
        assert_eq!(got[0].joints[0].x, 1.0);
        // Capture 30 ms before sending, on the episode's clock (to within the host's scheduling).
        let first = got[0].t_capture_s - (sent_at - 0.03);
        assert!(first.abs() < 0.02, "capture time off by {first} s");
        assert_eq!(got[1].joints[0].x, 2.0);
        assert!(got[1].t_capture_s > sent_at - 0.05 - 0.02);
        assert_eq!(c.refused_clock.load(Ordering::Relaxed), 1);
        assert_eq!(c.refused.load(Ordering::Relaxed), 1);
        assert_eq!(c.delivered.load(Ordering::Relaxed), 2);
    }

    #[test]
    fn a_reading_from_the_loops_future_waits_for_its_tick() {
        let (tx, rx) = sync_channel(FEED_QUEUE);
        let mut feed = ThreadFeed {
            rx,
            pending: None,
            counters: Arc::default(),
            stop: Arc::default(),
            error: Arc::default(),
            thread: None,
        };
        let reading = |t| SkeletonReading {
            t_capture_s: t,
            joints: [Vector3::zeros(); KINECT_V2_JOINTS],
        };
        tx.send(reading(1.0)).expect("send");
        tx.send(reading(1.5)).expect("send");
        assert!(feed.poll(0.999).is_none());
        assert_eq!(feed.poll(1.0).map(|r| r.t_capture_s), Some(1.0));
        assert!(feed.poll(1.2).is_none());
        assert_eq!(feed.poll(1.6).map(|r| r.t_capture_s), Some(1.5));
        assert!(feed.poll(9.0).is_none());
    }

    #[test]
    fn a_skeleton_file_is_checked_before_it_plays() {
        let dir = std::env::temp_dir().join(format!("uvs-feed-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let bad = dir.join("bad.jsonl");
        std::fs::write(&bad, format!("{}\nnonsense\n", message(Some(0.0), 25, 1.0)))
            .expect("write");
        let feed = skeleton_feed(SkeletonSource::File(bad), 0.0, Instant::now()).expect("opens");
        let error = feed.error();
        let until = Instant::now() + Duration::from_secs(5);
        while error.lock().expect("lock").is_none() && Instant::now() < until {
            std::thread::sleep(Duration::from_millis(5));
        }
        let e = error.lock().expect("lock").clone().expect("refused");
        assert!(e.contains("line 2"), "{e}");
        let missing = skeleton_feed(
            SkeletonSource::File(dir.join("missing.jsonl")),
            0.0,
            Instant::now(),
        );
        assert!(missing.is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
