//! The ex3 checks, on any implementation of the two updates ([`Updates`]).
//!
//! Each check is a function that panics, with a message saying what is wrong, when the
//! updates are wrong. [`run_checks`] runs them all and [`assert_all_pass`] fails with
//! a report naming every check that failed. CI runs them on the library's updates (the
//! answer key: they must pass) and on the unfilled learner's file (they must fail); a
//! learner runs them on their own file with `--features learner`.
//!
//! Two kinds of check: comparisons with the library's updates on fixed samples and
//! costs, and properties that hold for the right answer whoever wrote it (hand-computed
//! cases, equal costs, the floor, diverged rollouts, and the two limits where CEM and
//! MPPI agree), which make the checks mean something when they run on the library itself.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

use mpc_core::planner::CEM_STD_FLOOR;
use ndarray::{Array1, Array2, Array3, ArrayView2, Axis};
use ndarray_rand::rand_distr::StandardNormal;
use ndarray_rand::RandomExt;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::{Updates, REFERENCE};

/// One named check.
#[derive(Debug, Clone, Copy)]
pub struct Check {
    pub name: &'static str,
    pub run: fn(&Updates),
}

/// Every check, in the order they are reported.
pub const CHECKS: &[Check] = &[
    Check { name: "cem_matches_the_reference", run: cem_matches_the_reference },
    Check { name: "cem_keeps_the_lowest_cost_samples", run: cem_keeps_the_lowest_cost_samples },
    Check { name: "cem_std_includes_the_floor", run: cem_std_includes_the_floor },
    Check { name: "mppi_matches_the_reference", run: mppi_matches_the_reference },
    Check { name: "mppi_with_equal_costs_is_the_plain_average", run: mppi_with_equal_costs_is_the_plain_average },
    Check { name: "mppi_weights_are_a_softmax_of_negative_cost", run: mppi_weights_are_a_softmax_of_negative_cost },
    Check { name: "mppi_ignores_a_shift_of_every_cost", run: mppi_ignores_a_shift_of_every_cost },
    Check { name: "a_diverged_rollout_never_counts", run: a_diverged_rollout_never_counts },
    Check { name: "cem_with_one_elite_and_cold_mppi_agree", run: cem_with_one_elite_and_cold_mppi_agree },
    Check { name: "cem_with_every_elite_and_hot_mppi_agree", run: cem_with_every_elite_and_hot_mppi_agree },
];

/// How one check went: `failure` holds its message.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub check: &'static str,
    pub failure: Option<String>,
}

thread_local! {
    /// Whether this thread is inside a check: its panics become the check's failure
    /// message instead of being printed, with a backtrace, one per check.
    static IN_CHECK: Cell<bool> = const { Cell::new(false) };
    /// Where this thread's last panic inside a check happened.
    static PANICKED_AT: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Wraps the panic hook, once per process: quiet inside a check, as before elsewhere.
fn quiet_panics_inside_checks() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if IN_CHECK.with(Cell::get) {
                let at = info.location().map(|l| format!("{}:{}:{}", l.file(), l.line(), l.column()));
                PANICKED_AT.with(|p| *p.borrow_mut() = at);
            } else {
                previous(info);
            }
        }));
    });
}

/// Runs every check on `updates`, catching each failure (a wrong value, or a panic in
/// the updates themselves, such as a `todo!()`, which is reported with where it happened).
pub fn run_checks(updates: &Updates) -> Vec<Outcome> {
    quiet_panics_inside_checks();
    CHECKS
        .iter()
        .map(|check| {
            IN_CHECK.with(|c| c.set(true));
            let result = panic::catch_unwind(AssertUnwindSafe(|| (check.run)(updates)));
            IN_CHECK.with(|c| c.set(false));
            let failure = result.err().map(|payload| {
                let message = panic_message(&*payload);
                match PANICKED_AT.with(|p| p.borrow_mut().take()) {
                    // a panic in the updates, not a check's verdict: say where
                    Some(at) if !at.starts_with(concat!(file!(), ":")) => format!("{message} (panicked at {at})"),
                    _ => message,
                }
            });
            Outcome { check: check.name, failure }
        })
        .collect()
}

fn panic_message(payload: &(dyn Any + Send)) -> String {
    match (payload.downcast_ref::<String>(), payload.downcast_ref::<&str>()) {
        (Some(s), _) => s.clone(),
        (_, Some(s)) => s.to_string(),
        _ => "panicked".to_string(),
    }
}

/// A checklist: one line per check, with the message of each failure.
pub fn report(updates: &Updates, outcomes: &[Outcome]) -> String {
    let passed = outcomes.iter().filter(|o| o.failure.is_none()).count();
    let mut out = format!("ex3 checks on {}: {passed} of {} pass\n", updates.name, outcomes.len());
    for o in outcomes {
        match &o.failure {
            None => out.push_str(&format!("  ok    {}\n", o.check)),
            Some(why) => out.push_str(&format!("  FAIL  {}: {why}\n", o.check)),
        }
    }
    out
}

/// Runs every check on `updates`, prints the checklist, and panics with it unless all pass.
pub fn assert_all_pass(updates: &Updates) {
    let outcomes = run_checks(updates);
    let report = report(updates, &outcomes);
    assert!(outcomes.iter().all(|o| o.failure.is_none()), "{report}");
    println!("{report}"); // shown with `-- --nocapture`
}

/// `n` sequences of `h` actions of `nu` values, standard normal, from a fixed seed.
pub fn fixed_samples(n: usize, h: usize, nu: usize, seed: u64) -> Array3<f64> {
    Array3::random_using((n, h, nu), StandardNormal, &mut ChaCha8Rng::seed_from_u64(seed))
}

/// `n` distinct costs in a fixed shuffled order, at least 0.09 apart:
/// `1 + 0.1 * rank + jitter`, jitter in [0, 0.01).
pub fn fixed_costs(n: usize, seed: u64) -> Array1<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_add(1000));
    let mut ranks: Vec<usize> = (0..n).collect();
    ranks.shuffle(&mut rng);
    ranks.iter().map(|&r| 1.0 + 0.1 * r as f64 + 0.01 * rng.random::<f64>()).collect()
}

/// `(N, H, nu, seed)` of the fixed cases the comparisons with the library run on.
const CASES: [(usize, usize, usize, u64); 3] = [(64, 25, 1, 0), (40, 10, 2, 1), (5, 3, 1, 2)];

/// Panics unless `got` has `want`'s shape and every value is within `tol` (relative
/// above 1) of it; NaN never is.
fn assert_close(what: &str, got: ArrayView2<f64>, want: ArrayView2<f64>, tol: f64, hint: &str) {
    assert_eq!(
        got.dim(),
        want.dim(),
        "{what}: the result has shape {:?}, expected (H, nu) = {:?}",
        got.dim(),
        want.dim()
    );
    for (((t, u), g), w) in got.indexed_iter().zip(want.iter()) {
        let close = (g - w).abs() <= tol * (1.0 + w.abs());
        assert!(close, "{what}: [{t}, {u}] is {g}, expected {w}{hint}");
    }
}

fn one_step_plans(values: &[f64]) -> Array3<f64> {
    Array3::from_shape_vec((values.len(), 1, 1), values.to_vec()).expect("N x 1 x 1")
}

fn cem_matches_the_reference(u: &Updates) {
    for (n, h, nu, seed) in CASES {
        let (samples, costs) = (fixed_samples(n, h, nu, seed), fixed_costs(n, seed));
        for n_elite in [1, (n / 10).max(1), n / 2, n] {
            let (mean, std) = (u.cem_update)(samples.view(), costs.view(), n_elite);
            let (want_mean, want_std) = (REFERENCE.cem_update)(samples.view(), costs.view(), n_elite);
            let what = format!("cem_update on {n} fixed samples of shape ({h}, {nu}), n_elite {n_elite}");
            assert_close(&format!("{what}: mean"), mean.view(), want_mean.view(), 1e-9, ", like the library's");
            let hint = ", like the library's: the elites' population std (divide by n_elite) plus CEM_STD_FLOOR";
            assert_close(&format!("{what}: std"), std.view(), want_std.view(), 1e-9, hint);
        }
    }
}

fn cem_keeps_the_lowest_cost_samples(u: &Updates) {
    // Four one-step plans; from the lowest cost up they are 10 (cost 0), 2, 3, 1.
    let samples = one_step_plans(&[1.0, 2.0, 3.0, 10.0]);
    let costs = Array1::from(vec![3.0, 1.0, 2.0, 0.0]);
    let f = CEM_STD_FLOOR;
    // (n_elite, the elites, their mean, their population std + floor), by hand
    for (k, elites, mean, std) in [
        (1, "10", 10.0, f),
        (2, "10 and 2", 6.0, 4.0 + f),
        (3, "10, 2 and 3", 5.0, (38.0f64 / 3.0).sqrt() + f),
        (4, "all four", 4.0, (50.0f64 / 4.0).sqrt() + f),
    ] {
        let (m, s) = (u.cem_update)(samples.view(), costs.view(), k);
        let what = format!("cem_update([1, 2, 3, 10] with costs [3, 1, 2, 0], n_elite {k}) keeps {elites}");
        let want = |v: f64| Array2::from_elem((1, 1), v);
        let hint = ": the elites are the n_elite LOWEST-cost samples, and the mean is their average";
        assert_close(&format!("{what}: mean"), m.view(), want(mean).view(), 1e-12, hint);
        let hint = ": the population std of the elites (divide by n_elite, like numpy's std) plus CEM_STD_FLOOR";
        assert_close(&format!("{what}: std"), s.view(), want(std).view(), 1e-12, hint);
    }
}

fn cem_std_includes_the_floor(u: &Updates) {
    let floor = CEM_STD_FLOOR;
    // Elites that agree exactly have std 0: what is left is the floor.
    let same = Array3::from_elem((8, 4, 1), 0.3);
    let (mean, std) = (u.cem_update)(same.view(), fixed_costs(8, 7).view(), 3);
    let hint = ": eight identical samples";
    assert_close(
        "cem_update, identical samples: mean",
        mean.view(),
        Array2::from_elem((4, 1), 0.3).view(),
        1e-12,
        hint,
    );
    let hint = ": identical elites have std 0, so the std returned must be exactly CEM_STD_FLOOR (0.05)";
    assert_close(
        "cem_update, identical samples: std",
        std.view(),
        Array2::from_elem((4, 1), floor).view(),
        1e-12,
        hint,
    );
    // One elite: std 0 again, plus the floor.
    let (samples, costs) = (fixed_samples(64, 25, 1, 0), fixed_costs(64, 0));
    let (_, std) = (u.cem_update)(samples.view(), costs.view(), 1);
    let hint = ": one elite has std 0, so the std returned must be CEM_STD_FLOOR";
    assert_close("cem_update, n_elite 1: std", std.view(), Array2::from_elem((25, 1), floor).view(), 1e-12, hint);
    // Spread elites: never below the floor.
    let (_, std) = (u.cem_update)(samples.view(), costs.view(), 6);
    let low = std.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(low >= floor, "cem_update, n_elite 6: a std of {low} is below the floor CEM_STD_FLOOR = {floor}");
}

fn mppi_matches_the_reference(u: &Updates) {
    for (n, h, nu, seed) in CASES {
        let (samples, costs) = (fixed_samples(n, h, nu, seed), fixed_costs(n, seed));
        for temperature in [0.05, 0.25, 1.0, 10.0] {
            let mean = (u.mppi_update)(samples.view(), costs.view(), temperature);
            let want = (REFERENCE.mppi_update)(samples.view(), costs.view(), temperature);
            let what = format!("mppi_update on {n} fixed samples of shape ({h}, {nu}), temperature {temperature}");
            assert_close(&what, mean.view(), want.view(), 1e-9, ", like the library's");
        }
    }
}

fn mppi_with_equal_costs_is_the_plain_average(u: &Updates) {
    for (n, h, nu, seed) in CASES {
        let samples = fixed_samples(n, h, nu, seed);
        let average = samples.mean_axis(Axis(0)).expect("N >= 1");
        for cost in [0.0, 2.5, 1000.0] {
            let mean = (u.mppi_update)(samples.view(), Array1::from_elem(n, cost).view(), 0.25);
            let what = format!("mppi_update on {n} samples that all cost {cost}");
            let hint = ": equal costs give every sample the weight 1/N, so the mean is the plain average of \
                        the samples. Are the weights divided by their sum? Is the lowest cost subtracted before \
                        exp (exp(-1000 / 0.25) is 0 in f64)?";
            assert_close(&what, mean.view(), average.view(), 1e-9, hint);
        }
    }
}

fn mppi_weights_are_a_softmax_of_negative_cost(u: &Updates) {
    // Costs T ln 2 apart halve the weight: weights 1, 1/2, 1/4 normalise to 4/7, 2/7, 1/7,
    // so the mean of the plans 0, 3, 6 is 12/7, in whatever order the samples come.
    let (t, c) = (0.5, 7.0);
    let (ln2, ln4) = (t * 2f64.ln(), t * 4f64.ln());
    for (values, costs) in [([0.0, 3.0, 6.0], [c, c + ln2, c + ln4]), ([6.0, 0.0, 3.0], [c + ln4, c, c + ln2])] {
        let mean = (u.mppi_update)(one_step_plans(&values).view(), Array1::from(costs.to_vec()).view(), t);
        let what = format!("mppi_update({values:?}, costs {c} + [0, T ln 2, T ln 4] in that order, temperature {t})");
        let hint = ": the weights exp(-(cost - min) / T) are 1, 1/2, 1/4, normalised 4/7, 2/7, 1/7";
        assert_close(&what, mean.view(), Array2::from_elem((1, 1), 12.0 / 7.0).view(), 1e-12, hint);
    }
}

fn mppi_ignores_a_shift_of_every_cost(u: &Updates) {
    let (samples, costs) = (fixed_samples(64, 25, 1, 0), fixed_costs(64, 0));
    let mean = (u.mppi_update)(samples.view(), costs.view(), 0.25);
    let shifted = (u.mppi_update)(samples.view(), (&costs + 800.0).view(), 0.25);
    let hint = ": adding 800 to every cost changes no weight once the lowest cost is subtracted \
                (without it, exp(-(800 + cost) / 0.25) is 0 in f64 for every sample)";
    assert_close("mppi_update with every cost + 800", shifted.view(), mean.view(), 1e-9, hint);
}

fn a_diverged_rollout_never_counts(u: &Updates) {
    // Sample 7 diverged: a huge plan that costs +inf. The answer must be the same as if it
    // had never been sampled.
    let (n, h, diverged) = (16, 5, 7);
    let (mut samples, mut costs) = (fixed_samples(n, h, 1, 3), fixed_costs(n, 3));
    samples.index_axis_mut(Axis(0), diverged).fill(1e6);
    costs[diverged] = f64::INFINITY;
    let kept: Vec<usize> = (0..n).filter(|&i| i != diverged).collect();
    let (rest, rest_costs) = (samples.select(Axis(0), &kept), costs.select(Axis(0), &kept));

    let hint = ": a diverged rollout costs +inf, so it is never an elite";
    let (mean, std) = (u.cem_update)(samples.view(), costs.view(), n - 1);
    let (want_mean, want_std) = (REFERENCE.cem_update)(rest.view(), rest_costs.view(), n - 1);
    assert_close("cem_update, one of 16 costs +inf, n_elite 15: mean", mean.view(), want_mean.view(), 1e-9, hint);
    assert_close("cem_update, one of 16 costs +inf, n_elite 15: std", std.view(), want_std.view(), 1e-9, hint);

    let hint = ": a diverged rollout costs +inf, so its weight exp(-inf) is 0";
    let mean = (u.mppi_update)(samples.view(), costs.view(), 0.25);
    let want = (REFERENCE.mppi_update)(rest.view(), rest_costs.view(), 0.25);
    assert_close("mppi_update, one of 16 costs +inf", mean.view(), want.view(), 1e-9, hint);
}

/// The index of the lowest cost.
fn best(costs: &Array1<f64>) -> usize {
    (0..costs.len()).fold(0, |b, i| if costs[i] < costs[b] { i } else { b })
}

fn cem_with_one_elite_and_cold_mppi_agree(u: &Updates) {
    for (n, h, nu, seed) in CASES {
        let (samples, costs) = (fixed_samples(n, h, nu, seed), fixed_costs(n, seed));
        let b = best(&costs);
        let best_plan = samples.index_axis(Axis(0), b);
        let (cem, _) = (u.cem_update)(samples.view(), costs.view(), 1);
        let mppi = (u.mppi_update)(samples.view(), costs.view(), 1e-4);
        let hint = format!(": at the limit both trust the best plan, sample {b} of {n} (cost {:.4})", costs[b]);
        assert_close(&format!("cem_update, n_elite 1, {n} samples"), cem.view(), best_plan, 1e-12, &hint);
        assert_close(&format!("mppi_update, temperature 1e-4, {n} samples"), mppi.view(), best_plan, 1e-12, &hint);
        assert_close(
            "cem_update (n_elite 1) against mppi_update (temperature 1e-4)",
            cem.view(),
            mppi.view(),
            1e-12,
            &hint,
        );
    }
}

fn cem_with_every_elite_and_hot_mppi_agree(u: &Updates) {
    for (n, h, nu, seed) in CASES {
        let (samples, costs) = (fixed_samples(n, h, nu, seed), fixed_costs(n, seed));
        let average = samples.mean_axis(Axis(0)).expect("N >= 1");
        let (cem, _) = (u.cem_update)(samples.view(), costs.view(), n);
        let mppi = (u.mppi_update)(samples.view(), costs.view(), 1e9);
        let hint = ": at this limit both trust every plan alike and give the plain average";
        assert_close(&format!("cem_update, n_elite = N = {n}"), cem.view(), average.view(), 1e-9, hint);
        assert_close(&format!("mppi_update, temperature 1e9, {n} samples"), mppi.view(), average.view(), 1e-6, hint);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_names_are_unique_and_fixtures_are_fixed() {
        for (i, c) in CHECKS.iter().enumerate() {
            assert!(CHECKS[..i].iter().all(|d| d.name != c.name), "{} twice", c.name);
        }
        assert_eq!(fixed_samples(5, 3, 1, 2), fixed_samples(5, 3, 1, 2));
        assert_ne!(fixed_samples(5, 3, 1, 2), fixed_samples(5, 3, 1, 3));
        // distinct costs, at least 0.09 apart: the limits above rely on it
        let mut costs = fixed_costs(64, 0).to_vec();
        costs.sort_by(f64::total_cmp);
        assert!(costs.windows(2).all(|w| w[1] - w[0] >= 0.09), "{costs:?}");
    }
}
