//! The time loop does not allocate: the number of heap allocations of a run does not grow with
//! the number of steps (everything is reserved before the loop).

use plate_impact::{solve, Case, Model, Numerics, Record};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static A: Counting = Counting;

fn allocations(t_max: f64, record: Record) -> (usize, usize) {
    let case = Case::paper();
    let num = Numerics {
        t_max,
        ..Numerics::default()
    };
    let model = Model::new(7, &num).expect("valid model");
    let before = ALLOCS.load(Ordering::Relaxed);
    let s = solve(case.groups(), &model, &num, record);
    (ALLOCS.load(Ordering::Relaxed) - before, s.steps)
}

#[test]
fn allocations_do_not_grow_with_steps() {
    for record in [Record::Regime, Record::Full] {
        let (a1, s1) = allocations(0.1, record);
        let (a2, s2) = allocations(0.4, record);
        assert!(s2 > 3 * s1, "{s1} vs {s2} steps");
        // Exactly equal: the same buffers are reserved up front whatever the run's length.
        assert_eq!(
            a1, a2,
            "{record:?}: {a1} allocations for {s1} steps, {a2} for {s2}"
        );
    }
}
