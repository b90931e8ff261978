//! The native cost of one view-model update: `experiment::view` over the states a reader
//! passes through while dragging the q₁ slider, against `experiment::analyse` alone (the
//! same kinematics without any text, marks or allocation) as a trivial baseline.
//!
//! Std only, no benchmark framework: `cargo bench -p experiment --bench update` (or
//! `cargo xtask bench`, which reads the last line). Batches of the two alternate, so both see
//! the same machine; the figure is the median over batches of the mean time per update.

use std::hint::black_box;
use std::time::Instant;

use experiment::{ControlId, Controls, analyse, view};

/// Updates per timed batch: long enough that the clock's resolution does not matter.
const BATCH: usize = 2_000;
/// Timed batches per function; the median is reported.
const BATCHES: usize = 41;

fn main() {
    // q₁ from −180° to 180° in whole degrees, the other controls at the lesson's defaults:
    // what a drag across the slider asks for.
    let states: Vec<Controls> = (0..=360)
        .map(|degree| {
            Controls::default()
                .with(ControlId::ShoulderAngle, f64::from(degree) - 180.0)
                .0
        })
        .collect();
    let run_view = |controls: &Controls| {
        let _ = black_box(view(black_box(controls)));
    };
    let run_analyse = |controls: &Controls| {
        let _ = black_box(analyse(black_box(controls)));
    };
    // Warm up caches, the allocator and the CPU's clock.
    batch(&states, run_view);
    batch(&states, run_analyse);

    let mut view_ns = Vec::with_capacity(BATCHES);
    let mut analyse_ns = Vec::with_capacity(BATCHES);
    for _ in 0..BATCHES {
        view_ns.push(batch(&states, run_view));
        analyse_ns.push(batch(&states, run_analyse));
    }
    let view_median = median(&mut view_ns);
    let analyse_median = median(&mut analyse_ns);
    println!(
        "experiment::view, one update: median {view_median:.0} ns \
         ({BATCHES} batches of {BATCH}, q1 swept over -180..=180)"
    );
    println!(
        "experiment::analyse only:     median {analyse_median:.0} ns \
         (view / analyse = {:.1}x)",
        view_median / analyse_median
    );
    println!("bench-native view_ns={view_median:.1} analyse_ns={analyse_median:.1}");
}

/// Mean nanoseconds per call of `update` over one batch.
fn batch(states: &[Controls], mut update: impl FnMut(&Controls)) -> f64 {
    let started = Instant::now();
    for controls in states.iter().cycle().take(BATCH) {
        update(controls);
    }
    started.elapsed().as_nanos() as f64 / BATCH as f64
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}
