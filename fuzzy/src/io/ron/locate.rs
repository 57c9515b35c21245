//! Finds where things are in a RON source: the line and column of every struct field, map
//! key and sequence element, by path (`inputs["e"].terms["NB"]`).
//!
//! Only used to point errors at the file, so it runs only when loading fails. It is a
//! tolerant scanner, not a validator: on text it does not understand it stops and keeps what
//! it has found.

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
    pub(crate) path: Vec<Seg>,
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

/// Deepest path the locator records an entry for (real paths are at most 6 deep:
/// `outputs["u"].terms["NB"].points[3]`).
const RECORD_DEPTH: usize = 12;

/// Every field, key and element of a RON source with its position.
#[derive(Debug)]
pub(crate) struct Locator<'a> {
    src: &'a str,
    entries: Vec<Entry>,
}

struct Scanner {
    tokens: Vec<Token>,
    at: usize,
    entries: Vec<Entry>,
}

impl Scanner {
    fn peek(&self) -> Option<&Tok> {
        self.tokens.get(self.at).map(|t| &t.tok)
    }

    fn peek2(&self) -> Option<&Tok> {
        self.tokens.get(self.at + 1).map(|t| &t.tok)
    }

    fn pos(&self) -> Pos {
        self.tokens.get(self.at).map_or(
            Pos {
                line: usize::MAX,
                col: 0,
            },
            |t| t.start,
        )
    }

    fn last_end(&self) -> Pos {
        self.at
            .checked_sub(1)
            .and_then(|i| self.tokens.get(i))
            .map_or(Pos { line: 1, col: 1 }, |t| t.end)
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Punct(c)) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    /// Scans one value; false when the text stops making sense.
    fn value(&mut self, path: &mut Vec<Seg>, depth: usize) -> Option<Option<(usize, usize)>> {
        if depth > MAX_DEPTH {
            return None;
        }
        match self.peek()?.clone() {
            Tok::Ident(_) => {
                self.at += 1;
                if self.eat('(') {
                    self.body(path, ')', depth + 1)?;
                }
                Some(None)
            }
            Tok::Punct('(') => {
                self.at += 1;
                self.body(path, ')', depth + 1)?;
                Some(None)
            }
            Tok::Punct('[') => {
                self.at += 1;
                self.body(path, ']', depth + 1)?;
                Some(None)
            }
            Tok::Punct('{') => {
                self.at += 1;
                self.map(path, depth + 1)?;
                Some(None)
            }
            Tok::Str(_, raw) => {
                self.at += 1;
                Some(raw)
            }
            Tok::Other => {
                self.at += 1;
                Some(None)
            }
            Tok::Punct(_) => None,
        }
    }

    fn record(&mut self, path: &mut Vec<Seg>, seg: Seg, key: Pos, depth: usize) -> Option<()> {
        path.push(seg);
        let value = self.pos();
        // Every path an error can name is at most 6 segments deep; deeper elements (a hostile
        // file's nesting) are walked but not recorded, so memory stays linear in the file
        // instead of its size times its depth.
        let index = (path.len() <= RECORD_DEPTH).then(|| {
            self.entries.push(Entry {
                path: path.clone(),
                key,
                value,
                end: value,
                raw: None,
            });
            self.entries.len() - 1
        });
        let result = self.value(path, depth);
        let end = self.last_end();
        if let Some(e) = index.and_then(|i| self.entries.get_mut(i)) {
            e.end = end;
            e.raw = result.flatten();
        }
        path.pop();
        result.map(|_| ())
    }

    /// Struct fields or tuple/sequence elements, up to `close`.
    fn body(&mut self, path: &mut Vec<Seg>, close: char, depth: usize) -> Option<()> {
        let is_struct = close == ')'
            && matches!(self.peek(), Some(Tok::Ident(_)))
            && self.peek2() == Some(&Tok::Punct(':'));
        let mut index = 0;
        loop {
            if self.eat(close) {
                return Some(());
            }
            let key = self.pos();
            if is_struct {
                let Some(Tok::Ident(name)) = self.peek().cloned() else {
                    return None;
                };
                self.at += 1;
                if !self.eat(':') {
                    return None;
                }
                self.record(path, Seg::Field(name), key, depth)?;
            } else {
                self.record(path, Seg::Index(index), key, depth)?;
                index += 1;
            }
            if !self.eat(',') {
                return self.eat(close).then_some(());
            }
        }
    }

    fn map(&mut self, path: &mut Vec<Seg>, depth: usize) -> Option<()> {
        loop {
            if self.eat('}') {
                return Some(());
            }
            let key = self.pos();
            let name = match self.peek()?.clone() {
                Tok::Str(s, _) | Tok::Ident(s) => s,
                _ => return None,
            };
            self.at += 1;
            if !self.eat(':') {
                return None;
            }
            self.record(path, Seg::Key(name), key, depth)?;
            if !self.eat(',') {
                return self.eat('}').then_some(());
            }
        }
    }
}

impl<'a> Locator<'a> {
    /// Scans `src` (which need not be valid RON).
    pub(crate) fn new(src: &'a str) -> Self {
        let mut lexer = Lexer::new(src);
        let mut tokens = Vec::new();
        while let Some(t) = lexer.next_token() {
            tokens.push(t);
        }
        let mut s = Scanner {
            tokens,
            at: 0,
            entries: Vec::new(),
        };
        let mut path = Vec::new();
        let _ = s.value(&mut path, 0);
        Locator {
            src: lexer.src,
            entries: s.entries,
        }
    }

    /// Every entry at exactly `path`, in file order.
    pub(crate) fn all(&self, path: &[Seg]) -> Vec<&Entry> {
        self.entries.iter().filter(|e| e.path == path).collect()
    }

    /// The first entry at `path`.
    pub(crate) fn find(&self, path: &[Seg]) -> Option<&Entry> {
        self.entries.iter().find(|e| e.path == path)
    }

    /// The first entry found along `paths`, longest first, trying each in turn.
    pub(crate) fn find_any(&self, paths: &[&[Seg]]) -> Option<&Entry> {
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
        self.entries
            .iter()
            .filter(|e| {
                if strict {
                    e.key < pos && pos < e.end
                } else {
                    e.key <= pos && pos <= e.end
                }
            })
            .max_by_key(|e| e.path.len())
            .map(|e| display_path(&e.path))
            .unwrap_or_default()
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
        assert_eq!(l.in_string(r, 1), Pos { line: 7, col: 14 });
        assert_eq!(l.in_string(r, 22), Pos { line: 7, col: 36 });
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
        let deep = "[".repeat(10_000);
        assert!(Locator::new(&deep).entries.len() <= MAX_DEPTH + 1);
        // Deep nesting with many elements: entries only for the shallow levels.
        let wide = alloc::format!(
            "{}{}{}",
            "[".repeat(200),
            "0,".repeat(20_000),
            "]".repeat(200)
        );
        let l = Locator::new(&wide);
        assert!(l.entries.len() <= RECORD_DEPTH, "{}", l.entries.len());
        assert!(l.entries.iter().all(|e| e.path.len() <= RECORD_DEPTH));
    }
}
