//! The QP safety filter against independent truths: the identity when nothing binds, the closed
//! form projection onto one half-space, the KKT conditions of random QPs, finite differences of
//! the distance query, and closed loops on the kinematic TX90 (dt = 1 ms, q integrates the
//! filtered command exactly).
//!
//! The binary counts the allocations of the thread that asks (a thread-local flag in a global
//! allocator), so the allocation test can run beside the others.

#![allow(unsafe_code)]

use nalgebra::{DMatrix, DVector, Unit, Vector3, Vector6};
use rand::{Rng, SeedableRng, rngs::StdRng};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use uvs_core::distance::{
    DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape, PairDistance, PairOther,
};
use uvs_core::ik::{IkSettings, IkSolver};
use uvs_core::kinematics::{Kinematics, smallest_singular_value, transform_point};
use uvs_core::robot::{Capsule, RobotModel};
use uvs_core::safety::{
    ColumnMargin, DamperDistances, FilterInput, FilterReport, FilterStatus, JointMargin,
    MeasuredJoints, QpSolver, SafeStopReason, SafetyError, SafetyFilter, SafetyFilterConfig,
    SafetyFilterKind, SingularMargin, static_obstacles,
};
use uvs_core::so3;

// ---------------------------------------------------------------------------------------------
// Allocation counting (only the thread that enabled it is counted).

struct Counting;

thread_local! {
    static COUNT: Cell<Option<usize>> = const { Cell::new(None) };
}

fn bump() {
    let _ = COUNT.try_with(|c| {
        if let Some(n) = c.get() {
            c.set(Some(n + 1));
        }
    });
}

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_in<R>(f: impl FnOnce() -> R) -> (R, usize) {
    COUNT.with(|c| c.set(Some(0)));
    let r = f();
    let n = COUNT.with(|c| c.replace(None)).unwrap_or(0);
    (r, n)
}

// ---------------------------------------------------------------------------------------------
// Helpers.

const DT: f64 = 1e-3;

fn tx90() -> (RobotModel, Kinematics) {
    let model = RobotModel::tx90();
    let kin = Kinematics::new(&model);
    (model, kin)
}

/// A configuration well inside the limits, elbow bent, wrist not singular.
const Q_MID: [f64; 6] = [0.2, 0.3, 1.4, 0.3, 0.9, -0.2];

fn random_q(model: &RobotModel, rng: &mut StdRng, margin: f64) -> Vec<f64> {
    model
        .lower_limits()
        .iter()
        .zip(model.upper_limits())
        .map(|(lo, hi)| rng.random_range(lo + margin..hi - margin))
        .collect()
}

fn random_unit(rng: &mut StdRng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

fn static_obstacle() -> Obstacle {
    // Only the kind matters to the filter; the shape is whatever produced the pair.
    Obstacle {
        shape: ObstacleShape::Capsule(Capsule {
            a: Vector3::zeros(),
            b: Vector3::zeros(),
            radius: 0.0,
        }),
        kind: ObstacleKind::Static,
    }
}

fn human_obstacle() -> Obstacle {
    Obstacle {
        kind: ObstacleKind::Human,
        ..static_obstacle()
    }
}

/// A synthetic pair: a point fixed to `link` (given in its frame), a normal and a distance.
fn synthetic_pair(
    kin: &Kinematics,
    link: usize,
    p_link: Vector3<f64>,
    normal: Vector3<f64>,
    distance_m: f64,
    other: usize,
) -> PairDistance {
    let p_robot = transform_point(&kin.link_poses()[link], &p_link);
    PairDistance {
        link,
        other: PairOther::Obstacle(other),
        distance_m,
        p_robot,
        p_other: p_robot - normal * distance_m,
        normal,
    }
}

/// The damper row `nᵀJ_p` (m/rad), computed here from the point Jacobian.
fn gradient(model: &RobotModel, kin: &Kinematics, pair: &PairDistance) -> DVector<f64> {
    let mut jac = nalgebra::Matrix6xX::zeros(model.dof());
    let jac_at = |link: usize, p: &Vector3<f64>, jac: &mut nalgebra::Matrix6xX<f64>| {
        let p_link = kin.link_poses()[link].inverse_transform_point(&(*p).into());
        kin.point_jacobian(model, link, &p_link.coords, jac)
            .expect("valid link");
    };
    jac_at(pair.link, &pair.p_robot, &mut jac);
    let mut a = DVector::from_fn(model.dof(), |j, _| {
        pair.normal.dot(&jac.fixed_view::<3, 1>(0, j))
    });
    if let PairOther::Link(other) = pair.other {
        jac_at(other, &pair.p_other, &mut jac);
        for j in 0..model.dof() {
            a[j] -= pair.normal.dot(&jac.fixed_view::<3, 1>(0, j));
        }
    }
    a
}

/// The damper bound of the issue: `−ξ (d − d_s)/(d_i − d_s)` (m/s).
fn damper_bound(cfg: &SafetyFilterConfig, d_s: f64, d_i: f64, d: f64) -> f64 {
    -cfg.damper_gain_mps * (d - d_s) / (d_i - d_s)
}

fn run(
    filter: &mut SafetyFilter,
    model: &RobotModel,
    kin: &Kinematics,
    input: &FilterInput<'_>,
    out: &mut [f64],
) -> FilterReport {
    filter
        .filter(model, kin, input, static_obstacles, out)
        .expect("valid input")
}

fn assert_within_limits(model: &RobotModel, q: &[f64], prev: &[f64], out: &[f64], a_max: f64) {
    for j in 0..model.dof() {
        assert!(out[j].is_finite(), "joint {j}: {}", out[j]);
        assert!(
            out[j].abs() <= model.velocity_limits()[j],
            "joint {j}: velocity {} over {}",
            out[j],
            model.velocity_limits()[j]
        );
        assert!(
            (out[j] - prev[j]).abs() <= a_max * DT * (1.0 + 1e-9) + 1e-12,
            "joint {j}: acceleration {} over {a_max}",
            (out[j] - prev[j]) / DT
        );
        let next = q[j] + out[j] * DT;
        assert!(
            next <= model.upper_limits()[j] + 1e-12 && next >= model.lower_limits()[j] - 1e-12,
            "joint {j}: {next} leaves its limits"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The QP as a function.

#[test]
fn without_active_constraints_the_output_is_the_desired_command() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let cfg = SafetyFilterConfig::default();
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let mut rng = StdRng::seed_from_u64(11);
    let obstacles = [static_obstacle()];
    let mut out = [0.0; 6];
    for case in 0..200 {
        let prev: Vec<f64> = (0..6).map(|_| rng.random_range(-1.0..1.0)).collect();
        // Within the acceleration bound of the previous command.
        let des: Vec<f64> = prev
            .iter()
            .map(|p| p + rng.random_range(-0.009..0.009))
            .collect();
        // Case 0..100: no pair at all or far pairs; 100..200: a close pair moving away.
        let pairs: Vec<PairDistance> = if case < 100 {
            (0..case % 3)
                .map(|_| synthetic_pair(&kin, 4, Vector3::zeros(), random_unit(&mut rng), 0.5, 0))
                .collect()
        } else {
            let probe = synthetic_pair(&kin, 5, Vector3::zeros(), Vector3::z(), 0.1, 0);
            let a = gradient(&model, &kin, &probe);
            let rate: f64 = a.iter().zip(&des).map(|(a, d)| a * d).sum();
            // Point the normal so that the pair separates: the damper is present, not binding.
            let n = if rate >= 0.0 { 1.0 } else { -1.0 };
            vec![synthetic_pair(
                &kin,
                5,
                Vector3::zeros(),
                Vector3::z() * n,
                0.1,
                0,
            )]
        };
        let input = FilterInput {
            q: &Q_MID,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &pairs,
            obstacles: &obstacles,
            dt: DT,
        };
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(report.status, FilterStatus::Passed, "case {case}");
        assert_eq!(report.active_dampers, usize::from(case >= 100));
        for j in 0..6 {
            assert!((out[j] - des[j]).abs() <= 1e-9, "case {case} joint {j}");
        }
        assert_eq!(report.correction_norm, 0.0);
    }
}

/// A config whose joint box is wide (a_max·dt = 10 rad/s), so that only the dampers bind.
fn wide_box() -> SafetyFilterConfig {
    SafetyFilterConfig {
        joint_acceleration_limit_radps2: 1e4,
        ..SafetyFilterConfig::default()
    }
}

/// A random configuration and a pair of a point on one of links 2–6 with an obstacle at
/// `d_s − 0.03 … d_i`, along a random normal, with its damper row `a`; `None` when the row is
/// too weak to act on (the joints barely move the point along the normal).
fn random_close_pair(
    rng: &mut StdRng,
    model: &RobotModel,
    kin: &mut Kinematics,
    d_s: f64,
    d_i: f64,
) -> Option<(Vec<f64>, PairDistance, DVector<f64>)> {
    let q = random_q(model, rng, 0.5);
    kin.forward(model, &q).expect("valid");
    let link = rng.random_range(2..=6);
    let p_link = Vector3::new(
        rng.random_range(-0.1..0.1),
        rng.random_range(-0.1..0.1),
        rng.random_range(-0.1..0.2),
    );
    let d = rng.random_range(d_s - 0.03..d_i);
    let pair = synthetic_pair(kin, link, p_link, random_unit(rng), d, 0);
    let a = gradient(model, kin, &pair);
    (a.norm() >= 0.05).then_some((q, pair, a))
}

/// A desired command towards the obstacle that violates `aᵀq̇ ≥ b`, and its closed-form
/// projection onto that half-space; `None` when either is near a velocity limit (the box would
/// bind too) or the command happens to meet the bound.
fn violating_command(
    rng: &mut StdRng,
    model: &RobotModel,
    a: &DVector<f64>,
    b: f64,
) -> Option<(DVector<f64>, DVector<f64>)> {
    let des = DVector::from_fn(6, |_, _| rng.random_range(-0.5..0.5)) - a * 1.5 / a.norm();
    if a.dot(&des) >= b {
        return None;
    }
    let expected = &des + a * ((b - a.dot(&des)) / a.norm_squared());
    let vmax = model.velocity_limits();
    let near_limit =
        (0..6).any(|j| expected[j].abs() > 0.9 * vmax[j] || des[j].abs() > 0.9 * vmax[j]);
    (!near_limit).then_some((des, expected))
}

#[test]
fn a_single_damper_projects_onto_its_half_space() {
    let (model, mut kin) = tx90();
    let cfg = wide_box();
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let obstacles = [static_obstacle()];
    let (d_s, d_i) = (
        cfg.static_obstacle.security_m,
        cfg.static_obstacle.influence_m,
    );
    let mut rng = StdRng::seed_from_u64(12);
    let mut out = [0.0; 6];
    let mut checked = 0;
    while checked < 50 {
        let Some((q, pair, a)) = random_close_pair(&mut rng, &model, &mut kin, d_s, d_i) else {
            continue;
        };
        let d = pair.distance_m;
        let b = damper_bound(&cfg, d_s, d_i, d);
        let Some((des, expected)) = violating_command(&mut rng, &model, &a, b) else {
            continue;
        };
        let prev = [0.0; 6];
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: des.as_slice(),
            pairs: std::slice::from_ref(&pair),
            obstacles: &obstacles,
            dt: DT,
        };
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(report.status, FilterStatus::Filtered);
        assert_eq!(report.active_dampers, 1);
        assert!(report.iterations > 0);
        assert!(
            report.active_set && report.clarabel_solves == 0,
            "{report:?}"
        );
        for j in 0..6 {
            assert!(
                (out[j] - expected[j]).abs() < 1e-9,
                "joint {j}: {} vs {}",
                out[j],
                expected[j]
            );
        }
        assert!((report.correction_norm - (&expected - &des).norm()).abs() < 1e-9);
        checked += 1;
    }
}

/// Speed and separation: a person coming closer raises a damper's bound by their approach
/// speed (the arm gives way), one walking away does not lower it (the arm may approach no
/// faster than it may approach a person standing still). The output is the closed-form
/// projection onto the half-space of that bound.
#[test]
fn a_person_walking_away_does_not_let_the_arm_approach_faster() {
    let (model, mut kin) = tx90();
    let cfg = wide_box();
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let obstacles = [human_obstacle()];
    let (d_s, d_i) = (cfg.human.security_m, cfg.human.influence_m);
    let mut rng = StdRng::seed_from_u64(13);
    let mut out = [0.0; 6];
    let mut checked = [0usize; 2];
    while checked.iter().any(|c| *c < 20) {
        let Some((q, pair, a)) = random_close_pair(&mut rng, &model, &mut kin, d_s, d_i) else {
            continue;
        };
        let (d, normal) = (pair.distance_m, pair.normal);
        // Walking away at 1 m/s (case 0) or coming closer at 0.2 m/s (case 1).
        let case = usize::from(checked[0] >= 20);
        let (v, b) = if case == 0 {
            (-normal, damper_bound(&cfg, d_s, d_i, d))
        } else {
            (normal * 0.2, damper_bound(&cfg, d_s, d_i, d) + 0.2)
        };
        let Some((des, expected)) = violating_command(&mut rng, &model, &a, b) else {
            continue;
        };
        let prev = [0.0; 6];
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: des.as_slice(),
            pairs: std::slice::from_ref(&pair),
            obstacles: &obstacles,
            dt: DT,
        };
        let report = filter
            .filter(&model, &kin, &input, |_| v, &mut out)
            .expect("valid input");
        assert_eq!(report.status, FilterStatus::Filtered, "{report:?}");
        for j in 0..6 {
            assert!(
                (out[j] - expected[j]).abs() < 1e-9,
                "case {case}, joint {j}: {} vs {}",
                out[j],
                expected[j]
            );
        }
        checked[case] += 1;
    }
}

/// Least squares on the active set: multipliers λ with `x − x_des = G λ`; returns
/// (λ, residual norm).
fn multipliers(g: &[DVector<f64>], rhs: &DVector<f64>) -> (DVector<f64>, f64) {
    if g.is_empty() {
        return (DVector::zeros(0), rhs.norm());
    }
    let m = DMatrix::from_columns(g);
    let svd = m.clone().svd(true, true);
    let lambda = svd.solve(rhs, 1e-12).expect("svd solve");
    let residual = (&m * &lambda - rhs).norm();
    (lambda, residual)
}

#[test]
fn random_qps_satisfy_kkt_and_beat_random_feasible_points() {
    let (model, mut kin) = tx90();
    let cfg = SafetyFilterConfig {
        damper_gain_mps: 0.2,
        joint_acceleration_limit_radps2: 2000.0,
        ..SafetyFilterConfig::default()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    // The same problems by clarabel (with its polish): the filter's solver before the
    // active-set method, an independent interior-point implementation.
    let mut by_clarabel = SafetyFilter::new(
        &model,
        SafetyFilterConfig {
            solver: QpSolver::Clarabel,
            ..cfg
        },
    )
    .expect("valid config");
    let obstacles = [static_obstacle()];
    let (d_s, d_i) = (
        cfg.static_obstacle.security_m,
        cfg.static_obstacle.influence_m,
    );
    let mut rng = StdRng::seed_from_u64(13);
    let mut out = [0.0; 6];
    let mut out_clarabel = [0.0; 6];
    let mut worst_gap: f64 = 0.0;
    let (mut solved, mut polished, mut binding_total, mut solver_runs) = (0, 0, 0, 0);
    for case in 0..200 {
        let q = random_q(&model, &mut rng, 0.5);
        kin.forward(&model, &q).expect("valid");
        let prev: Vec<f64> = (0..6).map(|_| rng.random_range(-1.0..1.0)).collect();
        let des: Vec<f64> = (0..6).map(|_| rng.random_range(-3.0..3.0)).collect();
        let count = rng.random_range(1..=12);
        let mut pairs = Vec::new();
        let mut velocities = Vec::new();
        for _ in 0..count {
            let link = rng.random_range(2..=6);
            let p_link = Vector3::new(
                rng.random_range(-0.1..0.1),
                rng.random_range(-0.1..0.1),
                rng.random_range(-0.1..0.3),
            );
            let d = rng.random_range(d_s..d_i);
            let n = random_unit(&mut rng);
            // nᵀv ≤ ξ (d − d_s)/(d_i − d_s) keeps q̇ = 0 feasible, so the QP is feasible.
            let slack = -damper_bound(&cfg, d_s, d_i, d);
            let v = n * rng.random_range(-0.5..slack)
                + random_unit(&mut rng).cross(&n) * rng.random_range(0.0..1.0);
            pairs.push(synthetic_pair(&kin, link, p_link, n, d, 0));
            velocities.push(v);
        }
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &pairs,
            obstacles: &obstacles,
            dt: DT,
        };
        let velocity_of = |p: &PairDistance| {
            let i = pairs
                .iter()
                .position(|x| x.p_robot == p.p_robot && x.normal == p.normal)
                .expect("one of ours");
            velocities[i]
        };
        let report = filter
            .filter(&model, &kin, &input, velocity_of, &mut out)
            .expect("valid input");
        assert!(
            matches!(report.status, FilterStatus::Filtered | FilterStatus::Passed),
            "case {case}: {report:?}"
        );
        let theirs = by_clarabel
            .filter(&model, &kin, &input, velocity_of, &mut out_clarabel)
            .expect("valid input");
        assert_eq!(theirs.status, report.status, "case {case}");
        let gap = out
            .iter()
            .zip(&out_clarabel)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            gap < 1e-6,
            "case {case}: the two solvers differ by {gap} rad/s"
        );
        worst_gap = worst_gap.max(gap);
        if report.status == FilterStatus::Filtered {
            solved += 1;
            polished += usize::from(report.active_set);
            solver_runs += usize::from(report.solves > 0);
        }
        let x = DVector::from_row_slice(&out);
        let x_des = DVector::from_row_slice(&des);
        // The constraints, rebuilt here: aᵀx ≥ b for dampers (an obstacle coming closer
        // raises the bound by its approach speed; one moving away does not lower it), lo ≤ x ≤
        // hi for the box.
        let dampers: Vec<(DVector<f64>, f64)> = pairs
            .iter()
            .zip(&velocities)
            .map(|(p, v)| {
                (
                    gradient(&model, &kin, p),
                    damper_bound(&cfg, d_s, d_i, p.distance_m) + p.normal.dot(v).max(0.0),
                )
            })
            .collect();
        let a_dt = cfg.joint_acceleration_limit_radps2 * DT;
        let vmax = model.velocity_limits();
        let lo: Vec<f64> = (0..6).map(|j| (-vmax[j]).max(prev[j] - a_dt)).collect();
        let hi: Vec<f64> = (0..6).map(|j| vmax[j].min(prev[j] + a_dt)).collect();
        // Primal feasibility.
        for j in 0..6 {
            assert!(
                x[j] >= lo[j] - 1e-12 && x[j] <= hi[j] + 1e-12,
                "case {case}"
            );
        }
        for (a, b) in &dampers {
            assert!(a.dot(&x) >= b - 1e-7, "case {case}: {} < {b}", a.dot(&x));
        }
        // Stationarity with λ ≥ 0 on the active set; complementary slackness: inactive
        // constraints carry no multiplier, active ones have zero slack.
        let active_tol = 1e-6;
        let mut g = Vec::new();
        let mut slacks = Vec::new();
        for (a, b) in &dampers {
            let s = a.dot(&x) - b;
            if s <= active_tol {
                g.push(a.clone());
                slacks.push(s);
            }
        }
        for j in 0..6 {
            let mut e = DVector::zeros(6);
            if hi[j] - x[j] <= active_tol {
                e[j] = -1.0;
                g.push(e);
                slacks.push(hi[j] - x[j]);
            } else if x[j] - lo[j] <= active_tol {
                e[j] = 1.0;
                g.push(e);
                slacks.push(x[j] - lo[j]);
            }
        }
        binding_total += g.len();
        let (lambda, residual) = multipliers(&g, &(&x - &x_des));
        assert!(
            residual < 1e-5,
            "case {case}: stationarity residual {residual}"
        );
        for (l, s) in lambda.iter().zip(&slacks) {
            assert!(*l >= -1e-5, "case {case}: negative multiplier {l}");
            assert!((l * s).abs() < 1e-6, "case {case}: λ·s = {}", l * s);
        }
        // No random feasible point does better.
        let f = |p: &DVector<f64>| 0.5 * (p - &x_des).norm_squared();
        let best = f(&x);
        // Uniform samples of the box, and points near the solution in every feasible direction
        // (where a better point would be, if there were one): the feasible set is convex, so
        // the segment from the solution to q̇ = 0 or to a feasible sample stays in it.
        let mut feasible = 0;
        let mut anchors = vec![DVector::zeros(6)];
        for _ in 0..2000 {
            let p = DVector::from_fn(6, |j, _| rng.random_range(lo[j]..hi[j]));
            if dampers.iter().all(|(a, b)| a.dot(&p) >= *b) {
                feasible += 1;
                assert!(best <= f(&p) + 1e-9, "case {case}");
                anchors.push(p);
            }
        }
        for _ in 0..500 {
            let q = &anchors[rng.random_range(0..anchors.len())];
            let step = 10f64.powf(rng.random_range(-5.0..0.0));
            let p = &x + (q - &x) * step;
            // Feasible up to the solver's tolerance (x itself may sit 1e-9 outside).
            if dampers.iter().all(|(a, b)| a.dot(&p) >= *b - 1e-7) {
                feasible += 1;
                assert!(
                    best <= f(&p) + 1e-9,
                    "case {case}: a better point {step} of the way"
                );
            }
        }
        // q̇ = 0 is feasible by construction.
        assert!(best <= f(&DVector::zeros(6)) + 1e-9);
        assert!(
            feasible >= 100,
            "case {case}: only {feasible} feasible points to compare against"
        );
    }
    println!(
        "random QPs: {solved} filtered, {solver_runs} by a solver, {polished} of them by the \
         active-set method, {binding_total} binding; clarabel within {worst_gap:.1e} rad/s"
    );
    assert!(solved > 150, "only {solved} of 200 QPs needed filtering");
    // Every solve by the exact method: clarabel is only its backup.
    assert!(solver_runs > 100);
    assert_eq!(polished, solver_runs);
    assert!(
        binding_total > 200,
        "too few binding constraints: {binding_total}"
    );
}

#[test]
fn the_damper_rate_matches_finite_differences_of_the_distance_query() {
    // Both an obstacle pair and a self pair: the predicted ḋ = aᵀq̇ of the binding damper is
    // what the distance query measures when the arm moves along the filtered command.
    let (model, mut kin) = tx90();
    let cfg = SafetyFilterConfig {
        self_collision: uvs_core::safety::DamperDistances {
            security_m: 0.02,
            influence_m: 0.3,
        },
        ..wide_box()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let settings = DistanceSettings {
        influence_m: 0.5,
        ..DistanceSettings::default()
    };
    let mut query = DistanceQuery::new(&model, 4, settings).expect("valid");
    let pole = Obstacle {
        shape: ObstacleShape::Capsule(Capsule {
            a: Vector3::new(0.6, 0.2, 0.0),
            b: Vector3::new(0.6, 0.2, 1.5),
            radius: 0.05,
        }),
        kind: ObstacleKind::Static,
    };
    let obstacles = [pole];
    let mut rng = StdRng::seed_from_u64(14);
    let (mut self_checked, mut obstacle_checked) = (0, 0);
    let mut out = [0.0; 6];
    for _ in 0..4000 {
        if self_checked >= 10 && obstacle_checked >= 10 {
            break;
        }
        let q = random_q(&model, &mut rng, 0.3);
        kin.forward(&model, &q).expect("valid");
        let pairs = query
            .compute(kin.link_poses(), &obstacles)
            .expect("valid")
            .to_vec();
        for pair in &pairs {
            let is_self = matches!(pair.other, PairOther::Link(_));
            if (is_self && self_checked >= 10) || (!is_self && obstacle_checked >= 10) {
                continue;
            }
            let d = if is_self {
                cfg.self_collision
            } else {
                cfg.static_obstacle
            };
            if pair.distance_m <= d.security_m + 0.01 || pair.distance_m >= d.influence_m {
                continue;
            }
            let a = gradient(&model, &kin, pair);
            if a.norm() < 0.1 {
                continue;
            }
            let b = damper_bound(&cfg, d.security_m, d.influence_m, pair.distance_m);
            let des: Vec<f64> = (0..6).map(|j| -a[j] / a.norm()).collect();
            let prev = [0.0; 6];
            let input = FilterInput {
                q: &q,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &des,
                pairs: std::slice::from_ref(pair),
                obstacles: &obstacles,
                dt: DT,
            };
            let report = run(&mut filter, &model, &kin, &input, &mut out);
            if report.status != FilterStatus::Filtered {
                continue;
            }
            // Central difference of the true distance along the command.
            let h = 1e-5;
            let distance_at = |s: f64, kin: &mut Kinematics, query: &mut DistanceQuery| {
                let qs: Vec<f64> = q.iter().zip(&out).map(|(q, v)| q + s * v).collect();
                kin.forward(&model, &qs).expect("valid");
                query
                    .compute(kin.link_poses(), &obstacles)
                    .expect("valid")
                    .iter()
                    .find(|p| p.link == pair.link && p.other == pair.other)
                    .map(|p| p.distance_m)
            };
            let (Some(dp), Some(dm)) = (
                distance_at(h, &mut kin, &mut query),
                distance_at(-h, &mut kin, &mut query),
            ) else {
                continue;
            };
            kin.forward(&model, &q).expect("valid");
            let rate = (dp - dm) / (2.0 * h);
            assert!(
                (rate - b).abs() < 1e-4 * (1.0 + b.abs()),
                "{}: measured ḋ {rate} vs damper bound {b}",
                if is_self { "self" } else { "obstacle" }
            );
            if is_self {
                self_checked += 1;
            } else {
                obstacle_checked += 1;
            }
        }
    }
    assert!(self_checked >= 10, "self pairs checked: {self_checked}");
    assert!(
        obstacle_checked >= 10,
        "obstacle pairs checked: {obstacle_checked}"
    );
}

// ---------------------------------------------------------------------------------------------
// Closed loops on the kinematic TX90.

struct LoopResult {
    /// Smallest distance of any robot link to the pole, over every tick (m).
    min_pole_distance_m: f64,
    /// Smallest self distance over every tick (m).
    min_self_distance_m: f64,
    safe_stops: usize,
    filtered: usize,
    final_tip_to_goal_m: f64,
}

/// The tip is driven by the DLS step along a straight line through a vertical pole.
fn pole_scenario(kind: SafetyFilterKind) -> LoopResult {
    let (model, mut kin) = tx90();
    let cfg = SafetyFilterConfig {
        kind,
        ..SafetyFilterConfig::default()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("valid");
    let settings = DistanceSettings {
        influence_m: cfg.max_influence_m(),
        ..DistanceSettings::default()
    };
    let mut query = DistanceQuery::new(&model, 4, settings).expect("valid");
    let mut q = Q_MID.to_vec();
    kin.forward(&model, &q).expect("valid");
    let start = kin.tip_pose().translation.vector;
    let rot0 = kin.tip_pose().rotation;
    // A chord of 0.62 m across the workspace (the tip turned by −1 rad about the base axis).
    let goal = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), -1.0) * start;
    let mid = (start + goal) * 0.5;
    let pole = Obstacle {
        shape: ObstacleShape::Capsule(Capsule {
            a: mid - Vector3::z() * 0.5,
            b: mid + Vector3::z() * 0.3,
            radius: 0.05,
        }),
        kind: ObstacleKind::Static,
    };
    let obstacles = [pole];
    let a_max = cfg.joint_acceleration_limit_radps2;
    let d_s = cfg.static_obstacle.security_m;
    let mut prev = vec![0.0; 6];
    let mut des = vec![0.0; 6];
    let mut out = vec![0.0; 6];
    let mut result = LoopResult {
        min_pole_distance_m: f64::INFINITY,
        min_self_distance_m: f64::INFINITY,
        safe_stops: 0,
        filtered: 0,
        final_tip_to_goal_m: 0.0,
    };
    for tick in 0..5000 {
        kin.forward(&model, &q).expect("valid");
        let pairs = query
            .compute(kin.link_poses(), &obstacles)
            .expect("valid")
            .to_vec();
        for p in &pairs {
            match p.other {
                PairOther::Obstacle(_) => {
                    result.min_pole_distance_m = result.min_pole_distance_m.min(p.distance_m);
                    if kind == SafetyFilterKind::Qp {
                        assert!(
                            p.distance_m >= d_s,
                            "tick {tick}: link {} at {} m < d_s {d_s}",
                            p.link,
                            p.distance_m
                        );
                    }
                }
                PairOther::Link(_) => {
                    result.min_self_distance_m = result.min_self_distance_m.min(p.distance_m);
                }
            }
        }
        let tip = kin.tip_pose();
        let to_goal = goal - tip.translation.vector;
        let v = if to_goal.norm() * 2.0 > 0.3 {
            to_goal.normalize() * 0.3
        } else {
            to_goal * 2.0
        };
        let w = so3::rotation_error(&rot0, &tip.rotation) * 2.0;
        let twist = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
        ik.velocity_step(&model, &q, &twist, DT, &mut des)
            .expect("valid");
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &pairs,
            obstacles: &obstacles,
            dt: DT,
        };
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        match report.status {
            FilterStatus::SafeStop(_) => result.safe_stops += 1,
            FilterStatus::Filtered => result.filtered += 1,
            _ => {}
        }
        assert_within_limits(&model, &q, &prev, &out, a_max);
        for (qj, vj) in q.iter_mut().zip(&out) {
            *qj += vj * DT;
        }
        prev.copy_from_slice(&out);
    }
    kin.forward(&model, &q).expect("valid");
    result.final_tip_to_goal_m = (goal - kin.tip_pose().translation.vector).norm();
    result
}

#[test]
fn closed_loop_the_qp_keeps_the_security_distance_and_none_drives_through() {
    let qp = pole_scenario(SafetyFilterKind::Qp);
    let none = pole_scenario(SafetyFilterKind::None);
    println!(
        "pole: QP min distance {:.6} m (d_s 0.05), {} filtered ticks, {} safe stops, tip {:.3} m \
         from goal; None min distance {:.6} m, tip {:.3} m from goal; self min {:.4} / {:.4} m",
        qp.min_pole_distance_m,
        qp.filtered,
        qp.safe_stops,
        qp.final_tip_to_goal_m,
        none.min_pole_distance_m,
        none.final_tip_to_goal_m,
        qp.min_self_distance_m,
        none.min_self_distance_m
    );
    let d_s = SafetyFilterConfig::default().static_obstacle.security_m;
    assert!(qp.min_pole_distance_m >= d_s);
    assert!(
        qp.min_pole_distance_m < d_s + 0.01,
        "the damper was never tested"
    );
    assert_eq!(qp.safe_stops, 0);
    assert!(qp.filtered > 100);
    // Without the filter the arm reaches its goal through the pole.
    assert!(
        none.min_pole_distance_m < 0.0,
        "None: {}",
        none.min_pole_distance_m
    );
    assert!(none.final_tip_to_goal_m < 0.01);
}

#[test]
fn closed_loop_the_arm_yields_to_a_person_walking_into_it() {
    // The arm is told to hold still (q̇_des = 0); a person (a vertical capsule, r = 0.15 m)
    // walks at 0.4 m/s straight at the tip for 1.5 s (0.6 m, until it would touch where the
    // tip was). The damper's obstacle-velocity term makes
    // the arm back away, and the distance never falls below d_s.
    let (model, mut kin) = tx90();
    let cfg = SafetyFilterConfig::default();
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let settings = DistanceSettings {
        influence_m: cfg.max_influence_m(),
        ..DistanceSettings::default()
    };
    let mut query = DistanceQuery::new(&model, 4, settings).expect("valid");
    let mut q = Q_MID.to_vec();
    kin.forward(&model, &q).expect("valid");
    let tip = kin.tip_pose().translation.vector;
    let radial = Vector3::new(tip.x, tip.y, 0.0).normalize();
    let speed = 0.4;
    let v_person = -radial * speed;
    let start = tip + radial * 0.75;
    let d_s = cfg.human.security_m;
    let a_max = cfg.joint_acceleration_limit_radps2;
    let mut prev = vec![0.0; 6];
    let des = vec![0.0; 6];
    let mut out = vec![0.0; 6];
    let (mut min_d, mut filtered, mut moved_back) = (f64::INFINITY, 0, 0.0);
    for tick in 0..3000 {
        let t = tick as f64 * DT;
        let walking = t < 1.5;
        let centre = start + v_person * t.min(1.5);
        let person = Obstacle {
            shape: ObstacleShape::Capsule(Capsule {
                a: centre - Vector3::z() * 0.6,
                b: centre + Vector3::z() * 0.4,
                radius: 0.15,
            }),
            kind: ObstacleKind::Human,
        };
        let obstacles = [person];
        kin.forward(&model, &q).expect("valid");
        let pairs = query
            .compute(kin.link_poses(), &obstacles)
            .expect("valid")
            .to_vec();
        for p in pairs
            .iter()
            .filter(|p| matches!(p.other, PairOther::Obstacle(_)))
        {
            min_d = min_d.min(p.distance_m);
            assert!(p.distance_m >= d_s, "tick {tick}: {} m < d_s", p.distance_m);
        }
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &pairs,
            obstacles: &obstacles,
            dt: DT,
        };
        let velocity = |p: &PairDistance| match p.other {
            PairOther::Obstacle(_) if walking => v_person,
            _ => Vector3::zeros(),
        };
        let report = filter
            .filter(&model, &kin, &input, velocity, &mut out)
            .expect("valid input");
        assert!(
            !matches!(report.status, FilterStatus::SafeStop(_)),
            "tick {tick}: {report:?}"
        );
        if report.status == FilterStatus::Filtered {
            filtered += 1;
        }
        assert_within_limits(&model, &q, &prev, &out, a_max);
        for (qj, vj) in q.iter_mut().zip(&out) {
            *qj += vj * DT;
        }
        prev.copy_from_slice(&out);
        kin.forward(&model, &q).expect("valid");
        moved_back = (tip - kin.tip_pose().translation.vector).dot(&radial);
    }
    println!(
        "walking person: min distance {min_d:.6} m (d_s {d_s}), tip moved back {moved_back:.3} m, \
         {filtered} filtered ticks"
    );
    assert!(min_d < d_s + 0.06, "the person never came close: {min_d}");
    assert!(moved_back > 0.15, "the arm did not yield: {moved_back}");
}

#[test]
fn a_joint_driven_into_its_limit_stops_at_the_limit() {
    let (model, mut kin) = tx90();
    for kind in [SafetyFilterKind::Qp, SafetyFilterKind::None] {
        let cfg = SafetyFilterConfig {
            kind,
            ..SafetyFilterConfig::default()
        };
        let a_max = cfg.joint_acceleration_limit_radps2;
        let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
        // Joint 1 towards its upper limit, joint 2 towards its lower limit, both from 0.3 rad.
        let (up, lo) = (model.upper_limits()[0], model.lower_limits()[1]);
        let mut q = Q_MID.to_vec();
        q[0] = up - 0.3;
        q[1] = lo + 0.3;
        let des = [3.0, -3.0, 0.0, 0.0, 0.0, 0.0];
        let mut prev = vec![0.0; 6];
        let mut out = vec![0.0; 6];
        let (mut max_q0, mut min_q1) = (f64::NEG_INFINITY, f64::INFINITY);
        for _ in 0..2000 {
            kin.forward(&model, &q).expect("valid");
            let input = FilterInput {
                q: &q,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &des,
                pairs: &[],
                obstacles: &[],
                dt: DT,
            };
            let report = run(&mut filter, &model, &kin, &input, &mut out);
            assert!(!matches!(report.status, FilterStatus::SafeStop(_)));
            assert_within_limits(&model, &q, &prev, &out, a_max);
            for (qj, vj) in q.iter_mut().zip(&out) {
                *qj += vj * DT;
            }
            prev.copy_from_slice(&out);
            max_q0 = max_q0.max(q[0]);
            min_q1 = min_q1.min(q[1]);
        }
        assert!(max_q0 <= up, "{kind:?}: joint 1 reached {max_q0} > {up}");
        assert!(min_q1 >= lo, "{kind:?}: joint 2 reached {min_q1} < {lo}");
        assert!(
            up - q[0] < 1e-3,
            "{kind:?}: joint 1 stopped {} short",
            up - q[0]
        );
        assert!(
            q[1] - lo < 1e-3,
            "{kind:?}: joint 2 stopped {} short",
            q[1] - lo
        );
        assert!(out[0].abs() < 0.05 && out[1].abs() < 0.05);
    }
}

#[test]
fn velocity_and_acceleration_limits_hold_for_wild_commands() {
    let (model, mut kin) = tx90();
    let mut rng = StdRng::seed_from_u64(15);
    for kind in [SafetyFilterKind::Qp, SafetyFilterKind::None] {
        let cfg = SafetyFilterConfig {
            kind,
            ..SafetyFilterConfig::default()
        };
        let a_max = cfg.joint_acceleration_limit_radps2;
        let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
        let mut q = Q_MID.to_vec();
        let mut prev = vec![0.0; 6];
        let mut out = vec![0.0; 6];
        let mut des = vec![0.0; 6];
        let mut top_speed: f64 = 0.0;
        for tick in 0..20_000 {
            if tick % 500 == 0 {
                for d in des.iter_mut() {
                    *d = rng.random_range(-30.0..30.0);
                }
            }
            kin.forward(&model, &q).expect("valid");
            let input = FilterInput {
                q: &q,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &des,
                pairs: &[],
                obstacles: &[],
                dt: DT,
            };
            let report = run(&mut filter, &model, &kin, &input, &mut out);
            assert!(!matches!(report.status, FilterStatus::SafeStop(_)));
            assert_within_limits(&model, &q, &prev, &out, a_max);
            for (qj, vj) in q.iter_mut().zip(&out) {
                *qj += vj * DT;
            }
            assert!(model.within_limits(&q), "{kind:?} tick {tick}: {q:?}");
            top_speed = top_speed.max(out.iter().fold(0.0, |m, v| m.max(v.abs())));
            prev.copy_from_slice(&out);
        }
        assert!(top_speed > 2.0, "the commands never got fast: {top_speed}");
    }
}

// ---------------------------------------------------------------------------------------------
// Failures.

/// A damper no command within the (widened) acceleration bound can meet gives the motion that
/// falls short of it the least, not the safe stop: braking to rest would let a person who keeps
/// coming walk into a frozen arm.
#[test]
fn an_infeasible_damper_gives_the_least_violating_motion() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let cfg = SafetyFilterConfig::default();
    let a_max = cfg.joint_acceleration_limit_radps2;
    let emergency = a_max * uvs_core::safety::EMERGENCY_ACCELERATION_FACTOR;
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let obstacles = [human_obstacle()];
    let prev = [0.5, -0.3, 0.2, 0.1, 0.0, 0.4];
    let des = [1.0, -1.0, 0.5, 0.3, 0.2, 0.4];
    // Already inside d_s (0.05 < 0.10 m) with the person closing in at 2 m/s along the normal:
    // the arm would have to retreat at more than 2 m/s within one tick of acceleration.
    let n = Unit::new_normalize(Vector3::new(0.3, -0.5, 0.8)).into_inner();
    let pair = synthetic_pair(&kin, 6, Vector3::zeros(), n, 0.05, 0);
    let input = FilterInput {
        q: &Q_MID,
        measured: None,
        qdot_prev: &prev,
        qdot_desired: &des,
        pairs: std::slice::from_ref(&pair),
        obstacles: &obstacles,
        dt: DT,
    };
    let mut out = [0.0; 6];
    let report = filter
        .filter(
            &model,
            &kin,
            &input,
            |p: &PairDistance| p.normal * 2.0,
            &mut out,
        )
        .expect("valid input");
    assert_eq!(report.status, FilterStatus::Filtered, "{report:?}");
    assert!(report.relaxed_acceleration);
    assert!(report.damper_shortfall > 0.0, "{report:?}");
    assert_within_limits(&model, &Q_MID, &prev, &out, emergency);
    // The best a command in the widened box can do for the row `g·q̇ ≥ b` (g = nᵀJ_p) is to
    // put every joint at the end of its box that raises g·q̇: a linear program in closed form.
    // The least-violation command gets (nearly) there, and far beyond the safe stop.
    let g = gradient(&model, &kin, &pair);
    let rate = |v: &[f64]| (0..6).map(|j| g[j] * v[j]).sum::<f64>();
    let best: f64 = (0..6)
        .map(|j| {
            let (lo, hi) = (prev[j] - emergency * DT, prev[j] + emergency * DT);
            let vmax = model.velocity_limits()[j];
            let (lo, hi) = (lo.max(-vmax), hi.min(vmax));
            (g[j] * lo).max(g[j] * hi)
        })
        .sum();
    let stop: Vec<f64> = prev
        .iter()
        .map(|p| p.signum() * (p.abs() - a_max * DT).max(0.0))
        .collect();
    let (r_out, r_stop) = (rate(&out), rate(&stop));
    eprintln!(
        "separation rate: best {best:.4}, least violation {r_out:.4}, safe stop {r_stop:.4} m/s"
    );
    assert!(
        r_out >= best - 1e-3 * best.abs().max(1.0),
        "{r_out} vs best {best}"
    );
    assert!(r_out > r_stop + 1e-3, "{r_out} vs safe stop {r_stop}");
}

/// Every row of the least-violation fallback has a shortfall of its own, weighted by what it
/// keeps apart: a person no command can keep away does not spend the table's margin. (With
/// one shortfall shared by every row, as before, the table's row fell short by as much as the
/// person's, and the simulated `default` scenario once went 2.7 cm into the table.)
#[test]
fn a_person_out_of_reach_of_the_dampers_does_not_spend_the_tables_margin() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let cfg = SafetyFilterConfig::default();
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let obstacles = [
        human_obstacle(),
        Obstacle {
            kind: ObstacleKind::Table,
            ..static_obstacle()
        },
    ];
    let prev = [0.0; 6];
    let des = [0.2, -0.1, 0.1, 0.0, 0.1, 0.0];
    // The person is above the flange, inside d_s and coming down at 2 m/s: backing off means
    // going down, towards the table 3 cm below (d_s 2 cm).
    let down = Unit::new_normalize(Vector3::new(0.3, -0.2, -1.0)).into_inner();
    let person = synthetic_pair(&kin, 6, Vector3::zeros(), down, 0.05, 0);
    let table = synthetic_pair(&kin, 6, Vector3::zeros(), Vector3::z(), 0.03, 1);
    let pairs = [person, table];
    let input = FilterInput {
        q: &Q_MID,
        measured: None,
        qdot_prev: &prev,
        qdot_desired: &des,
        pairs: &pairs,
        obstacles: &obstacles,
        dt: DT,
    };
    let mut out = [0.0; 6];
    let report = filter
        .filter(
            &model,
            &kin,
            &input,
            |p: &PairDistance| match p.other {
                PairOther::Obstacle(0) => p.normal * 2.0,
                _ => Vector3::zeros(),
            },
            &mut out,
        )
        .expect("valid input");
    assert_eq!(report.status, FilterStatus::Filtered, "{report:?}");
    let rate = |pair: &PairDistance| {
        let g = gradient(&model, &kin, pair);
        (0..6).map(|j| g[j] * out[j]).sum::<f64>()
    };
    let person_short = (damper_bound(&cfg, 0.10, 0.40, 0.05) + 2.0 - rate(&person)).max(0.0);
    let table_short = (damper_bound(&cfg, 0.02, 0.15, 0.03) - rate(&table)).max(0.0);
    eprintln!("shortfall: person {person_short:.4} m/s, table {table_short:.6} m/s");
    assert!(
        person_short > 0.5,
        "the person's row cannot be met: {person_short}"
    );
    assert!(
        (report.damper_shortfall - person_short).abs() < 1e-6,
        "{report:?} vs {person_short}"
    );
    assert!(
        table_short <= 0.02 * person_short,
        "the table's row fell short by {table_short} m/s (the person's by {person_short})"
    );
}

/// The following window: the command of a joint that stalls (a motor at its effort limit) is
/// braked at `a_max` at once and stops within its braking distance of where the window stood;
/// without the window the command runs away, and every distance the filter computes at it
/// describes an arm that is not there.
#[test]
fn the_command_waits_for_an_arm_that_cannot_follow() {
    let (model, mut kin) = tx90();
    let window = 0.05;
    let mut worst = [0.0; 2];
    let mut at_stall = 0.0;
    let mut last = [0.0; 6];
    let mut commands: [Vec<[f64; 6]>; 2] = [Vec::new(), Vec::new()];
    for (i, following) in [Some(window), None].into_iter().enumerate() {
        let cfg = SafetyFilterConfig {
            following_window_rad: following,
            ..SafetyFilterConfig::default()
        };
        let a_max = cfg.joint_acceleration_limit_radps2;
        let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
        // Joint 1 (the shoulder) follows its command with a first-order lag of 20 ms (30 mrad
        // behind at 1.5 rad/s) until t = 0.3 s, then stalls where it is.
        let mut q = Q_MID.to_vec();
        let mut measured = Q_MID.to_vec();
        let mut measured_qdot = [0.0; 6];
        let mut prev = [0.0; 6];
        let des = [0.0, 1.5, 0.0, 0.0, 0.0, 0.0];
        let mut out = [0.0; 6];
        for tick in 0..1000 {
            kin.forward(&model, &q).expect("valid");
            let input = FilterInput {
                q: &q,
                measured: Some(MeasuredJoints {
                    q: &measured,
                    qdot: &measured_qdot,
                }),
                qdot_prev: &prev,
                qdot_desired: &des,
                pairs: &[],
                obstacles: &[],
                dt: DT,
            };
            run(&mut filter, &model, &kin, &input, &mut out);
            assert_within_limits(&model, &q, &prev, &out, a_max);
            for j in 0..6 {
                q[j] += out[j] * DT;
                measured_qdot[j] = if tick < 300 {
                    (q[j] - measured[j]) / 0.02
                } else {
                    0.0
                };
                measured[j] += measured_qdot[j] * DT;
            }
            prev = out;
            if tick < 300 {
                commands[i].push(out);
            } else if tick == 300 && following.is_some() {
                at_stall = q[1] - measured[1];
            }
            worst[i] = f64::max(worst[i], (q[1] - measured[1]).abs());
        }
        if i == 0 {
            last = out;
        }
    }
    eprintln!(
        "largest following error: window {:.4}, none {:.4} rad",
        worst[0], worst[1]
    );
    // While the arm follows, the window changes nothing: the command ramps up at a_max to
    // 1.5 rad/s exactly as without it.
    assert_eq!(commands[0], commands[1]);
    assert!(
        (commands[0][299][1] - 1.5).abs() < 1e-12,
        "{:?}",
        commands[0][299]
    );
    // Braking at a_max from 1.5 rad/s takes 1.5²/(2·10) = 0.1125 rad; then the command rests.
    let a_max = SafetyFilterConfig::default().joint_acceleration_limit_radps2;
    let bound = at_stall + 1.5 * 1.5 / (2.0 * a_max) + 1.5 * DT;
    assert!(
        at_stall < window,
        "following error at the stall: {at_stall}"
    );
    assert!(worst[0] <= bound, "with the window: {} > {bound}", worst[0]);
    assert_eq!(last, [0.0; 6], "the command comes to rest");
    assert!(
        worst[1] > 0.5,
        "without the window the command runs on: {}",
        worst[1]
    );
}

#[test]
fn measured_joints_of_the_wrong_size_or_not_finite_are_errors() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let mut filter = SafetyFilter::new(
        &model,
        SafetyFilterConfig {
            following_window_rad: Some(0.05),
            ..SafetyFilterConfig::default()
        },
    )
    .expect("valid config");
    let zeros = [0.0; 6];
    let short = [0.0; 5];
    let mut nan = Q_MID;
    nan[3] = f64::NAN;
    for (q, qdot, what) in [
        (&Q_MID[..], &short[..], "measured.qdot"),
        (&short[..], &zeros[..], "measured.q"),
        (&nan[..], &zeros[..], "measured.q"),
    ] {
        let input = FilterInput {
            q: &Q_MID,
            measured: Some(MeasuredJoints { q, qdot }),
            qdot_prev: &zeros,
            qdot_desired: &zeros,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let mut out = [1.0; 6];
        let err = filter
            .filter(&model, &kin, &input, static_obstacles, &mut out)
            .expect_err("bad measured joints");
        let named = match err {
            SafetyError::WrongLength { what, .. } | SafetyError::NonFinite { what, .. } => what,
            other => panic!("{other:?}"),
        };
        assert_eq!(named, what);
        assert!(out.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn an_empty_joint_box_gives_the_safe_stop() {
    // q̇_prev far over the velocity limit (not a command this filter made).
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    for kind in [SafetyFilterKind::Qp, SafetyFilterKind::None] {
        let cfg = SafetyFilterConfig {
            kind,
            ..SafetyFilterConfig::default()
        };
        let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
        let prev = [20.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let des = [20.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let input = FilterInput {
            q: &Q_MID,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let mut out = [0.0; 6];
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(
            report.status,
            FilterStatus::SafeStop(SafeStopReason::InconsistentLimits)
        );
        assert_eq!(out[0], model.velocity_limits()[0]);
    }
}

#[test]
fn nan_and_malformed_input_is_an_error_and_the_output_stays_safe() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let cfg = SafetyFilterConfig::default();
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let obstacles = [static_obstacle()];
    let prev = [0.5, -0.3, 0.2, 0.1, 0.0, 0.4];
    let good = [0.5, -0.3, 0.2, 0.1, 0.0, 0.4];
    let pair = synthetic_pair(&kin, 5, Vector3::zeros(), Vector3::z(), 0.1, 0);
    let mut nan_des = good;
    nan_des[3] = f64::NAN;
    let mut inf_q = Q_MID;
    inf_q[2] = f64::INFINITY;
    let mut nan_pair = pair;
    nan_pair.normal.y = f64::NAN;
    let cases: Vec<(FilterInput<'_>, &str)> = vec![
        (
            FilterInput {
                q: &Q_MID,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &nan_des,
                pairs: &[],
                obstacles: &obstacles,
                dt: DT,
            },
            "qdot_desired",
        ),
        (
            FilterInput {
                q: &inf_q,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &good,
                pairs: &[],
                obstacles: &obstacles,
                dt: DT,
            },
            "q",
        ),
        (
            FilterInput {
                q: &Q_MID,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &good,
                pairs: std::slice::from_ref(&nan_pair),
                obstacles: &obstacles,
                dt: DT,
            },
            "normal",
        ),
        (
            FilterInput {
                q: &Q_MID,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &good,
                pairs: &[],
                obstacles: &obstacles,
                dt: f64::NAN,
            },
            "dt",
        ),
        (
            FilterInput {
                q: &Q_MID[..5],
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &good,
                pairs: &[],
                obstacles: &obstacles,
                dt: DT,
            },
            "q",
        ),
        (
            FilterInput {
                q: &Q_MID,
                measured: None,
                qdot_prev: &prev,
                qdot_desired: &good,
                pairs: std::slice::from_ref(&pair),
                obstacles: &[],
                dt: DT,
            },
            "obstacle",
        ),
    ];
    for (input, what) in &cases {
        let mut out = [f64::NAN; 6];
        let err = filter
            .filter(&model, &kin, input, static_obstacles, &mut out)
            .expect_err("bad input");
        let message = err.to_string();
        assert!(message.contains(what), "{message:?} does not name {what}");
        assert!(out.iter().all(|v| v.is_finite()), "{what}: {out:?}");
        if input.dt.is_finite() {
            // The safe stop: decelerated from q̇_prev.
            for j in 0..6 {
                assert!(out[j].abs() <= prev[j].abs() && out[j] * prev[j] >= 0.0);
            }
        }
    }
    // A NaN obstacle velocity for a pair that gets a damper.
    let des = [-2.0; 6];
    let input = FilterInput {
        q: &Q_MID,
        measured: None,
        qdot_prev: &prev,
        qdot_desired: &des,
        pairs: std::slice::from_ref(&pair),
        obstacles: &obstacles,
        dt: DT,
    };
    let mut out = [0.0; 6];
    let err = filter
        .filter(
            &model,
            &kin,
            &input,
            |_: &PairDistance| Vector3::new(0.0, f64::NAN, 0.0),
            &mut out,
        )
        .expect_err("NaN velocity");
    assert!(matches!(
        err,
        SafetyError::NonFinitePair {
            pair: 0,
            field: "obstacle_velocity"
        }
    ));
    assert!(out.iter().all(|v| v.is_finite()));
}

#[test]
fn config_errors_name_the_key() {
    let model = RobotModel::tx90();
    let base = SafetyFilterConfig::default();
    base.validate().expect("defaults are valid");
    let cases: Vec<(SafetyFilterConfig, &str)> = vec![
        (
            SafetyFilterConfig {
                damper_gain_mps: 0.0,
                ..base
            },
            "damper_gain_mps",
        ),
        (
            SafetyFilterConfig {
                following_window_rad: Some(0.0),
                ..base
            },
            "following_window_rad",
        ),
        (
            SafetyFilterConfig {
                joint_acceleration_limit_radps2: f64::NAN,
                ..base
            },
            "joint_acceleration_limit_radps2",
        ),
        (
            SafetyFilterConfig {
                constraint_tolerance: -1.0,
                ..base
            },
            "constraint_tolerance",
        ),
        (
            SafetyFilterConfig {
                human: uvs_core::safety::DamperDistances {
                    security_m: -0.1,
                    influence_m: 0.4,
                },
                ..base
            },
            "human.security_m",
        ),
        (
            SafetyFilterConfig {
                table: uvs_core::safety::DamperDistances {
                    security_m: 0.2,
                    influence_m: 0.15,
                },
                ..base
            },
            "table.influence_m",
        ),
        (
            SafetyFilterConfig {
                static_obstacle: uvs_core::safety::DamperDistances {
                    security_m: 0.05,
                    influence_m: f64::INFINITY,
                },
                ..base
            },
            "static.influence_m",
        ),
        (
            SafetyFilterConfig {
                self_collision: uvs_core::safety::DamperDistances {
                    security_m: f64::NAN,
                    influence_m: 0.1,
                },
                ..base
            },
            "self.security_m",
        ),
        (
            SafetyFilterConfig {
                max_dampers: 0,
                ..base
            },
            "max_dampers",
        ),
        (
            SafetyFilterConfig {
                max_dampers: 1000,
                ..base
            },
            "max_dampers",
        ),
        (
            SafetyFilterConfig {
                max_iterations: 0,
                ..base
            },
            "max_iterations",
        ),
    ];
    for (cfg, key) in cases {
        let err = cfg.validate().expect_err(key);
        assert!(
            matches!(err, SafetyError::BadSetting { key: k, .. } if k == key),
            "{err:?} is not about {key}"
        );
        assert!(err.to_string().contains(key));
        let err = SafetyFilter::new(&model, cfg).expect_err(key);
        assert!(err.to_string().contains(key));
    }
    assert_eq!("qp".parse::<SafetyFilterKind>(), Ok(SafetyFilterKind::Qp));
    assert_eq!(
        "None".parse::<SafetyFilterKind>(),
        Ok(SafetyFilterKind::None)
    );
    let err = "fast"
        .parse::<SafetyFilterKind>()
        .expect_err("unknown kind");
    assert!(err.to_string().contains("safety_filter") && err.to_string().contains("fast"));
}

#[test]
fn the_closest_pairs_get_the_damper_rows() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let cfg = SafetyFilterConfig {
        max_dampers: 2,
        ..SafetyFilterConfig::default()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    assert_eq!(filter.rows(), 2 * 6 + 2);
    let obstacles = [static_obstacle()];
    // Five pairs inside the influence distance, plus one on the base (its distance cannot
    // change: no row).
    let mut pairs: Vec<PairDistance> = [0.19, 0.06, 0.15, 0.08, 0.12]
        .iter()
        .map(|&d| synthetic_pair(&kin, 5, Vector3::zeros(), Vector3::z(), d, 0))
        .collect();
    pairs.push(synthetic_pair(
        &kin,
        0,
        Vector3::zeros(),
        Vector3::z(),
        0.01,
        0,
    ));
    let prev = [0.0; 6];
    let des = [0.0; 6];
    let input = FilterInput {
        q: &Q_MID,
        measured: None,
        qdot_prev: &prev,
        qdot_desired: &des,
        pairs: &pairs,
        obstacles: &obstacles,
        dt: DT,
    };
    let mut out = [0.0; 6];
    let report = run(&mut filter, &model, &kin, &input, &mut out);
    assert_eq!(report.active_dampers, 2);
    assert_eq!(report.dropped_dampers, 3);
    assert_eq!(report.uncontrollable_pairs, 1);
    assert_eq!(report.min_distance_m, 0.01);
    assert_eq!(report.status, FilterStatus::Passed);
}

// ---------------------------------------------------------------------------------------------
// Allocation.

#[test]
fn allocations_per_tick() {
    let (model, mut kin) = tx90();
    kin.forward(&model, &Q_MID).expect("valid");
    let cfg = SafetyFilterConfig {
        following_window_rad: Some(0.05),
        ..SafetyFilterConfig::default()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid config");
    let obstacles = [static_obstacle(), human_obstacle()];
    let prev = [0.0; 6];
    let measured_q = Q_MID.map(|q| q - 0.01);
    let measured_qdot = [0.0; 6];
    let small = [0.005, -0.005, 0.0, 0.002, 0.0, 0.0];
    let big = [3.0, -3.0, 1.0, 0.0, 2.0, 0.0];
    let probe = synthetic_pair(&kin, 5, Vector3::zeros(), Vector3::z(), 0.0505, 0);
    let a = gradient(&model, &kin, &probe);
    let towards: Vec<f64> = (0..6).map(|j| -0.01 * a[j] / a.norm()).collect();
    let one = [probe];
    // Ten rows: the largest of the QP's sizes.
    let ten = [probe; 10];
    // A person inside d_s closing in at 2 m/s: infeasible, the least-violation fallback.
    let n = Unit::new_normalize(Vector3::new(0.3, -0.5, 0.8)).into_inner();
    let lunge = [synthetic_pair(&kin, 6, Vector3::zeros(), n, 0.05, 1)];
    let mut out = [0.0; 6];
    let mut tick = |des: &[f64], pairs: &[PairDistance]| {
        let input = FilterInput {
            q: &Q_MID,
            measured: Some(MeasuredJoints {
                q: &measured_q,
                qdot: &measured_qdot,
            }),
            qdot_prev: &prev,
            qdot_desired: des,
            pairs,
            obstacles: &obstacles,
            dt: DT,
        };
        let velocity = |p: &PairDistance| match p.other {
            PairOther::Obstacle(1) => p.normal * 2.0,
            _ => Vector3::zeros(),
        };
        allocations_in(|| {
            filter
                .filter(&model, &kin, &input, velocity, &mut out)
                .expect("valid input")
        })
    };
    // Our own paths: passed, clamped (the window on).
    for (des, pairs, expected) in [
        (&small[..], &[][..], FilterStatus::Passed),
        (&big[..], &[][..], FilterStatus::Filtered),
    ] {
        let (report, n) = tick(des, pairs);
        assert_eq!(report.status, expected);
        assert_eq!(report.solves, 0);
        assert_eq!(n, 0, "{expected:?} allocated {n} times");
    }
    // The solver's paths: the smallest QP, the largest, the fallback. The active-set method
    // solves all three and allocates nothing; clarabel (its backup, not called here) would
    // allocate once per solve (its internal timers re-create a hash-map entry).
    for (label, des, pairs) in [
        ("one row", &towards[..], &one[..]),
        ("ten rows", &towards[..], &ten[..]),
        ("fallback", &big[..], &lunge[..]),
    ] {
        let mut counts = Vec::new();
        let mut solves = 0;
        for _ in 0..20 {
            let (report, n) = tick(des, pairs);
            assert_eq!(report.status, FilterStatus::Filtered, "{label}: {report:?}");
            assert!(report.iterations > 0, "{label}");
            assert!(
                report.active_set && report.clarabel_solves == 0,
                "{label}: {report:?}"
            );
            solves = report.solves;
            counts.push(n);
        }
        println!("{label}: {solves} solves per tick, allocations per tick {counts:?}");
        assert!(solves >= 1);
        assert!(counts.iter().all(|&n| n == 0), "{label}: {counts:?}");
    }
    // The counter works: a Vec allocates.
    let (_, n) = allocations_in(|| std::hint::black_box(Vec::<u64>::with_capacity(16)));
    assert_eq!(n, 1);
}

// ---------------------------------------------------------------------------------------------
// Margin rows: the elbow joint and the base column.

fn elbow_margin() -> JointMargin {
    JointMargin {
        joint: 2,
        security_rad: 0.2,
        influence_rad: 0.6,
        gain_radps: 0.5,
    }
}

fn wrist_margin() -> JointMargin {
    JointMargin {
        joint: 4,
        security_rad: 0.05,
        influence_rad: 0.2,
        gain_radps: 0.5,
    }
}

/// Both joint margins at once, each in a row of its own: inside both influence margins and
/// driven towards both singularities, the command is the projection onto the two half-spaces
/// (they are orthogonal, `±e_3` and `±e_5`, so each bound binds exactly and alone), and the
/// other joints are untouched.
#[test]
fn the_wrist_margin_is_a_second_joint_half_space_beside_the_elbows() {
    let (model, mut kin) = tx90();
    let cfg = SafetyFilterConfig {
        elbow_margin: Some(elbow_margin()),
        wrist_margin: Some(wrist_margin()),
        ..wide_box()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid");
    assert_eq!(filter.rows(), 2 * 6 + cfg.max_dampers + 2);
    for (s3, s5) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
        let mut q = Q_MID;
        q[2] = 0.4 * s3;
        q[4] = 0.1 * s5;
        kin.forward(&model, &q).expect("valid");
        let des = [0.1, -0.2, -2.0 * s3, 0.3, -2.0 * s5, 0.1];
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &[0.0; 6],
            qdot_desired: &des,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let mut out = [0.0; 6];
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(report.status, FilterStatus::Filtered);
        assert_eq!(report.margin_rows, 2);
        let elbow = -0.5 * (0.4 - 0.2) / (0.6 - 0.2);
        let wrist = -0.5 * (0.1 - 0.05) / (0.2 - 0.05);
        assert!((out[2] * s3 - elbow).abs() < 1e-9, "q3: {}", out[2]);
        assert!((out[4] * s5 - wrist).abs() < 1e-9, "q5: {}", out[4]);
        for j in [0, 1, 3, 5] {
            assert!((out[j] - des[j]).abs() < 1e-9, "joint {j}: {}", out[j]);
        }
    }
}

/// Closed loop from |q5| = 0.6, the wrist driven through its singularity at 1.5 rad/s: it
/// brakes within the acceleration limit and never passes below the security margin.
#[test]
fn closed_loop_the_wrist_never_crosses_its_security_margin() {
    let cfg = SafetyFilterConfig {
        wrist_margin: Some(wrist_margin()),
        ..SafetyFilterConfig::default()
    };
    for sign in [1.0, -1.0] {
        let mut min_q5 = f64::INFINITY;
        drive_towards_zero(cfg, 4, 0.6 * sign, 3000, |_, _, q, _| {
            min_q5 = min_q5.min(q[4] * sign);
        });
        assert!(min_q5 >= 0.05 - 1e-9, "{min_q5}");
        // It got there: within 2 mrad of the margin, not stopped far off.
        assert!(min_q5 < 0.05 + 2e-3, "{min_q5}");
    }
}

#[test]
fn the_elbow_margin_is_the_projection_onto_its_joint_half_space() {
    let (model, mut kin) = tx90();
    let cfg = SafetyFilterConfig {
        elbow_margin: Some(elbow_margin()),
        ..wide_box()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid");
    assert_eq!(filter.rows(), 2 * 6 + cfg.max_dampers + 1);
    for sign in [1.0, -1.0] {
        let mut q = Q_MID;
        q[2] = 0.4 * sign;
        kin.forward(&model, &q).expect("valid");
        let prev = [0.0; 6];
        let mut des = [0.1, -0.2, 0.0, 0.3, 0.0, 0.1];
        des[2] = -2.0 * sign;
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let mut out = [0.0; 6];
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(report.status, FilterStatus::Filtered);
        assert_eq!(report.margin_rows, 1);
        assert_eq!(report.active_dampers, 0);
        // sign(q3)·q̇3 ≥ −ξ(|q3| − q_s)/(q_i − q_s) = −0.25 binds; the rest is untouched.
        let bound = -0.5 * (0.4 - 0.2) / (0.6 - 0.2);
        assert!((out[2] * sign - bound).abs() < 1e-9, "{}", out[2]);
        for j in [0, 1, 3, 4, 5] {
            assert!((out[j] - des[j]).abs() < 1e-9, "joint {j}: {}", out[j]);
        }
        // Moving away from the singularity passes unchanged.
        des[2] = 1.0 * sign;
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(report.status, FilterStatus::Passed);
        assert_eq!(out, des);
    }
    // Beyond the influence margin there is no row.
    kin.forward(&model, &Q_MID).expect("valid");
    let des = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0];
    let input = FilterInput {
        q: &Q_MID,
        measured: None,
        qdot_prev: &[0.0; 6],
        qdot_desired: &des,
        pairs: &[],
        obstacles: &[],
        dt: DT,
    };
    let mut out = [0.0; 6];
    let report = run(&mut filter, &model, &kin, &input, &mut out);
    assert_eq!(report.margin_rows, 0);
    assert_eq!(report.status, FilterStatus::Passed);
}

/// The TX90 from `Q_MID` with q3 = 0.9, its elbow driven towards the stretch at 1.5 rad/s through
/// a filter with `cfg` for `ticks` ticks, integrating the commands. Every tick: a passed or
/// filtered command within the joint limits, no allocation; `observe(q, report)` after each.
fn drive_to_the_stretch(
    cfg: SafetyFilterConfig,
    ticks: usize,
    observe: impl FnMut(&RobotModel, &mut Kinematics, &[f64], &FilterReport),
) {
    drive_towards_zero(cfg, 2, 0.9, ticks, observe);
}

/// As [`drive_to_the_stretch`], for joint `joint` started at `q0` and driven towards 0.
fn drive_towards_zero(
    cfg: SafetyFilterConfig,
    joint: usize,
    q0: f64,
    ticks: usize,
    mut observe: impl FnMut(&RobotModel, &mut Kinematics, &[f64], &FilterReport),
) {
    let (model, mut kin) = tx90();
    let a_max = cfg.joint_acceleration_limit_radps2;
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid");
    let mut q = Q_MID.to_vec();
    q[joint] = q0;
    let (mut prev, mut out) = (vec![0.0; 6], vec![0.0; 6]);
    let mut des = [0.0; 6];
    des[joint] = -1.5 * q0.signum();
    for _ in 0..ticks {
        kin.forward(&model, &q).expect("valid");
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let (report, allocated) =
            allocations_in(|| run(&mut filter, &model, &kin, &input, &mut out));
        assert_eq!(allocated, 0, "the margin rows allocate nothing");
        assert!(
            matches!(report.status, FilterStatus::Passed | FilterStatus::Filtered),
            "{report:?}"
        );
        assert_within_limits(&model, &q, &prev, &out, a_max);
        for j in 0..6 {
            q[j] += out[j] * DT;
        }
        prev.copy_from_slice(&out);
        observe(&model, &mut kin, &q, &report);
    }
}

#[test]
fn closed_loop_the_elbow_never_crosses_its_security_margin() {
    let cfg = SafetyFilterConfig {
        elbow_margin: Some(elbow_margin()),
        ..SafetyFilterConfig::default()
    };
    let mut min_q3 = f64::INFINITY;
    drive_to_the_stretch(cfg, 4000, |_, _, q, _| min_q3 = min_q3.min(q[2]));
    assert!(min_q3 >= 0.2 - 1e-9, "{min_q3}");
    assert!(min_q3 < 0.21, "it approaches the margin: {min_q3}");
}

#[test]
fn closed_loop_the_singular_value_margin_holds_the_stretch_without_naming_the_elbow() {
    // Driven to stretch its elbow, the TX90 with only the singular-value margin (no joint named)
    // stops where σ of its Jacobian meets the security value, on the same side of q3 = 0.
    let margin = SingularMargin::default();
    let cfg = SafetyFilterConfig {
        singular_margin: Some(margin),
        ..SafetyFilterConfig::default()
    };
    let (mut min_sigma, mut min_q3, mut rows) = (f64::INFINITY, f64::INFINITY, 0);
    drive_to_the_stretch(cfg, 6000, |model, kin, q, report| {
        rows = rows.max(report.margin_rows);
        kin.forward(model, q).expect("valid");
        let (sigma, _) = smallest_singular_value(kin.tip_jacobian(model)).expect("6 joints");
        min_sigma = min_sigma.min(sigma);
        min_q3 = min_q3.min(q[2]);
    });
    assert_eq!(rows, 1, "one margin row");
    assert!(min_sigma >= margin.security - 1e-6, "σ {min_sigma}");
    assert!(
        min_sigma < margin.security + 0.005,
        "it approaches the margin: σ {min_sigma}"
    );
    assert!(
        min_q3 > 0.0,
        "the elbow never reached the stretch: q3 {min_q3}"
    );
    // An arm of fewer than 6 joints has no such margin.
    let planar = RobotModel::from_urdf_str(
        r#"<robot name="p"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#,
        "p.urdf",
        None,
        None,
    )
    .expect("valid");
    let err = SafetyFilter::new(&planar, cfg).expect_err("refused");
    assert!(err.to_string().contains("singular_margin"), "{err}");
}

#[test]
fn the_base_column_row_keeps_the_flange_radial_speed_above_its_bound() {
    let (model, mut kin) = tx90();
    let column = ColumnMargin {
        radius_m: 0.15,
        distances: DamperDistances {
            security_m: 0.02,
            influence_m: 0.15,
        },
    };
    let cfg = SafetyFilterConfig {
        base_column: Some(column),
        ..wide_box()
    };
    let mut filter = SafetyFilter::new(&model, cfg).expect("valid");
    let mut rng = StdRng::seed_from_u64(11);
    let radius = |kin: &Kinematics| kin.tip_pose().translation.vector.xy().norm();
    let mut tested = 0;
    while tested < 50 {
        let q = random_q(&model, &mut rng, 0.3);
        kin.forward(&model, &q).expect("valid");
        let r = radius(&kin);
        let margin = r - column.radius_m;
        if !(0.03..0.14).contains(&margin) {
            continue;
        }
        tested += 1;
        let des: Vec<f64> = (0..6).map(|_| rng.random_range(-1.0..1.0)).collect();
        let input = FilterInput {
            q: &q,
            measured: None,
            qdot_prev: &[0.0; 6],
            qdot_desired: &des,
            pairs: &[],
            obstacles: &[],
            dt: DT,
        };
        let mut out = [0.0; 6];
        let report = run(&mut filter, &model, &kin, &input, &mut out);
        assert_eq!(report.margin_rows, 1);
        // ṙ by central finite differences of the forward kinematics.
        let h = 1e-6;
        let at = |s: f64, kin: &mut Kinematics| {
            let qs: Vec<f64> = q.iter().zip(&out).map(|(q, v)| q + s * v).collect();
            kin.forward(&model, &qs).expect("valid");
            radius(kin)
        };
        let rdot = (at(h, &mut kin) - at(-h, &mut kin)) / (2.0 * h);
        let bound = damper_bound(&cfg, 0.02, 0.15, margin);
        assert!(rdot >= bound - 1e-6, "ṙ {rdot} under {bound}");
        if report.status == FilterStatus::Filtered {
            assert!(
                (rdot - bound).abs() < 1e-5,
                "the row binds: {rdot} vs {bound}"
            );
        }
    }
}

#[test]
fn margin_settings_are_validated() {
    let model = RobotModel::tx90();
    let base = SafetyFilterConfig::default();
    let column = ColumnMargin {
        radius_m: 0.15,
        distances: DamperDistances {
            security_m: 0.02,
            influence_m: 0.15,
        },
    };
    let cases = [
        (
            SafetyFilterConfig {
                elbow_margin: Some(JointMargin {
                    influence_rad: 0.1,
                    ..elbow_margin()
                }),
                ..base
            },
            "elbow_margin.influence_rad",
        ),
        (
            SafetyFilterConfig {
                elbow_margin: Some(JointMargin {
                    gain_radps: 0.0,
                    ..elbow_margin()
                }),
                ..base
            },
            "elbow_margin.gain_radps",
        ),
        (
            SafetyFilterConfig {
                wrist_margin: Some(JointMargin {
                    security_rad: f64::NAN,
                    ..wrist_margin()
                }),
                ..base
            },
            "wrist_margin.security_rad",
        ),
        (
            SafetyFilterConfig {
                wrist_margin: Some(JointMargin {
                    influence_rad: 0.01,
                    ..wrist_margin()
                }),
                ..base
            },
            "wrist_margin.influence_rad",
        ),
        (
            SafetyFilterConfig {
                base_column: Some(ColumnMargin {
                    radius_m: -1.0,
                    ..column
                }),
                ..base
            },
            "base_column.radius_m",
        ),
        (
            SafetyFilterConfig {
                base_column: Some(ColumnMargin {
                    distances: DamperDistances {
                        security_m: 0.2,
                        influence_m: 0.1,
                    },
                    ..column
                }),
                ..base
            },
            "base_column.influence_m",
        ),
    ];
    for (cfg, key) in cases {
        let err = cfg.validate().expect_err(key);
        assert!(err.to_string().contains(key), "{err}");
        assert!(SafetyFilter::new(&model, cfg).is_err());
    }
    let cfg = SafetyFilterConfig {
        elbow_margin: Some(JointMargin {
            joint: 6,
            ..elbow_margin()
        }),
        ..base
    };
    cfg.validate()
        .expect("the joint index is checked against the model");
    let err = SafetyFilter::new(&model, cfg).expect_err("no joint 6");
    assert!(err.to_string().contains("elbow_margin.joint"), "{err}");
    let cfg = SafetyFilterConfig {
        wrist_margin: Some(JointMargin {
            joint: 9,
            ..wrist_margin()
        }),
        ..base
    };
    let err = SafetyFilter::new(&model, cfg).expect_err("no joint 9");
    assert!(err.to_string().contains("wrist_margin.joint"), "{err}");
}
