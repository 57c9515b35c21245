//! The tokens of a RON source, with their positions, for the locator.

use std::string::String;

/// A 1-based line and column (in characters), as `ron` counts them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Pos {
    pub(crate) line: usize,
    pub(crate) col: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub(super) enum Tok {
    Punct(char),
    Ident(String),
    /// Unescaped content; byte range of the raw content (inside the quotes) if it is a
    /// plain (non-raw) string.
    Str(String, Option<(usize, usize)>),
    Other,
}

#[derive(Debug, Clone)]
pub(super) struct Token {
    pub(super) tok: Tok,
    pub(super) start: Pos,
    pub(super) end: Pos,
}

pub(super) struct Lexer<'a> {
    chars: core::iter::Peekable<core::str::CharIndices<'a>>,
    pos: Pos,
}

impl<'a> Lexer<'a> {
    pub(super) fn new(src: &'a str) -> Self {
        Lexer {
            chars: src.char_indices().peekable(),
            pos: Pos { line: 1, col: 1 },
        }
    }

    fn bump(&mut self) -> Option<(usize, char)> {
        let (i, c) = self.chars.next()?;
        if c == '\n' {
            self.pos.line += 1;
            self.pos.col = 1;
        } else {
            self.pos.col += 1;
        }
        Some((i, c))
    }

    fn peek(&mut self) -> Option<char> {
        self.chars.peek().map(|&(_, c)| c)
    }

    fn second(&self) -> Option<char> {
        let mut it = self.chars.clone();
        it.next();
        it.next().map(|(_, c)| c)
    }

    /// Skips whitespace and comments; false on an unclosed block comment.
    fn skip_trivia(&mut self) -> bool {
        loop {
            match self.peek() {
                Some(c) if c.is_whitespace() => {
                    self.bump();
                }
                Some('/') if self.second() == Some('/') => {
                    while let Some(c) = self.peek() {
                        if c == '\n' {
                            break;
                        }
                        self.bump();
                    }
                }
                Some('/') if self.second() == Some('*') => {
                    self.bump();
                    self.bump();
                    let mut depth = 1usize;
                    while depth > 0 {
                        match self.bump() {
                            None => return false,
                            Some((_, '*')) if self.peek() == Some('/') => {
                                self.bump();
                                depth -= 1;
                            }
                            Some((_, '/')) if self.peek() == Some('*') => {
                                self.bump();
                                depth += 1;
                            }
                            Some(_) => {}
                        }
                    }
                }
                _ => return true,
            }
        }
    }

    pub(super) fn next_token(&mut self) -> Option<Token> {
        if !self.skip_trivia() {
            return None;
        }
        let start = self.pos;
        let c = self.peek()?;
        let tok = match c {
            '(' | ')' | '[' | ']' | '{' | '}' | ',' | ':' => {
                self.bump();
                Tok::Punct(c)
            }
            '"' => self.string()?,
            'r' if matches!(self.second(), Some('"' | '#')) => self.raw_string()?,
            'b' if self.second() == Some('"') => {
                self.bump();
                self.string()?
            }
            '\'' => {
                self.bump();
                while let Some((_, c)) = self.bump() {
                    match c {
                        '\\' => {
                            self.bump();
                        }
                        '\'' => break,
                        _ => {}
                    }
                }
                Tok::Other
            }
            c if c.is_alphabetic() || c == '_' => {
                let mut s = String::new();
                while let Some(c) = self.peek() {
                    if c.is_alphanumeric() || c == '_' || c == '#' {
                        s.push(c);
                        self.bump();
                    } else {
                        break;
                    }
                }
                Tok::Ident(s)
            }
            _ => {
                // Numbers and anything else: a run up to the next delimiter.
                self.bump();
                while let Some(c) = self.peek() {
                    if c.is_whitespace() || "()[]{},:\"".contains(c) {
                        break;
                    }
                    self.bump();
                }
                Tok::Other
            }
        };
        Some(Token {
            tok,
            start,
            end: self.pos,
        })
    }

    /// A `"…"` string; the opening quote is next.
    fn string(&mut self) -> Option<Tok> {
        let (open, _) = self.bump()?;
        let mut out = String::new();
        loop {
            let (i, c) = self.bump()?;
            match c {
                '"' => return Some(Tok::Str(out, Some((open + 1, i)))),
                '\\' => {
                    let (_, e) = self.bump()?;
                    match e {
                        'n' => out.push('\n'),
                        't' => out.push('\t'),
                        'r' => out.push('\r'),
                        '0' => out.push('\0'),
                        'u' => {
                            let mut hex = String::new();
                            if self.peek() == Some('{') {
                                self.bump();
                                while let Some((_, h)) = self.bump() {
                                    if h == '}' {
                                        break;
                                    }
                                    hex.push(h);
                                }
                            }
                            if let Some(ch) =
                                u32::from_str_radix(&hex, 16).ok().and_then(char::from_u32)
                            {
                                out.push(ch);
                            }
                        }
                        other => out.push(other),
                    }
                }
                c => out.push(c),
            }
        }
    }

    /// An `r#"…"#` string; the `r` is next.
    fn raw_string(&mut self) -> Option<Tok> {
        self.bump();
        let mut hashes = 0;
        while self.peek() == Some('#') {
            self.bump();
            hashes += 1;
        }
        if self.bump()?.1 != '"' {
            return Some(Tok::Other);
        }
        let mut out = String::new();
        loop {
            let (_, c) = self.bump()?;
            if c == '"' {
                let mut n = 0;
                while n < hashes && self.peek() == Some('#') {
                    self.bump();
                    n += 1;
                }
                if n == hashes {
                    return Some(Tok::Str(out, None));
                }
                out.push('"');
                out.extend(core::iter::repeat_n('#', n));
            } else {
                out.push(c);
            }
        }
    }
}
