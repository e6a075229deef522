//! The human body as capsules between skeleton joints (Kinect v1 and v2 layouts).
//!
//! A skeleton tracker reports joint positions; the safety layer needs volumes. Each body segment
//! (upper arm, forearm, torso…) becomes the capsule of its two joints with a radius per body part.
//! The default radii are the conservative 95th-percentile figures of DIN 33402-2 (upper arm
//! 0.10 m, forearm 0.066 m, hand 0.10 m, torso 0.22 m, head 0.22 m), about twice the
//! anthropometric ones, because a tracked skeleton is 50–100 mm off and a margin for the clothes
//! and the tracking error belongs in the radius. The leg radii are not in that source; they are a
//! judgement of the same kind (thigh 0.13 m, shank 0.10 m, foot 0.10 m).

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

/// A skeleton layout with radii: turns tracked joints into capsules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HumanModel {
    layout: SkeletonLayout,
    radii: BodyRadii,
}

impl Default for HumanModel {
    /// Kinect v2 with the default (conservative) radii.
    fn default() -> Self {
        Self {
            layout: SkeletonLayout::KinectV2,
            radii: BodyRadii::default(),
        }
    }
}

impl HumanModel {
    /// A model of `layout` with `radii` (validated).
    pub fn new(layout: SkeletonLayout, radii: BodyRadii) -> Result<Self, HumanError> {
        radii.validate()?;
        Ok(Self { layout, radii })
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
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
