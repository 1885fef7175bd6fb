//! The time-against-error plot: one log-log panel per group, the front joined by a line,
//! candela's defaults filled and ringed, the bandwidth and arithmetic floors as dashed lines; the
//! adapter in the title.

use std::path::Path;
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::markdown::sci;
use super::{Group, Report, Role};
use candela::Error;

/// The plot's width and height in pixels (the SVG's in user units).
pub const SIZE: (u32, u32) = (WIDTH, HEIGHT);
const WIDTH: u32 = 1500;
const HEIGHT: u32 = 1850;

fn plot_error(path: &Path) -> impl Fn(String) -> Error + '_ {
    move |message| Error::Write {
        path: path.display().to_string(),
        source: std::io::Error::other(message),
    }
}

/// Text needs a font; the bundled one keeps the plot the same on every machine.
fn register_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(
                "sans-serif",
                FontStyle::Normal,
                epaint_default_fonts::UBUNTU_LIGHT,
            )
            .map_err(|_| "the bundled font does not load".to_string())
        })
        .clone()
}

/// Writes the plot as SVG.
pub(crate) fn svg(report: &Report, path: &Path) -> Result<(), Error> {
    let fail = plot_error(path);
    register_font().map_err(&fail)?;
    {
        let root = SVGBackend::new(path, (WIDTH, HEIGHT)).into_drawing_area();
        draw(report, &root).map_err(&fail)?;
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    Ok(())
}

/// Writes the plot as PNG.
pub(crate) fn png(report: &Report, path: &Path) -> Result<(), Error> {
    let fail = plot_error(path);
    register_font().map_err(&fail)?;
    let mut rgb = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (WIDTH, HEIGHT)).into_drawing_area();
        draw(report, &root).map_err(&fail)?;
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    let file = std::fs::File::create(path).map_err(|source| Error::Write {
        path: path.display().to_string(),
        source,
    })?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), WIDTH, HEIGHT);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| fail(e.to_string()))?;
    writer
        .write_image_data(&rgb)
        .map_err(|e| fail(e.to_string()))?;
    writer.finish().map_err(|e| fail(e.to_string()))?;
    Ok(())
}

fn draw<DB: DrawingBackend>(report: &Report, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
    let text = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(text)?;
    let title = format!("candela: time against error on {}", report.adapter);
    let root = root.titled(&title, ("sans-serif", 22)).map_err(text)?;
    let panels = root.split_evenly((4, 3));
    for (group, area) in report.groups.iter().zip(panels.iter()) {
        if group.rows.iter().any(|r| r.light_count.is_some()) {
            count_panel(group, area).map_err(text)?;
        } else {
            panel(group, area).map_err(text)?;
        }
    }
    if let Some(area) = panels.get(report.groups.len()) {
        legend(report, area).map_err(text)?;
    }
    Ok(())
}

/// The smallest and largest of `values` (infinity and 0 for none).
fn extent(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)))
}

/// Where a non-finite error is drawn: past the largest finite one.
fn shown_error(error: f64, right: f64) -> f64 {
    if error.is_finite() { error } else { right }
}

fn panel<DB: DrawingBackend>(
    group: &Group,
    area: &DrawingArea<DB, Shift>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let measured: Vec<_> = group
        .rows
        .iter()
        .filter(|r| r.role != Role::Floor && r.time.median > 0.0)
        .filter_map(|r| r.errors.map(|e| (r, e.max)))
        .collect();
    let floor = group.role(Role::Floor).map(|r| r.time.median * 1e9);
    let arithmetic = group
        .role(Role::ArithmeticFloor)
        .map(|r| r.time.median * 1e9);
    let finite: Vec<f64> = measured
        .iter()
        .map(|(_, e)| *e)
        .filter(|e| e.is_finite() && *e > 0.0)
        .collect();
    let (mut lo, mut hi) = extent(&finite);
    if finite.is_empty() {
        (lo, hi) = (1e-8, 1.0);
    }
    let right = hi * 10.0;
    // Room on the right for the labels of the least accurate variants.
    let (x0, x1) = (lo / 4.0, right * 60.0);
    let times: Vec<f64> = measured
        .iter()
        .map(|(r, _)| r.time.median * 1e9)
        .chain(floor)
        .chain(arithmetic)
        .collect();
    let (t0, t1) = extent(&times);
    // At least a factor of 10, so a log axis has labelled ticks.
    let (y0, y1) = if times.is_empty() {
        (0.1, 10.0)
    } else {
        let middle = (t0 * t1).sqrt();
        let half = (t1 / t0).sqrt().max(10f64.sqrt()) * 1.3;
        (middle / half, middle * half)
    };
    let mut chart = ChartBuilder::on(area)
        .caption(&group.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(58)
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())?;
    chart
        .configure_mesh()
        .x_desc(format!("max error ({})", group.unit.describe()))
        .y_desc("ns per element")
        .x_label_formatter(&|x| sci(*x))
        .y_label_formatter(&|y| format!("{y}"))
        .y_labels(12)
        .label_style(("sans-serif", 12))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let lines = [
        (floor, "bandwidth floor", RGBColor(120, 120, 120), 6),
        (arithmetic, "arithmetic floor", RGBColor(150, 60, 150), 2),
    ];
    for (at, label, color, dash) in lines {
        let Some(f) = at else { continue };
        chart.draw_series(DashedLineSeries::new(
            [(x0, f), (x1, f)],
            dash,
            4,
            color.stroke_width(1),
        ))?;
        chart.draw_series(std::iter::once(Text::new(
            label,
            (x0 * 1.3, f * 1.08),
            ("sans-serif", 12).into_font().color(&color),
        )))?;
    }
    let blue = RGBColor(31, 97, 170);
    let orange = RGBColor(214, 110, 20);
    let mut front: Vec<(f64, f64)> = measured
        .iter()
        .filter(|(r, _)| r.on_front == Some(true))
        .map(|(r, e)| (shown_error(*e, right), r.time.median * 1e9))
        .collect();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    if group.front && front.len() > 1 {
        chart.draw_series(LineSeries::new(front, blue.stroke_width(2)))?;
    }
    // Labels are placed greedily, in pixels: the first of a few spots beside the point that
    // overlaps no label or point already drawn.
    let pixel = |at: (f64, f64)| chart.backend_coord(&at);
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    let mut taken: Vec<(i32, i32, i32, i32)> = measured
        .iter()
        .map(|(row, error)| {
            let (x, y) = pixel((shown_error(*error, right), row.time.median * 1e9));
            (x - 10, y - 10, x + 10, y + 10)
        })
        .collect();
    let mut labels = Vec::new();
    for (row, error) in &measured {
        let at = (shown_error(*error, right), row.time.median * 1e9);
        let color = if row.on_front == Some(false) {
            orange
        } else {
            blue
        };
        let label = if error.is_finite() {
            row.name.clone()
        } else {
            format!("{} (not finite)", row.name)
        };
        let (w, h) = (6 * label.chars().count() as i32 + 4, 14);
        let (px, py) = pixel(at);
        let left = -12 - w;
        let spots = [
            (12, -16),
            (12, 4),
            (12, -30),
            (12, 18),
            (12, -44),
            (12, 32),
            (left, -16),
            (left, 4),
            (left, -30),
            (left, 18),
        ];
        let overlaps = |(dx, dy): (i32, i32), taken: &[(i32, i32, i32, i32)]| {
            let (x0, y0) = (px + dx, py + dy);
            let outside = x0 < xs.start || x0 + w > xs.end || y0 < ys.start || y0 + h > ys.end;
            outside
                || taken
                    .iter()
                    .filter(|&&(a, b, c, d)| {
                        !(a == px - 10 && b == py - 10 && c == px + 10 && d == py + 10)
                    })
                    .any(|&(a, b, c, d)| x0 < c && a < x0 + w && y0 < d && b < y0 + h)
        };
        let spots: Vec<(i32, i32)> = if error.is_finite() {
            spots.to_vec()
        } else {
            spots.iter().copied().filter(|&(dx, _)| dx < 0).collect()
        };
        let (dx, dy) = spots
            .iter()
            .copied()
            .find(|&spot| !overlaps(spot, &taken))
            .unwrap_or(spots[0]);
        taken.push((px + dx, py + dy, px + dx + w, py + dy + h));
        labels.push((row.role, at, color, label, (dx, dy)));
    }
    for (role, at, color, label, (dx, dy)) in labels {
        let style = ("sans-serif", 12).into_font().color(&RGBColor(40, 40, 40));
        let marker = if role == Role::Default {
            EmptyElement::at(at)
                + Circle::new((0, 0), 7, color.filled())
                + Circle::new((0, 0), 10, BLACK.stroke_width(1))
                + Text::new(label, (dx, dy), style)
        } else {
            EmptyElement::at(at)
                + Circle::new((0, 0), 5, color.stroke_width(2))
                + Circle::new((0, 0), 1, color.filled())
                + Text::new(label, (dx, dy), style)
        };
        chart.draw_series(std::iter::once(marker))?;
    }
    Ok(())
}

/// A group that varies the number of lights: ns per element against the count, log-log, one
/// line per series, candela's default ringed.
fn count_panel<DB: DrawingBackend>(
    group: &Group,
    area: &DrawingArea<DB, Shift>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let mut series: Vec<(&str, Vec<(f64, f64)>)> = Vec::new();
    for row in &group.rows {
        let Some(l) = &row.light_count else { continue };
        let at = (f64::from(l.lights), row.time.median * 1e9);
        match series.iter_mut().find(|(name, _)| *name == l.series) {
            Some((_, points)) => points.push(at),
            None => series.push((&l.series, vec![at])),
        }
    }
    let times: Vec<f64> = series
        .iter()
        .flat_map(|(_, p)| p.iter().map(|&(_, t)| t))
        .filter(|t| *t > 0.0 && t.is_finite())
        .collect();
    let (t0, t1) = extent(&times);
    let (y0, y1) = if times.is_empty() {
        (0.1, 10.0)
    } else {
        (t0 / 1.5, t1 * 1.5)
    };
    let largest = series
        .iter()
        .flat_map(|(_, p)| p.iter().map(|&(n, _)| n))
        .fold(1.0f64, f64::max);
    let mut chart = ChartBuilder::on(area)
        .caption(&group.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(58)
        .build_cartesian_2d((0.8..largest * 1.25).log_scale(), (y0..y1).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("lights")
        .y_desc("ns per element")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y}"))
        .label_style(("sans-serif", 12))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let colors = [
        RGBColor(31, 97, 170),
        RGBColor(214, 110, 20),
        RGBColor(60, 150, 60),
        RGBColor(150, 60, 150),
        RGBColor(120, 120, 120),
        RGBColor(190, 40, 40),
        RGBColor(20, 160, 170),
    ];
    for (k, (name, points)) in series.iter().enumerate() {
        let color = colors[k % colors.len()];
        chart
            .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], color.stroke_width(2)));
        chart.draw_series(points.iter().map(|&at| Circle::new(at, 3, color.filled())))?;
    }
    if let Some(row) = group.default_row() {
        let at = (
            f64::from(row.light_count.as_ref().map_or(1, |l| l.lights)),
            row.time.median * 1e9,
        );
        chart.draw_series(std::iter::once(Circle::new(at, 8, BLACK.stroke_width(1))))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font(("sans-serif", 12))
        .background_style(WHITE.mix(0.8))
        .border_style(RGBColor(200, 200, 200))
        .draw()?;
    Ok(())
}

fn legend<DB: DrawingBackend>(
    report: &Report,
    area: &DrawingArea<DB, Shift>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = ("sans-serif", 15).into_font().color(&RGBColor(40, 40, 40));
    let lines = [
        "filled and ringed: candela's default".to_string(),
        "blue: on the front (nothing beats it on both)".to_string(),
        "orange: dominated".to_string(),
        "blue line: the front".to_string(),
        "grey dashes: the bandwidth floor".to_string(),
        "purple dashes: the arithmetic floor (lecture, no guards)".to_string(),
        "specialisation, vertex, materials, lights: each variant".to_string(),
        "    against its own model".to_string(),
        "lights: ns per element against the light count".to_string(),
        String::new(),
        format!(
            "{} elements a dispatch, {} rounds",
            report.elements, report.config.rounds
        ),
        format!(
            "device type {}{}",
            report.device_type,
            if report.predicated {
                ", branches predicated"
            } else {
                ""
            }
        ),
    ];
    for (i, line) in lines.iter().enumerate() {
        area.draw(&Text::new(
            line.as_str(),
            (30, 40 + 28 * i as i32),
            style.clone(),
        ))?;
    }
    Ok(())
}
