//! The script: where the person, the target and the rig are at a time, and the summary.

use super::*;

impl Scenario {
    /// The person's keyframe interpolated at `t` (held before the first and after the last),
    /// with the distance walked so far (m, for the gait).
    fn person_state(&self, t: f64) -> (PersonKeyframe, f64) {
        let kfs = &self.person_keyframes;
        let mut walked = 0.0;
        // Validation guarantees a keyframe; a hand-built scenario without one stands still at
        // the origin rather than panicking.
        let (Some(&first), Some(&last)) = (kfs.first(), kfs.last()) else {
            let s = self.person_height_m / REFERENCE_HEIGHT_M;
            let rest = PersonKeyframe {
                t_s: 0.0,
                position_m: Vector2::zeros(),
                heading_rad: 0.0,
                left_hand_m: Vector3::from(REST_LEFT_HAND) * s,
                right_hand_m: Vector3::from(REST_RIGHT_HAND) * s,
                crouch_m: 0.0,
            };
            return (rest, 0.0);
        };
        if t <= first.t_s || kfs.len() == 1 {
            return (first, 0.0);
        }
        for w in kfs.windows(2) {
            let (a, b) = (w[0], w[1]);
            let seg = (b.position_m - a.position_m).norm();
            if t < b.t_s {
                let u = (t - a.t_s) / (b.t_s - a.t_s);
                let lerp = |x: f64, y: f64| x + (y - x) * u;
                let k = PersonKeyframe {
                    t_s: t,
                    position_m: a.position_m.lerp(&b.position_m, u),
                    heading_rad: lerp(a.heading_rad, b.heading_rad),
                    left_hand_m: a.left_hand_m.lerp(&b.left_hand_m, u),
                    right_hand_m: a.right_hand_m.lerp(&b.right_hand_m, u),
                    crouch_m: lerp(a.crouch_m, b.crouch_m),
                };
                return (k, walked + seg * u);
            }
            walked += seg;
        }
        (last, walked)
    }

    /// The rotation from the body frame at `t` to base, and the body origin in base.
    fn body_frame(&self, k: &PersonKeyframe) -> Isometry3<f64> {
        Isometry3::from_parts(
            Vector3::new(k.position_m.x, k.position_m.y, self.floor_height_m).into(),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), k.heading_rad),
        )
    }

    /// The person's 25 Kinect v2 joints in base at time `t` (the true skeleton; the sensor adds
    /// noise). The body walks along the keyframes (linear interpolation, a gait that swings the
    /// feet with the distance walked); each arm reaches for its scripted hand position with a
    /// two-link solution (elbow down and out), clamped to the arm's reach.
    pub fn person_skeleton(&self, t: f64) -> [Vector3<f64>; KINECT_V2_JOINTS] {
        let (k, walked) = self.person_state(t);
        let s = self.person_height_m / REFERENCE_HEIGHT_M;
        let body = self.body_frame(&k);
        let mut j = [Vector3::zeros(); KINECT_V2_JOINTS];
        let p = |x: f64, y: f64, z: f64| Vector3::new(x, y, z) * s;
        j[SPINE_BASE] = p(0.0, 0.0, 0.95);
        j[SPINE_MID] = p(0.0, 0.0, 1.20);
        j[SPINE_SHOULDER] = p(0.0, 0.0, SHOULDER_HEIGHT_M);
        j[NECK] = p(0.0, 0.0, 1.50);
        j[HEAD] = p(0.0, 0.0, 1.62);
        j[SHOULDER_LEFT] = p(0.0, SHOULDER_HALF_WIDTH_M, SHOULDER_HEIGHT_M - 0.02);
        j[SHOULDER_RIGHT] = p(0.0, -SHOULDER_HALF_WIDTH_M, SHOULDER_HEIGHT_M - 0.02);
        // Crouch: lower the upper body (hands are goals measured from the floor).
        for i in [
            SPINE_BASE,
            SPINE_MID,
            SPINE_SHOULDER,
            NECK,
            HEAD,
            SHOULDER_LEFT,
            SHOULDER_RIGHT,
        ] {
            j[i].z -= k.crouch_m;
        }
        // Legs: the feet swing in antiphase with the distance walked.
        let phase = std::f64::consts::TAU * walked / STRIDE_M;
        for (side, hip, knee, ankle, foot, sign) in [
            (1.0, HIP_LEFT, KNEE_LEFT, ANKLE_LEFT, FOOT_LEFT, 1.0),
            (-1.0, HIP_RIGHT, KNEE_RIGHT, ANKLE_RIGHT, FOOT_RIGHT, -1.0),
        ] {
            let swing = sign * FOOT_SWING_M * phase.sin();
            j[hip] = p(0.0, side * 0.09, 0.92) - Vector3::z() * k.crouch_m;
            j[knee] = p(0.5 * swing, side * 0.10, 0.50)
                + Vector3::new(0.6 * k.crouch_m, 0.0, -0.3 * k.crouch_m);
            j[ankle] = p(swing, side * 0.10, 0.08);
            j[foot] = p(swing + 0.12, side * 0.10, 0.02);
        }
        // Arms.
        for (side, shoulder, elbow, wrist, hand, tip, thumb, goal) in [
            (
                1.0,
                SHOULDER_LEFT,
                ELBOW_LEFT,
                WRIST_LEFT,
                HAND_LEFT,
                HAND_TIP_LEFT,
                THUMB_LEFT,
                k.left_hand_m,
            ),
            (
                -1.0,
                SHOULDER_RIGHT,
                ELBOW_RIGHT,
                WRIST_RIGHT,
                HAND_RIGHT,
                HAND_TIP_RIGHT,
                THUMB_RIGHT,
                k.right_hand_m,
            ),
        ] {
            let arm = solve_arm(&j[shoulder], &goal, side, s);
            j[elbow] = arm.elbow;
            j[wrist] = arm.wrist;
            j[hand] = arm.hand;
            j[tip] = arm.hand + arm.dir * 0.07 * s;
            j[thumb] = arm.hand + arm.dir * 0.02 * s + arm.side * 0.04 * s;
        }
        for q in &mut j {
            *q = (body * Point3::from(*q)).coords;
        }
        j
    }

    /// The true pose of the target marker in base at `t` (`base_T_target`; the marker's z axis
    /// is its face normal).
    pub fn target_pose(&self, t: f64) -> Isometry3<f64> {
        match &self.target {
            TargetSpec::InHand {
                hand,
                hand_T_target,
            } => {
                let (k, _) = self.person_state(t);
                let joints = self.person_skeleton(t);
                let h = joints[match hand {
                    Hand::Left => HAND_LEFT,
                    Hand::Right => HAND_RIGHT,
                }];
                let body = self.body_frame(&k);
                Isometry3::from_parts(
                    (h + body.rotation * hand_T_target.translation.vector).into(),
                    body.rotation * hand_T_target.rotation,
                )
            }
            TargetSpec::Keyframes(kfs) => {
                let (Some(first), Some(last)) = (kfs.first(), kfs.last()) else {
                    return Isometry3::identity();
                };
                if t <= first.t_s {
                    return first.base_T_target;
                }
                for w in kfs.windows(2) {
                    if t < w[1].t_s {
                        let u = (t - w[0].t_s) / (w[1].t_s - w[0].t_s);
                        return w[0].base_T_target.lerp_slerp(&w[1].base_T_target, u);
                    }
                }
                last.base_T_target
            }
        }
    }

    /// The true pose of the left camera in base at `t` (`base_T_cam`), with every rig event
    /// up to `t` applied: an instant move from its `t_s` on, a carried move smoothly
    /// (smoothstep, zero velocity at both ends) over its duration.
    pub fn rig_pose(&self, t: f64) -> Isometry3<f64> {
        let mut pose = self.rig.base_T_cam;
        for e in &self.rig_events {
            if t < e.t_s {
                break;
            }
            let s = if e.duration_s > 0.0 {
                let u = ((t - e.t_s) / e.duration_s).clamp(0.0, 1.0);
                u * u * (3.0 - 2.0 * u)
            } else {
                1.0
            };
            pose = e.apply(&pose, s);
        }
        pose
    }

    /// Whether `camera` is blinded at `t` (inside `[t_s, t_s + duration_s)` of an occlusion of
    /// that camera or of both).
    pub fn occluded(&self, t: f64, camera: Camera) -> bool {
        self.occlusions.iter().any(|o| {
            let hits = matches!(
                (o.camera, camera),
                (OccludedCamera::Both, _)
                    | (OccludedCamera::Left, Camera::Left)
                    | (OccludedCamera::Right, Camera::Right)
            );
            hits && t >= o.t_s && t < o.t_s + o.duration_s
        })
    }

    /// A summary of the script for reports: one line per keyframe and event.
    pub fn summary(&self) -> String {
        let mut out = format!(
            "{} ({} s): {}\n",
            self.name, self.duration_s, self.description
        );
        for e in &self.rig_events {
            let _ = writeln!(
                out,
                "  rig moves at {} s over {} s by {:.3} m",
                e.t_s,
                e.duration_s,
                e.translation_m.norm()
            );
        }
        for o in &self.occlusions {
            let _ = writeln!(
                out,
                "  {:?} camera occluded at {} s for {} s",
                o.camera, o.t_s, o.duration_s
            );
        }
        out
    }
}

/// Joints of one arm, in the body frame.
pub(super) struct ArmPose {
    pub(super) elbow: Vector3<f64>,
    pub(super) wrist: Vector3<f64>,
    pub(super) hand: Vector3<f64>,
    /// Unit direction of the forearm and hand.
    pub(super) dir: Vector3<f64>,
    /// Unit sideways direction of the hand (for the thumb).
    pub(super) side: Vector3<f64>,
}

/// Two-link arm from `shoulder` to the hand `goal` (body frame), elbow towards a pole down,
/// outwards (`side` +1 left, -1 right) and back. The forearm and hand are one straight link;
/// a goal beyond reach is pulled in to 99.9 % of it (continuous).
pub(super) fn solve_arm(
    shoulder: &Vector3<f64>,
    goal: &Vector3<f64>,
    side: f64,
    scale: f64,
) -> ArmPose {
    let a = UPPER_ARM_M * scale;
    let b = (FOREARM_M + HAND_M) * scale;
    let mut d = goal - shoulder;
    let reach = (a + b) * 0.999;
    let min_reach = (a - b).abs() + 0.01 * scale;
    let mut n = d.norm();
    if n < 1e-9 {
        d = Vector3::new(0.0, 0.0, -min_reach);
        n = min_reach;
    }
    let u = d / n;
    let n = n.clamp(min_reach, reach);
    let hand = shoulder + u * n;
    // Law of cosines: angle at the shoulder between the shoulder-hand line and the upper arm.
    let cos_alpha = ((a * a + n * n - b * b) / (2.0 * a * n)).clamp(-1.0, 1.0);
    let sin_alpha = (1.0 - cos_alpha * cos_alpha).sqrt();
    let mut w = Vector3::zeros();
    for pole in [
        Vector3::new(-0.3, 0.5 * side, -1.0),
        Vector3::new(0.0, side, 0.0),
    ] {
        let perp = pole - u * pole.dot(&u);
        if perp.norm() > 1e-6 {
            w = perp.normalize();
            break;
        }
    }
    let elbow = shoulder + a * (cos_alpha * u + sin_alpha * w);
    let dir = (hand - elbow).normalize();
    let wrist = hand - dir * HAND_M * scale;
    let lateral = dir.cross(&Vector3::z());
    let side_dir = if lateral.norm() > 1e-6 {
        lateral.normalize() * -side
    } else {
        Vector3::new(0.0, side, 0.0)
    };
    ArmPose {
        elbow,
        wrist,
        hand,
        dir,
        side: side_dir,
    }
}
