//! Rows of whitespace-separated numbers: `#` comments, blank lines and a first line of names
//! skipped.

/// Calls `f(line_number, row)` for every data row of `src`, with the row's numbers in a
/// reused buffer, or a message saying why the row is not `columns` numbers.
pub fn for_each_row<E>(
    src: &str,
    columns: usize,
    names: &[String],
    mut f: impl FnMut(usize, Result<&[f64], String>) -> Result<(), E>,
) -> Result<(), E> {
    let mut buf = Vec::with_capacity(columns);
    let mut first = true;
    for (k, line) in src.lines().enumerate() {
        let text = line.trim();
        if text.is_empty() || text.starts_with('#') {
            continue;
        }
        buf.clear();
        let mut bad = None;
        for (c, token) in text.split_whitespace().enumerate() {
            match token.parse::<f64>() {
                Ok(v) => buf.push(v),
                Err(_) => {
                    bad.get_or_insert((c + 1, token));
                }
            }
        }
        let header = first && buf.is_empty();
        first = false;
        if header {
            // A first line with no number in it: column names.
            continue;
        }
        let row = match bad {
            Some((c, token)) => Err(format!("`{token}` in column {c} is not a number")),
            None if buf.len() != columns => Err(format!(
                "expected {columns} number{} ({}), found {}",
                if columns == 1 { "" } else { "s" },
                names.join(" "),
                buf.len()
            )),
            None => Ok(buf.as_slice()),
        };
        f(k + 1, row)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(src: &str) -> Vec<(usize, Result<Vec<f64>, String>)> {
        let mut v = Vec::new();
        let names = ["a".to_string(), "b".to_string()];
        let _ = for_each_row::<()>(src, 2, &names, |n, r| {
            v.push((n, r.map(<[f64]>::to_vec)));
            Ok(())
        });
        v
    }

    #[test]
    fn comments_blank_lines_and_a_header_are_skipped() {
        let rows = collect("# c\n a b \n\n1 2\n# x\n-0.5\t1e-3\n");
        assert_eq!(rows, [(4, Ok(vec![1.0, 2.0])), (6, Ok(vec![-0.5, 1e-3]))]);
    }

    #[test]
    fn bad_rows_say_why_with_their_line() {
        let rows = collect("1 2\nx y\n1 2 3\n1 zz\n");
        assert_eq!(rows[1], (2, Err("`x` in column 1 is not a number".into())));
        assert_eq!(
            rows[2],
            (3, Err("expected 2 numbers (a b), found 3".into()))
        );
        assert_eq!(rows[3], (4, Err("`zz` in column 2 is not a number".into())));
    }
}
