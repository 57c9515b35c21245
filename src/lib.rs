//! The fuzzy workspace's root package: examples and benches (never published). This library
//! holds only the doctests of the repository README, so its Rust examples cannot rot.

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
