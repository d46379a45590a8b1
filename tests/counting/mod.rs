//! A global allocator that counts allocations, for the tests that the time loop allocates
//! nothing (`tests/alloc.rs`, `tests/issue13_alloc.rs`; each test binary needs its own).
//!
//! The count is the calling thread's: the test harness's own thread allocates at times of its
//! choosing while a test runs (measured: 4 allocations that fell into either of two equal
//! runs, so that a process-wide count made the comparison flaky).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

pub struct Counting;

thread_local! {
    // A const initialiser: no lazy set-up, so reading it inside the allocator allocates nothing.
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

/// Allocations (and reallocations) made so far on this thread.
pub fn allocated() -> usize {
    ALLOCS.with(|c| c.get())
}

fn count() {
    // try_with: a thread being torn down has no slot left; its allocations are not ours.
    let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static A: Counting = Counting;
