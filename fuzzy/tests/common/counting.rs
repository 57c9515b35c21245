//! A counting global allocator for the zero-allocation and memory-bound tests: it wraps
//! `System` and counts allocations, live bytes and the peak of live bytes per thread. A test binary installs it with
//! `#[global_allocator] static GLOBAL: Counting = Counting;`.

// `unsafe impl GlobalAlloc` is the only unsafe code in the workspace; not every test binary
// that includes `common` installs the allocator.
#![allow(unsafe_code, dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Forwards to [`System`], counting `alloc` and `realloc` calls.
pub struct Counting;

thread_local! {
    // Per thread, so that the test harness's other threads do not count.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    // Bytes allocated minus bytes freed by this thread (negative if it frees another's).
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

fn add_live(bytes: isize) {
    let live = LIVE.with(|l| {
        let v = l.get().saturating_add(bytes);
        l.set(v);
        v
    });
    PEAK.with(|p| p.set(p.get().max(live)));
}

fn to_isize(bytes: usize) -> isize {
    isize::try_from(bytes).unwrap_or(isize::MAX)
}

// SAFETY: every call forwards to `System` unchanged; the counter is a thread-local `Cell`
// that never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        add_live(to_isize(layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add_live(-to_isize(layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        add_live(to_isize(new_size) - to_isize(layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocations made by this thread so far.
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Starts a new peak measurement on this thread: the peak is reset to the live bytes now.
pub fn reset_peak() {
    PEAK.with(|p| p.set(LIVE.with(Cell::get)));
}

/// Most bytes this thread had live at once since [`reset_peak`], above the live bytes then.
pub fn peak_bytes_since(start_live: isize) -> usize {
    usize::try_from(PEAK.with(Cell::get) - start_live).unwrap_or(0)
}

/// Bytes this thread has live now (allocated minus freed).
pub fn live_bytes() -> isize {
    LIVE.with(Cell::get)
}
