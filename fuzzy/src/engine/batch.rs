//! Many rows at once ([`Engine::evaluate_batch`]), optionally in parallel (feature `rayon`),
//! and output gradients ([`Engine::jacobian_into`]).

use super::{Engine, EvalError, Scratch};

impl Engine {
    /// Evaluates `rows.len() / inputs` rows: row r is `rows[r·n_in .. (r + 1)·n_in]` and its
    /// outputs go to `outputs[r·n_out .. (r + 1)·n_out]`, each exactly as
    /// [`evaluate_into`](Self::evaluate_into) would give them with the same `scratch` (so a
    /// `Hold` fallback holds across rows, in row order). No allocation once `scratch` is sized.
    ///
    /// # Errors
    ///
    /// [`EvalError::Arity`] when `rows` is not a whole number of rows or `outputs` does not
    /// have one slot per output and row; otherwise the first row's error, as
    /// `evaluate_into` reports it (rows before it are written, rows after it are still
    /// evaluated).
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{Engine, InputVariable, OutputVariable, term::Triangle};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::builder()
    ///     .input(InputVariable::new("x", 0.0, 1.0).term("HIGH", Triangle::new(0.0, 1.0, 1.0)?))
    ///     .output(OutputVariable::new("y", 0.0, 1.0).term("HIGH", Triangle::new(0.0, 1.0, 1.0)?))
    ///     .rule("if x is HIGH then y is HIGH")
    ///     .build()?;
    /// let rows = [0.25, 0.5, 0.75];
    /// let mut out = [0.0; 3];
    /// engine.evaluate_batch(&rows, &mut engine.scratch(), &mut out)?;
    /// assert_eq!(out[1], engine.evaluate(&[0.5])?[0]);
    /// # Ok(()) }
    /// ```
    pub fn evaluate_batch(
        &self,
        rows: &[f64],
        scratch: &mut Scratch,
        outputs: &mut [f64],
    ) -> Result<(), EvalError> {
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        let n = self.check_batch(rows, outputs)?;
        let mut first = None;
        for (row, out) in rows
            .chunks_exact(n_in)
            .zip(outputs.chunks_exact_mut(n_out))
            .take(n)
        {
            if let Err(e) = self.evaluate_into(row, scratch, out) {
                first.get_or_insert(e);
            }
        }
        first.map_or(Ok(()), Err)
    }

    /// The number of rows, or the arity error of a batch.
    fn check_batch(&self, rows: &[f64], outputs: &[f64]) -> Result<usize, EvalError> {
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        if n_in == 0 || !rows.len().is_multiple_of(n_in) {
            return Err(EvalError::Arity {
                kind: "input",
                expected: n_in,
                got: rows.len() % n_in.max(1),
            });
        }
        let n = rows.len() / n_in;
        if outputs.len() != n * n_out {
            return Err(EvalError::Arity {
                kind: "output",
                expected: n * n_out,
                got: outputs.len(),
            });
        }
        Ok(n)
    }

    /// [`evaluate_batch`](Self::evaluate_batch) on all cores: rows in chunks of `chunk`
    /// rows (at least 1), one fresh [`Scratch`] per chunk. Each row's outputs are bit for bit
    /// those of `evaluate_batch`, except that a `Hold` fallback holds only within a chunk.
    ///
    /// # Errors
    ///
    /// As [`evaluate_batch`](Self::evaluate_batch); the error of the first failing chunk.
    #[cfg(feature = "rayon")]
    pub fn evaluate_batch_par(
        &self,
        rows: &[f64],
        outputs: &mut [f64],
        chunk: usize,
    ) -> Result<(), EvalError> {
        use rayon::prelude::*;
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        self.check_batch(rows, outputs)?;
        let chunk = chunk.max(1);
        let results: alloc::vec::Vec<Result<(), EvalError>> = rows
            .par_chunks(chunk * n_in)
            .zip(outputs.par_chunks_mut(chunk * n_out))
            .map(|(r, o)| self.evaluate_batch(r, &mut self.scratch(), o))
            .collect();
        results.into_iter().find(Result::is_err).unwrap_or(Ok(()))
    }

    /// ∂outputs/∂inputs at `inputs` into `jacobian` (row-major, one row per output:
    /// `jacobian[o·n_in + i]` = ∂y_o/∂x_i), by central differences with step
    /// h_i = 1e-6·(max_i − min_i), one-sided at a universe end. The truncation error is
    /// O(h²·|y'''|), the rounding error about ε·|y|/h (about 1e-10 on a unit universe);
    /// across a kink of the controller (a clip level changing its winner) the difference
    /// quotient averages the two one-sided slopes. The outputs at `inputs` are left in
    /// [`Scratch::last_outputs`]. No allocation once `scratch` is sized.
    ///
    /// # Errors
    ///
    /// [`EvalError::Arity`] when `jacobian` is not n_out × n_in; otherwise any error of
    /// [`evaluate_into`](Self::evaluate_into) at one of the probe points.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{Engine, InputVariable, OutputVariable, term::Triangle};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::builder()
    ///     .input(InputVariable::new("x", 0.0, 1.0).term("HIGH", Triangle::new(0.0, 1.0, 1.0)?))
    ///     .output(OutputVariable::new("y", 0.0, 1.0).term("HIGH", Triangle::new(0.0, 1.0, 1.0)?))
    ///     .rule("if x is HIGH then y is HIGH")
    ///     .build()?;
    /// let mut j = [0.0];
    /// engine.jacobian_into(&[0.5], &mut engine.scratch(), &mut j)?;
    /// assert!(j[0] > 0.0);
    /// # Ok(()) }
    /// ```
    pub fn jacobian_into(
        &self,
        inputs: &[f64],
        scratch: &mut Scratch,
        jacobian: &mut [f64],
    ) -> Result<(), EvalError> {
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        if jacobian.len() != n_in * n_out {
            return Err(EvalError::Arity {
                kind: "jacobian",
                expected: n_in * n_out,
                got: jacobian.len(),
            });
        }
        if inputs.len() != n_in {
            return Err(EvalError::Arity {
                kind: "input",
                expected: n_in,
                got: inputs.len(),
            });
        }
        scratch.prepare(self);
        let mut probe = core::mem::take(&mut scratch.probe);
        probe.clear();
        probe.extend_from_slice(inputs);
        probe.resize(n_in + 2 * n_out, 0.0);
        let result = (|| {
            for (i, (input, &given)) in self.inputs.iter().zip(inputs).enumerate() {
                let range = input.range;
                let x = range.clamp(given);
                let h = 1e-6 * (range.max - range.min);
                let (lo, hi) = ((x - h).max(range.min), (x + h).min(range.max));
                let (point, rest) = probe.split_at_mut(n_in);
                let (down, up) = rest.split_at_mut(n_out);
                point[i] = hi;
                self.evaluate_into(point, scratch, up)?;
                point[i] = lo;
                self.evaluate_into(point, scratch, down)?;
                point[i] = given;
                for (row, (u, d)) in jacobian
                    .chunks_exact_mut(n_in)
                    .zip(up.iter().zip(down.iter()))
                {
                    row[i] = if hi > lo { (u - d) / (hi - lo) } else { 0.0 };
                }
            }
            let (point, rest) = probe.split_at_mut(n_in);
            self.evaluate_into(point, scratch, &mut rest[..n_out])
        })();
        scratch.probe = probe;
        result
    }
}
