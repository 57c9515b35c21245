//! Regression tests for what the fuzz campaign found (`fuzz/`, `docs/RELIABILITY.md`); the
//! minimised inputs are also in `fuzz/corpus/<target>/`.

use fuzzy::rule::Rule;

/// `rule_parse`, found at once from the seed `with 1e309`: the weight overflowed to ∞ and
/// was accepted, and the rule printed as `with inf`, which does not parse back.
#[test]
fn a_weight_that_overflows_is_a_syntax_error() {
    let e = Rule::parse("if e is Z then u is Z with 1e309").unwrap_err();
    assert!(e.to_string().contains("expected a weight"), "{e}");
    // Every rule that parses prints to text that parses back to it.
    for text in [
        "if e is Z then u is Z with 1e308",
        "if e is Z then u is Z with 5e-324",
        "if e is Z then u is Z with 0.1",
    ] {
        let rule = Rule::parse(text).unwrap();
        assert_eq!(Rule::parse(&rule.to_string()).unwrap(), rule, "{text}");
    }
}
