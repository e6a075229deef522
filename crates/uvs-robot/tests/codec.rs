//! Property tests of the simple_message codec, over more than a million cases in all: every
//! message round-trips bit for bit, random bytes and damaged frames never panic and never make
//! the reader wait past a bounded length, and a stream cut anywhere reassembles to the same
//! messages.

use proptest::prelude::*;
use proptest::test_runner::Config;
use uvs_robot::message::{
    self, Body, CodecError, CommType, FrameBuffer, JointFeedback, JointPosition, JointTrajPt,
    MAX_FRAME, MAX_JOINTS, MAX_LENGTH, Message, ReplyCode, RobotStatus, TriState,
};

fn joints() -> impl Strategy<Value = [f32; MAX_JOINTS]> {
    // Any bit pattern: NaNs and infinities travel too (the link rejects them, not the codec).
    prop::array::uniform10(any::<u32>().prop_map(f32::from_bits))
}

fn tri() -> impl Strategy<Value = TriState> {
    prop_oneof![
        Just(TriState::Unknown),
        Just(TriState::False),
        Just(TriState::True)
    ]
}

fn body() -> impl Strategy<Value = Body> {
    prop_oneof![
        Just(Body::Ping),
        (any::<i32>(), joints())
            .prop_map(|(sequence, joints)| Body::JointPosition(JointPosition { sequence, joints })),
        (any::<i32>(), joints(), any::<u32>(), any::<u32>()).prop_map(
            |(sequence, joints, v, d)| {
                Body::JointTrajPt(JointTrajPt {
                    sequence,
                    joints,
                    velocity: f32::from_bits(v),
                    duration: f32::from_bits(d),
                })
            }
        ),
        (
            tri(),
            tri(),
            any::<i32>(),
            tri(),
            tri(),
            any::<i32>(),
            tri()
        )
            .prop_map(
                |(
                    drives_powered,
                    e_stopped,
                    error_code,
                    in_error,
                    in_motion,
                    mode,
                    motion_possible,
                )| {
                    Body::Status(RobotStatus {
                        drives_powered,
                        e_stopped,
                        error_code,
                        in_error,
                        in_motion,
                        mode,
                        motion_possible,
                    })
                }
            ),
        (
            any::<i32>(),
            any::<i32>(),
            any::<u32>(),
            joints(),
            joints(),
            joints()
        )
            .prop_map(
                |(robot_id, valid_fields, t, positions, velocities, accelerations)| {
                    Body::JointFeedback(JointFeedback {
                        robot_id,
                        valid_fields,
                        time: f32::from_bits(t),
                        positions,
                        velocities,
                        accelerations,
                    })
                }
            ),
        (1000..2000i32, 0..=(MAX_LENGTH - 12))
            .prop_map(|(msg_type, body_len)| Body::Other { msg_type, body_len }),
    ]
}

fn message() -> impl Strategy<Value = Message> {
    let comm = prop_oneof![
        Just(CommType::Invalid),
        Just(CommType::Topic),
        Just(CommType::ServiceRequest),
        Just(CommType::ServiceReply)
    ];
    let reply = prop_oneof![
        Just(ReplyCode::Invalid),
        Just(ReplyCode::Success),
        Just(ReplyCode::Failure)
    ];
    (comm, reply, body()).prop_map(|(comm, reply, body)| Message { comm, reply, body })
}

fn encoded(m: &Message) -> Vec<u8> {
    let mut out = [0u8; MAX_FRAME];
    let n = message::encode(m, &mut out).expect("every generated message encodes");
    out[..n].to_vec()
}

proptest! {
    #![proptest_config(Config { cases: 400_000, failure_persistence: None, ..Config::default() })]

    #[test]
    fn every_message_round_trips_bit_for_bit(m in message()) {
        let bytes = encoded(&m);
        // The length field counts everything after itself.
        prop_assert_eq!(i32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) as usize, bytes.len() - 4);
        let (back, used) = message::decode(&bytes).expect("decodes").expect("whole");
        prop_assert_eq!(used, bytes.len());
        // Bit for bit (NaN payloads included), through the bytes.
        prop_assert_eq!(encoded(&back), bytes.clone());
        // Every proper prefix is incomplete, never an error and never a message.
        for cut in [0, 3, 4, 15, bytes.len() - 1] {
            prop_assert_eq!(message::decode(&bytes[..cut.min(bytes.len() - 1)]), Ok(None));
        }
    }

    #[test]
    fn random_bytes_never_panic_and_lengths_are_bounded(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        match message::decode(&bytes) {
            Ok(Some((m, used))) => {
                prop_assert!(used <= bytes.len() && used <= MAX_FRAME);
                prop_assert_eq!(encoded(&m).len(), used);
            }
            Ok(None) => {
                // Incomplete: only while fewer bytes than a bounded frame are there.
                let need = message::frame_len(&bytes).expect("no error").unwrap_or(4);
                prop_assert!(bytes.len() < need && need <= MAX_FRAME);
            }
            Err(CodecError::BadLength(l)) => {
                prop_assert!(!(12..=MAX_LENGTH as i64).contains(&l));
            }
            Err(_) => {}
        }
        let mut buf = FrameBuffer::new();
        buf.spare()[..bytes.len()].copy_from_slice(&bytes);
        buf.filled(bytes.len());
        let mut n = 0;
        while let Some(r) = buf.next_message() {
            n += 1;
            prop_assert!(n <= bytes.len(), "the buffer always makes progress");
            if r.as_ref().is_err_and(CodecError::desynchronizes) {
                break;
            }
        }
    }
}

proptest! {
    #![proptest_config(Config { cases: 200_000, failure_persistence: None, ..Config::default() })]

    #[test]
    fn damaged_frames_never_panic(m in message(), at in 0usize..152, byte in any::<u8>()) {
        let mut bytes = encoded(&m);
        let at = at % bytes.len();
        bytes[at] = byte;
        // A damaged length may make the frame shorter (the rest is the next frame's start).
        if let Ok(Some((back, used))) = message::decode(&bytes) {
            prop_assert!(used <= bytes.len());
            prop_assert_eq!(encoded(&back).len(), used);
        }
    }
}

proptest! {
    #![proptest_config(Config { cases: 50_000, failure_persistence: None, ..Config::default() })]

    #[test]
    fn a_stream_cut_anywhere_reassembles(ms in prop::collection::vec(message(), 1..8), cuts in prop::collection::vec(1usize..40, 1..20)) {
        let stream: Vec<u8> = ms.iter().flat_map(encoded).collect();
        let mut buf = FrameBuffer::new();
        let mut got = Vec::new();
        let mut at = 0;
        let mut k = 0;
        while at < stream.len() {
            let n = cuts[k % cuts.len()].min(stream.len() - at);
            k += 1;
            buf.spare()[..n].copy_from_slice(&stream[at..at + n]);
            buf.filled(n);
            at += n;
            while let Some(r) = buf.next_message() {
                got.push(encoded(&r.expect("valid frames")));
            }
        }
        let want: Vec<Vec<u8>> = ms.iter().map(encoded).collect();
        prop_assert_eq!(got, want);
    }
}
