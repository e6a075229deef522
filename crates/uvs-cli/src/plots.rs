//! The PNG plots of a run (plotters, bitmap backend), drawn from the logged series.
//!
//! Text is rendered with ab_glyph from a TrueType font read at run time (no fontconfig or
//! freetype): `$UVS_PLOT_FONT`, else DejaVu Sans (Debian `fonts-dejavu-core`) or Liberation Sans.

use std::error::Error;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use uvs_sim::metrics::{PhaseKind, SETTLE_BAND_MM};

use crate::log::FORCE_NAMES;
use crate::report::{RunLog, Series};

type Res = Result<(), Box<dyn Error>>;

const FONT_PATHS: [&str; 4] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

/// Register the font once; `Err` says why there is none.
fn font() -> Result<(), String> {
    static FONT: OnceLock<Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        let env = std::env::var("UVS_PLOT_FONT").ok();
        let candidates: Vec<String> = env
            .iter()
            .cloned()
            .chain(FONT_PATHS.iter().map(|s| (*s).to_string()))
            .collect();
        for (k, path) in candidates.iter().enumerate() {
            let registered = std::fs::read(path).map_err(|e| e.to_string()).and_then(|bytes| {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                    .map_err(|_| "not a TrueType font".to_string())
            });
            match registered {
                Ok(()) => return Ok(()),
                // The font asked for is not silently replaced by another.
                Err(e) if k == 0 && env.is_some() => {
                    eprintln!("warning: UVS_PLOT_FONT={path}: {e}; trying the system fonts");
                }
                Err(_) => {}
            }
        }
        Err(format!(
            "no TrueType font found for the plot labels (tried {}; set UVS_PLOT_FONT or install fonts-dejavu-core)",
            candidates.join(", ")
        ))
    })
    .clone()
}

const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// A line of a panel.
struct Line<'a> {
    label: String,
    color: RGBColor,
    x: &'a [f64],
    y: Vec<f64>,
    dashed: bool,
}

/// A panel: lines, horizontal reference lines, labelled vertical event lines, shaded x-bands
/// (each with a legend entry per label) and labelled points.
struct Panel<'a> {
    title: String,
    x_desc: &'a str,
    y_desc: String,
    lines: Vec<Line<'a>>,
    hlines: Vec<(String, f64, RGBColor)>,
    /// Events: (time, label written at the top of the line).
    vlines: Vec<(f64, String)>,
    y_clip: Option<(f64, f64)>,
    /// Draw y on a log scale (the values must be > 0; the others are left out).
    log_y: bool,
    /// What an empty panel says (no finite value in any line).
    empty_note: String,
    equal_aspect: bool,
    bands: Vec<Band>,
    marks: Vec<Mark>,
}

/// How many times the trajectories plot marks the person at.
const PERSON_MARKS: usize = 4;

/// A shaded stretch `[x0, x1]` of a panel, the whole height.
#[derive(Clone, Copy)]
struct Band {
    label: &'static str,
    x0: f64,
    x1: f64,
    color: RGBColor,
}

/// A point drawn as a dot with a label beside it.
struct Mark {
    label: String,
    x: f64,
    y: f64,
    color: RGBColor,
}

/// Split at non-finite points: each run of finite points is drawn as its own polyline.
fn runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for (a, b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            if let Some(last) = out.last_mut() {
                last.push((*a, *b));
            }
        } else if out.last().is_some_and(|l| !l.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    (lo <= hi).then(|| {
        let pad = ((hi - lo) * 0.05).max(1e-3);
        (lo - pad, hi + pad)
    })
}

/// The legend corner the drawn shapes cross least, and how much they cross it (the sum over
/// the shapes of the share of their points under it).
fn emptiest_corner(
    lines: &[(Vec<(f64, f64)>, bool)],
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> (SeriesLabelPosition, f64) {
    // A legend takes about the outer 35 % of the width and 30 % of the height.
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    // Each drawn thing counts by the share of its points under the corner, so a reference
    // line of 21 points weighs as much as a curve of 70,000.
    let covered = |right: bool, upper: bool| {
        lines
            .iter()
            .filter(|(pts, _)| !pts.is_empty())
            .map(|(pts, _)| {
                let inside = pts
                    .iter()
                    .filter(|(x, y)| {
                        let u = (x - x0) / (x1 - x0);
                        let v = (y - y0) / (y1 - y0);
                        (if right { u > 0.65 } else { u < 0.35 })
                            && (if upper { v > 0.7 } else { v < 0.3 })
                    })
                    .count();
                inside as f64 / pts.len() as f64
            })
            .sum::<f64>()
    };
    corners
        .into_iter()
        .map(|(c, right, upper)| (c, covered(right, upper)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((SeriesLabelPosition::UpperRight, 0.0))
}

fn draw_panel(area: &DrawingArea<BitMapBackend<'_>, Shift>, p: &Panel<'_>) -> Res {
    // On a log scale every value is drawn as its log10 (and labelled back in its units).
    let to_y = |v: f64| {
        if !p.log_y {
            v
        } else if v > 0.0 {
            v.log10()
        } else {
            f64::NAN
        }
    };
    let ys_of: Vec<Vec<f64>> = p
        .lines
        .iter()
        .map(|l| l.y.iter().map(|v| to_y(*v)).collect())
        .collect();
    let xs = p
        .lines
        .iter()
        .flat_map(|l| l.x.iter().copied())
        .chain(p.marks.iter().map(|m| m.x));
    let (x0, x1) = range(xs).unwrap_or((0.0, 1.0));
    let ys = ys_of
        .iter()
        .flat_map(|y| y.iter().copied())
        .chain(p.hlines.iter().map(|h| to_y(h.1)))
        .chain(p.marks.iter().map(|m| m.y));
    let (mut y0, mut y1) = range(ys).unwrap_or((0.0, 1.0));
    if let Some((lo, hi)) = p.y_clip {
        y0 = y0.max(lo);
        y1 = y1.min(hi);
        if y0 >= y1 {
            (y0, y1) = (lo, hi);
        }
    }
    let (mut x0, mut x1) = (x0, x1);
    if !p.marks.is_empty() {
        // Room for the labels right of the dots.
        x1 += 0.12 * (x1 - x0);
    }
    if p.equal_aspect {
        // Same metres per pixel on both axes.
        let (w, h) = area.dim_in_pixel();
        let scale = ((x1 - x0) / f64::from(w.max(1))).max((y1 - y0) / f64::from(h.max(1)));
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let (hw, hh) = (
            scale * f64::from(w) / 2.0 * 0.95,
            scale * f64::from(h) / 2.0 * 0.8,
        );
        (x0, x1, y0, y1) = (cx - hw, cx + hw, cy - hh, cy + hh);
    }
    // Where the legend goes: the corner the curves and reference lines cross least; where
    // they cross every corner, headroom is added above them for it.
    let mut shapes: Vec<(Vec<(f64, f64)>, bool)> = p
        .hlines
        .iter()
        .map(|h| to_y(h.1))
        .filter(|y| y.is_finite())
        .map(|y| {
            let pts = (0..=20).map(|k| (x0 + (x1 - x0) * f64::from(k) / 20.0, y));
            (pts.collect(), true)
        })
        .collect();
    for (l, ys) in p.lines.iter().zip(&ys_of) {
        shapes.extend(runs(l.x, ys).into_iter().map(|r| (r, l.dashed)));
    }
    let (mut legend_at, crossed) = emptiest_corner(&shapes, (x0, x1), (y0, y1));
    // (Not past a clip: a panel zoomed to a range keeps it.)
    let headroom = y1 + 0.45 * (y1 - y0);
    if crossed > 0.01
        && !p.equal_aspect
        && p.marks.is_empty()
        && headroom <= p.y_clip.map_or(f64::INFINITY, |c| c.1)
    {
        y1 = headroom;
        legend_at = if matches!(
            legend_at,
            SeriesLabelPosition::UpperLeft | SeriesLabelPosition::LowerLeft
        ) {
            SeriesLabelPosition::UpperLeft
        } else {
            SeriesLabelPosition::UpperRight
        };
    }
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(65)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let log_label = |v: &f64| {
        let x = 10f64.powf(*v);
        if x >= 10.0 {
            format!("{x:.0}")
        } else {
            let digits = (-x.log10().floor()).max(0.0) as usize + 1;
            format!("{x:.digits$}")
        }
    };
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(p.x_desc)
        .y_desc(p.y_desc.as_str())
        .label_style(("sans-serif", 14))
        .light_line_style(WHITE.mix(0.0));
    if p.log_y {
        mesh.y_label_formatter(&log_label);
    }
    mesh.draw()?;
    let has_data = ys_of
        .iter()
        .zip(&p.lines)
        .any(|(y, l)| !runs(l.x, y).is_empty());
    if !has_data && !p.empty_note.is_empty() {
        let (w, h) = area.dim_in_pixel();
        area.draw(&Text::new(
            p.empty_note.clone(),
            (w as i32 / 2 - 4 * p.empty_note.len() as i32, h as i32 / 2),
            ("sans-serif", 18).into_font().color(&BLACK.mix(0.6)),
        ))?;
    }
    let mut labelled: Vec<&str> = Vec::new();
    for b in &p.bands {
        let color = b.color;
        let (x0b, x1b) = (b.x0.max(x0), b.x1.min(x1));
        if x1b < x0b {
            continue;
        }
        let series = chart.draw_series(std::iter::once(Rectangle::new(
            [(x0b, y0), (x1b, y1)],
            color.mix(0.25).filled(),
        )))?;
        if !labelled.contains(&b.label) {
            labelled.push(b.label);
            series.label(b.label).legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 20, y + 5)], color.mix(0.4).filled())
            });
        }
    }
    for (t, label) in &p.vlines {
        if !(x0..=x1).contains(t) {
            continue;
        }
        chart.draw_series(LineSeries::new(
            vec![(*t, y0), (*t, y1)],
            ShapeStyle::from(&BLACK.mix(0.5)).stroke_width(1),
        ))?;
        chart.draw_series(std::iter::once(
            EmptyElement::at((*t, y1))
                + Text::new(label.clone(), (4, 4), ("sans-serif", 13).into_font()),
        ))?;
    }
    for (label, y, c) in &p.hlines {
        let color = *c;
        let y = to_y(*y);
        if !y.is_finite() {
            continue;
        }
        let style = ShapeStyle::from(&color).stroke_width(2);
        chart
            .draw_series(DashedLineSeries::new(vec![(x0, y), (x1, y)], 6, 4, style))?
            .label(label.as_str())
            // The legend's sample is dashed like the line.
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (6, 0)], style)
                    + PathElement::new(vec![(10, 0), (16, 0)], style)
                    + PathElement::new(vec![(20, 0), (22, 0)], style)
            });
    }
    for (l, ys) in p.lines.iter().zip(&ys_of) {
        let color = l.color;
        // Width 1: plotters joins thick polylines with unbounded miters, which spike at sharp turns.
        let style = ShapeStyle::from(&color).stroke_width(1);
        let mut first = true;
        for run in runs(l.x, ys) {
            let series = if run.len() == 1 {
                chart.draw_series(run.into_iter().map(|pt| Circle::new(pt, 2, style.filled())))?
            } else if l.dashed {
                chart.draw_series(DashedLineSeries::new(run, 4, 3, style))?
            } else {
                chart.draw_series(LineSeries::new(run, style))?
            };
            if first {
                let dashed = l.dashed;
                // The legend's sample is drawn like the line: dashed or solid.
                let (end, restart) = if dashed { (8, 12) } else { (22, 22) };
                series.label(l.label.as_str()).legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (end, 0)], style)
                        + PathElement::new(vec![(restart, 0), (22, 0)], style)
                });
                first = false;
            }
        }
    }
    for m in &p.marks {
        let style = ShapeStyle::from(&m.color).filled();
        chart.draw_series(std::iter::once(
            EmptyElement::at((m.x, m.y))
                + Circle::new((0, 0), 5, style)
                + Text::new(m.label.clone(), (7, -16), ("sans-serif", 14)),
        ))?;
    }
    if has_data || !p.hlines.is_empty() {
        // Off the curves: the corner they cross least.
        chart
            .configure_series_labels()
            .position(legend_at)
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}

fn figure(path: &Path, size: (u32, u32), grid: (usize, usize), panels: &[Panel<'_>]) -> Res {
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly(grid);
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    root.present()?;
    Ok(())
}

fn line<'a>(label: &str, color: RGBColor, x: &'a [f64], y: Vec<f64>) -> Line<'a> {
    Line {
        label: label.to_string(),
        color,
        x,
        y,
        dashed: false,
    }
}

/// Draw every plot into `dir`; the files written, or why there are none.
pub fn draw_all(log: &RunLog, s: &Series, dir: &Path) -> Result<Vec<PathBuf>, String> {
    font()?;
    let info = &log.info;
    let t = &s.t[..];
    let moves: Vec<(f64, String)> = info
        .rig_move_times_s
        .iter()
        .map(|t| (*t, "rig move".to_string()))
        .collect();
    let time = "time (s)";
    let mut written = Vec::new();
    let mut go = |name: &str, size, grid, panels: Vec<Panel<'_>>| -> Result<(), String> {
        let path = dir.join(name);
        figure(&path, size, grid, &panels).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
        Ok(())
    };
    let panel = |title: &str, y_desc: &str, lines, hlines, vlines: Vec<(f64, String)>| Panel {
        title: title.to_string(),
        x_desc: time,
        y_desc: y_desc.to_string(),
        lines,
        hlines,
        vlines,
        y_clip: None,
        log_y: false,
        empty_note: "nothing to draw in this run".to_string(),
        equal_aspect: false,
        bands: vec![],
        marks: vec![],
    };

    // Fig. 7: calibration error over time, rig moves marked.
    go(
        "calibration.png",
        (1200, 800),
        (2, 1),
        // On a log scale: the steady state (hundredths of a degree, tenths of a millimetre)
        // stays readable next to a rig move's error of degrees and centimetres.
        vec![
            Panel {
                log_y: true,
                empty_note: "no calibration estimate in this run".to_string(),
                ..panel(
                    "Calibration error: rotation (log scale)",
                    "rotation error (deg)",
                    vec![line(
                        "rotation error",
                        COLORS[0],
                        t,
                        s.calib_rot_deg.clone(),
                    )],
                    vec![],
                    moves.clone(),
                )
            },
            Panel {
                log_y: true,
                empty_note: "no calibration estimate in this run".to_string(),
                ..panel(
                    "Calibration error over the workspace grid (log scale)",
                    "workspace RMS error (mm)",
                    vec![line("workspace error", COLORS[1], t, s.calib_ws_mm.clone())],
                    vec![],
                    moves.clone(),
                )
            },
        ],
    )?;

    // Fig. 9: top and side views of the tracking: the flange and the target in tracking mode
    // (NaN elsewhere, so no segment joins two stints), the person's head as a dot at a few
    // labelled times.
    let tracked = |v: &[nalgebra::Vector3<f64>], i: usize| {
        v.iter()
            .zip(&s.in_tracking)
            .map(|(p, tracking)| if *tracking { p[i] } else { f64::NAN })
            .collect::<Vec<_>>()
    };
    let fx = tracked(&s.flange, 0);
    let tx = tracked(&s.target, 0);
    let tracking_ticks: Vec<usize> = (0..t.len()).filter(|&k| s.in_tracking[k]).collect();
    let head = &s.person[0];
    let person_at: Vec<usize> = (0..PERSON_MARKS)
        .filter_map(|m| {
            let k = *tracking_ticks.get(m * tracking_ticks.len() / PERSON_MARKS)?;
            head.get(k)
                .is_some_and(|p| p.iter().all(|v| v.is_finite()))
                .then_some(k)
        })
        .collect();
    let view = |title: &str, y_desc: &str, axis: usize| {
        let lines = vec![
            line(
                "flange (tracking)",
                COLORS[0],
                &fx,
                tracked(&s.flange, axis),
            ),
            line(
                "target (tracking)",
                COLORS[2],
                &tx,
                tracked(&s.target, axis),
            ),
        ];
        let marks = person_at
            .iter()
            .map(|&k| Mark {
                label: format!("person {:.0} s", t[k]),
                x: head[k].x,
                y: head[k][axis],
                color: COLORS[4],
            })
            .collect();
        Panel {
            title: title.to_string(),
            x_desc: "x (m)",
            y_desc: y_desc.to_string(),
            lines,
            hlines: if axis == 2 {
                vec![(
                    "table top".to_string(),
                    info.table_height_m,
                    RGBColor(140, 86, 75),
                )]
            } else {
                vec![]
            },
            vlines: vec![],
            y_clip: None,
            log_y: false,
            empty_note: "the arm was never in tracking mode with the target seen".to_string(),
            equal_aspect: true,
            bands: vec![],
            marks,
        }
    };
    go(
        "trajectories.png",
        (1400, 700),
        (1, 2),
        vec![
            view("Top view (base frame)", "y (m)", 1),
            view("Side view (base frame)", "z (m)", 2),
        ],
    )?;

    // Distances with thresholds.
    let mut human = panel(
        "True arm-person distance",
        "distance (m)",
        vec![line("arm to person", COLORS[0], t, s.human_m.clone())],
        vec![
            (
                "protective distance".to_string(),
                info.protective_distance_m,
                COLORS[3],
            ),
            (
                "field threshold".to_string(),
                info.field_thresholds_m.human,
                COLORS[7],
            ),
        ],
        moves.clone(),
    );
    human.y_clip = Some((-0.05, 2.0));
    human.empty_note = "no person in this run".to_string();
    let mut table = panel(
        "True table clearance",
        "clearance (m)",
        vec![line("arm to table", COLORS[1], t, s.table_m.clone())],
        vec![
            ("contact (0)".to_string(), 0.0, COLORS[3]),
            (
                "field threshold".to_string(),
                info.field_thresholds_m.table,
                COLORS[7],
            ),
        ],
        vec![],
    );
    table.y_clip = Some((-0.05, 2.0));
    let mut selfd = panel(
        "True link-link distance",
        "distance (m)",
        vec![line("link to link", COLORS[2], t, s.self_m.clone())],
        vec![
            ("contact (0)".to_string(), 0.0, COLORS[3]),
            (
                "field threshold".to_string(),
                info.field_thresholds_m.self_collision,
                COLORS[7],
            ),
        ],
        vec![],
    );
    selfd.y_clip = Some((-0.05, 2.0));
    go(
        "distances.png",
        (1200, 1100),
        (3, 1),
        vec![human, table, selfd],
    )?;

    // Tracking error, its phases shaded; the second panel is the same, zoomed to the steady
    // following.
    let bands: Vec<Band> = log
        .phases
        .iter()
        .map(|p| {
            let (label, color) = match p.kind {
                PhaseKind::Acquisition => ("acquisition", COLORS[1]),
                PhaseKind::Recovery => ("recovery", COLORS[4]),
                PhaseKind::Steady => ("steady", COLORS[2]),
                PhaseKind::Constrained => ("goal out of reach", COLORS[7]),
            };
            Band {
                label,
                x0: p.t0_s,
                x1: p.t1_s,
                color,
            }
        })
        .collect();
    let error_panel = |title: &str, y_clip: Option<(f64, f64)>| Panel {
        y_clip,
        bands: bands.to_vec(),
        empty_note: "the arm was never in tracking mode with the target seen".to_string(),
        ..panel(
            title,
            "flange to goal (mm)",
            vec![line("position error", COLORS[0], t, s.tracking_mm.clone())],
            vec![(
                format!("settling band ({SETTLE_BAND_MM:.0} mm)"),
                SETTLE_BAND_MM,
                COLORS[3],
            )],
            moves.clone(),
        )
    };
    go(
        "tracking.png",
        (1200, 900),
        (2, 1),
        vec![
            error_panel(
                "Tracking error (tracking mode, target seen by both cameras)",
                None,
            ),
            error_panel("The same, up to 150 mm", Some((0.0, 150.0))),
        ],
    )?;

    // Joint angles against limits.
    let joints: Vec<Panel<'_>> =
        s.q.iter()
            .enumerate()
            .map(|(j, q)| {
                let name = info
                    .joint_names
                    .get(j)
                    .cloned()
                    .unwrap_or_else(|| format!("joint {}", j + 1));
                let mut hl = Vec::new();
                if let Some(lo) = info.lower.get(j).filter(|v| v.is_finite()) {
                    hl.push(("lower limit".to_string(), *lo, COLORS[3]));
                }
                if let Some(hi) = info.upper.get(j).filter(|v| v.is_finite()) {
                    hl.push(("upper limit".to_string(), *hi, COLORS[3]));
                }
                panel(
                    &name,
                    "angle (rad)",
                    vec![line("q", COLORS[0], t, q.clone())],
                    hl,
                    vec![],
                )
            })
            .collect();
    let rows = joints.len().div_ceil(2).max(1);
    go("joints.png", (1400, 350 * rows as u32), (rows, 2), joints)?;

    // Each force over time.
    let forces: Vec<Panel<'_>> = FORCE_NAMES
        .iter()
        .enumerate()
        .map(|(k, name)| {
            panel(
                &format!("|F| {}", name.replace('_', " ")),
                "force (N)",
                vec![line(name, COLORS[k % COLORS.len()], t, s.forces[k].clone())],
                vec![],
                vec![],
            )
        })
        .collect();
    let rows = forces.len().div_ceil(2);
    go("forces.png", (1400, 300 * rows as u32), (rows, 2), forces)?;
    Ok(written)
}

/// A vertical line of a histogram: a bound or an aim, labelled in the legend.
pub struct Marker {
    /// The legend's text.
    pub label: String,
    /// Where (in the values' unit).
    pub x: f64,
}

/// A histogram's content.
pub struct Histogram<'a> {
    /// The title (what is counted is added to it).
    pub title: &'a str,
    /// The x axis (the values' unit).
    pub x_desc: &'a str,
    /// What one value is (`runs`, `rig moves`): the y axis.
    pub counted: &'a str,
    /// What a value that is not finite means (`without a value`, `never recalibrated`).
    pub missing: &'a str,
    /// The values (those that are not finite are counted, not drawn).
    pub values: Vec<f64>,
    /// Bounds and aims, drawn as dashed vertical lines.
    pub markers: Vec<Marker>,
}

/// Draw `h` into `path`.
pub fn histogram(path: &Path, h: &Histogram<'_>) -> Result<(), String> {
    font()?;
    draw_histogram(path, h).map_err(|e| format!("{}: {e}", path.display()))
}

fn draw_histogram(path: &Path, h: &Histogram<'_>) -> Res {
    let finite: Vec<f64> = h.values.iter().copied().filter(|v| v.is_finite()).collect();
    let missing = h.values.len() - finite.len();
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let marks = h.markers.iter().map(|m| m.x);
    let (lo, hi) = match range(finite.iter().copied().chain(marks.clone())) {
        // Nothing but the markers: from zero to past the farthest one.
        Some(_) if finite.is_empty() => range(marks.chain([0.0]))
            .map_or((0.0, 1.0), |(a, b)| (a.min(0.0), b.max(a + 1e-9) * 1.5)),
        Some(r) => r,
        None => (0.0, 1.0),
    };
    let pad = 0.04 * (hi - lo).max(1e-9);
    let (x0, x1) = (lo - pad, hi + pad);
    // Square-root rule, between 10 and 60 bins.
    let bins = ((finite.len() as f64).sqrt().ceil() as usize).clamp(10, 60);
    let width = (x1 - x0) / bins as f64;
    let mut counts = vec![0usize; bins];
    for v in &finite {
        let k = (((v - x0) / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(0).max(1) as f64 * 1.25;
    let mut caption = format!("{} ({} {}", h.title, h.values.len(), h.counted);
    if missing > 0 {
        caption.push_str(&format!("; {missing} {}", h.missing));
    }
    caption.push(')');
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(x0..x1, 0.0..top)?;
    chart
        .configure_mesh()
        .x_desc(h.x_desc)
        .y_desc(h.counted)
        // Counts are whole: no "20.0" on the axis (and no ticks between whole counts).
        .y_label_formatter(&|y| {
            if (y - y.round()).abs() < 1e-9 {
                format!("{y:.0}")
            } else {
                String::new()
            }
        })
        .label_style(("sans-serif", 14))
        .draw()?;
    chart.draw_series(counts.iter().enumerate().map(|(k, &c)| {
        let a = x0 + k as f64 * width;
        Rectangle::new(
            [(a, 0.0), (a + width, c as f64)],
            COLORS[0].mix(0.7).filled(),
        )
    }))?;
    for (i, m) in h.markers.iter().enumerate() {
        let color = COLORS[(i + 3) % COLORS.len()];
        let dashes = (0..40).map(|k| {
            let y = top * f64::from(k) / 40.0;
            [(m.x, y), (m.x, y + top / 80.0)]
        });
        chart
            .draw_series(dashes.map(|seg| PathElement::new(seg.to_vec(), color.stroke_width(2))))?
            .label(m.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
    }
    if !h.markers.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    root.present()?;
    Ok(())
}
