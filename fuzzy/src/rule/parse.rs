//! Rule-text lexer and recursive-descent parser with 1-based character columns.

use alloc::boxed::Box;
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use super::RuleError;
use super::{Antecedent, Consequent, Hedge, Proposition, Rule, Span};

/// Deepest parenthesis nesting accepted, so that hostile text cannot exhaust the stack.
pub(crate) const MAX_DEPTH: usize = 64;

/// Most propositions in one rule's antecedent: `and`/`or` chains build trees as deep as they
/// are long, so this bounds the depth of every parsed rule (and the stack of everything that
/// walks it) together with `MAX_DEPTH`.
pub(crate) const MAX_PROPOSITIONS: usize = 256;

/// Whether `name` can stand for a variable or term in rule text.
pub(crate) fn is_valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.chars().all(is_name_char)
        && !name.starts_with(|c: char| c.is_ascii_digit())
        && !KEYWORDS.contains(&name)
}

/// The words of the rule grammar itself (the hedge words are the rest of [`KEYWORDS`]).
pub const SYNTAX_WORDS: [&str; 6] = ["if", "then", "is", "and", "or", "with"];

/// Every reserved word of rule text: [`SYNTAX_WORDS`], then each hedge's
/// [`word`](Hedge::word) in the order of [`Hedge::ALL`]. None of them can name a variable or
/// a term. (`fuzzy-derive` keeps a copy, checked against this list by its tests.)
///
/// # Examples
///
/// ```
/// use fuzzy::rule::{Hedge, KEYWORDS};
///
/// assert!(KEYWORDS.contains(&"then"));
/// assert!(Hedge::ALL.iter().all(|h| KEYWORDS.contains(&h.word())));
/// ```
pub const KEYWORDS: [&str; SYNTAX_WORDS.len() + Hedge::ALL.len()] = keywords();

const fn keywords() -> [&'static str; SYNTAX_WORDS.len() + Hedge::ALL.len()] {
    let mut out = [""; SYNTAX_WORDS.len() + Hedge::ALL.len()];
    let mut i = 0;
    while i < SYNTAX_WORDS.len() {
        out[i] = SYNTAX_WORDS[i];
        i += 1;
    }
    let mut j = 0;
    while j < Hedge::ALL.len() {
        out[SYNTAX_WORDS.len() + j] = Hedge::ALL[j].word();
        j += 1;
    }
    out
}

#[derive(Debug, Clone, PartialEq)]
enum Tok<'a> {
    Word(&'a str),
    Number(&'a str),
    Open,
    Close,
}

#[derive(Debug, Clone)]
struct Token<'a> {
    tok: Tok<'a>,
    col: usize,
}

struct Parser<'a> {
    text: &'a str,
    index: usize,
    tokens: Vec<Token<'a>>,
    pos: usize,
    /// Propositions read so far (against `MAX_PROPOSITIONS`).
    propositions: usize,
    /// Column just past the end, for "found end of rule".
    end_col: usize,
}

fn is_name_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

fn lex<'a>(text: &'a str, index: usize) -> Result<(Vec<Token<'a>>, usize), RuleError> {
    let mut tokens = Vec::new();
    let mut chars = text.char_indices().enumerate().peekable();
    let mut col_end = 1;
    while let Some((ci, (bi, c))) = chars.next() {
        let col = ci + 1;
        col_end = col + 1;
        if c.is_whitespace() {
            continue;
        }
        match c {
            '(' => tokens.push(Token {
                tok: Tok::Open,
                col,
            }),
            ')' => tokens.push(Token {
                tok: Tok::Close,
                col,
            }),
            c if c.is_ascii_digit() || c == '.' || c == '-' || c == '+' => {
                let mut end = bi + c.len_utf8();
                let mut prev = c;
                while let Some(&(_, (bj, d))) = chars.peek() {
                    let exp_sign = (d == '-' || d == '+') && (prev == 'e' || prev == 'E');
                    if d.is_ascii_alphanumeric() || d == '.' || exp_sign {
                        end = bj + d.len_utf8();
                        prev = d;
                        col_end += 1;
                        chars.next();
                    } else {
                        break;
                    }
                }
                tokens.push(Token {
                    tok: Tok::Number(&text[bi..end]),
                    col,
                });
            }
            c if is_name_char(c) => {
                let mut end = bi + c.len_utf8();
                while let Some(&(_, (bj, d))) = chars.peek() {
                    if is_name_char(d) {
                        end = bj + d.len_utf8();
                        col_end += 1;
                        chars.next();
                    } else {
                        break;
                    }
                }
                tokens.push(Token {
                    tok: Tok::Word(&text[bi..end]),
                    col,
                });
            }
            other => {
                return Err(RuleError::Syntax {
                    rule: index,
                    text: text.to_string(),
                    column: col,
                    expected: "a name, a keyword or a parenthesis".to_string(),
                    found: format!("`{other}`"),
                });
            }
        }
    }
    Ok((tokens, col_end))
}

/// Parses one rule; `index` is the rule's position in its rule base, for error messages.
pub(crate) fn parse_rule(text: &str, index: usize) -> Result<Rule, RuleError> {
    let (tokens, end_col) = lex(text, index)?;
    let mut p = Parser {
        text,
        index,
        tokens,
        pos: 0,
        propositions: 0,
        end_col,
    };
    let rule = p.rule()?;
    match p.peek() {
        None => Ok(rule),
        Some(_) => Err(p.error("end of rule")),
    }
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<&Token<'a>> {
        self.tokens.get(self.pos)
    }

    fn peek_word(&self) -> Option<&'a str> {
        match self.peek() {
            Some(Token {
                tok: Tok::Word(w), ..
            }) => Some(w),
            _ => None,
        }
    }

    fn col(&self) -> usize {
        self.peek().map_or(self.end_col, |t| t.col)
    }

    fn error(&self, expected: &str) -> RuleError {
        let found = match self.peek() {
            None => "end of rule".to_string(),
            Some(Token {
                tok: Tok::Word(w) | Tok::Number(w),
                ..
            }) => format!("`{w}`"),
            Some(Token { tok: Tok::Open, .. }) => "`(`".to_string(),
            Some(Token {
                tok: Tok::Close, ..
            }) => "`)`".to_string(),
        };
        RuleError::Syntax {
            rule: self.index,
            text: self.text.to_string(),
            column: self.col(),
            expected: expected.to_string(),
            found,
        }
    }

    fn keyword(&mut self, kw: &str) -> Result<(), RuleError> {
        if self.peek_word() == Some(kw) {
            self.pos += 1;
            Ok(())
        } else {
            Err(self.error(&format!("`{kw}`")))
        }
    }

    fn name(&mut self, what: &str) -> Result<(String, Span), RuleError> {
        match self.peek_word() {
            Some(w) if !KEYWORDS.contains(&w) && !w.starts_with(|c: char| c.is_ascii_digit()) => {
                let span = Span(Some(self.col()));
                self.pos += 1;
                Ok((w.to_string(), span))
            }
            _ => Err(self.error(what)),
        }
    }

    fn hedges(&mut self) -> Vec<Hedge> {
        let mut hedges = Vec::new();
        while let Some(h) = self.peek_word().and_then(Hedge::from_word) {
            if h == Hedge::Any {
                break;
            }
            hedges.push(h);
            self.pos += 1;
        }
        hedges
    }

    fn rule(&mut self) -> Result<Rule, RuleError> {
        self.keyword("if")?;
        let antecedent = self.expr(0)?;
        self.keyword("then")?;
        let mut consequents = alloc::vec![self.consequent()?];
        while self.peek_word() == Some("and") {
            self.pos += 1;
            consequents.push(self.consequent()?);
        }
        let (mut weight, mut weight_span) = (1.0, Span(None));
        if self.peek_word() == Some("with") {
            self.pos += 1;
            weight_span = Span(Some(self.col()));
            weight = match self.peek() {
                Some(Token {
                    tok: Tok::Number(n),
                    ..
                }) => n
                    .parse::<f64>()
                    .ok()
                    // `1e309` overflows to ∞, which would print as `with inf` and not parse
                    // back: a weight too large for an f64 is no number (found by fuzzing).
                    .filter(|w| w.is_finite())
                    .ok_or_else(|| self.error("a weight (a number in [0, 1])"))?,
                _ => return Err(self.error("a weight (a number in [0, 1])")),
            };
            self.pos += 1;
        }
        Ok(Rule {
            antecedent,
            consequents,
            weight,
            weight_span,
        })
    }

    fn expr(&mut self, depth: usize) -> Result<Antecedent, RuleError> {
        let mut left = self.conj(depth)?;
        while self.peek_word() == Some("or") {
            self.pos += 1;
            let right = self.conj(depth)?;
            left = Antecedent::Or(Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    fn conj(&mut self, depth: usize) -> Result<Antecedent, RuleError> {
        let mut left = self.factor(depth)?;
        // `and` after the antecedent separates consequents only after `then`, so here it is
        // always a conjunction.
        while self.peek_word() == Some("and") {
            self.pos += 1;
            let right = self.factor(depth)?;
            left = Antecedent::And(Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    fn factor(&mut self, depth: usize) -> Result<Antecedent, RuleError> {
        if depth >= MAX_DEPTH {
            return Err(self.error(&format!("at most {MAX_DEPTH} nested parentheses")));
        }
        match self.peek() {
            Some(Token { tok: Tok::Open, .. }) => {
                self.pos += 1;
                let inner = self.expr(depth + 1)?;
                self.close()?;
                Ok(inner)
            }
            Some(Token {
                tok: Tok::Word("not"),
                ..
            }) => {
                self.pos += 1;
                match self.peek() {
                    Some(Token { tok: Tok::Open, .. }) => self.pos += 1,
                    _ => return Err(self.error("`(` after `not`")),
                }
                let inner = self.expr(depth + 1)?;
                self.close()?;
                Ok(Antecedent::Not(Box::new(inner)))
            }
            _ => self.proposition(),
        }
    }

    fn close(&mut self) -> Result<(), RuleError> {
        match self.peek() {
            Some(Token {
                tok: Tok::Close, ..
            }) => {
                self.pos += 1;
                Ok(())
            }
            _ => Err(self.error("`)`")),
        }
    }

    fn proposition(&mut self) -> Result<Antecedent, RuleError> {
        self.propositions += 1;
        if self.propositions > MAX_PROPOSITIONS {
            return Err(self.error(&format!(
                "at most {MAX_PROPOSITIONS} propositions in a rule"
            )));
        }
        let (variable, variable_span) = self.name("an input variable name or `(`")?;
        self.keyword("is")?;
        let hedges = self.hedges();
        if self.peek_word() == Some("any") {
            let term_span = Span(Some(self.col()));
            self.pos += 1;
            return Ok(Antecedent::Is(Proposition {
                variable,
                hedges,
                term: None,
                variable_span,
                term_span,
            }));
        }
        let (term, term_span) = self.name("a term name, a hedge or `any`")?;
        Ok(Antecedent::Is(Proposition {
            variable,
            hedges,
            term: Some(term),
            variable_span,
            term_span,
        }))
    }

    fn consequent(&mut self) -> Result<Consequent, RuleError> {
        let (variable, variable_span) = self.name("an output variable name")?;
        self.keyword("is")?;
        let hedges = self.hedges();
        let (term, term_span) = self.name("a term name or a hedge")?;
        Ok(Consequent {
            variable,
            hedges,
            term,
            variable_span,
            term_span,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn syntax(text: &str) -> (usize, String, String) {
        match parse_rule(text, 3) {
            Err(RuleError::Syntax {
                rule,
                column,
                expected,
                found,
                ..
            }) => {
                assert_eq!(rule, 3);
                (column, expected, found)
            }
            other => panic!("expected a syntax error for {text:?}, got {other:?}"),
        }
    }

    #[test]
    fn parses_the_paper_rule() {
        let r = parse_rule("if e is N and de is PB then u is PS", 0).unwrap();
        assert_eq!(r.consequents.len(), 1);
        assert_eq!(r.weight, 1.0);
        let Antecedent::And(l, _) = &r.antecedent else {
            panic!("not an and: {r:?}")
        };
        let Antecedent::Is(p) = &**l else { panic!() };
        assert_eq!((p.variable.as_str(), p.term.as_deref()), ("e", Some("N")));
        assert_eq!((p.variable_span.0, p.term_span.0), (Some(4), Some(9)));
    }

    #[test]
    fn and_binds_tighter_than_or() {
        let r = parse_rule("if a is X or b is Y and c is Z then u is P", 0).unwrap();
        assert!(
            matches!(r.antecedent, Antecedent::Or(_, ref rhs) if matches!(**rhs, Antecedent::And(..)))
        );
    }

    #[test]
    fn several_consequents_weight_hedges_any() {
        let r = parse_rule(
            "if a is very not X and b is any then u is P and v is somewhat Q with 0.25",
            0,
        )
        .unwrap();
        assert_eq!(r.consequents.len(), 2);
        assert_eq!(r.consequents[1].hedges, [Hedge::Somewhat]);
        assert_eq!(r.weight, 0.25);
        assert_eq!(r.weight_span.0, Some(70));
        let Antecedent::And(l, rr) = &r.antecedent else {
            panic!()
        };
        let Antecedent::Is(p) = &**l else { panic!() };
        assert_eq!(p.hedges, [Hedge::Very, Hedge::Not]);
        let Antecedent::Is(q) = &**rr else { panic!() };
        assert_eq!(q.term, None);
    }

    #[test]
    fn unicode_names_and_columns() {
        let r = parse_rule("if φ is N then U2 is P", 0).unwrap();
        let Antecedent::Is(p) = &r.antecedent else {
            panic!()
        };
        assert_eq!(p.variable, "φ");
        assert_eq!(p.term_span.0, Some(9));
    }

    #[test]
    fn syntax_errors_name_column_and_word() {
        let (c, e, f) = syntax("if e is N an de is PB then u is PS");
        assert_eq!((c, f.as_str()), (11, "`an`"));
        assert!(e.contains("then"), "{e}");
        let (c, _, f) = syntax("if e is N then");
        assert_eq!((c, f.as_str()), (15, "end of rule"));
        let (c, _, f) = syntax("e is N then u is P");
        assert_eq!((c, f.as_str()), (1, "`e`"));
        let (c, _, f) = syntax("if e is then u is P");
        assert_eq!((c, f.as_str()), (9, "`then`"));
        let (c, _, f) = syntax("if (e is N then u is P");
        assert_eq!((c, f.as_str()), (12, "`then`"));
        let (c, _, f) = syntax("if e is N then u is P with high");
        assert_eq!((c, f.as_str()), (28, "`high`"));
        let (c, _, f) = syntax("if e is N then u is P with 0.5 0.5");
        assert_eq!((c, f.as_str()), (32, "`0.5`"));
        let (c, _, f) = syntax("if e is N; then u is P");
        assert_eq!((c, f.as_str()), (10, "`;`"));
        let (_, _, f) = syntax("if e is N then u is any");
        assert_eq!(f, "`any`");
        let (_, _, f) = syntax("if not e is N then u is P");
        assert_eq!(f, "`e`");
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        let deep = format!(
            "if {}e is N{} then u is P",
            "(".repeat(10_000),
            ")".repeat(10_000)
        );
        let (_, e, _) = syntax(&deep);
        assert!(e.contains("nested"), "{e}");
        let ok = format!("if {}e is N{} then u is P", "(".repeat(10), ")".repeat(10));
        assert!(parse_rule(&ok, 0).is_ok());
    }
}
