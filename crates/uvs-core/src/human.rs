//! The human body as capsules between skeleton joints (Kinect v1 and v2 layouts).
//!
//! A skeleton tracker reports joint positions; the safety layer needs volumes. Each body segment
//! (upper arm, forearm, torso…) becomes the capsule of its two joints with a radius per body part.
//! The default radii are the conservative 95th-percentile figures of DIN 33402-2 (upper arm
//! 0.10 m, forearm 0.066 m, hand 0.10 m, torso 0.22 m, head 0.22 m), about twice the
//! anthropometric ones, because a tracked skeleton is 50–100 mm off and a margin for the clothes
//! and the tracking error belongs in the radius. The leg radii are not in that source; they are a
//! judgement of the same kind (thigh 0.13 m, shank 0.10 m, foot 0.10 m).
//!
//! **Untracked joints.** Real trackers report joints they lost (Kinect: `NotTracked`; here a
//! non-finite position) all the time. A person must never vanish because part of their skeleton is
//! missing, so [`HumanModel::place`] gives every joint a *centre* and an *uncertainty radius* ρ,
//! the ball the joint is known to lie in:
//! - tracked now: its position, ρ = 0;
//! - lost for `age` s (at most [`TrackingGaps::max_bridge_s`]): its last tracked position,
//!   ρ = [`TrackingGaps::max_joint_speed_m_s`] · `age` (bridged);
//! - otherwise, or when that is tighter: the nearest joint tracked now along the skeleton tree,
//!   ρ = the sum of the longest possible segments on the way ([`BodyLengths`]) (bounded).
//!
//! Each segment then becomes the capsule between its joints' centres with radius
//! `r + max(ρ_from, ρ_to)`: every point `(1−s)·u + s·v` of a segment whose ends lie within ρ_u
//! and ρ_v of the centres is within `(1−s)·ρ_u + s·ρ_v ≤ max(ρ_u, ρ_v)` of the centres' segment,
//! so the capsule contains every body the tracker's data allows. A person with no joint tracked
//! now and a joint lost for longer than the bridge cannot be placed at all: the
//! [`Placement`] says so, and the controller stops for them instead of forgetting them.

use crate::robot::Capsule;
use nalgebra::Vector3;
use thiserror::Error;

/// Bad input to the human model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum HumanError {
    /// The skeleton has the wrong number of joints for its layout.
    #[error("{layout:?} skeleton needs {expected} joints, got {got}")]
    WrongJointCount {
        /// The layout.
        layout: SkeletonLayout,
        /// Joints it has.
        expected: usize,
        /// Joints given.
        got: usize,
    },
    /// A joint position is NaN or infinite.
    #[error("skeleton joint {index} ({name}) is not finite")]
    NonFiniteJoint {
        /// Joint index.
        index: usize,
        /// Joint name.
        name: &'static str,
    },
    /// The output slice is too short for the layout's segments.
    #[error("output holds {got} capsules, the layout has {expected} segments")]
    OutputTooShort {
        /// Segments of the layout.
        expected: usize,
        /// Capacity given.
        got: usize,
    },
    /// A radius is not a positive finite number.
    #[error("human radius `{key}` = {value} m must be positive and finite")]
    BadRadius {
        /// Name of the setting.
        key: &'static str,
        /// Its value.
        value: f64,
    },
    /// A tracking-gap setting is out of range.
    #[error("human tracking gap `{key}` = {value}: expected {expected}")]
    BadSetting {
        /// Name of the setting.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

/// Joint layout of a skeleton tracker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SkeletonLayout {
    /// Kinect v1: 20 joints.
    KinectV1,
    /// Kinect v2: 25 joints (v1's order, then SpineShoulder, HandTipLeft, ThumbLeft,
    /// HandTipRight, ThumbRight).
    KinectV2,
}

/// Body part of a segment; selects its radius.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyPart {
    /// Neck and head.
    Head,
    /// Trunk.
    Torso,
    /// Shoulder to elbow (and the shoulder girdle).
    UpperArm,
    /// Elbow to wrist.
    Forearm,
    /// Wrist to hand, hand tip and thumb.
    Hand,
    /// Hip to knee (and the pelvis).
    Thigh,
    /// Knee to ankle.
    Shank,
    /// Ankle to foot.
    Foot,
}

/// One body segment: the capsule between joints `from` and `to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BodySegment {
    /// Name, for logs and diagnostics.
    pub name: &'static str,
    /// First joint index.
    pub from: usize,
    /// Second joint index.
    pub to: usize,
    /// Part, which selects the radius.
    pub part: BodyPart,
}

const V1_JOINTS: [&str; 20] = [
    "HIP_CENTER",
    "SPINE",
    "SHOULDER_CENTER",
    "HEAD",
    "SHOULDER_LEFT",
    "ELBOW_LEFT",
    "WRIST_LEFT",
    "HAND_LEFT",
    "SHOULDER_RIGHT",
    "ELBOW_RIGHT",
    "WRIST_RIGHT",
    "HAND_RIGHT",
    "HIP_LEFT",
    "KNEE_LEFT",
    "ANKLE_LEFT",
    "FOOT_LEFT",
    "HIP_RIGHT",
    "KNEE_RIGHT",
    "ANKLE_RIGHT",
    "FOOT_RIGHT",
];

const V2_JOINTS: [&str; 25] = [
    "SpineBase",
    "SpineMid",
    "Neck",
    "Head",
    "ShoulderLeft",
    "ElbowLeft",
    "WristLeft",
    "HandLeft",
    "ShoulderRight",
    "ElbowRight",
    "WristRight",
    "HandRight",
    "HipLeft",
    "KneeLeft",
    "AnkleLeft",
    "FootLeft",
    "HipRight",
    "KneeRight",
    "AnkleRight",
    "FootRight",
    "SpineShoulder",
    "HandTipLeft",
    "ThumbLeft",
    "HandTipRight",
    "ThumbRight",
];

const fn seg(name: &'static str, from: usize, to: usize, part: BodyPart) -> BodySegment {
    BodySegment {
        name,
        from,
        to,
        part,
    }
}

use BodyPart::*;

/// Limbs shared by both layouts (same joint indices 4–19).
macro_rules! limbs {
    ($girdle:expr) => {
        [
            seg("shoulder_left", $girdle, 4, UpperArm),
            seg("upper_arm_left", 4, 5, UpperArm),
            seg("forearm_left", 5, 6, Forearm),
            seg("hand_left", 6, 7, Hand),
            seg("shoulder_right", $girdle, 8, UpperArm),
            seg("upper_arm_right", 8, 9, UpperArm),
            seg("forearm_right", 9, 10, Forearm),
            seg("hand_right", 10, 11, Hand),
            seg("hip_left", 0, 12, Thigh),
            seg("thigh_left", 12, 13, Thigh),
            seg("shank_left", 13, 14, Shank),
            seg("foot_left", 14, 15, Foot),
            seg("hip_right", 0, 16, Thigh),
            seg("thigh_right", 16, 17, Thigh),
            seg("shank_right", 17, 18, Shank),
            seg("foot_right", 18, 19, Foot),
        ]
    };
}

const V1_LIMBS: [BodySegment; 16] = limbs!(2);
const V2_LIMBS: [BodySegment; 16] = limbs!(20);

const V1_SEGMENTS: [BodySegment; 19] = {
    let mut out = [seg("", 0, 0, Head); 19];
    out[0] = seg("pelvis_spine", 0, 1, Torso);
    out[1] = seg("spine_chest", 1, 2, Torso);
    out[2] = seg("neck_head", 2, 3, Head);
    let mut i = 0;
    while i < 16 {
        out[3 + i] = V1_LIMBS[i];
        i += 1;
    }
    out
};

const V2_SEGMENTS: [BodySegment; 24] = {
    let mut out = [seg("", 0, 0, Head); 24];
    out[0] = seg("pelvis_spine", 0, 1, Torso);
    out[1] = seg("spine_chest", 1, 20, Torso);
    out[2] = seg("chest_neck", 20, 2, Torso);
    out[3] = seg("neck_head", 2, 3, Head);
    let mut i = 0;
    while i < 16 {
        out[4 + i] = V2_LIMBS[i];
        i += 1;
    }
    out[20] = seg("hand_tip_left", 7, 21, Hand);
    out[21] = seg("thumb_left", 7, 22, Hand);
    out[22] = seg("hand_tip_right", 11, 23, Hand);
    out[23] = seg("thumb_right", 11, 24, Hand);
    out
};

/// The most segments any layout has (size output buffers with it).
pub const MAX_SEGMENTS: usize = 24;

/// The most joints any layout has.
pub const MAX_JOINTS: usize = 25;

impl SkeletonLayout {
    /// Joint names in the tracker's order.
    pub fn joint_names(self) -> &'static [&'static str] {
        match self {
            Self::KinectV1 => &V1_JOINTS,
            Self::KinectV2 => &V2_JOINTS,
        }
    }

    /// Number of joints.
    pub fn joint_count(self) -> usize {
        self.joint_names().len()
    }

    /// Body segments (capsules) of the layout.
    pub fn segments(self) -> &'static [BodySegment] {
        match self {
            Self::KinectV1 => &V1_SEGMENTS,
            Self::KinectV2 => &V2_SEGMENTS,
        }
    }
}

/// Capsule radius per body part (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyRadii {
    /// Neck and head.
    pub head_m: f64,
    /// Trunk.
    pub torso_m: f64,
    /// Upper arm and shoulder girdle.
    pub upper_arm_m: f64,
    /// Forearm.
    pub forearm_m: f64,
    /// Hand.
    pub hand_m: f64,
    /// Thigh and pelvis.
    pub thigh_m: f64,
    /// Shank.
    pub shank_m: f64,
    /// Foot.
    pub foot_m: f64,
}

impl Default for BodyRadii {
    fn default() -> Self {
        Self {
            head_m: 0.22,
            torso_m: 0.22,
            upper_arm_m: 0.10,
            forearm_m: 0.066,
            hand_m: 0.10,
            thigh_m: 0.13,
            shank_m: 0.10,
            foot_m: 0.10,
        }
    }
}

impl BodyRadii {
    /// The radius of a body part.
    pub fn of(&self, part: BodyPart) -> f64 {
        match part {
            Head => self.head_m,
            Torso => self.torso_m,
            UpperArm => self.upper_arm_m,
            Forearm => self.forearm_m,
            Hand => self.hand_m,
            Thigh => self.thigh_m,
            Shank => self.shank_m,
            Foot => self.foot_m,
        }
    }

    /// Every radius positive and finite; the error names the first bad one.
    pub fn validate(&self) -> Result<(), HumanError> {
        for (key, value) in [
            ("head_m", self.head_m),
            ("torso_m", self.torso_m),
            ("upper_arm_m", self.upper_arm_m),
            ("forearm_m", self.forearm_m),
            ("hand_m", self.hand_m),
            ("thigh_m", self.thigh_m),
            ("shank_m", self.shank_m),
            ("foot_m", self.foot_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(HumanError::BadRadius { key, value });
            }
        }
        Ok(())
    }
}

/// The longest a segment of each body part can be (m): where an untracked joint can be, given
/// a tracked neighbour. A judgement, above the 99th percentile of adult segment lengths (the
/// script's 1.75 m person has a 0.30 m upper arm, a 0.26 m forearm, a 0.08 m hand); a longer
/// bound only inflates the capsules of an untracked limb.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyLengths {
    /// Neck to head.
    pub head_m: f64,
    /// One trunk segment (pelvis–spine, spine–chest, chest–neck).
    pub torso_m: f64,
    /// Shoulder girdle and upper arm.
    pub upper_arm_m: f64,
    /// Forearm.
    pub forearm_m: f64,
    /// Wrist to hand, hand tip, thumb.
    pub hand_m: f64,
    /// Pelvis to hip, and thigh.
    pub thigh_m: f64,
    /// Shank.
    pub shank_m: f64,
    /// Foot.
    pub foot_m: f64,
}

impl Default for BodyLengths {
    fn default() -> Self {
        Self {
            head_m: 0.30,
            torso_m: 0.40,
            upper_arm_m: 0.40,
            forearm_m: 0.35,
            hand_m: 0.20,
            thigh_m: 0.55,
            shank_m: 0.55,
            foot_m: 0.30,
        }
    }
}

impl BodyLengths {
    /// The longest segment of a body part.
    pub fn of(&self, part: BodyPart) -> f64 {
        match part {
            Head => self.head_m,
            Torso => self.torso_m,
            UpperArm => self.upper_arm_m,
            Forearm => self.forearm_m,
            Hand => self.hand_m,
            Thigh => self.thigh_m,
            Shank => self.shank_m,
            Foot => self.foot_m,
        }
    }
}

/// How [`HumanModel::place`] bounds the joints a tracker lost (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingGaps {
    /// Fastest a body joint moves (m/s): a joint lost `age` s ago is within this times `age` of
    /// where it was last tracked. Default 2.0 (the human joint speed bound used for
    /// speed-and-separation monitoring).
    pub max_joint_speed_m_s: f64,
    /// Longest a lost joint is bridged from its last tracked position (s). Default 0.5 (1 m of
    /// uncertainty at 2 m/s). Past it, only a tracked neighbour places the joint.
    pub max_bridge_s: f64,
    /// Longest segment per body part, for joints placed by a tracked neighbour.
    pub max_lengths: BodyLengths,
}

impl Default for TrackingGaps {
    fn default() -> Self {
        Self {
            max_joint_speed_m_s: 2.0,
            max_bridge_s: 0.5,
            max_lengths: BodyLengths::default(),
        }
    }
}

impl TrackingGaps {
    /// Every number positive and finite (the bridge may be 0: no bridging).
    pub fn validate(&self) -> Result<(), HumanError> {
        let l = &self.max_lengths;
        for (key, value) in [
            ("max_joint_speed_m_s", self.max_joint_speed_m_s),
            ("max_lengths.head_m", l.head_m),
            ("max_lengths.torso_m", l.torso_m),
            ("max_lengths.upper_arm_m", l.upper_arm_m),
            ("max_lengths.forearm_m", l.forearm_m),
            ("max_lengths.hand_m", l.hand_m),
            ("max_lengths.thigh_m", l.thigh_m),
            ("max_lengths.shank_m", l.shank_m),
            ("max_lengths.foot_m", l.foot_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(HumanError::BadSetting {
                    key,
                    value,
                    expected: "a positive finite number",
                });
            }
        }
        if !(self.max_bridge_s.is_finite() && self.max_bridge_s >= 0.0) {
            return Err(HumanError::BadSetting {
                key: "max_bridge_s",
                value: self.max_bridge_s,
                expected: "a finite time >= 0 (s)",
            });
        }
        Ok(())
    }
}

/// What [`HumanModel::place`] keeps of one person between frames: each joint's last tracked
/// position and when it was tracked. Fixed size; reset it when the tracker's person changes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PersonTrack {
    last: [Vector3<f64>; MAX_JOINTS],
    seen_s: [f64; MAX_JOINTS],
}

impl Default for PersonTrack {
    fn default() -> Self {
        Self {
            last: [Vector3::zeros(); MAX_JOINTS],
            seen_s: [f64::NEG_INFINITY; MAX_JOINTS],
        }
    }
}

impl PersonTrack {
    /// Forget every joint (a new person).
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

/// How one person of a skeleton frame was placed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Placement {
    /// Capsules written (every segment when `placed`; the ones whose joints could be bounded
    /// otherwise).
    pub capsules: usize,
    /// Joints the frame did not track (non-finite).
    pub untracked: usize,
    /// Of those, joints bridged from their last tracked position.
    pub bridged: usize,
    /// Of those, joints bounded by a tracked neighbour.
    pub bounded: usize,
    /// Whether every joint could be bounded. `false`: the person cannot be placed (no joint
    /// tracked and one lost for longer than the bridge); treat them as anywhere.
    pub placed: bool,
}

/// A skeleton layout with radii: turns tracked joints into capsules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HumanModel {
    layout: SkeletonLayout,
    radii: BodyRadii,
    gaps: TrackingGaps,
}

impl Default for HumanModel {
    /// Kinect v2 with the default (conservative) radii and tracking gaps.
    fn default() -> Self {
        Self {
            layout: SkeletonLayout::KinectV2,
            radii: BodyRadii::default(),
            gaps: TrackingGaps::default(),
        }
    }
}

impl HumanModel {
    /// A model of `layout` with `radii` (validated) and the default [`TrackingGaps`].
    pub fn new(layout: SkeletonLayout, radii: BodyRadii) -> Result<Self, HumanError> {
        radii.validate()?;
        Ok(Self {
            layout,
            radii,
            gaps: TrackingGaps::default(),
        })
    }

    /// The same model with other tracking-gap settings (validated).
    pub fn with_gaps(mut self, gaps: TrackingGaps) -> Result<Self, HumanError> {
        gaps.validate()?;
        self.gaps = gaps;
        Ok(self)
    }

    /// How untracked joints are bounded.
    pub fn gaps(&self) -> &TrackingGaps {
        &self.gaps
    }

    /// The layout.
    pub fn layout(&self) -> SkeletonLayout {
        self.layout
    }

    /// The radii.
    pub fn radii(&self) -> &BodyRadii {
        &self.radii
    }

    /// Fill `out` with one capsule per segment (in the frame of `joints`, usually base) and
    /// return how many were written. Allocation-free.
    pub fn capsules(
        &self,
        joints: &[Vector3<f64>],
        out: &mut [Capsule],
    ) -> Result<usize, HumanError> {
        let names = self.layout.joint_names();
        if joints.len() != names.len() {
            return Err(HumanError::WrongJointCount {
                layout: self.layout,
                expected: names.len(),
                got: joints.len(),
            });
        }
        if let Some(index) = joints.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(HumanError::NonFiniteJoint {
                index,
                name: names[index],
            });
        }
        let segments = self.layout.segments();
        if out.len() < segments.len() {
            return Err(HumanError::OutputTooShort {
                expected: segments.len(),
                got: out.len(),
            });
        }
        for (s, c) in segments.iter().zip(out.iter_mut()) {
            *c = Capsule {
                a: joints[s.from],
                b: joints[s.to],
                radius: self.radii.of(s.part),
            };
        }
        Ok(segments.len())
    }

    /// Capsules of one person of a skeleton frame taken at `t_s`, with the joints the tracker
    /// lost (non-finite) bridged or bounded as the module docs say; `track` carries the person's
    /// last tracked joints from frame to frame. Writes the capsules of the segments it can bound
    /// into `out` (in the layout's segment order, skipping the others) and says how the person
    /// was placed. Allocation-free.
    ///
    /// # Errors
    /// The wrong number of joints for the layout, or `out` too short: nothing can be placed.
    pub fn place(
        &self,
        joints: &[Vector3<f64>],
        t_s: f64,
        track: &mut PersonTrack,
        out: &mut [Capsule],
    ) -> Result<Placement, HumanError> {
        let n = self.layout.joint_count();
        if joints.len() != n {
            return Err(HumanError::WrongJointCount {
                layout: self.layout,
                expected: n,
                got: joints.len(),
            });
        }
        let segments = self.layout.segments();
        if out.len() < segments.len() {
            return Err(HumanError::OutputTooShort {
                expected: segments.len(),
                got: out.len(),
            });
        }
        let mut placement = Placement::default();
        // The ball each joint lies in: centre and radius (∞: unknown).
        let mut centre = [Vector3::zeros(); MAX_JOINTS];
        let mut rho = [f64::INFINITY; MAX_JOINTS];
        let mut tracked = [false; MAX_JOINTS];
        for (j, p) in joints.iter().enumerate() {
            if p.iter().all(|v| v.is_finite()) && t_s.is_finite() {
                centre[j] = *p;
                rho[j] = 0.0;
                tracked[j] = true;
                track.last[j] = *p;
                track.seen_s[j] = t_s;
            } else {
                placement.untracked += 1;
            }
        }
        // Bounds through the tree from the joints tracked now: multi-source shortest paths,
        // relaxed until nothing changes (a tree of n joints needs at most n passes).
        let mut through_tree = rho;
        let mut anchor = [0usize; MAX_JOINTS];
        for (j, a) in anchor.iter_mut().enumerate().take(n) {
            *a = j;
        }
        for _ in 0..n {
            let mut changed = false;
            for s in segments {
                let l = self.gaps.max_lengths.of(s.part);
                for (u, v) in [(s.from, s.to), (s.to, s.from)] {
                    if through_tree[u] + l < through_tree[v] {
                        through_tree[v] = through_tree[u] + l;
                        anchor[v] = anchor[u];
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
        for j in 0..n {
            if tracked[j] {
                continue;
            }
            let age = t_s - track.seen_s[j];
            let bridge = if age >= 0.0 && age <= self.gaps.max_bridge_s {
                self.gaps.max_joint_speed_m_s * age
            } else {
                f64::INFINITY
            };
            if bridge <= through_tree[j] && bridge.is_finite() {
                centre[j] = track.last[j];
                rho[j] = bridge;
                placement.bridged += 1;
            } else if through_tree[j].is_finite() {
                centre[j] = joints[anchor[j]];
                rho[j] = through_tree[j];
                placement.bounded += 1;
            }
        }
        placement.placed = rho[..n].iter().all(|r| r.is_finite());
        for s in segments {
            let grow = rho[s.from].max(rho[s.to]);
            if !grow.is_finite() {
                continue;
            }
            out[placement.capsules] = Capsule {
                a: centre[s.from],
                b: centre[s.to],
                radius: self.radii.of(s.part) + grow,
            };
            placement.capsules += 1;
        }
        Ok(placement)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn layouts_match_the_published_joint_counts_and_connect_every_joint() {
        for (layout, joints) in [
            (SkeletonLayout::KinectV1, 20),
            (SkeletonLayout::KinectV2, 25),
        ] {
            assert_eq!(layout.joint_count(), joints);
            let mut touched = vec![false; joints];
            for s in layout.segments() {
                assert!(s.from < joints && s.to < joints && s.from != s.to, "{s:?}");
                touched[s.from] = true;
                touched[s.to] = true;
            }
            assert!(
                touched.iter().all(|t| *t),
                "{layout:?}: a joint in no segment"
            );
            // A tree over the joints: one segment fewer than joints.
            assert_eq!(layout.segments().len(), joints - 1, "{layout:?}");
            assert!(layout.segments().len() <= MAX_SEGMENTS);
        }
        assert_eq!(SkeletonLayout::KinectV2.joint_names()[20], "SpineShoulder");
        assert_eq!(SkeletonLayout::KinectV1.joint_names()[11], "HAND_RIGHT");
    }

    #[test]
    fn capsules_use_the_part_radii_and_reject_bad_skeletons() {
        let model = HumanModel::new(SkeletonLayout::KinectV1, BodyRadii::default()).expect("ok");
        let joints: Vec<Vector3<f64>> = (0..20).map(|i| Vector3::new(i as f64, 0.0, 1.0)).collect();
        let mut out = [Capsule {
            a: Vector3::zeros(),
            b: Vector3::zeros(),
            radius: 0.0,
        }; MAX_SEGMENTS];
        let n = model.capsules(&joints, &mut out).expect("valid");
        assert_eq!(n, 19);
        let forearm = SkeletonLayout::KinectV1
            .segments()
            .iter()
            .position(|s| s.name == "forearm_left")
            .expect("exists");
        assert_eq!(out[forearm].radius, 0.066);
        assert_eq!(out[forearm].a, joints[5]);
        assert_eq!(out[forearm].b, joints[6]);
        assert!(matches!(
            model.capsules(&joints[..19], &mut out),
            Err(HumanError::WrongJointCount {
                expected: 20,
                got: 19,
                ..
            })
        ));
        let mut bad = joints.clone();
        bad[7].y = f64::NAN;
        assert!(matches!(
            model.capsules(&bad, &mut out),
            Err(HumanError::NonFiniteJoint {
                index: 7,
                name: "HAND_LEFT"
            })
        ));
        let radii = BodyRadii {
            forearm_m: -0.1,
            ..BodyRadii::default()
        };
        assert!(matches!(
            HumanModel::new(SkeletonLayout::KinectV2, radii),
            Err(HumanError::BadRadius {
                key: "forearm_m",
                ..
            })
        ));
    }

    fn placeholder() -> [Capsule; MAX_SEGMENTS] {
        [Capsule {
            a: Vector3::zeros(),
            b: Vector3::zeros(),
            radius: 0.0,
        }; MAX_SEGMENTS]
    }

    /// A random Kinect v2 body: each segment leaves its parent joint (segments are listed
    /// parent first) in a random direction with a random length up to the bound.
    fn random_body(rng: &mut impl rand::Rng, gaps: &TrackingGaps) -> Vec<Vector3<f64>> {
        let layout = SkeletonLayout::KinectV2;
        let mut joints = vec![Vector3::new(0.8, 0.0, 1.0); layout.joint_count()];
        let mut placed = vec![false; layout.joint_count()];
        placed[0] = true;
        for s in layout.segments() {
            assert!(placed[s.from], "segments are listed parent first");
            let dir = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            )
            .normalize();
            let length = gaps.max_lengths.of(s.part) * rng.random_range(0.3..1.0);
            joints[s.to] = joints[s.from] + dir * length;
            placed[s.to] = true;
        }
        joints
    }

    /// Largest amount by which the true body's segment sticks out of the placed capsule:
    /// points along the true segment, at their true radius, against the capsule (≤ 0: inside).
    fn worst_excess(truth: &Capsule, placed: &Capsule) -> f64 {
        let mut worst = f64::NEG_INFINITY;
        for k in 0..=20 {
            let s = k as f64 / 20.0;
            let p = truth.a * (1.0 - s) + truth.b * s;
            let ab = placed.b - placed.a;
            let u = if ab.norm_squared() > 0.0 {
                ((p - placed.a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let d = (p - (placed.a + ab * u)).norm();
            worst = worst.max(d + truth.radius - placed.radius);
        }
        worst
    }

    #[test]
    fn placing_a_fully_tracked_person_gives_the_plain_capsules() {
        let model = HumanModel::default();
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        let joints = random_body(&mut rng, model.gaps());
        let (mut a, mut b) = (placeholder(), placeholder());
        let n = model.capsules(&joints, &mut a).expect("valid");
        let mut track = PersonTrack::default();
        let p = model
            .place(&joints, 0.0, &mut track, &mut b)
            .expect("valid");
        assert_eq!(
            p,
            Placement {
                capsules: n,
                untracked: 0,
                bridged: 0,
                bounded: 0,
                placed: true
            }
        );
        assert_eq!(a[..n], b[..n]);
    }

    /// The independent truth: random bodies (segments up to the length bounds), random joints
    /// lost, the body moving up to the speed bound since the last frame. Every point of the true
    /// body lies inside the capsules `place` gives; and a lost hand is bridged, then bounded.
    #[test]
    fn capsules_of_a_partly_tracked_person_contain_the_true_body() {
        use rand::Rng;
        let model = HumanModel::default();
        let gaps = *model.gaps();
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let (mut truth, mut placed) = (placeholder(), placeholder());
        let (mut bridged, mut bounded) = (0, 0);
        for case in 0..2000 {
            let mut track = PersonTrack::default();
            let before = random_body(&mut rng, &gaps);
            model
                .place(&before, 0.0, &mut track, &mut placed)
                .expect("valid");
            // Up to 0.6 s later, every joint moved by at most the speed bound (one random shift
            // for the whole body keeps the bone lengths), some lost.
            let age = rng.random_range(0.0..0.6);
            let shift = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            )
            .normalize()
                * gaps.max_joint_speed_m_s
                * age
                * rng.random_range(0.0..1.0);
            let now: Vec<Vector3<f64>> = before.iter().map(|p| p + shift).collect();
            let lost = rng.random_range(0.0..0.9);
            let seen: Vec<Vector3<f64>> = now
                .iter()
                .map(|p| {
                    if rng.random::<f64>() < lost {
                        Vector3::repeat(f64::NAN)
                    } else {
                        *p
                    }
                })
                .collect();
            let p = model
                .place(&seen, age, &mut track, &mut placed)
                .expect("valid");
            if p.placed {
                assert_eq!(p.untracked, p.bridged + p.bounded, "case {case}");
            }
            bridged += p.bridged;
            bounded += p.bounded;
            if !p.placed {
                assert!(
                    seen.iter().all(|j| j.x.is_nan()),
                    "case {case}: a tracked joint places everyone"
                );
                assert!(age > gaps.max_bridge_s, "case {case}: within the bridge");
                continue;
            }
            let n = model.capsules(&now, &mut truth).expect("valid");
            assert_eq!(p.capsules, n);
            for (k, (t, c)) in truth[..n].iter().zip(&placed[..n]).enumerate() {
                let excess = worst_excess(t, c);
                assert!(
                    excess <= 1e-9,
                    "case {case}: segment {} sticks out by {excess} m",
                    SkeletonLayout::KinectV2.segments()[k].name
                );
            }
        }
        assert!(
            bridged > 1000 && bounded > 1000,
            "{bridged} bridged, {bounded} bounded"
        );
    }

    #[test]
    fn a_lost_person_is_bridged_then_cannot_be_placed() {
        let model = HumanModel::default();
        let gaps = *model.gaps();
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let body = random_body(&mut rng, &gaps);
        let (mut plain, mut out) = (placeholder(), placeholder());
        let n = model.capsules(&body, &mut plain).expect("valid");
        let mut track = PersonTrack::default();
        model
            .place(&body, 1.0, &mut track, &mut out)
            .expect("valid");
        let lost = vec![Vector3::repeat(f64::NAN); body.len()];
        // 0.1 s later: every capsule where it was, 0.2 m fatter (2 m/s).
        let p = model
            .place(&lost, 1.1, &mut track, &mut out)
            .expect("valid");
        assert!(
            p.placed && p.bridged == body.len() && p.capsules == n,
            "{p:?}"
        );
        for (a, b) in plain[..n].iter().zip(&out[..n]) {
            assert_eq!((a.a, a.b), (b.a, b.b));
            assert!(
                (b.radius - a.radius - 0.2).abs() < 1e-9,
                "{} vs {}",
                b.radius,
                a.radius
            );
        }
        // Past the bridge, with nothing tracked: nowhere to put them.
        let p = model
            .place(&lost, 1.0 + gaps.max_bridge_s + 0.01, &mut track, &mut out)
            .expect("valid");
        assert_eq!(
            p,
            Placement {
                capsules: 0,
                untracked: body.len(),
                bridged: 0,
                bounded: 0,
                placed: false
            }
        );
        // A person never seen, with only the head tracked: the whole body around the head.
        let mut fresh = PersonTrack::default();
        let mut head_only = lost.clone();
        head_only[3] = body[3];
        let p = model
            .place(&head_only, 2.0, &mut fresh, &mut out)
            .expect("valid");
        assert!(p.placed && p.bounded == body.len() - 1, "{p:?}");
        for c in &out[..p.capsules] {
            assert_eq!(c.a, body[3]);
            assert_eq!(c.b, body[3]);
        }
        // The wrong layout is an error, nothing placed.
        assert!(matches!(
            model.place(&body[..20], 2.0, &mut fresh, &mut out),
            Err(HumanError::WrongJointCount { .. })
        ));
        assert!(matches!(
            HumanModel::default().with_gaps(TrackingGaps {
                max_joint_speed_m_s: 0.0,
                ..TrackingGaps::default()
            }),
            Err(HumanError::BadSetting {
                key: "max_joint_speed_m_s",
                ..
            })
        ));
    }
}
