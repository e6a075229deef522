//! The link against the simulated controller on loopback: following, e-stop, a controller
//! killed and restarted, delayed and jittered state, a client that vanishes, and the queue's
//! refusals counted on both sides. Every wait is bounded.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::time::{Duration, Instant};

use uvs_core::robot::RobotModel;
use uvs_robot::client::{Blocked, FeedbackFault, LinkConfig, LinkJoints, RobotLink};
use uvs_robot::message::{
    self, Body, CommType, JointPosition, JointTrajPt, MAX_FRAME, MAX_JOINTS, Message, ReplyCode,
    StatusRefusal,
};
use uvs_robot::sim::{RobotSim, RobotSimConfig, StateMessage};
use uvs_sim::world::WorldConfig;

const Q0: [f64; 6] = [0.0, 0.3, 1.6, 0.0, 1.0, 0.0];

/// One test at a time: each runs a 1 kHz simulated controller in real time, and on a
/// two-core machine several at once would fall behind wall time (and fill their queues).
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn sim_with(config: RobotSimConfig) -> RobotSim {
    RobotSim::start(
        &RobotModel::tx90(),
        WorldConfig::default(),
        RobotSimConfig {
            motion_port: 0,
            state_port: 0,
            q0: Q0.to_vec(),
            ..config
        },
    )
    .expect("robot-sim starts")
}

fn sim() -> RobotSim {
    sim_with(RobotSimConfig::default())
}

fn link_to(motion: SocketAddr, state: SocketAddr, rate_hz: f64) -> RobotLink {
    RobotLink::start(
        LinkConfig {
            host: "127.0.0.1".into(),
            motion_port: motion.port(),
            state_port: state.port(),
            stream_rate_hz: rate_hz,
            ..LinkConfig::default()
        },
        LinkJoints::of(&RobotModel::tx90()),
        Instant::now(),
    )
    .expect("link starts")
}

fn link(sim: &RobotSim) -> RobotLink {
    link_to(sim.motion_addr(), sim.state_addr(), 250.0)
}

/// Poll `f` every millisecond until it holds or `limit_s` passes.
fn wait_until(limit_s: f64, mut f: impl FnMut() -> bool) -> bool {
    let until = Instant::now() + Duration::from_secs_f64(limit_s);
    while Instant::now() < until {
        if f() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    f()
}

/// Play the controller for `seconds`: each millisecond read the joints and command
/// `path(t)` (absolute joint targets), unless the link is blocked. Returns the largest
/// distance (rad) between the commanded path and the arm's true joints after `settle_s`,
/// allowing `lag_s` of delay.
fn follow(
    link: &RobotLink,
    sim: &RobotSim,
    seconds: f64,
    path: impl Fn(f64) -> [f64; 6],
) -> Vec<(f64, [f64; 6], Vec<f64>)> {
    let mut q = [0.0; 6];
    let start = link.now_s();
    let mut trace = Vec::new();
    while link.now_s() - start < seconds {
        let t = link.now_s();
        let _ = link.joints(t, &mut q);
        if link.blocked(t).is_none() {
            let cmd = path(t - start);
            link.command(t, &cmd);
            let (truth, _) = sim.joints();
            trace.push((t - start, cmd, truth));
        } else {
            link.stop();
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    trace
}

fn sine(t: f64) -> [f64; 6] {
    let mut q = Q0;
    q[0] += 0.2 * (std::f64::consts::TAU * 0.25 * t).sin();
    q[2] += 0.1 * (std::f64::consts::TAU * 0.25 * t).sin();
    q
}

#[test]
fn the_arm_follows_a_streamed_path_and_every_point_is_accepted() {
    let _serial = serial();
    let sim = sim();
    let link = link(&sim);
    assert!(
        wait_until(5.0, || link.blocked(link.now_s()).is_none()),
        "link up: {:?}",
        link.blocked(link.now_s())
    );
    let mut q = [0.0; 6];
    let reading = link.joints(link.now_s(), &mut q).expect("state");
    for (a, b) in q.iter().zip(Q0) {
        // The motors hold q0 against gravity within a few mrad.
        assert!((a - b).abs() < 5e-3, "reported {q:?} vs q0 {Q0:?}");
    }
    assert!(reading.age_s < 0.1);
    let trace = follow(&link, &sim, 3.0, sine);
    // After the first half second, the arm is within 0.2 s of lag of the path: compare the
    // true joints with the path 0–0.2 s earlier and take the best fit.
    let mut worst: f64 = 0.0;
    for (t, _, truth) in trace.iter().filter(|(t, _, _)| *t > 0.5) {
        let best = (0..=20)
            .map(|k| {
                let p = sine(t - 0.01 * k as f64);
                p.iter()
                    .zip(truth)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max)
            })
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(best);
    }
    let c = link.close();
    let s = sim.stop();
    eprintln!("following: worst {worst:.4} rad; link {c:?}; sim {s:?}");
    assert!(
        worst < 0.01,
        "the arm follows the path within 0.01 rad: {worst}"
    );
    assert!(c.points_sent > 500, "{c:?}");
    // On a quiet machine every point is taken; a simulator stalled for longer than its queue
    // (10 points, 40 ms) by a busy machine refuses a few, and each refusal is counted on both
    // sides.
    assert!(c.replies_failure * 100 <= c.points_sent, "{c:?} / {s:?}");
    assert_eq!(c.replies_failure, s.refused_queue_full, "{c:?} / {s:?}");
    assert_eq!(s.points_accepted + s.refused_queue_full, c.points_sent);
    assert!(
        c.replies_success + 20 >= c.points_sent,
        "replies come back: {c:?}"
    );
    assert!(c.state_messages > 100, "{c:?}");
    assert_eq!(c.decode_errors + s.decode_errors, 0);
}

#[test]
fn an_e_stop_blocks_motion_and_the_arm_holds() {
    let _serial = serial();
    let sim = sim();
    let link = link(&sim);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
    let _ = follow(&link, &sim, 0.5, sine);
    sim.set_estop(true);
    let engaged = link.now_s();
    // STATUS goes out every 0.1 s: the link knows within two of them.
    let seen = wait_until(1.0, || {
        link.blocked(link.now_s()) == Some(Blocked::Status(StatusRefusal::EStopped))
    });
    let noticed_s = link.now_s() - engaged;
    assert!(seen, "e-stop seen: {:?}", link.blocked(link.now_s()));
    // The link itself refuses to stream while e-stopped, even with a fresh command.
    let sent = link.counters().points_sent;
    // The brakes stop the arm from speed within a few tens of milliseconds.
    std::thread::sleep(Duration::from_millis(150));
    let (held, _) = sim.joints();
    let trace = follow(&link, &sim, 0.5, sine);
    assert!(trace.is_empty(), "the test's controller saw the block too");
    for k in 0..100 {
        link.command(link.now_s(), &sine(1.0 + 0.01 * k as f64));
        std::thread::sleep(Duration::from_millis(2));
    }
    let c = link.counters();
    assert_eq!(c.points_sent, sent, "nothing streamed while e-stopped");
    assert!(
        c.stops_sent >= 2,
        "one STOP_TRAJECTORY when the stream ended: {c:?}"
    );
    let (now, _) = sim.joints();
    let moved = held
        .iter()
        .zip(&now)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved < 2e-3, "the arm holds: moved {moved} rad");
    // Released: motion is possible again.
    sim.set_estop(false);
    assert!(wait_until(1.0, || link.blocked(link.now_s()).is_none()));
    let trace = follow(&link, &sim, 0.3, |t| sine(t + 1.0));
    assert!(!trace.is_empty());
    eprintln!("e-stop noticed after {:.0} ms", noticed_s * 1e3);
}

#[test]
fn a_controller_killed_and_restarted_is_reconnected_without_old_commands() {
    let _serial = serial();
    let sim = sim();
    let (motion, state) = (sim.motion_addr(), sim.state_addr());
    let link = link(&sim);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
    let _ = follow(&link, &sim, 0.5, sine);
    let (last, _) = sim.joints();
    let killed = link.now_s();
    drop(sim);
    // The controller side notices at once (the sockets close); the controller thread stops
    // commanding, as `run` does.
    assert!(wait_until(1.0, || link.blocked(link.now_s())
        == Some(Blocked::Disconnected)));
    let noticed_s = link.now_s() - killed;
    link.stop();
    let sent = link.counters().points_sent;
    // Restarted where it stopped, on the same ports.
    let sim = RobotSim::start(
        &RobotModel::tx90(),
        WorldConfig::default(),
        RobotSimConfig {
            motion_port: motion.port(),
            state_port: state.port(),
            q0: last.clone(),
            ..RobotSimConfig::default()
        },
    )
    .expect("the ports are free again");
    assert!(
        wait_until(5.0, || link.blocked(link.now_s()).is_none()),
        "{:?}",
        link.blocked(link.now_s())
    );
    let c = link.counters();
    assert!(c.motion_reconnects >= 1 && c.state_reconnects >= 1, "{c:?}");
    // Without a new command nothing is streamed: the old one is not replayed, and the arm
    // holds (after settling against gravity where it was restarted).
    std::thread::sleep(Duration::from_millis(100));
    let (settled, _) = sim.joints();
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(
        link.counters().points_sent,
        sent,
        "no old command after reconnecting"
    );
    let (now, _) = sim.joints();
    let moved = settled
        .iter()
        .zip(&now)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved < 1e-3, "the restarted arm holds: {moved} rad");
    eprintln!(
        "controller killed: noticed after {:.1} ms, {c:?}",
        noticed_s * 1e3
    );
}

#[test]
fn delayed_jittered_state_is_extrapolated_at_most_one_period_and_counted_stale() {
    let _serial = serial();
    let sim = sim_with(RobotSimConfig {
        latency_s: 0.05,
        jitter_s: 0.02,
        ..RobotSimConfig::default()
    });
    let link = link(&sim);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
    let mut q = [0.0; 6];
    let mut ages = Vec::new();
    let mut stale = 0;
    let start = link.now_s();
    while link.now_s() - start < 2.0 {
        let t = link.now_s();
        if let Some(r) = link.joints(t, &mut q) {
            ages.push(r.age_s);
            stale += usize::from(r.stale);
            assert!(r.t_s <= t + 1e-9);
        }
        if link.blocked(t).is_none() {
            link.command(t, &sine(t - start));
        } else {
            link.stop();
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    ages.sort_by(f64::total_cmp);
    let p99 = ages[ages.len() * 99 / 100];
    let c = link.close();
    eprintln!(
        "state 50 ms ± 20 ms late: age p99 {:.1} ms, stale {:.1} % of ticks, {c:?}",
        p99 * 1e3,
        100.0 * stale as f64 / ages.len() as f64
    );
    // Nothing lost (one message each 20 ms) and the link stays up: the gaps (up to a period
    // plus twice the jitter) stay inside the 0.1 s timeout.
    assert!(c.state_messages >= 90, "{c:?}");
    assert!(p99 < 0.1, "age p99 {p99}");
    assert!(
        stale > 0,
        "jitter leaves gaps longer than a period, flagged stale"
    );
    assert_eq!((c.motion_reconnects, c.state_reconnects), (0, 0), "{c:?}");
}

#[test]
fn a_client_that_vanishes_leaves_the_arm_stopped() {
    let _serial = serial();
    let sim = sim();
    let link = link(&sim);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
    // A fast move, then the client is gone mid-way.
    let _ = follow(&link, &sim, 0.3, |t| {
        let mut q = Q0;
        q[0] += 0.8 * t;
        q
    });
    drop(link);
    assert!(wait_until(1.0, || sim.clients() == (false, false)));
    std::thread::sleep(Duration::from_millis(100));
    let (a, _) = sim.joints();
    std::thread::sleep(Duration::from_millis(300));
    let (b, _) = sim.joints();
    let moved = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(moved < 1e-3, "stopped, not moving on: {moved} rad in 0.3 s");
}

#[test]
fn joint_feedback_state_is_read_too() {
    let _serial = serial();
    let sim = sim_with(RobotSimConfig {
        state_message: StateMessage::JointFeedback,
        ..RobotSimConfig::default()
    });
    let link = link(&sim);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
    let trace = follow(&link, &sim, 1.0, sine);
    assert!(!trace.is_empty());
    let c = link.close();
    assert!(c.state_messages > 30 && c.feedback_faults == 0, "{c:?}");
}

/// A raw client of the motion port.
fn raw(addr: SocketAddr) -> TcpStream {
    let s = TcpStream::connect_timeout(&addr, Duration::from_secs(1)).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(2)))
        .expect("timeout");
    s
}

fn send(s: &mut TcpStream, m: &Message) {
    let mut out = [0u8; MAX_FRAME];
    let n = message::encode(m, &mut out).expect("encodes");
    s.write_all(&out[..n]).expect("send");
}

fn point(sequence: i32, q: [f64; 6], velocity: f32) -> Message {
    let mut joints = [0.0f32; MAX_JOINTS];
    for (d, s) in joints.iter_mut().zip(q) {
        *d = s as f32;
    }
    Message::request(Body::JointTrajPt(JointTrajPt {
        sequence,
        joints,
        velocity,
        duration: 0.004,
    }))
}

/// Read replies until `n` arrived; their codes.
fn replies(s: &mut TcpStream, n: usize) -> Vec<ReplyCode> {
    let mut buf = message::FrameBuffer::new();
    let mut out = Vec::new();
    while out.len() < n {
        let k = s.read(buf.spare()).expect("reply bytes");
        assert!(k > 0, "connection closed after {} replies", out.len());
        buf.filled(k);
        while let Some(m) = buf.next_message() {
            let m = m.expect("a valid reply");
            assert_eq!(m.comm, CommType::ServiceReply);
            out.push(m.reply);
        }
    }
    out
}

/// Whether the peer closes the connection within 2 s (reading whatever it sends).
fn closed(s: &mut TcpStream) -> bool {
    let mut b = [0u8; 256];
    let until = Instant::now() + Duration::from_secs(2);
    while Instant::now() < until {
        match s.read(&mut b) {
            Ok(0) => return true,
            Ok(_) => {}
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {}
            Err(e) if e.kind() == std::io::ErrorKind::TimedOut => {}
            Err(_) => return true,
        }
    }
    false
}

#[test]
fn points_beyond_the_limits_or_without_speed_or_beyond_the_queue_are_refused_and_counted() {
    let _serial = serial();
    let sim = sim();
    let mut s = raw(sim.motion_addr());
    let mut beyond = Q0;
    beyond[1] = 10.0;
    send(&mut s, &point(1, beyond, 0.5));
    send(&mut s, &point(2, Q0, 0.0));
    send(&mut s, &point(3, Q0, -1.0));
    send(&mut s, &point(4, Q0, f32::NAN));
    assert_eq!(replies(&mut s, 4), vec![ReplyCode::Failure; 4]);
    // 100 points at once: the queue (10) takes the first, the 4 ms motion task drains it
    // slowly; the rest are refused, each with its own FAILURE.
    for k in 0..100 {
        let mut q = Q0;
        q[0] += 0.01 * k as f64;
        send(&mut s, &point(10 + k, q, 0.05));
    }
    let r = replies(&mut s, 100);
    let ok = r.iter().filter(|c| **c == ReplyCode::Success).count();
    assert!((10..30).contains(&ok), "{ok} of 100 accepted");
    // The counters are published at the end of the simulator's tick.
    assert!(wait_until(1.0, || sim.counters().refused_queue_full
        as usize
        == 100 - ok));
    let c = sim.counters();
    assert_eq!((c.refused_limits, c.refused_velocity), (1, 3), "{c:?}");
    // A topic gets no reply; a ping request does.
    send(&mut s, &Message::topic(Body::Ping));
    send(&mut s, &Message::request(Body::Ping));
    assert_eq!(replies(&mut s, 1), vec![ReplyCode::Success]);
    // STOP_TRAJECTORY clears the queue: the arm stops short of the last point.
    send(&mut s, &point(message::SEQ_STOP_TRAJECTORY, Q0, 0.0));
    assert_eq!(replies(&mut s, 1), vec![ReplyCode::Success]);
    std::thread::sleep(Duration::from_millis(300));
    let (a, _) = sim.joints();
    std::thread::sleep(Duration::from_millis(200));
    let (b, _) = sim.joints();
    assert!((a[0] - b[0]).abs() < 1e-3, "stopped: {} → {}", a[0], b[0]);
    assert!(
        a[0] < Q0[0] + 0.01 * 99.0 - 0.1,
        "short of the last point: {}",
        a[0]
    );
}

#[test]
fn a_second_client_is_refused_and_the_first_keeps_its_port() {
    let _serial = serial();
    let sim = sim();
    let mut first = raw(sim.motion_addr());
    send(&mut first, &Message::request(Body::Ping));
    assert_eq!(replies(&mut first, 1), vec![ReplyCode::Success]);
    let mut second = raw(sim.motion_addr());
    assert!(closed(&mut second), "the second client is closed");
    send(&mut first, &Message::request(Body::Ping));
    assert_eq!(replies(&mut first, 1), vec![ReplyCode::Success]);
    // The counters are published at the end of the simulator's tick.
    assert!(
        wait_until(1.0, || sim.counters().clients_refused == 1),
        "{:?}",
        sim.counters()
    );
}

#[test]
fn garbage_truncated_and_absurd_lengths_drop_the_connection_on_both_ports() {
    let _serial = serial();
    let sim = sim();
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("garbage", b"GET / HTTP/1.1\r\nHost: robot\r\n\r\n".to_vec()),
        ("length 2^31-1", i32::MAX.to_le_bytes().to_vec()),
        ("negative length", (-5i32).to_le_bytes().to_vec()),
        ("comm_type 9", {
            let mut b = Vec::new();
            for v in [12i32, 1, 9, 0] {
                b.extend(v.to_le_bytes());
            }
            b
        }),
    ];
    for addr in [sim.motion_addr(), sim.state_addr()] {
        for (what, bytes) in &cases {
            let mut s = raw(addr);
            s.write_all(bytes).expect("send");
            assert!(closed(&mut s), "{what} on {addr}: dropped");
        }
        // Truncated: half a point, then the client leaves; the port is free again.
        let mut s = raw(addr);
        let mut out = [0u8; MAX_FRAME];
        let n = message::encode(&point(1, Q0, 0.5), &mut out).expect("encodes");
        s.write_all(&out[..n / 2]).expect("send");
        drop(s);
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(sim.running(), "robot-sim survives");
    assert_eq!(sim.counters().decode_errors, 8);
    // And still serves a proper client.
    let link = link(&sim);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
}

/// A fake controller whose state port sends `frames`, for the link's side of bad input.
fn fake_state_port(
    frames: Vec<Vec<u8>>,
) -> (SocketAddr, SocketAddr, std::thread::JoinHandle<usize>) {
    let motion = TcpListener::bind("127.0.0.1:0").expect("bind");
    let state = TcpListener::bind("127.0.0.1:0").expect("bind");
    let (m, s) = (
        motion.local_addr().expect("addr"),
        state.local_addr().expect("addr"),
    );
    let h = std::thread::spawn(move || {
        let _motion = motion.accept().expect("motion client");
        let mut connections = 0;
        state.set_nonblocking(true).expect("nonblocking");
        let until = Instant::now() + Duration::from_secs(3);
        while Instant::now() < until && connections < 2 {
            if let Ok((mut c, _)) = state.accept() {
                connections += 1;
                for f in &frames {
                    let _ = c.write_all(f);
                    std::thread::sleep(Duration::from_millis(20));
                }
                std::thread::sleep(Duration::from_millis(50));
            }
            std::thread::sleep(Duration::from_millis(5));
        }
        connections
    });
    (m, s, h)
}

fn state_frame(q: [f32; 6]) -> Vec<u8> {
    let mut joints = [0.0f32; MAX_JOINTS];
    joints[..6].copy_from_slice(&q);
    let mut out = [0u8; MAX_FRAME];
    let n = message::encode(
        &Message::topic(Body::JointPosition(JointPosition {
            sequence: 1,
            joints,
        })),
        &mut out,
    )
    .expect("encodes");
    out[..n].to_vec()
}

#[test]
fn the_link_refuses_invalid_feedback_and_reconnects() {
    let _serial = serial();
    let good = state_frame([0.0, 0.3, 1.6, 0.0, 1.0, 0.0]);
    for (what, bad, fault) in [
        (
            "NaN",
            state_frame([0.0, f32::NAN, 1.6, 0.0, 1.0, 0.0]),
            FeedbackFault::NotFinite,
        ),
        (
            "out of range",
            state_frame([0.0, 0.3, 1.6, 0.0, 1.0, 99.0]),
            FeedbackFault::OutOfRange,
        ),
        (
            "garbage",
            b"\xff\xff\xff\x7fxxxx".to_vec(),
            FeedbackFault::Garbage,
        ),
    ] {
        let (m, s, server) = fake_state_port(vec![good.clone(), good.clone(), bad]);
        let link = link_to(m, s, 250.0);
        let seen = wait_until(3.0, || {
            link.counters().feedback_faults + link.counters().decode_errors > 0
        });
        assert!(seen, "{what}: fault counted");
        // The connection is dropped and reopened; the fault blocks motion meanwhile.
        let blocked = link.blocked(link.now_s());
        assert!(
            matches!(blocked, Some(Blocked::Feedback(f)) if f == fault)
                || blocked == Some(Blocked::Disconnected)
                || blocked == Some(Blocked::NoState),
            "{what}: {blocked:?}"
        );
        assert!(
            wait_until(3.0, || link.counters().state_reconnects >= 1),
            "{what}: reconnects"
        );
        drop(link);
        assert_eq!(server.join().expect("server"), 2, "{what}");
    }
}

#[test]
fn a_client_faster_than_the_queue_drains_gets_failures_counted_not_dropped() {
    let _serial = serial();
    let sim = sim();
    let link = link_to(sim.motion_addr(), sim.state_addr(), 1000.0);
    assert!(wait_until(5.0, || link.blocked(link.now_s()).is_none()));
    let _ = follow(&link, &sim, 1.0, sine);
    // The stream ends (one STOP_TRAJECTORY); every reply is read before closing.
    link.stop();
    assert!(wait_until(2.0, || link.counters().stops_sent == 2));
    assert!(wait_until(2.0, || {
        let (c, s) = (link.counters(), sim.counters());
        c.replies_success + c.replies_failure == s.points_accepted + s.refused_queue_full + s.stops
            && c.replies_failure == s.refused_queue_full
    }));
    let c = link.close();
    let s = sim.stop();
    eprintln!("1000 Hz into a 4 ms queue: {c:?} / {s:?}");
    assert!(c.replies_failure > 100, "{c:?}");
    assert_eq!(
        c.replies_failure, s.refused_queue_full,
        "every refusal seen by the client"
    );
    assert_eq!(c.points_sent, s.points_accepted + s.refused_queue_full);
}
