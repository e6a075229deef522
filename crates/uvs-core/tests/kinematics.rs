//! Robot model, forward kinematics and Jacobians, each against an independent truth:
//! published TX90 geometry, analytic chains, and central finite differences.

use nalgebra::{Matrix6xX, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use uvs_core::kinematics::{
    Kinematics, KinematicsError, smallest_singular_value, smallest_singular_value_gradient,
};
use uvs_core::robot::{Capsule, JointKind, MAX_CAPSULES_PER_MESH, Mesh, RobotError, RobotModel};
use uvs_core::so3;

fn random_q(model: &RobotModel, rng: &mut StdRng) -> Vec<f64> {
    model
        .lower_limits()
        .iter()
        .zip(model.upper_limits())
        .map(|(lo, hi)| {
            let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
            rng.random_range(lo..hi)
        })
        .collect()
}

#[test]
fn tx90_flange_at_zero_is_the_published_point() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    kin.forward(&model, &[0.0; 6]).expect("valid q");
    let p = kin.tip_pose().translation.vector;
    assert!((p - Vector3::new(0.05, 0.05, 1.428)).norm() < 1e-12, "{p}");
    assert!(kin.tip_pose().rotation.angle() < 1e-12);
    assert_eq!(model.dof(), 6);
    assert_eq!(
        model.links().last().map(|l| l.name.as_str()),
        Some("flange")
    );
    let names: Vec<&str> = model.joint_names().collect();
    assert_eq!(
        names,
        [
            "joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"
        ]
    );
}

#[test]
fn the_links_whose_height_never_changes_are_counted_from_the_axes() {
    // TX90: the base and the shoulder that J1 turns about the vertical.
    assert_eq!(RobotModel::tx90().height_fixed_links(), 2);
    // A world link and a fixed mounting joint, a vertical pan joint, a tilted mounting, a
    // vertical joint after a horizontal one: world, base, shoulder.
    let chain = |joints: &str| {
        let links: String = (0..5).map(|k| format!(r#"<link name="l{k}"/>"#)).collect();
        format!(r#"<robot name="r">{links}{joints}</robot>"#)
    };
    let joint = |k: usize, kind: &str, rpy: &str, axis: &str| {
        format!(
            r#"<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{}"/><origin xyz="0 0 0.1" rpy="{rpy}"/><axis xyz="{axis}"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>"#,
            k + 1
        )
    };
    let ur_like = chain(
        &[
            joint(0, "fixed", "0 0 0", "0 0 1"),
            joint(1, "revolute", "0 0 0.7", "0 0 1"),
            joint(2, "revolute", "0 0 0", "0 1 0"),
            joint(3, "revolute", "0 0 0", "0 0 1"),
        ]
        .concat(),
    );
    let model = RobotModel::from_urdf_str(&ur_like, "r.urdf", None, None).expect("valid");
    assert_eq!(model.height_fixed_links(), 3);
    // The link the first tilting joint (j2, about y) moves: a housing about that axis stands
    // on the table by construction, a tube off the axis does not.
    let housed = ur_like.replace(
        r#"<link name="l3"/>"#,
        r#"<link name="l3"><collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision><collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision></link>"#,
    );
    let model = RobotModel::from_urdf_str(&housed, "r.urdf", None, None).expect("valid");
    assert_eq!(model.table_exempt_capsules(), [true, false]);
    // The TX90: base and shoulder exempt, its upper arm (shoulder to elbow) not.
    let tx90 = RobotModel::tx90();
    let exempt = tx90.table_exempt_capsules();
    assert_eq!(exempt.len(), 7);
    assert_eq!(exempt.iter().filter(|e| **e).count(), 2);
    assert!(exempt[0] && exempt[1]);
    // A joint axis made vertical by its origin's rotation counts; one tilted by it does not.
    let turned = chain(
        &[
            joint(0, "revolute", "1.5707963267948966 0 0", "0 1 0"),
            joint(1, "revolute", "0.3 0 0", "0 0 1"),
            joint(2, "revolute", "0 0 0", "0 0 1"),
            joint(3, "revolute", "0 0 0", "0 0 1"),
        ]
        .concat(),
    );
    let model = RobotModel::from_urdf_str(&turned, "r.urdf", None, None).expect("valid");
    assert_eq!(model.height_fixed_links(), 2);
    // A lift first: nothing but the base keeps its height.
    let lift = chain(
        &[
            joint(0, "prismatic", "0 0 0", "0 0 1"),
            joint(1, "revolute", "0 0 0", "0 0 1"),
            joint(2, "revolute", "0 0 0", "0 1 0"),
            joint(3, "revolute", "0 0 0", "0 0 1"),
        ]
        .concat(),
    );
    let model = RobotModel::from_urdf_str(&lift, "r.urdf", None, None).expect("valid");
    assert_eq!(model.height_fixed_links(), 1);
}

#[test]
fn tx90_model_carries_the_published_limits_masses_and_capsules() {
    let model = RobotModel::tx90();
    let deg = |d: f64| d.to_radians();
    let expected = [
        (-180.0, 180.0, 400.0),
        (-130.0, 147.5, 400.0),
        (-145.0, 145.0, 430.0),
        (-270.0, 270.0, 540.0),
        (-115.0, 140.0, 475.0),
        (-270.0, 270.0, 760.0),
    ];
    for (k, (lo, hi, v)) in expected.iter().enumerate() {
        assert!((model.lower_limits()[k] - deg(*lo)).abs() < 1e-6);
        assert!((model.upper_limits()[k] - deg(*hi)).abs() < 1e-6);
        assert!((model.velocity_limits()[k] - deg(*v)).abs() < 1e-5);
    }
    let masses: Vec<f64> = model.links().iter().map(|l| l.mass).collect();
    assert_eq!(
        &masses[..7],
        &[10.73, 16.93, 12.99, 7.50, 4.54, 0.569, 0.031]
    );
    for link in &model.links()[..7] {
        assert_eq!(link.capsules.len(), 1, "link {}", link.name);
        // Positive-definite inertia of a solid body: principal moments obey the triangle rule.
        let eig = link.inertia.symmetric_eigenvalues();
        assert!(eig.iter().all(|v| *v > 0.0), "{}", link.name);
        let s: f64 = eig.iter().sum();
        assert!(eig.iter().all(|v| *v <= s - v + 1e-12), "{}", link.name);
    }
}

/// Whether `p` (base frame) lies inside one of `links`' capsules at the poses of `kin`.
fn covered(
    model: &RobotModel,
    kin: &Kinematics,
    links: &[usize],
    p: &nalgebra::Point3<f64>,
) -> bool {
    links.iter().any(|&l| {
        model.links()[l].capsules.iter().any(|c| {
            let pose = &kin.link_poses()[l];
            let a = pose * nalgebra::Point3::from(c.a);
            let b = pose * nalgebra::Point3::from(c.b);
            let ab = b - a;
            let t = ((p - a).dot(&ab) / ab.norm_squared().max(1e-18)).clamp(0.0, 1.0);
            (a + ab * t - p).norm() <= c.radius
        })
    })
}

#[test]
fn tx90_capsules_cover_the_kinematic_skeleton() {
    // The arm's skeleton is the polyline through the joint origins, base to flange: every point
    // along it (not only the origins, which are fixed in both links next to them) lies inside
    // the capsules of the link it is rigid in (the segment from origin i to origin i+1 belongs
    // to link i) or of the links next to it, at any configuration: the capsules leave no gap
    // along the arm.
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(7);
    let last = model.links().len() - 1;
    for _ in 0..200 {
        let q = random_q(&model, &mut rng);
        kin.forward(&model, &q).expect("valid q");
        for i in 0..last {
            let a = nalgebra::Point3::from(kin.link_poses()[i].translation.vector);
            let b = nalgebra::Point3::from(kin.link_poses()[i + 1].translation.vector);
            for k in 0..=20 {
                let p = a + (b - a) * (k as f64 / 20.0);
                assert!(
                    covered(&model, &kin, &[i.saturating_sub(1), i, i + 1], &p),
                    "a point {k}/20 of the way from the origin of {} to that of {} is not covered",
                    model.links()[i].name,
                    model.links()[i + 1].name
                );
            }
        }
    }
}

/// A collision element with an unusable size is refused with the link and the value, instead
/// of being skipped (a skipped link would be left out of every distance check).
#[test]
fn invalid_collision_geometry_is_an_error_naming_the_link() {
    let with_geometry = |geometry: &str| {
        MIXED.replace(
            r#"<link name="arm"/>"#,
            &format!(
                r#"<link name="arm"><collision><geometry>{geometry}</geometry></collision></link>"#
            ),
        )
    };
    assert!(
        RobotModel::from_urdf_str(
            &with_geometry(r#"<cylinder radius="0.05" length="0.3"/>"#),
            "cell.urdf",
            None,
            None
        )
        .is_ok()
    );
    for (geometry, says) in [
        (
            r#"<cylinder radius="-0.05" length="0.3"/>"#,
            "cylinder radius -0.05",
        ),
        (
            r#"<cylinder radius="NaN" length="0.3"/>"#,
            "cylinder radius NaN",
        ),
        (
            r#"<cylinder radius="0.05" length="-1"/>"#,
            "cylinder length -1",
        ),
        (r#"<sphere radius="0"/>"#, "sphere radius 0"),
        (r#"<sphere radius="inf"/>"#, "sphere radius inf"),
        (r#"<box size="0.1 -0.2 0.3"/>"#, "box size y -0.2"),
        (r#"<box size="0.1 0 0"/>"#, "no extent in two directions"),
    ] {
        let e = load_err(&with_geometry(geometry), None, None);
        assert!(
            matches!(&e, RobotError::BadGeometry { link, .. } if link == "arm"),
            "{geometry}: {e}"
        );
        assert!(e.to_string().contains(says), "{geometry}: {e}");
        assert!(e.to_string().starts_with("cell.urdf: "), "{e}");
    }
}

/// Distance from `p` to the capsule's segment, less its radius (≤ 0: inside).
fn capsule_gap(c: &Capsule, p: &Vector3<f64>) -> f64 {
    let ab = c.b - c.a;
    let t = if ab.norm_squared() > 0.0 {
        ((p - c.a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (c.a + ab * t)).norm() - c.radius
}

#[test]
fn the_enclosing_capsule_holds_every_point_and_fits_a_cylinder() {
    let mut rng = StdRng::seed_from_u64(5);
    for case in 0..300 {
        // Clouds of every shape: long, flat, round, a few points or many, anywhere.
        let n = rng.random_range(1..400);
        let scale = Vector3::new(
            rng.random_range(0.001..0.5),
            rng.random_range(0.001..0.5),
            rng.random_range(0.001..0.5),
        );
        let rot = UnitQuaternion::from_euler_angles(
            rng.random_range(-3.0..3.0),
            rng.random_range(-3.0..3.0),
            rng.random_range(-3.0..3.0),
        );
        let shift = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let points: Vec<Vector3<f64>> = (0..n)
            .map(|_| {
                let u = Vector3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                );
                rot * u.component_mul(&scale) + shift
            })
            .collect();
        let c = Capsule::enclosing(&points).expect("points");
        let worst = points
            .iter()
            .map(|p| capsule_gap(&c, p))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(worst <= 1e-9, "case {case}: a point {worst} m outside");
    }
    // The vertices of a cylinder (radius 0.05, length 0.4, along x): the capsule is the
    // cylinder's own axis and radius, its ends pulled in so that the rims still fit.
    let mut rim = Vec::new();
    for k in 0..64 {
        let a = k as f64 * std::f64::consts::TAU / 64.0;
        for x in [-0.2, 0.2] {
            rim.push(Vector3::new(x, 0.05 * a.cos(), 0.05 * a.sin()));
        }
    }
    let c = Capsule::enclosing(&rim).expect("points");
    assert!((c.radius - 0.05).abs() < 1e-9, "{c:?}");
    assert!(
        (c.a.x.abs() - 0.2).abs() < 1e-9 && (c.b.x.abs() - 0.2).abs() < 1e-9,
        "{c:?}"
    );
    assert!(Capsule::enclosing(&[]).is_none());
    assert!(Capsule::enclosing(&[Vector3::new(f64::NAN, 0.0, 0.0)]).is_none());
}

#[test]
fn collision_meshes_become_capsules_around_their_placed_vertices() {
    let urdf = MIXED.replace(
        r#"<link name="arm"/>"#,
        r#"<link name="arm"><collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><mesh filename="package://cell/arm.stl" scale="2 2 2"/></geometry></collision><collision><geometry><mesh filename="arm.dae"/></geometry></collision></link>"#,
    );
    // A box of 0.1 × 0.1 × 0.3 m in the mesh's own frame: doubled by the scale, lifted 0.1 m.
    let corners: Vec<Vector3<f64>> = (0..8)
        .map(|k| {
            Vector3::new(
                if k & 1 == 0 { -0.05 } else { 0.05 },
                if k & 2 == 0 { -0.05 } else { 0.05 },
                if k & 4 == 0 { -0.15 } else { 0.15 },
            )
        })
        .collect();
    let mut asked = Vec::new();
    let model = RobotModel::from_urdf_str_with_meshes(&urdf, "cell.urdf", None, None, &mut |f| {
        asked.push(f.to_string());
        // A bare point cloud (no triangles): one capsule round every vertex.
        Ok(f.ends_with(".stl").then(|| Mesh {
            vertices: corners.clone(),
            triangles: Vec::new(),
        }))
    })
    .expect("valid");
    assert_eq!(asked, ["package://cell/arm.stl", "arm.dae"]);
    let arm = model.links().iter().find(|l| l.name == "arm").expect("arm");
    assert_eq!(
        (arm.capsules.len(), arm.mesh_capsules, arm.skipped_meshes),
        (1, 1, 1)
    );
    let c = &arm.capsules[0];
    for p in &corners {
        let placed = p * 2.0 + Vector3::new(0.0, 0.0, 0.1);
        assert!(capsule_gap(c, &placed) <= 1e-9, "{placed:?} outside {c:?}");
    }
    // Along z, as wide as the doubled box's half diagonal across.
    assert!(
        (c.radius - (0.1f64 * 0.1 * 2.0).sqrt()).abs() < 1e-9,
        "{c:?}"
    );
    // Without a mesh source the meshes are skipped; a source's error names link and file.
    let plain = RobotModel::from_urdf_str(&urdf, "cell.urdf", None, None).expect("valid");
    let arm = plain.links().iter().find(|l| l.name == "arm").expect("arm");
    assert_eq!((arm.capsules.len(), arm.skipped_meshes), (0, 2));
    let e = RobotModel::from_urdf_str_with_meshes(&urdf, "cell.urdf", None, None, &mut |_| {
        Err("not found".into())
    })
    .expect_err("refused");
    assert!(
        matches!(&e, RobotError::BadGeometry { link, .. } if link == "arm")
            && e.to_string().contains("package://cell/arm.stl")
            && e.to_string().contains("not found"),
        "{e}"
    );
}

/// The 8 corners and 12 triangles of a box (centre, half extents), appended to a mesh.
fn push_box(mesh: &mut Mesh, centre: Vector3<f64>, half: Vector3<f64>) {
    let base = mesh.vertices.len();
    for k in 0..8 {
        let s = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
        mesh.vertices
            .push(centre + Vector3::new(s(1) * half.x, s(2) * half.y, s(4) * half.z));
    }
    // Two triangles per face: the faces x = ±, y = ±, z = ±.
    let faces = [
        [0, 2, 6, 4],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 3, 7, 6],
        [0, 1, 3, 2],
        [4, 5, 7, 6],
    ];
    for f in faces {
        mesh.triangles.push([base + f[0], base + f[1], base + f[2]]);
        mesh.triangles.push([base + f[0], base + f[2], base + f[3]]);
    }
}

fn in_capsule(c: &Capsule, p: &Vector3<f64>) -> bool {
    capsule_gap(c, p) <= 1e-9
}

#[test]
fn a_mesh_gets_capsules_that_hold_every_triangle() {
    // A link as arms are built: a housing across each end (about the joint axes, y) and a thin
    // tube between.
    let mut mesh = Mesh::default();
    push_box(
        &mut mesh,
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(0.07, 0.12, 0.07),
    );
    push_box(
        &mut mesh,
        Vector3::new(0.0, 0.0, 0.4),
        Vector3::new(0.06, 0.10, 0.06),
    );
    push_box(
        &mut mesh,
        Vector3::new(0.0, 0.0, 0.2),
        Vector3::new(0.03, 0.03, 0.15),
    );
    let one = Capsule::enclosing(&mesh.vertices).expect("points");
    let fitted = Capsule::fit_mesh(&mesh.vertices, &mesh.triangles, MAX_CAPSULES_PER_MESH)
        .expect("a valid mesh");
    assert!(fitted.len() > 1, "{fitted:?}");
    let volume = |c: &Capsule| {
        std::f64::consts::PI * c.radius.powi(2) * ((c.b - c.a).norm() + 4.0 / 3.0 * c.radius)
    };
    let total: f64 = fitted.iter().map(volume).sum();
    assert!(
        total < 0.85 * volume(&one),
        "fitted {total:.5} m³, one capsule {:.5} m³",
        volume(&one)
    );
    // Every point of every triangle is in some capsule (points sampled on each triangle, its
    // corners and edges included).
    let mut rng = StdRng::seed_from_u64(7);
    for (k, tri) in mesh.triangles.iter().enumerate() {
        let corners = tri.map(|i| mesh.vertices[i]);
        for n in 0..400 {
            let (u, v): (f64, f64) = match n {
                0 => (0.0, 0.0),
                1 => (1.0, 0.0),
                2 => (0.0, 1.0),
                3..=50 => (rng.random_range(0.0..1.0), 0.0),
                _ => (rng.random_range(0.0..1.0), rng.random_range(0.0..1.0)),
            };
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            let p = corners[0] + (corners[1] - corners[0]) * u + (corners[2] - corners[0]) * v;
            assert!(
                fitted.iter().any(|c| in_capsule(c, &p)),
                "triangle {k}: {p:?} outside every capsule"
            );
        }
    }
    // One capsule asked for, or no triangles: the enclosing capsule.
    assert_eq!(
        Capsule::fit_mesh(&mesh.vertices, &mesh.triangles, 1),
        Some(vec![one])
    );
    assert_eq!(Capsule::fit_mesh(&mesh.vertices, &[], 3), Some(vec![one]));
    // A triangle naming a vertex that is not there is refused.
    assert_eq!(Capsule::fit_mesh(&mesh.vertices, &[[0, 1, 99]], 3), None);
}

/// Central-difference Jacobian of a point fixed to `link`, through the configuration space.
fn finite_difference_jacobian(
    model: &RobotModel,
    q: &[f64],
    link: usize,
    p_link: &Vector3<f64>,
) -> Matrix6xX<f64> {
    let h = 1e-6;
    let mut kin = Kinematics::new(model);
    let mut out = Matrix6xX::zeros(model.dof());
    for k in 0..model.dof() {
        let mut qp = q.to_vec();
        let mut qm = q.to_vec();
        qp[k] += h;
        qm[k] -= h;
        kin.forward(model, &qp).expect("valid q");
        let tp = kin.link_poses()[link];
        kin.forward(model, &qm).expect("valid q");
        let tm = kin.link_poses()[link];
        let v = ((tp * nalgebra::Point3::from(*p_link)) - (tm * nalgebra::Point3::from(*p_link)))
            / (2.0 * h);
        let w = so3::rotation_error(&tp.rotation, &tm.rotation) / (2.0 * h);
        out.fixed_view_mut::<3, 1>(0, k).copy_from(&v);
        out.fixed_view_mut::<3, 1>(3, k).copy_from(&w);
    }
    out
}

#[test]
fn tip_jacobian_equals_finite_differences_at_1000_configurations() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(1);
    let tol = f64::EPSILON.sqrt();
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let q = random_q(&model, &mut rng);
        kin.forward(&model, &q).expect("valid q");
        let j = kin.tip_jacobian(&model).clone();
        let fd = finite_difference_jacobian(&model, &q, model.tip_index(), &Vector3::zeros());
        let err = (j - fd).abs().max();
        worst = worst.max(err);
        assert!(err < tol, "q = {q:?}: |J - FD| = {err:e}");
    }
    eprintln!("worst |J - FD| over 1000 configurations: {worst:e} (tolerance {tol:e})");
}

#[test]
fn point_jacobian_of_any_link_point_equals_finite_differences() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(2);
    let mut out = Matrix6xX::zeros(model.dof());
    for _ in 0..300 {
        let q = random_q(&model, &mut rng);
        let link = rng.random_range(0..model.links().len());
        let p = Vector3::new(
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
        );
        kin.forward(&model, &q).expect("valid q");
        kin.point_jacobian(&model, link, &p, &mut out)
            .expect("valid link");
        let fd = finite_difference_jacobian(&model, &q, link, &p);
        let err = (&out - fd).abs().max();
        assert!(err < f64::EPSILON.sqrt(), "link {link}: {err:e}");
        // Joints below the link do not move it.
        for k in link..model.dof() {
            assert!(out.column(k).norm() == 0.0, "link {link} column {k}");
        }
    }
    assert_eq!(
        kin.point_jacobian(&model, 99, &Vector3::zeros(), &mut out),
        Err(KinematicsError::NoSuchLink {
            index: 99,
            links: 8
        })
    );
}

#[test]
fn jacobian_times_qdot_is_the_tip_velocity() {
    // v = J q̇ along a random direction, against the motion of the tip over a small time step.
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..200 {
        let q = random_q(&model, &mut rng);
        let qdot: Vec<f64> = (0..6).map(|_| rng.random_range(-1.0..1.0)).collect();
        kin.forward(&model, &q).expect("valid q");
        let twist = kin.tip_jacobian(&model) * nalgebra::DVector::from_column_slice(&qdot);
        let h = 1e-6;
        let step = |s: f64| -> Vec<f64> { q.iter().zip(&qdot).map(|(a, b)| a + s * b).collect() };
        kin.forward(&model, &step(h)).expect("valid q");
        let tp = *kin.tip_pose();
        kin.forward(&model, &step(-h)).expect("valid q");
        let tm = *kin.tip_pose();
        let v = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
        let w = so3::rotation_error(&tp.rotation, &tm.rotation) / (2.0 * h);
        assert!((twist.fixed_rows::<3>(0) - v).norm() < 1e-7);
        assert!((twist.fixed_rows::<3>(3) - w).norm() < 1e-7);
    }
}

#[test]
fn forward_rejects_bad_configurations() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    assert_eq!(
        kin.forward(&model, &[0.0; 5]),
        Err(KinematicsError::WrongLength {
            got: 5,
            expected: 6
        })
    );
    let err = kin.forward(&model, &[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]);
    assert!(matches!(
        err,
        Err(KinematicsError::NonFinite { index: 2, .. })
    ));
    let err = kin.forward(&model, &[0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0]);
    assert!(matches!(
        err,
        Err(KinematicsError::NonFinite { index: 3, .. })
    ));
}

/// A small chain with every supported joint type: a prismatic lift, a continuous turntable, a
/// fixed bracket and a revolute arm with a rotated origin and a non-unit axis.
const MIXED: &str = r#"<?xml version="1.0"?>
<robot name="mixed">
  <link name="world"/>
  <link name="carriage"/>
  <link name="turntable"/>
  <link name="bracket"/>
  <link name="arm"/>
  <link name="tool"/>
  <joint name="lift" type="prismatic">
    <parent link="world"/><child link="carriage"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0"/><axis xyz="0 0 2"/>
    <limit lower="0" upper="0.5" velocity="0.3" effort="100"/>
  </joint>
  <joint name="turn" type="continuous">
    <parent link="carriage"/><child link="turntable"/>
    <axis xyz="0 0 1"/><limit velocity="1" effort="10"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="turntable"/><child link="bracket"/>
    <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="swing" type="revolute">
    <parent link="bracket"/><child link="arm"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="5"/>
  </joint>
  <joint name="tip" type="fixed">
    <parent link="arm"/><child link="tool"/><origin xyz="0.25 0 0"/>
  </joint>
</robot>"#;

#[test]
fn loader_handles_prismatic_continuous_and_fixed_joints() {
    let model = RobotModel::from_urdf_str(MIXED, "mixed.urdf", None, None).expect("loads");
    assert_eq!(model.dof(), 3);
    let kinds: Vec<JointKind> = model.joints().iter().map(|j| j.kind).collect();
    use JointKind::*;
    assert_eq!(kinds, [Prismatic, Revolute, Fixed, Revolute, Fixed]);
    assert_eq!(model.lower_limits()[1], f64::NEG_INFINITY);
    assert_eq!(model.upper_limits()[1], f64::INFINITY);
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(4);
    for _ in 0..100 {
        let (z, yaw, swing) = (
            rng.random_range(0.0..0.5),
            rng.random_range(-6.0..6.0),
            rng.random_range(-1.0..1.0),
        );
        kin.forward(&model, &[z, yaw, swing]).expect("valid q");
        // Analytic: the bracket sits 0.3 m out along the turntable's x; the arm frame is the
        // bracket frame rotated +90° about z then +90° about x, so it swings in a vertical plane
        // containing the radial direction; the tool is 0.25 m along the arm's x.
        let radial = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
        let tangential = Vector3::new(-yaw.sin(), yaw.cos(), 0.0);
        let bracket = Vector3::new(0.1, 0.0, 0.2 + z) + 0.3 * radial;
        let tool = bracket + 0.25 * (swing.cos() * tangential + swing.sin() * Vector3::z());
        assert!((kin.tip_pose().translation.vector - tool).norm() < 1e-12);
        let expected_rot = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
            * UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2)
            * UnitQuaternion::from_euler_angles(std::f64::consts::FRAC_PI_2, 0.0, 0.0)
            * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), swing);
        assert!(kin.tip_pose().rotation.angle_to(&expected_rot) < 1e-12);
        let fd = finite_difference_jacobian(
            &model,
            &[z, yaw, swing],
            model.tip_index(),
            &Vector3::zeros(),
        );
        assert!((kin.tip_jacobian(&model) - fd).abs().max() < 1e-7);
    }
    // A sub-chain between named links.
    let sub = RobotModel::from_urdf_str(MIXED, "mixed.urdf", Some("turntable"), Some("arm"))
        .expect("sub-chain loads");
    assert_eq!(sub.dof(), 1);
    assert_eq!(
        sub.links().first().map(|l| l.name.as_str()),
        Some("turntable")
    );
}

fn with_joint(original: &str, replacement: &str) -> String {
    MIXED.replace(original, replacement)
}

fn load_err(xml: &str, base: Option<&str>, tip: Option<&str>) -> RobotError {
    RobotModel::from_urdf_str(xml, "cell.urdf", base, tip).expect_err("must be refused")
}

#[test]
fn loader_errors_name_the_file_and_the_joint_or_link() {
    let e = load_err("<robot name='x'><link name='a'/>", None, None);
    assert!(matches!(e, RobotError::Parse { .. }), "{e}");
    assert!(e.to_string().starts_with("cell.urdf: "), "{e}");

    let e = load_err(MIXED, None, Some("gripper"));
    assert!(
        matches!(&e, RobotError::NoSuchLink { link, .. } if link == "gripper"),
        "{e}"
    );
    assert!(e.to_string().contains("cell.urdf") && e.to_string().contains("gripper"));

    let e = load_err(MIXED, Some("arm"), Some("carriage"));
    assert!(matches!(e, RobotError::TipNotReachable { .. }), "{e}");
    assert!(e.to_string().contains("'carriage'") && e.to_string().contains("'arm'"));

    let branching = MIXED.replace(
        "</robot>",
        r#"<link name="camera"/><joint name="cam_mount" type="fixed"><parent link="turntable"/><child link="camera"/></joint></robot>"#,
    );
    let e = load_err(&branching, None, None);
    assert!(
        matches!(&e, RobotError::AmbiguousTip { link, candidates, .. }
        if link == "turntable" && candidates.contains("camera") && candidates.contains("tool")),
        "{e}"
    );
    // Choosing the tip resolves it.
    assert!(RobotModel::from_urdf_str(&branching, "cell.urdf", None, Some("tool")).is_ok());

    let e = load_err(
        &with_joint(r#"<axis xyz="0 0 2"/>"#, r#"<axis xyz="0 0 0"/>"#),
        None,
        None,
    );
    assert!(
        matches!(&e, RobotError::BadAxis { joint, .. } if joint == "lift"),
        "{e}"
    );
    let e = load_err(
        &with_joint(r#"<axis xyz="0 0 2"/>"#, r#"<axis xyz="0 NaN 1"/>"#),
        None,
        None,
    );
    assert!(
        matches!(&e, RobotError::BadAxis { joint, .. } if joint == "lift"),
        "{e}"
    );

    let e = load_err(
        &with_joint(r#"lower="-1" upper="1""#, r#"lower="1" upper="-1""#),
        None,
        None,
    );
    assert!(
        matches!(&e, RobotError::BadLimits { joint, .. } if joint == "swing"),
        "{e}"
    );
    assert!(e.to_string().contains("lower 1 > upper -1"), "{e}");

    let e = load_err(
        &with_joint(r#"type="continuous""#, r#"type="floating""#),
        None,
        None,
    );
    assert!(
        matches!(&e, RobotError::UnsupportedJoint { joint, .. } if joint == "turn"),
        "{e}"
    );

    let e = load_err(MIXED, Some("arm"), Some("tool"));
    assert!(matches!(e, RobotError::NoMovingJoint { .. }), "{e}");

    let two_roots = MIXED.replace("</robot>", r#"<link name="floor"/></robot>"#);
    let e = load_err(&two_roots, None, None);
    assert!(
        matches!(&e, RobotError::AmbiguousBase { roots, .. } if roots.contains("floor")),
        "{e}"
    );
    // With a tip, the base is the root above it.
    let m = RobotModel::from_urdf_str(&two_roots, "cell.urdf", None, Some("tool")).expect("loads");
    assert_eq!(m.links()[0].name, "world");
}

/// σ_min of the tip Jacobian at `q`, from nalgebra's SVD (independent of the 6 × 6 route).
fn sigma_min_svd(model: &RobotModel, q: &[f64]) -> f64 {
    let mut kin = Kinematics::new(model);
    kin.forward(model, q).expect("valid q");
    let j = kin.tip_jacobian(model).clone();
    j.svd(false, false)
        .singular_values
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_smallest_singular_value_and_its_gradient_match_svd_and_finite_differences() {
    // The TX90, and a 7-joint arm with a prismatic joint in the middle.
    let links: String = (0..8).map(|k| format!(r#"<link name="l{k}"/>"#)).collect();
    let joints: String = [
        ("revolute", "0 0 0.3", "0 0 1"),
        ("revolute", "0.1 0 0.2", "0 1 0"),
        ("prismatic", "0 0 0.3", "0 0 1"),
        ("revolute", "0 0.05 0.3", "0 1 0"),
        ("revolute", "0.2 0 0", "1 0 0"),
        ("revolute", "0.1 0 0", "0 1 0"),
        ("revolute", "0.08 0 0", "1 0 0"),
    ]
    .iter()
    .enumerate()
    .map(|(k, (kind, xyz, axis))| {
        format!(
            r#"<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{}"/><origin xyz="{xyz}"/><axis xyz="{axis}"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>"#,
            k + 1
        )
    })
    .collect();
    let seven = RobotModel::from_urdf_str(
        &format!(r#"<robot name="seven">{links}{joints}</robot>"#),
        "seven.urdf",
        None,
        None,
    )
    .expect("valid");
    let mut rng = StdRng::seed_from_u64(3);
    for model in [RobotModel::tx90(), seven] {
        let n = model.dof();
        let mut kin = Kinematics::new(&model);
        let (mut v, mut grad) = (vec![0.0; n], vec![0.0; n]);
        for _ in 0..50 {
            let q: Vec<f64> = (0..n).map(|_| rng.random_range(-1.5..1.5)).collect();
            kin.forward(&model, &q).expect("valid q");
            let jac = kin.tip_jacobian(&model).clone();
            let (sigma, u) = smallest_singular_value(&jac).expect("6 x n, finite");
            let svd = sigma_min_svd(&model, &q);
            assert!((sigma - svd).abs() < 1e-9, "{sigma} vs svd {svd}");
            smallest_singular_value_gradient(&jac, sigma, &u, &mut v, &mut grad);
            for k in 0..n {
                let h = 1e-6;
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[k] += h;
                qm[k] -= h;
                let fd = (sigma_min_svd(&model, &qp) - sigma_min_svd(&model, &qm)) / (2.0 * h);
                assert!(
                    (grad[k] - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                    "{}: dσ/dq{k} {} vs finite difference {fd} at {q:?}",
                    model.name(),
                    grad[k]
                );
            }
        }
    }
    // The TX90 stretched (q3 = 0) is singular; fewer than 6 joints has no σ of J·Jᵀ.
    let tx90 = RobotModel::tx90();
    let mut kin = Kinematics::new(&tx90);
    kin.forward(&tx90, &[0.0, 0.3, 0.0, 0.0, 0.8, 0.0])
        .expect("valid");
    let (sigma, _) = smallest_singular_value(kin.tip_jacobian(&tx90)).expect("6 x 6");
    assert!(sigma < 1e-6, "{sigma}");
    assert!(smallest_singular_value(&Matrix6xX::zeros(5)).is_none());
}
