//! The native cost of one view-model update: `experiment::view` over the states a reader
//! passes through while dragging the q₁ slider, against `experiment::analyse` alone (the
//! same kinematics without any text, marks or allocation) as a trivial baseline.
//!
//! Std only, no benchmark framework: `cargo bench -p experiment --bench update
//! --no-default-features --features interactions`, the view model as the module builds it,
//! without the markup's names (or `cargo xtask bench`, which runs that and reads the last
//! line). Batches of the two alternate, so both see the same machine; the wall-clock figure
//! is the median over batches of the mean time per update. On Linux a second figure is the
//! thread's CPU time per update (from `/proc/thread-self/stat`), which does not grow when other
//! processes hold the core: the median of eleven runs of 200 ms, alternating with `analyse` as
//! the batches do.

use std::hint::black_box;
use std::time::{Duration, Instant};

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
    // The same for the elbow: a shoulder drag reuses the step-error plot, which does not depend
    // on q₁; an elbow drag recomputes everything, so it is reported beside the budget figure.
    let elbow_states: Vec<Controls> = (0..=360)
        .map(|degree| {
            Controls::default()
                .with(ControlId::ElbowAngle, f64::from(degree) - 180.0)
                .0
        })
        .collect();
    let mut elbow_ns: Vec<f64> = (0..BATCHES)
        .map(|_| batch(&elbow_states, run_view))
        .collect();
    let elbow_median = median(&mut elbow_ns);
    println!(
        "experiment::view, one update: median {view_median:.0} ns \
         ({BATCHES} batches of {BATCH}, q1 swept over -180..=180)"
    );
    println!(
        "experiment::analyse only:     median {analyse_median:.0} ns \
         (view / analyse = {:.1}x)",
        view_median / analyse_median
    );
    println!(
        "experiment::view, q2 swept instead: median {elbow_median:.0} ns \
         (nothing to reuse from one state to the next)"
    );
    let mut line = format!("bench-native view_ns={view_median:.1} analyse_ns={analyse_median:.1}");
    if let Some((view_cpu, analyse_cpu)) = cpu_medians(&states, run_view, run_analyse) {
        println!(
            "CPU time per update:          view {view_cpu:.0} ns, analyse {analyse_cpu:.0} ns \
             (this thread's user + system time, median of {CPU_WINDOWS} runs of \
             {CPU_WINDOW:?} each, the two alternating)"
        );
        line.push_str(&format!(
            " view_cpu_ns={view_cpu:.1} analyse_cpu_ns={analyse_cpu:.1}"
        ));
    }
    println!("{line}");
}

/// Runs of each function for the CPU-time figure, the two alternating; the median is reported,
/// so that a slow spell of the machine during one run does not decide the figure.
const CPU_WINDOWS: usize = 11;
/// How long each run lasts: twenty ticks of the 10 ms clock, so a tick more or less moves a run
/// by 5 %.
const CPU_WINDOW: Duration = Duration::from_millis(200);

/// The medians of this thread's CPU nanoseconds per call of `view` and of `analyse`, over
/// [`CPU_WINDOWS`] alternating runs of each; `None` where `/proc/thread-self/stat` cannot be
/// read.
fn cpu_medians(
    states: &[Controls],
    view: impl Fn(&Controls),
    analyse: impl Fn(&Controls),
) -> Option<(f64, f64)> {
    let mut view_ns = Vec::with_capacity(CPU_WINDOWS);
    let mut analyse_ns = Vec::with_capacity(CPU_WINDOWS);
    for _ in 0..CPU_WINDOWS {
        view_ns.push(cpu_per_update(states, &view)?);
        analyse_ns.push(cpu_per_update(states, &analyse)?);
    }
    Some((median(&mut view_ns), median(&mut analyse_ns)))
}

/// This thread's CPU nanoseconds per call of `update`, run for [`CPU_WINDOW`].
fn cpu_per_update(states: &[Controls], mut update: impl FnMut(&Controls)) -> Option<f64> {
    let started = (Instant::now(), cpu_ticks()?);
    let mut calls = 0usize;
    while started.0.elapsed() < CPU_WINDOW {
        for controls in states {
            update(controls);
        }
        calls += states.len();
    }
    let ticks = cpu_ticks()? - started.1;
    Some(ticks as f64 * 1e9 / *TICKS_PER_SECOND / calls as f64)
}

/// User plus system time of this thread, in clock ticks (fields 14 and 15 of its stat line).
fn cpu_ticks() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").ok()?;
    // The command name in parentheses may hold spaces; the fields after it do not.
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let user: u64 = fields.get(11)?.parse().ok()?;
    let system: u64 = fields.get(12)?.parse().ok()?;
    Some(user + system)
}

/// `getconf CLK_TCK`, asked once.
static TICKS_PER_SECOND: std::sync::LazyLock<f64> =
    std::sync::LazyLock::new(clock_ticks_per_second);

/// `getconf CLK_TCK`, which is 100 on every Linux this runs on.
fn clock_ticks_per_second() -> f64 {
    std::process::Command::new("getconf")
        .arg("CLK_TCK")
        .output()
        .ok()
        .and_then(|output| String::from_utf8(output.stdout).ok())
        .and_then(|text| text.trim().parse().ok())
        .unwrap_or(100.0)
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
