//! `scenario`: see `check_scenario` in `fuzz/checks.rs` for the contract.
#![no_main]

#[path = "../checks.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::check_scenario(data));
