//! The ROS-Industrial simple_message wire format, as bytes in and typed messages out (and back).
//! No I/O, no allocation, no panics.
//!
//! A frame is `i32 length` (the bytes after it: the 12-byte header and the body), then
//! `i32 msg_type`, `i32 comm_type`, `i32 reply_code` and the body, all little-endian, every
//! integer and real 4 bytes (`docs/robot.md` has the layouts and their sources). A length is
//! checked against [`MAX_LENGTH`], the largest message this codec knows, before anything is
//! read past it: a peer cannot make a reader wait for (or buffer) gigabytes.

use thiserror::Error;

/// Joint slots in every simple_message joint array.
pub const MAX_JOINTS: usize = 10;
/// Bytes of the header after the length prefix (`msg_type`, `comm_type`, `reply_code`).
pub const HEADER_BYTES: usize = 12;
/// The largest `length` field accepted: JOINT_TRAJ_PT_FULL's (148). Vendor and other message
/// types up to this size are read and skipped; anything longer is a framing error.
pub const MAX_LENGTH: usize = 148;
/// The largest frame, its length prefix included.
pub const MAX_FRAME: usize = 4 + MAX_LENGTH;

/// `msg_type` of PING.
pub const PING: i32 = 1;
/// `msg_type` of JOINT_POSITION.
pub const JOINT_POSITION: i32 = 10;
/// `msg_type` of JOINT_TRAJ_PT.
pub const JOINT_TRAJ_PT: i32 = 11;
/// `msg_type` of STATUS.
pub const STATUS: i32 = 13;
/// `msg_type` of JOINT_TRAJ_PT_FULL (known for its size; not decoded).
pub const JOINT_TRAJ_PT_FULL: i32 = 14;
/// `msg_type` of JOINT_FEEDBACK.
pub const JOINT_FEEDBACK: i32 = 15;
/// First vendor-specific `msg_type`.
pub const VENDOR_MIN: i32 = 1000;

/// JOINT_TRAJ_PT sequence: start a trajectory download.
pub const SEQ_START_TRAJECTORY_DOWNLOAD: i32 = -1;
/// JOINT_TRAJ_PT sequence: start streaming.
pub const SEQ_START_TRAJECTORY_STREAMING: i32 = -2;
/// JOINT_TRAJ_PT sequence: end of a trajectory.
pub const SEQ_END_TRAJECTORY: i32 = -3;
/// JOINT_TRAJ_PT sequence: stop at once and clear the queue.
pub const SEQ_STOP_TRAJECTORY: i32 = -4;

/// Body bytes of JOINT_POSITION.
const JOINT_POSITION_BODY: usize = 4 + 4 * MAX_JOINTS;
/// Body bytes of JOINT_TRAJ_PT.
const JOINT_TRAJ_PT_BODY: usize = 4 + 4 * MAX_JOINTS + 8;
/// Body bytes of STATUS.
const STATUS_BODY: usize = 7 * 4;
/// Body bytes of JOINT_FEEDBACK.
const JOINT_FEEDBACK_BODY: usize = 12 + 3 * 4 * MAX_JOINTS;

/// What a message is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommType {
    /// 0: not set.
    Invalid,
    /// 1: a one-way message.
    Topic,
    /// 2: a request that expects a reply.
    ServiceRequest,
    /// 3: the reply to a request.
    ServiceReply,
}

impl CommType {
    fn code(self) -> i32 {
        match self {
            Self::Invalid => 0,
            Self::Topic => 1,
            Self::ServiceRequest => 2,
            Self::ServiceReply => 3,
        }
    }

    fn from_code(code: i32) -> Option<Self> {
        Some(match code {
            0 => Self::Invalid,
            1 => Self::Topic,
            2 => Self::ServiceRequest,
            3 => Self::ServiceReply,
            _ => return None,
        })
    }
}

/// The outcome a reply carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReplyCode {
    /// 0: not a reply (topics and requests).
    Invalid,
    /// 1: done.
    Success,
    /// 2: refused.
    Failure,
}

impl ReplyCode {
    fn code(self) -> i32 {
        match self {
            Self::Invalid => 0,
            Self::Success => 1,
            Self::Failure => 2,
        }
    }

    fn from_code(code: i32) -> Option<Self> {
        Some(match code {
            0 => Self::Invalid,
            1 => Self::Success,
            2 => Self::Failure,
            _ => return None,
        })
    }
}

/// A tri-state flag of STATUS.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TriState {
    /// -1 (or any value other than 0 and 1).
    Unknown,
    /// 0.
    False,
    /// 1.
    True,
}

impl TriState {
    fn code(self) -> i32 {
        match self {
            Self::Unknown => -1,
            Self::False => 0,
            Self::True => 1,
        }
    }

    fn from_code(code: i32) -> Self {
        match code {
            0 => Self::False,
            1 => Self::True,
            _ => Self::Unknown,
        }
    }
}

impl From<bool> for TriState {
    fn from(b: bool) -> Self {
        if b { Self::True } else { Self::False }
    }
}

/// STATUS: the controller's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RobotStatus {
    /// The drives have power.
    pub drives_powered: TriState,
    /// The emergency stop is engaged.
    pub e_stopped: TriState,
    /// The controller's error code (vendor-specific; 0: none).
    pub error_code: i32,
    /// The controller is in error.
    pub in_error: TriState,
    /// The arm is moving.
    pub in_motion: TriState,
    /// -1 unknown, 1 manual, 2 auto.
    pub mode: i32,
    /// The controller would execute motion now.
    pub motion_possible: TriState,
}

impl RobotStatus {
    /// Why this status forbids motion, if it does: e-stopped, in error, or motion not
    /// possible (an unknown flag does not forbid it).
    pub fn refusal(&self) -> Option<StatusRefusal> {
        if self.e_stopped == TriState::True {
            Some(StatusRefusal::EStopped)
        } else if self.in_error == TriState::True {
            Some(StatusRefusal::InError(self.error_code))
        } else if self.motion_possible == TriState::False {
            Some(StatusRefusal::MotionNotPossible)
        } else {
            None
        }
    }
}

/// Why a [`RobotStatus`] forbids motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusRefusal {
    /// The emergency stop is engaged.
    EStopped,
    /// The controller is in error (its code).
    InError(i32),
    /// The controller says motion is not possible (manual mode, drives off, ...).
    MotionNotPossible,
}

/// JOINT_POSITION (also the layout of the sequence and joints of JOINT_TRAJ_PT).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointPosition {
    /// Sequence number.
    pub sequence: i32,
    /// Joint positions (rad), unused slots 0.
    pub joints: [f32; MAX_JOINTS],
}

/// JOINT_TRAJ_PT: one point of a trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointTrajPt {
    /// Sequence number, or one of the special `SEQ_*` values.
    pub sequence: i32,
    /// Joint positions (rad), unused slots 0.
    pub joints: [f32; MAX_JOINTS],
    /// Fraction of the maximum joint speed (0–1).
    pub velocity: f32,
    /// Time to reach the point (s).
    pub duration: f32,
}

/// JOINT_FEEDBACK: positions (and optionally velocities and accelerations) with a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointFeedback {
    /// Robot (group) index.
    pub robot_id: i32,
    /// Which fields are valid: bit 0 time, 1 positions, 2 velocities, 3 accelerations.
    pub valid_fields: i32,
    /// Measurement time (s, the controller's clock).
    pub time: f32,
    /// Joint positions (rad).
    pub positions: [f32; MAX_JOINTS],
    /// Joint velocities (rad/s).
    pub velocities: [f32; MAX_JOINTS],
    /// Joint accelerations (rad/s²).
    pub accelerations: [f32; MAX_JOINTS],
}

/// `valid_fields` bit of JOINT_FEEDBACK: `time` is set.
pub const FEEDBACK_TIME: i32 = 1;
/// `valid_fields` bit of JOINT_FEEDBACK: `positions` are set.
pub const FEEDBACK_POSITIONS: i32 = 2;
/// `valid_fields` bit of JOINT_FEEDBACK: `velocities` are set.
pub const FEEDBACK_VELOCITIES: i32 = 4;

/// A message body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Body {
    /// PING (no body).
    Ping,
    /// JOINT_POSITION.
    JointPosition(JointPosition),
    /// JOINT_TRAJ_PT.
    JointTrajPt(JointTrajPt),
    /// STATUS.
    Status(RobotStatus),
    /// JOINT_FEEDBACK.
    JointFeedback(JointFeedback),
    /// A message of another type (vendor types among them), within [`MAX_LENGTH`]: skipped.
    /// For a reply, the body is usually empty.
    Other {
        /// Its `msg_type`.
        msg_type: i32,
        /// Its body's bytes.
        body_len: usize,
    },
    /// An empty body of a known type: the reply of a controller that answers a request with
    /// the header alone.
    Empty {
        /// Its `msg_type`.
        msg_type: i32,
    },
}

impl Body {
    /// The `msg_type` of this body.
    pub fn msg_type(&self) -> i32 {
        match self {
            Self::Ping => PING,
            Self::JointPosition(_) => JOINT_POSITION,
            Self::JointTrajPt(_) => JOINT_TRAJ_PT,
            Self::Status(_) => STATUS,
            Self::JointFeedback(_) => JOINT_FEEDBACK,
            Self::Other { msg_type, .. } | Self::Empty { msg_type } => *msg_type,
        }
    }
}

/// One simple_message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Message {
    /// Topic, request or reply.
    pub comm: CommType,
    /// The reply's outcome (`Invalid` for topics and requests).
    pub reply: ReplyCode,
    /// The body.
    pub body: Body,
}

impl Message {
    /// A one-way message.
    pub fn topic(body: Body) -> Self {
        Self {
            comm: CommType::Topic,
            reply: ReplyCode::Invalid,
            body,
        }
    }

    /// A request that expects a reply.
    pub fn request(body: Body) -> Self {
        Self {
            comm: CommType::ServiceRequest,
            reply: ReplyCode::Invalid,
            body,
        }
    }

    /// The reply to a request of type `msg_type`, with its outcome and no body.
    pub fn reply(msg_type: i32, reply: ReplyCode) -> Self {
        Self {
            comm: CommType::ServiceReply,
            reply,
            body: Body::Empty { msg_type },
        }
    }
}

/// Why bytes are not a message. Every one but [`CodecError::BadBody`] leaves the stream out
/// of step: the connection is dropped and reopened.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum CodecError {
    /// The length field is below the header's 12 bytes or above [`MAX_LENGTH`].
    #[error("simple_message length {0} outside 12..={MAX_LENGTH}")]
    BadLength(i64),
    /// The comm_type is not 0–3.
    #[error("simple_message comm_type {0} unknown")]
    BadCommType(i32),
    /// The reply_code is not 0–2.
    #[error("simple_message reply_code {0} unknown")]
    BadReplyCode(i32),
    /// A known message type with a body of the wrong size.
    #[error("simple_message type {msg_type}: body of {got} bytes, expected {expected}")]
    BadBody {
        /// The type.
        msg_type: i32,
        /// Body bytes received.
        got: usize,
        /// Body bytes of that type.
        expected: usize,
    },
    /// An encoded message has a `Body::Other` larger than [`MAX_LENGTH`] allows.
    #[error("simple_message body of {0} bytes cannot be encoded")]
    TooLong(usize),
}

impl CodecError {
    /// Whether the byte stream can no longer be trusted to be in step (drop the connection).
    pub fn desynchronizes(&self) -> bool {
        !matches!(self, Self::BadBody { .. })
    }
}

fn i32_at(b: &[u8], at: usize) -> i32 {
    let mut w = [0u8; 4];
    if let Some(s) = b.get(at..at + 4) {
        w.copy_from_slice(s);
    }
    i32::from_le_bytes(w)
}

fn f32_at(b: &[u8], at: usize) -> f32 {
    f32::from_bits(i32_at(b, at) as u32)
}

fn joints_at(b: &[u8], at: usize) -> [f32; MAX_JOINTS] {
    let mut j = [0.0f32; MAX_JOINTS];
    for (k, v) in j.iter_mut().enumerate() {
        *v = f32_at(b, at + 4 * k);
    }
    j
}

/// Decode the first message in `buf`.
///
/// Returns `Ok(None)` while `buf` holds less than a whole frame (read more bytes and call
/// again), `Ok(Some((message, used)))` with the bytes the frame took, or the error. A length
/// outside `12..=MAX_LENGTH` is an error as soon as its 4 bytes are there.
///
/// # Errors
/// [`CodecError`]; a [`CodecError::BadBody`] frame was whole and can be skipped (its length
/// is `4 + length`, see [`frame_len`]); the others cannot.
pub fn decode(buf: &[u8]) -> Result<Option<(Message, usize)>, CodecError> {
    let Some(len) = frame_len(buf)? else {
        return Ok(None);
    };
    let Some(frame) = buf.get(..len) else {
        return Ok(None);
    };
    let msg_type = i32_at(frame, 4);
    let comm =
        CommType::from_code(i32_at(frame, 8)).ok_or(CodecError::BadCommType(i32_at(frame, 8)))?;
    let reply = ReplyCode::from_code(i32_at(frame, 12))
        .ok_or(CodecError::BadReplyCode(i32_at(frame, 12)))?;
    let body_bytes = &frame[4 + HEADER_BYTES..];
    let expect = |expected: usize| {
        if body_bytes.len() == expected {
            Ok(())
        } else {
            Err(CodecError::BadBody {
                msg_type,
                got: body_bytes.len(),
                expected,
            })
        }
    };
    let known = matches!(
        msg_type,
        PING | JOINT_POSITION | JOINT_TRAJ_PT | STATUS | JOINT_FEEDBACK
    );
    let body = if known && body_bytes.is_empty() && msg_type != PING {
        Body::Empty { msg_type }
    } else {
        match msg_type {
            PING => {
                expect(0)?;
                Body::Ping
            }
            JOINT_POSITION => {
                expect(JOINT_POSITION_BODY)?;
                Body::JointPosition(JointPosition {
                    sequence: i32_at(body_bytes, 0),
                    joints: joints_at(body_bytes, 4),
                })
            }
            JOINT_TRAJ_PT => {
                expect(JOINT_TRAJ_PT_BODY)?;
                Body::JointTrajPt(JointTrajPt {
                    sequence: i32_at(body_bytes, 0),
                    joints: joints_at(body_bytes, 4),
                    velocity: f32_at(body_bytes, 4 + 4 * MAX_JOINTS),
                    duration: f32_at(body_bytes, 8 + 4 * MAX_JOINTS),
                })
            }
            STATUS => {
                expect(STATUS_BODY)?;
                let t = |k: usize| TriState::from_code(i32_at(body_bytes, 4 * k));
                Body::Status(RobotStatus {
                    drives_powered: t(0),
                    e_stopped: t(1),
                    error_code: i32_at(body_bytes, 8),
                    in_error: t(3),
                    in_motion: t(4),
                    mode: i32_at(body_bytes, 20),
                    motion_possible: t(6),
                })
            }
            JOINT_FEEDBACK => {
                expect(JOINT_FEEDBACK_BODY)?;
                Body::JointFeedback(JointFeedback {
                    robot_id: i32_at(body_bytes, 0),
                    valid_fields: i32_at(body_bytes, 4),
                    time: f32_at(body_bytes, 8),
                    positions: joints_at(body_bytes, 12),
                    velocities: joints_at(body_bytes, 12 + 4 * MAX_JOINTS),
                    accelerations: joints_at(body_bytes, 12 + 8 * MAX_JOINTS),
                })
            }
            _ => Body::Other {
                msg_type,
                body_len: body_bytes.len(),
            },
        }
    };
    Ok(Some((Message { comm, reply, body }, len)))
}

/// The whole frame's bytes (`4 + length`) once the length prefix is in `buf`.
///
/// # Errors
/// [`CodecError::BadLength`] for a length outside `12..=MAX_LENGTH`.
pub fn frame_len(buf: &[u8]) -> Result<Option<usize>, CodecError> {
    if buf.len() < 4 {
        return Ok(None);
    }
    let length = i32_at(buf, 0);
    match usize::try_from(length) {
        Ok(l) if (HEADER_BYTES..=MAX_LENGTH).contains(&l) => Ok(Some(4 + l)),
        _ => Err(CodecError::BadLength(i64::from(length))),
    }
}

struct Writer<'a> {
    out: &'a mut [u8; MAX_FRAME],
    at: usize,
}

impl Writer<'_> {
    fn i32(&mut self, v: i32) {
        if let Some(dst) = self.out.get_mut(self.at..self.at + 4) {
            dst.copy_from_slice(&v.to_le_bytes());
        }
        self.at += 4;
    }

    fn f32(&mut self, v: f32) {
        self.i32(v.to_bits() as i32);
    }

    fn joints(&mut self, j: &[f32; MAX_JOINTS]) {
        for &v in j {
            self.f32(v);
        }
    }
}

/// Encode `message` into `out`; returns the frame's bytes (its length prefix included).
///
/// # Errors
/// [`CodecError::TooLong`] for a `Body::Other` beyond [`MAX_LENGTH`] (its body is written as
/// zeros).
pub fn encode(message: &Message, out: &mut [u8; MAX_FRAME]) -> Result<usize, CodecError> {
    let body_len = match message.body {
        Body::Ping | Body::Empty { .. } => 0,
        Body::JointPosition(_) => JOINT_POSITION_BODY,
        Body::JointTrajPt(_) => JOINT_TRAJ_PT_BODY,
        Body::Status(_) => STATUS_BODY,
        Body::JointFeedback(_) => JOINT_FEEDBACK_BODY,
        Body::Other { body_len, .. } => body_len,
    };
    if HEADER_BYTES + body_len > MAX_LENGTH {
        return Err(CodecError::TooLong(body_len));
    }
    let mut w = Writer { out, at: 0 };
    w.i32((HEADER_BYTES + body_len) as i32);
    w.i32(message.body.msg_type());
    w.i32(message.comm.code());
    w.i32(message.reply.code());
    match &message.body {
        Body::Ping | Body::Empty { .. } => {}
        Body::JointPosition(p) => {
            w.i32(p.sequence);
            w.joints(&p.joints);
        }
        Body::JointTrajPt(p) => {
            w.i32(p.sequence);
            w.joints(&p.joints);
            w.f32(p.velocity);
            w.f32(p.duration);
        }
        Body::Status(s) => {
            for v in [
                s.drives_powered.code(),
                s.e_stopped.code(),
                s.error_code,
                s.in_error.code(),
                s.in_motion.code(),
                s.mode,
                s.motion_possible.code(),
            ] {
                w.i32(v);
            }
        }
        Body::JointFeedback(f) => {
            w.i32(f.robot_id);
            w.i32(f.valid_fields);
            w.f32(f.time);
            w.joints(&f.positions);
            w.joints(&f.velocities);
            w.joints(&f.accelerations);
        }
        Body::Other { body_len, .. } => {
            for _ in 0..*body_len / 4 {
                w.i32(0);
            }
            let rest = body_len % 4;
            if let Some(dst) = w.out.get_mut(w.at..w.at + rest) {
                dst.fill(0);
            }
            w.at += rest;
        }
    }
    Ok(w.at)
}

/// A reassembly buffer for one connection: bytes read in, whole messages out. Fixed size, no
/// allocation after [`FrameBuffer::new`].
#[derive(Debug, Clone)]
pub struct FrameBuffer {
    buf: Box<[u8; 4096]>,
    len: usize,
}

impl Default for FrameBuffer {
    fn default() -> Self {
        Self::new()
    }
}

impl FrameBuffer {
    /// An empty buffer.
    pub fn new() -> Self {
        Self {
            buf: Box::new([0; 4096]),
            len: 0,
        }
    }

    /// The free space to read into; call [`Self::filled`] with the bytes read.
    pub fn spare(&mut self) -> &mut [u8] {
        &mut self.buf[self.len..]
    }

    /// `n` bytes were read into [`Self::spare`].
    pub fn filled(&mut self, n: usize) {
        self.len = (self.len + n).min(self.buf.len());
    }

    /// The next whole message, if one is buffered. A frame with a bad body is skipped and
    /// reported; after any other error the buffer is cleared (the connection should be
    /// dropped: the stream is out of step).
    pub fn next_message(&mut self) -> Option<Result<Message, CodecError>> {
        let result = decode(&self.buf[..self.len]);
        let (out, used) = match result {
            Ok(None) => return None,
            Ok(Some((m, used))) => (Ok(m), used),
            Err(e) if !e.desynchronizes() => {
                let used = frame_len(&self.buf[..self.len])
                    .ok()
                    .flatten()
                    .unwrap_or(self.len);
                (Err(e), used)
            }
            Err(e) => (Err(e), self.len),
        };
        let used = used.min(self.len);
        self.buf.copy_within(used..self.len, 0);
        self.len -= used;
        Some(out)
    }

    /// Forget every buffered byte (a new connection).
    pub fn clear(&mut self) {
        self.len = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_traj_pt_has_the_documented_size() {
        let mut out = [0u8; MAX_FRAME];
        let m = Message::request(Body::JointTrajPt(JointTrajPt {
            sequence: 7,
            joints: [0.5; MAX_JOINTS],
            velocity: 0.25,
            duration: 0.004,
        }));
        let n = encode(&m, &mut out).expect("encodes");
        assert_eq!(n, 4 + 64);
        assert_eq!(i32_at(&out, 0), 64);
        assert_eq!(i32_at(&out, 4), 11);
        assert_eq!(i32_at(&out, 8), 2);
        assert_eq!(decode(&out[..n]), Ok(Some((m, n))));
        assert_eq!(decode(&out[..n - 1]), Ok(None));
    }

    #[test]
    fn lengths_out_of_bounds_are_refused_before_the_body() {
        for l in [i32::MAX, -1, i32::MIN, 11, 149] {
            let b = l.to_le_bytes();
            assert_eq!(decode(&b), Err(CodecError::BadLength(i64::from(l))));
        }
    }
}
