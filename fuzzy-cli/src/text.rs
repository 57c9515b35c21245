//! `fuzzy explain` as text: tables and a small plot of each aggregated set.

use std::fmt::Write as _;

use fuzzy::{Engine, Explanation, OutputExplanation};

/// Columns of the text plot.
const WIDTH: usize = 64;
/// Rows of the text plot.
const HEIGHT: usize = 8;

/// The explanation as text: inputs, term degrees, rule strengths, outputs with plots.
pub fn explain(engine: &Engine, x: &Explanation) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "inputs");
    for (v, a) in engine.inputs().iter().zip(&x.inputs) {
        let clamped = v.range.clamp(*a);
        let note = if clamped == *a {
            String::new()
        } else {
            format!(
                "  (outside [{}, {}]: clamped to {clamped})",
                v.range.min, v.range.max
            )
        };
        let _ = writeln!(s, "  {} = {a}{note}", v.name);
    }
    let _ = writeln!(s, "\nterm degrees");
    let width = x
        .terms
        .iter()
        .map(|t| t.variable.len() + t.term.len() + 4)
        .max()
        .unwrap_or(0);
    for t in &x.terms {
        let label = format!("{} is {}", t.variable, t.term);
        let _ = writeln!(s, "  {label:<width$}  {}", number(t.degree));
    }
    let _ = writeln!(
        s,
        "\nrule strengths (rules that fire)\n  rule    strength  text"
    );
    let mut fired = 0;
    for r in x.rules.iter().filter(|r| r.strength > 0.0) {
        fired += 1;
        let _ = writeln!(
            s,
            "  {:>4}  {:>10}  {}",
            r.index + 1,
            number(r.strength),
            r.text
        );
    }
    let _ = writeln!(s, "  {fired} of {} rules fire", x.rules.len());
    for o in &x.outputs {
        let _ = writeln!(s);
        match o.value {
            Some(v) => {
                let _ = writeln!(s, "output {} = {v}", o.variable);
            }
            None => {
                let _ = writeln!(
                    s,
                    "output {}: no value (no rule fired and no fallback)",
                    o.variable
                );
            }
        }
        s.push_str(&plot(o));
    }
    s
}

/// Six decimals, or three significant digits for tiny nonzero degrees (Gaussian tails).
fn number(v: f64) -> String {
    if v != 0.0 && v.abs() < 1e-3 {
        format!("{v:.3e}")
    } else {
        format!("{v:.6}")
    }
}

/// A text plot of the aggregated set, the crisp value marked with `^` under the axis.
pub fn plot(o: &OutputExplanation) -> String {
    let mut s = String::new();
    let (Some(&lo), Some(&hi)) = (o.xs.first(), o.xs.last()) else {
        return s;
    };
    let mut column = [0.0f64; WIDTH];
    for (&x, &m) in o.xs.iter().zip(&o.samples) {
        let c = if hi > lo {
            ((x - lo) / (hi - lo) * WIDTH as f64) as usize
        } else {
            0
        };
        let c = c.min(WIDTH - 1);
        column[c] = column[c].max(m);
    }
    for row in (0..HEIGHT).rev() {
        let level = (row as f64 + 0.5) / HEIGHT as f64;
        let label = if row + 1 == HEIGHT {
            "1.0 |"
        } else if row == 0 {
            "0.0 |"
        } else {
            "    |"
        };
        s.push_str("  ");
        s.push_str(label);
        for m in column {
            s.push(if m >= level { '#' } else { ' ' });
        }
        s.push('\n');
    }
    let _ = writeln!(s, "      +{}", "-".repeat(WIDTH));
    if let Some(v) = o.value.filter(|v| v.is_finite() && hi > lo) {
        let c = (((v - lo) / (hi - lo) * WIDTH as f64) as usize).min(WIDTH - 1);
        let _ = writeln!(s, "       {}^ {v}", " ".repeat(c));
    }
    let lo_text = format!("{lo}");
    let pad = (WIDTH + 1).saturating_sub(lo_text.len() + format!("{hi}").len());
    let _ = writeln!(s, "       {lo_text}{}{hi}", " ".repeat(pad));
    s
}
