//! `rule_parse`: see `check_rule_parse` in `fuzz/checks.rs` for the contract.
#![no_main]

#[path = "../checks.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::check_rule_parse(data));
