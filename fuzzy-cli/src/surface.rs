//! `fuzzy surface`: names resolved, the library's surface computed, written as SVG or CSV.

use std::fmt::Write as _;
use std::path::Path;

use fuzzy::{Engine, Surface, SurfaceAxes};

use crate::Failure;
use crate::commands::{extension, write_file};

/// The command line's surface request, names unresolved.
#[derive(Debug)]
pub struct Request<'a> {
    pub x: Option<&'a str>,
    pub y: Option<&'a str>,
    pub output: Option<&'a str>,
    pub at: &'a [String],
    pub grid: usize,
}

fn input_index(engine: &Engine, name: &str) -> Result<usize, Failure> {
    engine.input_index(name).ok_or_else(|| {
        let known: Vec<&str> = engine.inputs().iter().map(|v| v.name.as_str()).collect();
        Failure::Usage(format!("no input `{name}` (inputs: {})", known.join(", ")))
    })
}

/// Axes and fixed values from the request.
pub fn resolve(engine: &Engine, r: &Request<'_>) -> Result<(SurfaceAxes, Vec<f64>), Failure> {
    let n = engine.inputs().len();
    if n < 2 || engine.outputs().is_empty() {
        return Err(Failure::Failed(format!(
            "a surface needs two inputs and an output; `{}` has {n} input(s) and {} output(s)",
            engine.name(),
            engine.outputs().len()
        )));
    }
    let x = r.x.map_or(Ok(0), |x| input_index(engine, x))?;
    let y = match r.y {
        Some(y) => input_index(engine, y)?,
        None => usize::from(x == 0),
    };
    if x == y {
        return Err(Failure::Usage(format!(
            "--x and --y must be different inputs, both are `{}`",
            engine.inputs()[x].name
        )));
    }
    let output = match r.output {
        None => 0,
        Some(o) => engine.output_index(o).ok_or_else(|| {
            let known: Vec<&str> = engine.outputs().iter().map(|v| v.name.as_str()).collect();
            Failure::Usage(format!("no output `{o}` (outputs: {})", known.join(", ")))
        })?,
    };
    if !(2..=fuzzy::MAX_SURFACE_POINTS).contains(&r.grid) {
        return Err(Failure::Usage(format!(
            "--grid must be in 2..={}, got {}",
            fuzzy::MAX_SURFACE_POINTS,
            r.grid
        )));
    }
    let mut at: Vec<f64> = engine
        .inputs()
        .iter()
        .map(|v| 0.5 * (v.range.min + v.range.max))
        .collect();
    for a in r.at {
        let Some((name, value)) = a.split_once('=') else {
            return Err(Failure::Usage(format!("--at `{a}`: expected NAME=VALUE")));
        };
        let i = input_index(engine, name.trim())?;
        let v = value
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|v| !v.is_nan())
            .ok_or_else(|| Failure::Usage(format!("--at `{a}`: `{value}` is not a number")))?;
        if i == x || i == y {
            return Err(Failure::Usage(format!(
                "--at `{a}`: `{}` is an axis of the surface",
                name.trim()
            )));
        }
        at[i] = v;
    }
    Ok((SurfaceAxes::new(x, y).output(output).points(r.grid), at))
}

/// The surface as CSV: a header of the three names, then `x,y,value` rows (`nan` for none).
pub fn csv(s: &Surface) -> String {
    let mut out = String::with_capacity(s.values.len() * 24);
    let _ = writeln!(out, "{},{},{}", s.x_name, s.y_name, s.output_name);
    for (j, y) in s.ys.iter().enumerate() {
        for (i, x) in s.xs.iter().enumerate() {
            let v = s.value(i, j);
            let _ = if v.is_nan() {
                writeln!(out, "{x},{y},nan")
            } else {
                writeln!(out, "{x},{y},{v}")
            };
        }
    }
    out
}

pub fn run(engine: &Engine, r: &Request<'_>, out: &Path) -> Result<(), Failure> {
    let ext = extension(out);
    if ext != "svg" && ext != "csv" {
        return Err(Failure::Usage(format!(
            "`{}`: the output must be an .svg or a .csv file",
            out.display()
        )));
    }
    let (axes, at) = resolve(engine, r)?;
    let mut scratch = engine.scratch();
    let surface = engine
        .surface(axes, &at, &mut scratch)
        .map_err(Failure::failed)?;
    let text = if ext == "csv" {
        csv(&surface)
    } else {
        crate::plot::surface_svg(engine, &surface, axes).map_err(Failure::Failed)?
    };
    write_file(out, &text)?;
    let range = surface.value_range().map_or_else(
        || "no values".to_owned(),
        |(lo, hi)| format!("{} in [{lo:.6}, {hi:.6}]", surface.output_name),
    );
    eprintln!(
        "wrote `{}`: {}×{} points, {range}{}",
        out.display(),
        surface.xs.len(),
        surface.ys.len(),
        if surface.missing > 0 {
            format!(", {} without a value", surface.missing)
        } else {
            String::new()
        }
    );
    Ok(())
}
