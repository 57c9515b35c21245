//! SVG figures with plotters' SVG backend (text is laid out by the viewer): the surface heat
//! map, the membership functions and the aggregated sets of `explain`.

use fuzzy::{Engine, Explanation, Surface, SurfaceAxes};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::series::DashedLineSeries;

const FONT: &str = "sans-serif";
// Font sizes below are plotters' sizes; its SVG backend writes them at about 0.8 of that in
// pixels, so 19 is a 15 px label.

/// Tableau 10: distinct colours that survive print and most colour-vision deficiencies when
/// paired with the line styles below.
const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

/// Dash patterns (dash, gap) in pixels; `None` is a solid line.
const DASHES: [Option<(u32, u32)>; 4] = [None, Some((10, 5)), Some((2, 4)), Some((18, 5))];

/// The viridis colour map at nine points (perceptually uniform, readable in grey).
const VIRIDIS: [(f64, f64, f64); 9] = [
    (68.0, 1.0, 84.0),
    (71.0, 44.0, 122.0),
    (59.0, 81.0, 139.0),
    (44.0, 113.0, 142.0),
    (33.0, 144.0, 141.0),
    (39.0, 173.0, 129.0),
    (92.0, 200.0, 99.0),
    (170.0, 220.0, 50.0),
    (253.0, 231.0, 37.0),
];

/// Colour levels of the heat map (cells of one level in a row merge into one rectangle).
const LEVELS: usize = 96;

const NO_VALUE: RGBColor = RGBColor(205, 205, 205);

fn viridis(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let s = t * (VIRIDIS.len() - 1) as f64;
    let k = (s.floor() as usize).min(VIRIDIS.len() - 2);
    let f = s - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round().clamp(0.0, 255.0) as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The colour level of `v` on `[lo, hi]`, or `None` for no value.
fn level(v: f64, lo: f64, hi: f64) -> Option<usize> {
    if !v.is_finite() {
        return None;
    }
    let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    Some(((t * LEVELS as f64) as usize).min(LEVELS - 1))
}

fn level_color(l: Option<usize>) -> RGBColor {
    l.map_or(NO_VALUE, |l| viridis((l as f64 + 0.5) / LEVELS as f64))
}

/// Cell edges around grid points: midpoints between neighbours, the ends at the ends.
fn edges(xs: &[f64]) -> Vec<f64> {
    let mut e = Vec::with_capacity(xs.len() + 1);
    e.push(xs.first().copied().unwrap_or(0.0));
    e.extend(xs.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(xs.last().copied().unwrap_or(0.0));
    e
}

fn err(e: impl std::fmt::Display) -> String {
    format!("cannot draw the figure: {e}")
}

/// The other inputs' fixed values, `a = 1, b = 2`.
fn fixed(engine: &Engine, s: &Surface, axes: SurfaceAxes) -> String {
    engine
        .inputs()
        .iter()
        .zip(&s.at)
        .enumerate()
        .filter(|(i, _)| *i != axes.x && *i != axes.y)
        .map(|(_, (v, a))| format!("{} = {a}", v.name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The surface as a heat map with a colour bar, axes named after the engine's inputs.
pub fn surface_svg(engine: &Engine, s: &Surface, axes: SurfaceAxes) -> Result<String, String> {
    let (lo, hi) = s.value_range().unwrap_or((0.0, 1.0));
    let (bar_lo, bar_hi) = if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, lo + 0.5)
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (860, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (head, body) = root.split_vertically(64);
        let title = format!(
            "{}: {} over {} and {}",
            engine.name(),
            s.output_name,
            s.x_name,
            s.y_name
        );
        let title = if engine.name().is_empty() {
            title.trim_start_matches(": ").to_owned()
        } else {
            title
        };
        head.draw(&Text::new(title, (24, 12), (FONT, 27).into_font()))
            .map_err(err)?;
        let mut sub = fixed(engine, s, axes);
        if s.missing > 0 {
            let note = format!("grey: no value ({} points)", s.missing);
            sub = if sub.is_empty() {
                note
            } else {
                format!("{sub}; {note}")
            };
        }
        if !sub.is_empty() {
            head.draw(&Text::new(
                sub,
                (24, 40),
                (FONT, 19).into_font().color(&RGBColor(80, 80, 80)),
            ))
            .map_err(err)?;
        }
        let (left, right) = body.split_horizontally(700);
        let (x0, x1) = (s.xs[0], s.xs[s.xs.len() - 1]);
        let (y0, y1) = (s.ys[0], s.ys[s.ys.len() - 1]);
        let mut chart = ChartBuilder::on(&left)
            .margin(14)
            .margin_right(24)
            .x_label_area_size(56)
            .y_label_area_size(76)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&s.x_name)
            .y_desc(&s.y_name)
            .label_style((FONT, 19))
            .axis_desc_style((FONT, 21))
            .draw()
            .map_err(err)?;
        let (ex, ey) = (edges(&s.xs), edges(&s.ys));
        let mut cells = Vec::new();
        for j in 0..s.ys.len() {
            let mut i = 0;
            while i < s.xs.len() {
                let l = level(s.value(i, j), lo, hi);
                let mut k = i + 1;
                while k < s.xs.len() && level(s.value(k, j), lo, hi) == l {
                    k += 1;
                }
                cells.push(Rectangle::new(
                    [(ex[i], ey[j]), (ex[k], ey[j + 1])],
                    level_color(l).filled(),
                ));
                i = k;
            }
        }
        chart.draw_series(cells).map_err(err)?;
        let mut bar = ChartBuilder::on(&right)
            .margin_top(14)
            .margin_bottom(70)
            .margin_left(8)
            .margin_right(20)
            .right_y_label_area_size(90)
            .build_cartesian_2d(0.0..1.0, bar_lo..bar_hi)
            .map_err(err)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&s.output_name)
            .y_label_style((FONT, 19))
            .axis_desc_style((FONT, 21))
            .draw()
            .map_err(err)?;
        let step = (bar_hi - bar_lo) / LEVELS as f64;
        bar.draw_series((0..LEVELS).map(|l| {
            let a = bar_lo + step * l as f64;
            Rectangle::new([(0.0, a), (1.0, a + step)], level_color(Some(l)).filled())
        }))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// Draws a legend strip: a line sample in each term's style, then its name, left to right.
fn legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, names: &[&str]) -> Result<(), String> {
    let (w, _) = area.dim_in_pixel();
    let (mut x, mut y) = (70i32, 8i32);
    for (t, name) in names.iter().enumerate() {
        let width = 44 + 9 * i32::try_from(name.chars().count()).unwrap_or(20);
        if x + width > i32::try_from(w).unwrap_or(i32::MAX) - 10 && x > 70 {
            x = 70;
            y += 22;
        }
        let style = COLORS[t % COLORS.len()].stroke_width(3);
        let line = [(x, y + 8), (x + 32, y + 8)];
        match DASHES[t % DASHES.len()] {
            None => area.draw(&PathElement::new(line, style)),
            Some((d, g)) => area.draw(&DashedPathElement::new(line, d, g, style)),
        }
        .map_err(err)?;
        area.draw(&Text::new(
            name.to_string(),
            (x + 38, y),
            (FONT, 19).into_font(),
        ))
        .map_err(err)?;
        x += width + 12;
    }
    Ok(())
}

type Var<'a> = (
    &'static str,
    &'a str,
    fuzzy::Universe,
    &'a [fuzzy::term::Term],
);

/// Every variable's membership functions, one panel each, terms told apart by colour and
/// line style, with a legend under each panel.
pub fn membership_svg(engine: &Engine) -> Result<String, String> {
    let vars: Vec<Var<'_>> = engine
        .inputs()
        .iter()
        .map(|v| ("input", v.name.as_str(), v.range, v.terms.as_slice()))
        .chain(
            engine
                .outputs()
                .iter()
                .map(|v| ("output", v.name.as_str(), v.range, v.terms.as_slice())),
        )
        .collect();
    if vars.is_empty() {
        return Err("the engine has no variables to plot".into());
    }
    let columns = vars.len().min(2);
    let rows = vars.len().div_ceil(columns);
    let (pw, ph) = (620u32, 380u32);
    let mut svg = String::new();
    {
        let height = 50 + ph * u32::try_from(rows).unwrap_or(1);
        let root =
            SVGBackend::with_string(&mut svg, (pw * u32::try_from(columns).unwrap_or(1), height))
                .into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (head, body) = root.split_vertically(50);
        let title = if engine.name().is_empty() {
            "membership functions".to_owned()
        } else {
            format!("{}: membership functions", engine.name())
        };
        head.draw(&Text::new(title, (24, 14), (FONT, 27).into_font()))
            .map_err(err)?;
        let panels = body.split_evenly((rows, columns));
        for ((role, name, range, terms), panel) in vars.iter().zip(&panels) {
            let names: Vec<&str> = terms.iter().map(fuzzy::term::Term::name).collect();
            let legend_rows = 1 + names.iter().map(|n| 56 + 9 * n.len()).sum::<usize>() / 520;
            let legend_h = 14 + 22 * u32::try_from(legend_rows).unwrap_or(1);
            let (plot, strip) = panel.split_vertically(ph - legend_h);
            let mut chart = ChartBuilder::on(&plot)
                .caption(format!("{role} {name}"), (FONT, 22))
                .margin(10)
                .margin_right(24)
                .x_label_area_size(48)
                .y_label_area_size(56)
                .build_cartesian_2d(range.min..range.max, 0.0..1.05)
                .map_err(err)?;
            chart
                .configure_mesh()
                .light_line_style(TRANSPARENT)
                .bold_line_style(RGBColor(215, 215, 215))
                .x_desc(*name)
                .y_desc("membership μ")
                .label_style((FONT, 19))
                .axis_desc_style((FONT, 19))
                .draw()
                .map_err(err)?;
            let n = 601;
            for (t, term) in terms.iter().enumerate() {
                let points: Vec<(f64, f64)> = (0..n)
                    .map(|k| {
                        let x = if k + 1 == n {
                            range.max
                        } else {
                            range.min + (range.max - range.min) * k as f64 / (n - 1) as f64
                        };
                        (x, term.membership(x).clamp(0.0, 1.05))
                    })
                    .collect();
                let style = COLORS[t % COLORS.len()].stroke_width(3);
                match DASHES[t % DASHES.len()] {
                    None => chart
                        .draw_series(LineSeries::new(points, style))
                        .map(|_| ()),
                    Some((d, g)) => chart
                        .draw_series(DashedLineSeries::new(points, d, g, style))
                        .map(|_| ()),
                }
                .map_err(err)?;
            }
            legend(&strip, &names)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The aggregated set of every output, filled, with the crisp value marked.
pub fn explain_svg(engine: &Engine, x: &Explanation) -> Result<String, String> {
    let n = x.outputs.len().max(1);
    let (pw, ph) = (760u32, 340u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (pw, 50 + ph * u32::try_from(n).unwrap_or(1)))
            .into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (head, body) = root.split_vertically(50);
        let inputs = engine
            .inputs()
            .iter()
            .zip(&x.inputs)
            .map(|(v, a)| format!("{} = {a}", v.name))
            .collect::<Vec<_>>()
            .join(", ");
        head.draw(&Text::new(
            format!("aggregated output at {inputs}"),
            (24, 14),
            (FONT, 25).into_font(),
        ))
        .map_err(err)?;
        for (o, panel) in x.outputs.iter().zip(body.split_evenly((n, 1))) {
            let range = engine
                .outputs()
                .iter()
                .find(|v| v.name == o.variable)
                .map(|v| v.range);
            let (lo, hi) = range.map_or((0.0, 1.0), |r| (r.min, r.max));
            let caption = match o.value {
                Some(v) => format!("{} = {v}", o.variable),
                None => format!("{}: no value (no rule fired)", o.variable),
            };
            let mut chart = ChartBuilder::on(&panel)
                .caption(caption, (FONT, 22))
                .margin(10)
                .margin_right(24)
                .x_label_area_size(48)
                .y_label_area_size(56)
                .build_cartesian_2d(lo..hi, 0.0..1.05)
                .map_err(err)?;
            chart
                .configure_mesh()
                .light_line_style(TRANSPARENT)
                .bold_line_style(RGBColor(215, 215, 215))
                .x_desc(&o.variable)
                .y_desc("membership μ")
                .label_style((FONT, 19))
                .axis_desc_style((FONT, 19))
                .draw()
                .map_err(err)?;
            let points: Vec<(f64, f64)> =
                o.xs.iter()
                    .copied()
                    .zip(o.samples.iter().copied())
                    .collect();
            chart
                .draw_series(
                    AreaSeries::new(points, 0.0, COLORS[0].mix(0.3))
                        .border_style(COLORS[0].stroke_width(2)),
                )
                .map_err(err)?;
            if let Some(v) = o.value {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(v, 0.0), (v, 1.05)],
                        8,
                        4,
                        COLORS[1].stroke_width(2),
                    ))
                    .map_err(err)?;
            }
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}
