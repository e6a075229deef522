//! Parsing and validation: TOML text to a [`Scenario`], every error named with its key.

use super::*;

/// Key path of the span of a TOML error: the key on that line, prefixed by the table header
/// above it (`[[rig_events]]` counts its entries). Best effort; `None` when unclear.
pub(super) fn key_at(text: &str, offset: usize) -> Option<String> {
    // Byte offsets: every one used to slice lies on a character boundary (any UTF-8 is safe).
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text.get(line_start..line_end)?.trim();
    let is_key_char = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.';
    // An unknown key: the span is the key itself (an identifier followed by `=`).
    let rest = &text[offset..line_end];
    let end = rest.find(|c: char| !is_key_char(c)).unwrap_or(rest.len());
    let key = if end > 0 && rest[end..].trim_start().starts_with('=') {
        Some(rest[..end].to_string())
    } else {
        // A bad value: the key is the identifier before the last `=` ahead of it on the line
        // (inline tables have several).
        let before = &text[line_start..offset];
        before.rfind('=').map(|eq| {
            let head = before[..eq].trim_end();
            let start = head
                .char_indices()
                .rev()
                .find(|(_, c)| !is_key_char(*c))
                .map_or(0, |(i, c)| i + c.len_utf8());
            head[start..].to_string()
        })
    }
    .filter(|k| !k.is_empty());
    // Find the table header in force, and an open multi-line array of inline tables.
    let mut header: Option<String> = None;
    let mut counts: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut array: Option<(String, usize)> = None;
    for l in text[..line_start].lines() {
        let l = l.trim();
        if let Some(name) = l.strip_prefix("[[").and_then(|r| r.split_once("]]")) {
            let name = name.0.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            header = Some(format!("{name}[{n}]"));
            *n += 1;
            array = None;
        } else if let Some(name) = l.strip_prefix('[').and_then(|r| r.split_once(']')) {
            header = Some(name.0.trim().to_string());
            array = None;
        } else if l.starts_with('#') {
            continue;
        } else if l.starts_with('{') {
            if let Some((_, n)) = array.as_mut() {
                *n += 1;
            }
        } else if let Some((name, value)) = l.split_once('=') {
            if value.trim() == "[" {
                array = Some((name.trim().to_string(), 0));
            }
        } else if l.starts_with(']') {
            array = None;
        }
    }
    let mut path: Vec<String> = header.into_iter().collect();
    if let Some((name, n)) = array.filter(|_| line.starts_with('{')) {
        path.push(format!("{name}[{n}]"));
    }
    path.extend(key);
    (!path.is_empty()).then(|| path.join("."))
}

pub(super) struct Validator<'a> {
    pub(super) source: &'a str,
    /// The scenario file's directory (relative paths in it start there).
    pub(super) dir: Option<&'a Path>,
}

impl Validator<'_> {
    pub(super) fn err(&self, key: impl Into<String>, reason: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            source_name: self.source.to_string(),
            key: key.into(),
            reason: reason.into(),
        }
    }

    pub(super) fn finite(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} is not a finite number")))
        }
    }

    pub(super) fn positive(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be positive and finite")))
        }
    }

    /// A sensor rate: at most one frame per 1 kHz tick.
    pub(super) fn rate(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v > 0.0 && v <= crate::sensor::MAX_RATE_HZ {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be a rate in (0, 1000] Hz")))
        }
    }

    /// A sensor latency, in [0, 10] s.
    pub(super) fn latency(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if (0.0..=crate::sensor::MAX_LATENCY_S).contains(&v) {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be a latency in [0, 10] s")))
        }
    }

    pub(super) fn non_negative(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be non-negative and finite")))
        }
    }

    pub(super) fn probability(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if (0.0..=1.0).contains(&v) {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} is not a probability in [0, 1]")))
        }
    }

    pub(super) fn vec3(&self, key: &str, v: [f64; 3]) -> Result<Vector3<f64>, ScenarioError> {
        for (i, x) in v.iter().enumerate() {
            self.finite(&format!("{key}[{i}]"), *x)?;
        }
        Ok(Vector3::from(v))
    }

    pub(super) fn rpy(&self, key: &str, v: [f64; 3]) -> Result<UnitQuaternion<f64>, ScenarioError> {
        let r = self.vec3(key, v)?;
        Ok(UnitQuaternion::from_euler_angles(
            r.x.to_radians(),
            r.y.to_radians(),
            r.z.to_radians(),
        ))
    }

    /// Time `t` at `key` within [0, duration].
    pub(super) fn time(&self, key: &str, t: f64, duration: f64) -> Result<f64, ScenarioError> {
        if t.is_finite() && (0.0..=duration).contains(&t) {
            Ok(t)
        } else {
            Err(self.err(
                key,
                format!("{t} s is outside the episode [0, {duration}] s"),
            ))
        }
    }

    /// Keyframe times strictly increasing.
    pub(super) fn increasing(&self, list: &str, times: &[f64]) -> Result<(), ScenarioError> {
        for (i, w) in times.windows(2).enumerate() {
            if w[1] <= w[0] {
                return Err(self.err(
                    format!("{list}[{}].t_s", i + 1),
                    format!(
                        "{} s is not after the previous keyframe's {} s (keyframes must be in strictly increasing time)",
                        w[1], w[0]
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl Scenario {
    /// Parse and validate a scenario from TOML `text`; `source` (a file name, or
    /// `builtin:<name>`) is named in every error.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, ScenarioError> {
        Self::parse(text, source, None)
    }

    pub(super) fn parse(
        text: &str,
        source: &str,
        dir: Option<&Path>,
    ) -> Result<Self, ScenarioError> {
        let syntax = |e: toml::de::Error| ScenarioError::Parse {
            source_name: source.to_string(),
            key: e.span().and_then(|s| key_at(text, s.start)),
            message: e.to_string().trim_end().to_string(),
        };
        let de = toml::Deserializer::parse(text).map_err(syntax)?;
        // The key path from the deserializer itself (`person.keyframes[3].heading_deg`); a
        // missing key is named by the message (`missing field `person``) at the table that
        // lacks it.
        let file: ScenarioFile = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            let line = inner
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            let message = inner.message().trim().replace('\n', " ");
            let (key, message) = match (path.as_str(), message.starts_with("missing field")) {
                (".", _) => (None, message),
                (_, true) => (Some(path), message),
                (_, false) => (
                    Some(path),
                    line.map_or(message.clone(), |l| format!("line {l}: {message}")),
                ),
            };
            ScenarioError::Parse {
                source_name: source.to_string(),
                key,
                message,
            }
        })?;
        Self::validate(file, &Validator { source, dir })
    }

    /// Read, parse and validate the scenario file at `path`; a relative `robot.urdf`,
    /// `robot.package_dirs` entry or `rig.file` is resolved against the file's directory.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| ScenarioError::Io {
            source_name: source.clone(),
            error,
        })?;
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
        Self::parse(&text, &source, dir)
    }

    /// A built-in scenario, parsed and validated.
    pub fn builtin(name: &str) -> Result<Self, ScenarioError> {
        let text = builtin(name).ok_or_else(|| ScenarioError::UnknownBuiltin {
            name: name.to_string(),
            known: builtin_names()
                .map(|(n, _)| n)
                .collect::<Vec<_>>()
                .join(", "),
        })?;
        Self::from_toml_str(text, &format!("builtin:{name}"))
    }

    pub(super) fn validate(mut f: ScenarioFile, v: &Validator<'_>) -> Result<Self, ScenarioError> {
        // A randomized scenario keeps its file: each seed's cell is drawn from it.
        let randomize_table = f.randomize.take();
        let randomize_file = randomize_table.as_ref().map(|_| f.clone());
        if f.name.trim().is_empty() {
            return Err(v.err("name", "must not be empty"));
        }
        let duration_s = v.positive("duration_s", f.duration_s)?;

        // Robot.
        let q0_deg = match (&f.robot.q0_deg, &f.robot.urdf) {
            (Some(q), _) => q.clone(),
            (None, None) => default_q0_deg(),
            (None, Some(_)) => {
                return Err(v.err(
                    "robot.q0_deg",
                    "required with robot.urdf: the arm's start, one value (deg) per joint",
                ));
            }
        };
        if q0_deg.is_empty() {
            return Err(v.err("robot.q0_deg", "needs one value per joint"));
        }
        for (key, given) in [
            ("robot.base", f.robot.base.is_some()),
            ("robot.tip", f.robot.tip.is_some()),
            ("robot.package_dirs", !f.robot.package_dirs.is_empty()),
        ] {
            if given && f.robot.urdf.is_none() {
                return Err(v.err(key, "only with robot.urdf (the TX90's chain is fixed)"));
            }
        }
        let q0_rad = q0_deg
            .iter()
            .enumerate()
            .map(|(i, q)| {
                v.finite(&format!("robot.q0_deg[{i}]"), *q)
                    .map(f64::to_radians)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let joint_noise_rad = v
            .non_negative("robot.joint_noise_deg", f.robot.joint_noise_deg)?
            .to_radians();
        if let Some(u) = &f.robot.urdf {
            if u.trim().is_empty() {
                return Err(v.err(
                    "robot.urdf",
                    "must not be empty (leave it out for the TX90)",
                ));
            }
        }

        // Cell.
        let table_height_m = v.finite("cell.table_height_m", f.cell.table_height_m)?;
        let floor_height_m = v.finite("cell.floor_height_m", f.cell.floor_height_m)?;
        if floor_height_m >= table_height_m {
            return Err(v.err(
                "cell.floor_height_m",
                format!("{floor_height_m} m must be below the table top ({table_height_m} m)"),
            ));
        }
        let mut boxes = Vec::with_capacity(f.cell.boxes.len());
        for (i, b) in f.cell.boxes.iter().enumerate() {
            let k = format!("cell.boxes[{i}]");
            let center = v.vec3(&format!("{k}.center_m"), b.center_m)?;
            let half = v.vec3(&format!("{k}.half_extents_m"), b.half_extents_m)?;
            for j in 0..3 {
                v.positive(&format!("{k}.half_extents_m[{j}]"), half[j])?;
            }
            let rot = v.rpy(&format!("{k}.rpy_deg"), b.rpy_deg)?;
            boxes.push(CellBox {
                base_T_box: Isometry3::from_parts(center.into(), rot),
                half_extents_m: half,
            });
        }

        // Rig.
        let r = &f.rig;
        let position = v.vec3("rig.position_m", r.position_m)?;
        let look_at = v.vec3("rig.look_at_m", r.look_at_m)?;
        let dir = look_at - position;
        if dir.norm() < 1e-3 {
            return Err(v.err("rig.look_at_m", "must differ from rig.position_m"));
        }
        if dir.normalize().z.abs() > 0.999 {
            return Err(v.err(
                "rig.look_at_m",
                "the rig may not look straight up or down (its image y axis would be undefined)",
            ));
        }
        let stereo = match &r.file {
            Some(file) => {
                for (key, given) in [
                    ("rig.width_px", r.width_px.is_some()),
                    ("rig.height_px", r.height_px.is_some()),
                    ("rig.hfov_deg", r.hfov_deg.is_some()),
                    ("rig.baseline_m", r.baseline_m.is_some()),
                ] {
                    if given {
                        return Err(v.err(key, "the rig file gives the cameras; drop this key"));
                    }
                }
                let path = match v.dir {
                    Some(dir) if Path::new(file).is_relative() => dir.join(file),
                    _ => Path::new(file).to_path_buf(),
                };
                let rig_file = uvs_vision::rig_file::RigFile::load(&path)
                    .map_err(|e| v.err("rig.file", e.to_string()))?;
                rig_file
                    .rig(&path.display().to_string())
                    .map_err(|e| v.err("rig.file", e.to_string()))?
            }
            None => {
                let (width, height) = (r.width_px.unwrap_or(640), r.height_px.unwrap_or(480));
                if width == 0 {
                    return Err(v.err("rig.width_px", "must be positive"));
                }
                if height == 0 {
                    return Err(v.err("rig.height_px", "must be positive"));
                }
                let hfov = v.finite("rig.hfov_deg", r.hfov_deg.unwrap_or(60.0))?;
                if !(hfov > 0.0 && hfov < 180.0) {
                    return Err(v.err("rig.hfov_deg", format!("{hfov} deg must be in (0, 180)")));
                }
                let baseline = v.positive("rig.baseline_m", r.baseline_m.unwrap_or(0.2))?;
                let cam = PinholeCamera::from_hfov(width, height, hfov.to_radians())
                    .map_err(|e| v.err("rig.hfov_deg", e.to_string()))?;
                // Right camera at +x of the left: p_right = p_left - (b, 0, 0).
                StereoRig::new(
                    cam,
                    cam,
                    Matrix3::identity(),
                    Vector3::new(-baseline, 0.0, 0.0),
                )
                .map_err(|e| v.err("rig.baseline_m", e.to_string()))?
            }
        };
        let camera = match r.camera.as_deref() {
            None => CameraMode::Projected,
            Some(name) => CameraMode::from_name(name).ok_or_else(|| {
                v.err(
                    "rig.camera",
                    format!("{name:?}: expected \"projected\" or \"rendered\""),
                )
            })?,
        };
        let defaults = uvs_vision::render::RenderSettings::default();
        let render = RenderSpec {
            blur_px: v.non_negative("rig.blur_px", r.blur_px.unwrap_or(defaults.blur_sigma_px))?,
            image_noise: v.non_negative(
                "rig.image_noise",
                r.image_noise.unwrap_or(defaults.noise_sigma),
            )?,
            exposure_s: v.non_negative(
                "rig.exposure_s",
                r.exposure_s.unwrap_or(defaults.exposure_s),
            )?,
        };
        let rate = v.rate("rig.rate_hz", r.rate_hz)?;
        let latency = match r.latency_s {
            Some(l) => v.latency("rig.latency_s", l)?,
            None => 1.0 / rate,
        };
        let pixel_noise = v.non_negative("rig.pixel_noise_px", r.pixel_noise_px)?;
        let detection = v.probability("rig.detection_probability", r.detection_probability)?;
        let base_T_cam = Isometry3::from_parts(
            position.into(),
            UnitQuaternion::face_towards(&dir, &-Vector3::z()),
        );
        let rig = RigSpec {
            rig: stereo,
            camera,
            render,
            base_T_cam,
            rate_hz: rate,
            latency_s: latency,
            pixel_noise_px: pixel_noise,
            detection_probability: detection,
        };

        // Markers.
        let m = &f.markers;
        let dictionary = uvs_vision::Dictionary::by_name(&m.dictionary)
            .map_err(|e| v.err("markers.dictionary", e.to_string()))?;
        uvs_vision::MarkerIds::new(m.target_id, &m.ee_face_ids)
            .map_err(|e| v.err("markers", e.to_string()))?;
        for (key, id) in std::iter::once(("markers.target_id", &m.target_id))
            .chain(m.ee_face_ids.iter().map(|id| ("markers.ee_face_ids", id)))
        {
            if !dictionary.contains(*id) {
                return Err(v.err(
                    key,
                    format!(
                        "id {id} is not in {} (ids 0 to {})",
                        dictionary.name(),
                        dictionary.len().saturating_sub(1)
                    ),
                ));
            }
        }
        let markers = MarkerSpec {
            dictionary: m.dictionary.clone(),
            target_id: m.target_id,
            ee_face_ids: m.ee_face_ids.clone(),
        };

        // Rig events.
        let mut rig_events = Vec::with_capacity(f.rig_events.len());
        for (i, e) in f.rig_events.iter().enumerate() {
            let k = format!("rig_events[{i}]");
            let t = v.time(&format!("{k}.t_s"), e.t_s, duration_s)?;
            let d = v.non_negative(&format!("{k}.duration_s"), e.duration_s)?;
            if t + d > duration_s {
                return Err(v.err(
                    format!("{k}.duration_s"),
                    format!(
                        "the move ends at {} s, after the episode ({duration_s} s)",
                        t + d
                    ),
                ));
            }
            if let Some(prev) = rig_events.last().map(|p: &RigEvent| p.t_s + p.duration_s) {
                if t < prev {
                    return Err(v.err(
                        format!("{k}.t_s"),
                        format!(
                            "{t} s starts before the previous rig event ends ({prev} s); events must be in time order and not overlap"
                        ),
                    ));
                }
            }
            rig_events.push(RigEvent {
                t_s: t,
                duration_s: d,
                translation_m: v.vec3(&format!("{k}.translation_m"), e.translation_m)?,
                rotation: v.rpy(&format!("{k}.rpy_deg"), e.rpy_deg)?,
            });
        }

        // Skeleton sensor.
        let s = &f.skeleton;
        let s_rate = v.rate("skeleton.rate_hz", s.rate_hz)?;
        let skeleton = SkeletonSpec {
            rate_hz: s_rate,
            latency_s: match s.latency_s {
                Some(l) => v.latency("skeleton.latency_s", l)?,
                None => 1.0 / s_rate,
            },
            noise_m: v.non_negative("skeleton.noise_m", s.noise_m)?,
            dropout_probability: v
                .probability("skeleton.dropout_probability", s.dropout_probability)?,
            untracked_probability: v
                .probability("skeleton.untracked_probability", s.untracked_probability)?,
        };

        // Person.
        let h = v.finite("person.height_m", f.person.height_m)?;
        if !(1.2..=2.2).contains(&h) {
            return Err(v.err("person.height_m", format!("{h} m is not in [1.2, 2.2]")));
        }
        if f.person.keyframes.is_empty() {
            return Err(v.err("person.keyframes", "needs at least one keyframe"));
        }
        let scale = h / REFERENCE_HEIGHT_M;
        let mut person_keyframes = Vec::with_capacity(f.person.keyframes.len());
        for (i, kf) in f.person.keyframes.iter().enumerate() {
            let k = format!("person.keyframes[{i}]");
            let t = v.time(&format!("{k}.t_s"), kf.t_s, duration_s)?;
            let px = v.finite(&format!("{k}.position_m[0]"), kf.position_m[0])?;
            let py = v.finite(&format!("{k}.position_m[1]"), kf.position_m[1])?;
            let heading = v.finite(&format!("{k}.heading_deg"), kf.heading_deg)?;
            let crouch = v.finite(&format!("{k}.crouch_m"), kf.crouch_m)?;
            if !(0.0..=0.5).contains(&crouch) {
                return Err(v.err(
                    format!("{k}.crouch_m"),
                    format!("{crouch} m is not in [0, 0.5]"),
                ));
            }
            let hand = |name: &str, given: Option<[f64; 3]>, rest: [f64; 3]| match given {
                Some(p) => v.vec3(&format!("{k}.{name}"), p),
                None => Ok(Vector3::from(rest) * scale),
            };
            person_keyframes.push(PersonKeyframe {
                t_s: t,
                position_m: Vector2::new(px, py),
                heading_rad: heading.to_radians(),
                left_hand_m: hand("left_hand_m", kf.left_hand_m, REST_LEFT_HAND)?,
                right_hand_m: hand("right_hand_m", kf.right_hand_m, REST_RIGHT_HAND)?,
                crouch_m: crouch,
            });
        }
        let times: Vec<f64> = person_keyframes.iter().map(|k| k.t_s).collect();
        v.increasing("person.keyframes", &times)?;

        // Target.
        let tf = &f.target;
        let target = match tf.mode {
            TargetMode::InHand => {
                if !tf.keyframes.is_empty() {
                    return Err(v.err(
                        "target.keyframes",
                        "given, but target.mode is \"in_hand\" (use mode = \"keyframes\")",
                    ));
                }
                let offset = v.vec3("target.offset_m", tf.offset_m)?;
                if offset.norm() > 0.3 {
                    return Err(v.err(
                        "target.offset_m",
                        format!(
                            "{:.3} m from the hand is not in the hand (≤ 0.3 m)",
                            offset.norm()
                        ),
                    ));
                }
                TargetSpec::InHand {
                    hand: tf.hand,
                    hand_T_target: Isometry3::from_parts(
                        offset.into(),
                        v.rpy("target.rpy_deg", tf.rpy_deg)?,
                    ),
                }
            }
            TargetMode::Keyframes => {
                if tf.keyframes.is_empty() {
                    return Err(v.err(
                        "target.keyframes",
                        "needs at least one keyframe when target.mode is \"keyframes\"",
                    ));
                }
                let mut kfs = Vec::with_capacity(tf.keyframes.len());
                for (i, kf) in tf.keyframes.iter().enumerate() {
                    let k = format!("target.keyframes[{i}]");
                    kfs.push(TargetKeyframe {
                        t_s: v.time(&format!("{k}.t_s"), kf.t_s, duration_s)?,
                        base_T_target: Isometry3::from_parts(
                            v.vec3(&format!("{k}.p_base_m"), kf.p_base_m)?.into(),
                            v.rpy(&format!("{k}.rpy_deg"), kf.rpy_deg)?,
                        ),
                    });
                }
                let times: Vec<f64> = kfs.iter().map(|k| k.t_s).collect();
                v.increasing("target.keyframes", &times)?;
                TargetSpec::Keyframes(kfs)
            }
        };

        // Occlusions.
        let mut occlusions = Vec::with_capacity(f.occlusions.len());
        for (i, o) in f.occlusions.iter().enumerate() {
            let k = format!("occlusions[{i}]");
            let t = v.time(&format!("{k}.t_s"), o.t_s, duration_s)?;
            let d = v.positive(&format!("{k}.duration_s"), o.duration_s)?;
            occlusions.push(Occlusion {
                t_s: t,
                duration_s: d,
                camera: o.camera,
            });
        }

        // Controller.
        let c = &f.controller;
        let controller = ControllerOverrides {
            safety_filter: c.safety_filter,
            protective_distance_m: c
                .protective_distance_m
                .map(|d| v.positive("controller.protective_distance_m", d))
                .transpose()?,
            max_flange_speed_m_s: c
                .max_flange_speed_m_s
                .map(|d| v.positive("controller.max_flange_speed_m_s", d))
                .transpose()?,
            fixed_calibration: c.fixed_calibration,
        };

        // Paths in the file are relative to its directory.
        let resolve = |p: String| match v.dir {
            Some(dir) if Path::new(&p).is_relative() => dir.join(&p).display().to_string(),
            _ => p,
        };
        let mut scenario = Self {
            name: f.name,
            description: f.description,
            duration_s,
            seed_default: f.seed_default,
            urdf: f.robot.urdf.map(resolve),
            robot_base: f.robot.base,
            robot_tip: f.robot.tip,
            package_dirs: f.robot.package_dirs.into_iter().map(resolve).collect(),
            q0_rad,
            joint_noise_rad,
            table_height_m,
            floor_height_m,
            boxes,
            rig,
            markers,
            rig_events,
            skeleton,
            person_height_m: h,
            person_keyframes,
            target,
            occlusions,
            controller,
            randomize: None,
        };
        if let (Some(table), Some(file)) = (randomize_table, randomize_file) {
            scenario.randomize = Some(randomize::validate(&table, file, &scenario, v)?);
        }
        Ok(scenario)
    }
}
