//! The error-against-run-time plot of `mxjit bench --plot` (plotters, SVG).

use std::path::Path;

use plotters::prelude::*;

use crate::bench::{GraphResult, Mode};

/// Errors below this are drawn at it (a log axis has no 0).
const FLOOR: f64 = 1e-9;

/// The color of a mode's markers.
fn color(m: Mode) -> RGBColor {
    match m {
        Mode::Interp64 => RGBColor(90, 90, 90),
        Mode::Interp32 => RGBColor(31, 119, 180),
        Mode::JitNone => RGBColor(255, 127, 14),
        Mode::Jit => RGBColor(44, 160, 44),
        Mode::JitFast => RGBColor(214, 39, 40),
        Mode::JitBatch => RGBColor(23, 190, 207),
        Mode::JitFastBatch => RGBColor(227, 119, 194),
        Mode::JitSoa => RGBColor(140, 86, 75),
        Mode::JitTrilinear => RGBColor(188, 189, 34),
        Mode::JitBake => RGBColor(0, 0, 128),
        Mode::Rust => RGBColor(148, 103, 189),
    }
}

/// The modes of one graph that no other mode beats in both time and error, fastest first.
pub fn pareto(g: &GraphResult) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = g
        .modes
        .iter()
        .map(|m| (m.ns_per_sample, m.err.max_abs.max(FLOOR)))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut front: Vec<(f64, f64)> = vec![];
    for p in pts {
        if front.last().is_none_or(|l| p.1 < l.1) {
            front.push(p);
        }
    }
    front
}

/// Plots max absolute error against ns per sample, log-log: a marker per mode and graph
/// (the color is the mode), each graph's Pareto front as a line labelled with its name.
pub fn error_vs_time(results: &[GraphResult], path: &Path) -> Result<(), String> {
    let all: Vec<(f64, f64)> = results
        .iter()
        .flat_map(|g| g.modes.iter())
        .map(|m| (m.ns_per_sample.max(1e-3), m.err.max_abs.max(FLOOR)))
        .collect();
    if all.is_empty() {
        return Err("nothing to plot".into());
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in &all {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    let (x0, x1) = (x0 / 1.5, x1 * 1.5);
    let (y0, y1) = (y0 / 3.0, y1 * 3.0);
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    let root = SVGBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "Error against run time ({} points per graph, 1 thread; errors below {FLOOR:e} drawn at it)",
                results.first().map_or(0, |g| g.points)
            ),
            ("sans-serif", 18),
        )
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("ns per sample")
        .y_desc("max abs error against interp64")
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .x_label_formatter(&|x| format!("{x:.0}"))
        .draw()
        .map_err(e)?;
    for g in results {
        let front = pareto(g);
        chart
            .draw_series(LineSeries::new(front.clone(), RGBColor(160, 160, 160)))
            .map_err(e)?;
        if let Some(&(x, y)) = front.last() {
            chart
                .draw_series(std::iter::once(Text::new(
                    g.name.clone(),
                    (x * 1.06, y),
                    ("sans-serif", 12),
                )))
                .map_err(e)?;
        }
    }
    for mode in Mode::ALL {
        let pts: Vec<(f64, f64)> = results
            .iter()
            .filter_map(|g| g.mode(mode))
            .map(|m| (m.ns_per_sample.max(1e-3), m.err.max_abs.max(FLOOR)))
            .collect();
        if pts.is_empty() {
            continue;
        }
        let c = color(mode);
        chart
            .draw_series(pts.into_iter().map(|p| Circle::new(p, 5, c.filled())))
            .map_err(e)?
            .label(mode.name())
            .legend(move |(x, y)| Circle::new((x, y), 5, c.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.9))
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}
