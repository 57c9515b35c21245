//! Finds where things are in a RON source: the line and column of every struct field, map
//! key and sequence element, by path (`inputs["e"].terms["NB"]`).
//!
//! Only used to point errors at the file, so it runs only when loading fails. It is a
//! tolerant scanner, not a validator: on text it does not understand it stops where it is.
//!
//! Each question walks the text again, token by token, keeping only the path to where it
//! is and what answers the question: memory is bounded by the nesting, not the file size. (It
//! used to keep every token and every entry with a copy of its path, 1.8 GB for the error in
//! a 10 MB file; issue 14, D3.)

use core::ops::ControlFlow;
use std::string::{String, ToString};
use std::vec::Vec;

pub(crate) use super::lex::Pos;
use super::lex::{Lexer, Tok, Token};

/// One step of a path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Seg {
    /// A struct field, `name: …`.
    Field(String),
    /// A map key, `"name": …`.
    Key(String),
    /// A sequence or tuple element.
    Index(usize),
}

/// Something found at a path.
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    /// The field name, key or element start.
    pub(crate) key: Pos,
    /// Where the value starts.
    pub(crate) value: Pos,
    /// Where the value ends (just after its last character).
    pub(crate) end: Pos,
    /// Byte range of the value's raw text when it is a plain `"…"` string (for rules).
    raw: Option<(usize, usize)>,
}

/// Deepest nesting the scanner follows (`ron` itself stops at 128).
const MAX_DEPTH: usize = 256;

/// Deepest path the locator reports an entry for (real paths are at most 6 deep:
/// `outputs["u"].terms["NB"].points[3]`).
const RECORD_DEPTH: usize = 12;

/// A RON source to answer questions about.
#[derive(Debug)]
pub(crate) struct Locator<'a> {
    src: &'a str,
}

/// A walk over the entries of a source: `visit` sees each entry when its value has been
/// scanned, with its path and its index in file (pre-)order, and may stop the walk.
struct Scanner<'a, F> {
    lexer: Lexer<'a>,
    /// The current token and the one after it.
    current: Option<Token>,
    next: Option<Token>,
    /// End of the token before `current`.
    last_end: Pos,
    /// Entries started so far (the next one's pre-order index).
    started: usize,
    visit: F,
}

/// Why a walk ended early.
enum Stop {
    /// The text stopped making sense.
    Junk,
    /// The visitor has its answer.
    Done,
}

impl<'a, F: FnMut(&[Seg], usize, &Entry) -> ControlFlow<()>> Scanner<'a, F> {
    fn new(src: &'a str, visit: F) -> Self {
        let mut lexer = Lexer::new(src);
        let current = lexer.next_token();
        let next = lexer.next_token();
        Scanner {
            lexer,
            current,
            next,
            last_end: Pos { line: 1, col: 1 },
            started: 0,
            visit,
        }
    }

    fn peek(&self) -> Option<&Tok> {
        self.current.as_ref().map(|t| &t.tok)
    }

    fn peek2(&self) -> Option<&Tok> {
        self.next.as_ref().map(|t| &t.tok)
    }

    fn advance(&mut self) {
        if let Some(t) = &self.current {
            self.last_end = t.end;
        }
        self.current = self.next.take();
        if self.current.is_some() {
            self.next = self.lexer.next_token();
        }
    }

    fn pos(&self) -> Pos {
        self.current.as_ref().map_or(
            Pos {
                line: usize::MAX,
                col: 0,
            },
            |t| t.start,
        )
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Punct(c)) {
            self.advance();
            true
        } else {
            false
        }
    }

    /// Scans one value, with the raw range of a plain string.
    fn value(&mut self, path: &mut Vec<Seg>, depth: usize) -> Result<Option<(usize, usize)>, Stop> {
        if depth > MAX_DEPTH {
            return Err(Stop::Junk);
        }
        match self.peek().ok_or(Stop::Junk)? {
            Tok::Ident(_) => {
                self.advance();
                if self.eat('(') {
                    self.body(path, ')', depth + 1)?;
                }
                Ok(None)
            }
            Tok::Punct('(') => {
                self.advance();
                self.body(path, ')', depth + 1)?;
                Ok(None)
            }
            Tok::Punct('[') => {
                self.advance();
                self.body(path, ']', depth + 1)?;
                Ok(None)
            }
            Tok::Punct('{') => {
                self.advance();
                self.map(path, depth + 1)?;
                Ok(None)
            }
            &Tok::Str(_, raw) => {
                self.advance();
                Ok(raw)
            }
            Tok::Other => {
                self.advance();
                Ok(None)
            }
            Tok::Punct(_) => Err(Stop::Junk),
        }
    }

    fn record(
        &mut self,
        path: &mut Vec<Seg>,
        seg: Seg,
        key: Pos,
        depth: usize,
    ) -> Result<(), Stop> {
        path.push(seg);
        let value = self.pos();
        let order = self.started;
        self.started += 1;
        let result = self.value(path, depth);
        // Every path an error can name is at most 6 segments deep; deeper elements (a hostile
        // file's nesting) are walked but not reported. An entry the text breaks off in is
        // reported up to where the text stopped making sense.
        if path.len() <= RECORD_DEPTH && !matches!(result, Err(Stop::Done)) {
            let entry = Entry {
                key,
                value,
                end: self.last_end,
                raw: result.as_ref().ok().copied().flatten(),
            };
            if (self.visit)(path, order, &entry).is_break() {
                return Err(Stop::Done);
            }
        }
        path.pop();
        result.map(|_| ())
    }

    /// Struct fields or tuple/sequence elements, up to `close`.
    fn body(&mut self, path: &mut Vec<Seg>, close: char, depth: usize) -> Result<(), Stop> {
        let is_struct = close == ')'
            && matches!(self.peek(), Some(Tok::Ident(_)))
            && self.peek2() == Some(&Tok::Punct(':'));
        let mut index = 0;
        loop {
            if self.eat(close) {
                return Ok(());
            }
            let key = self.pos();
            if is_struct {
                let Some(Tok::Ident(name)) = self.peek() else {
                    return Err(Stop::Junk);
                };
                let name = name.clone();
                self.advance();
                if !self.eat(':') {
                    return Err(Stop::Junk);
                }
                self.record(path, Seg::Field(name), key, depth)?;
            } else {
                self.record(path, Seg::Index(index), key, depth)?;
                index += 1;
            }
            if !self.eat(',') {
                return if self.eat(close) {
                    Ok(())
                } else {
                    Err(Stop::Junk)
                };
            }
        }
    }

    fn map(&mut self, path: &mut Vec<Seg>, depth: usize) -> Result<(), Stop> {
        loop {
            if self.eat('}') {
                return Ok(());
            }
            let key = self.pos();
            let name = match self.peek().ok_or(Stop::Junk)? {
                Tok::Str(s, _) | Tok::Ident(s) => s.clone(),
                _ => return Err(Stop::Junk),
            };
            self.advance();
            if !self.eat(':') {
                return Err(Stop::Junk);
            }
            self.record(path, Seg::Key(name), key, depth)?;
            if !self.eat(',') {
                return if self.eat('}') {
                    Ok(())
                } else {
                    Err(Stop::Junk)
                };
            }
        }
    }
}

impl<'a> Locator<'a> {
    /// A locator for `src` (which need not be valid RON). Scanning happens per question.
    pub(crate) fn new(src: &'a str) -> Self {
        Locator { src }
    }

    /// Walks every entry in the order its value ends, until `visit` breaks.
    fn walk(&self, visit: impl FnMut(&[Seg], usize, &Entry) -> ControlFlow<()>) {
        let mut s = Scanner::new(self.src, visit);
        let mut path = Vec::new();
        let _ = s.value(&mut path, 0);
    }

    /// Every entry at exactly `path`, in file order.
    pub(crate) fn all(&self, path: &[Seg]) -> Vec<Entry> {
        // Entries at one path cannot nest, so the order their values end is file order.
        let mut found = Vec::new();
        self.walk(|p, _, e| {
            if p == path {
                found.push(e.clone());
            }
            ControlFlow::Continue(())
        });
        found
    }

    /// The first entry at `path`.
    pub(crate) fn find(&self, path: &[Seg]) -> Option<Entry> {
        let mut found = None;
        self.walk(|p, _, e| {
            if p == path {
                found = Some(e.clone());
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        found
    }

    /// The first entry found along `paths`, longest first, trying each in turn.
    pub(crate) fn find_any(&self, paths: &[&[Seg]]) -> Option<Entry> {
        paths.iter().find_map(|p| self.find(p))
    }

    /// The position of character `column` (1-based) of the string value of `entry`.
    pub(crate) fn in_string(&self, entry: &Entry, column: usize) -> Pos {
        let Some((start, end)) = entry.raw else {
            return entry.value;
        };
        let Some(raw) = self.src.get(start..end) else {
            return entry.value;
        };
        // Past the opening quote.
        let mut pos = Pos {
            line: entry.value.line,
            col: entry.value.col + 1,
        };
        let mut chars = raw.chars();
        let mut n = 1;
        while n < column {
            let Some(c) = chars.next() else { break };
            if c == '\\' {
                // An escape is one character of the text and several of the file.
                let e = chars.next();
                pos.col += 2;
                if e == Some('u') {
                    for c in chars.by_ref() {
                        pos.col += 1;
                        if c == '}' {
                            break;
                        }
                    }
                }
            } else if c == '\n' {
                pos.line += 1;
                pos.col = 1;
            } else {
                pos.col += 1;
            }
            n += 1;
        }
        pos
    }

    /// The deepest entry whose text contains `pos`, as a readable path
    /// (`inputs["e"].terms["NB"]`), or an empty string at the top level. With `strict`, an
    /// entry that starts or ends exactly at `pos` does not count: for an error on a field
    /// name or at a closing parenthesis, the context is the struct around it.
    pub(crate) fn context(&self, pos: Pos, strict: bool) -> String {
        // The deepest, and of those the last in file order, as a search of every entry would.
        let mut best: Option<(usize, usize, Vec<Seg>)> = None;
        self.walk(|p, order, e| {
            let inside = if strict {
                e.key < pos && pos < e.end
            } else {
                e.key <= pos && pos <= e.end
            };
            if inside && best.as_ref().is_none_or(|b| (p.len(), order) > (b.0, b.1)) {
                best = Some((p.len(), order, p.to_vec()));
            }
            ControlFlow::Continue(())
        });
        best.map(|(_, _, p)| display_path(&p)).unwrap_or_default()
    }
}

/// `inputs["e"].terms["NB"]`.
pub(crate) fn display_path(path: &[Seg]) -> String {
    let mut s = String::new();
    for seg in path {
        match seg {
            Seg::Field(f) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(f);
            }
            Seg::Key(k) => {
                s.push_str("[\"");
                s.push_str(k);
                s.push_str("\"]");
            }
            Seg::Index(i) => {
                s.push('[');
                s.push_str(&i.to_string());
                s.push(']');
            }
        }
    }
    s
}

/// Shorthand for building paths.
pub(crate) fn field(name: &str) -> Seg {
    Seg::Field(name.into())
}

/// Shorthand for building paths.
pub(crate) fn key(name: &str) -> Seg {
    Seg::Key(name.into())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SRC: &str = r##"// a comment
Engine(
    name: "x", /* block /* nested */ */
    inputs: {
        "e": (range: (min: -1.0, max: 1.0), terms: { "N": Gaussian(mean: -0.5, sd: 0.2) }),
    },
    rules: ["if e is N then u is \"P\"", r#"raw"#],
)"##;

    #[test]
    fn finds_fields_keys_and_elements() {
        let l = Locator::new(SRC);
        let e = l.find(&[field("inputs"), key("e")]).unwrap();
        assert_eq!(e.key, Pos { line: 5, col: 9 });
        let n = l
            .find(&[field("inputs"), key("e"), field("terms"), key("N")])
            .unwrap();
        assert_eq!((n.key.line, n.key.col, n.value.col), (5, 54, 59));
        let sd = l
            .find(&[
                field("inputs"),
                key("e"),
                field("terms"),
                key("N"),
                field("sd"),
            ])
            .unwrap();
        assert_eq!(sd.value.line, 5);
        let r = l.find(&[field("rules"), Seg::Index(0)]).unwrap();
        assert_eq!(r.value, Pos { line: 7, col: 13 });
        // Column 1 of the text is just past the quote; column 22 is after the escape.
        assert_eq!(l.in_string(&r, 1), Pos { line: 7, col: 14 });
        assert_eq!(l.in_string(&r, 22), Pos { line: 7, col: 36 });
        assert!(l.find(&[field("rules"), Seg::Index(1)]).is_some());
        assert_eq!(l.context(sd.value, false), r#"inputs["e"].terms["N"].sd"#);
        assert_eq!(l.context(sd.key, true), r#"inputs["e"].terms["N"]"#);
        assert_eq!(l.context(Pos { line: 1, col: 1 }, false), "");
    }

    #[test]
    fn tolerates_junk() {
        for src in [
            "",
            "(",
            "Engine(inputs: {\"e\": (",
            "\"unterminated",
            "/* open",
            "((((",
            "]",
            "r###",
        ] {
            let _ = Locator::new(src).context(Pos { line: 1, col: 1 }, false);
        }
        let entries = |l: &Locator<'_>| {
            let (mut n, mut deepest) = (0, 0);
            l.walk(|p, _, _| {
                n += 1;
                deepest = deepest.max(p.len());
                ControlFlow::Continue(())
            });
            (n, deepest)
        };
        let deep = "[".repeat(10_000);
        assert!(entries(&Locator::new(&deep)).0 <= MAX_DEPTH + 1);
        // Deep nesting with many elements: entries only for the shallow levels.
        let wide = alloc::format!(
            "{}{}{}",
            "[".repeat(200),
            "0,".repeat(20_000),
            "]".repeat(200)
        );
        let (n, deepest) = entries(&Locator::new(&wide));
        assert!(n <= RECORD_DEPTH, "{n}");
        assert!(deepest <= RECORD_DEPTH);
    }
}
