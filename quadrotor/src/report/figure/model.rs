//! The figure model: colours, line styles, series, panels (lines or a heat map) and figures.
//! It knows nothing about plotters; [`super::backend`] draws it.

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LineStyle {
    /// Colour.
    pub color: Rgb,
    /// Dashed (the paper draws PD dashed) or solid.
    pub dashed: bool,
    /// Stroke width, px.
    pub width: u32,
}

impl LineStyle {
    /// The paper's PD style: dashed (blue here).
    pub const PD: Self = Self {
        color: Rgb(31, 119, 180),
        dashed: true,
        width: 2,
    };
    /// The paper's fuzzy PD style: solid (red here).
    pub const FUZZY: Self = Self {
        color: Rgb(214, 39, 40),
        dashed: false,
        width: 2,
    };
    /// Set points and references: thin grey dashes.
    pub const REFERENCE: Self = Self {
        color: Rgb(120, 120, 120),
        dashed: true,
        width: 1,
    };
}

/// One labelled curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label (empty: not in the legend).
    pub label: String,
    /// Points (x, y) in plot units.
    pub points: Vec<(f64, f64)>,
    /// Style.
    pub style: LineStyle,
}

/// What a panel draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum PanelKind {
    /// Curves ([`Panel::series`]) over shaded intervals, with annotations and a legend.
    #[default]
    Lines,
    /// A heat map with a colour bar (a fuzzy module's control surface).
    HeatMap(HeatMap),
}

/// A square grid of values drawn as banded colour cells (blue −, white 0, red +) beside a
/// colour bar. Cell (i, j) covers x ∈ [−x_half + i h_x, −x_half + (i + 1) h_x] and likewise y,
/// with h_x = 2 x_half/n.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Cells per axis, n.
    pub cells: usize,
    /// The n² values, row by row (index j·n + i, j along y).
    pub values: Vec<f64>,
    /// Half span of the x axis: it runs over [−x_half, x_half].
    pub x_half: f64,
    /// Half span of the y axis.
    pub y_half: f64,
    /// Half span of the colour bar: values are coloured by value/z_half, clamped to ±1.
    pub z_half: f64,
    /// Label of the colour bar with unit.
    pub z_label: String,
}

/// One chart of a figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Lines (default) or a heat map.
    pub kind: PanelKind,
    /// Caption above the chart.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
    /// x intervals shaded in the background (e.g. disturbance pulses).
    pub shaded: Vec<(f64, f64)>,
    /// Whether to draw the legend in this panel.
    pub legend: bool,
    /// Legend in the lower right corner instead of the upper right.
    pub legend_low: bool,
    /// Fixed y range (`None`: the data range with a margin).
    pub y_range: Option<(f64, f64)>,
    /// Text placed at data coordinates (x, y), e.g. term names.
    pub annotations: Vec<(f64, f64, String)>,
}

/// A figure: a title and a grid of panels, written as one SVG.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Title across the top (names the paper figure it reproduces).
    pub title: String,
    /// Panels, row by row.
    pub panels: Vec<Panel>,
    /// Panels per row (≥ 1).
    pub columns: usize,
    /// Size of one panel, px.
    pub panel_size: (u32, u32),
}

/// Largest number of points drawn per series; longer series are decimated evenly (the last
/// point kept), which a 1 kHz record of 20 s needs to keep the SVG small.
pub const MAX_POINTS: usize = 2000;
