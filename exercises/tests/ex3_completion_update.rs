//! ex3_completion_update: the checks of the two update rules, on the library's updates
//! (the answer key: they must pass), on the learner's file (`--features learner`), on
//! the learner's file as shipped, unfilled (they must all fail), and on the usual
//! mistakes (each must be caught by the check written for it).

use exercises::checks::{assert_all_pass, report, run_checks};
use exercises::{Updates, LEARNER, REFERENCE};

#[test]
fn ex3_the_reference_updates_pass_every_check() {
    assert_all_pass(&REFERENCE);
}

/// The learner's one command: `cargo test --release -p exercises --features learner --test ex3_completion_update`.
#[cfg(feature = "learner")]
#[test]
fn ex3_your_updates_pass_every_check() {
    assert_all_pass(&LEARNER);
}

#[cfg(not(feature = "learner"))]
#[test]
fn ex3_every_check_fails_on_the_unfilled_learner_file() {
    let source = include_str!("../src/ex3_completion_update.rs");
    assert_eq!(
        source.lines().filter(|l| l.trim_start().starts_with("todo!(")).count(),
        2,
        "exercises/src/ex3_completion_update.rs ships unfilled, one todo!() per update (no answer in the \
         learner's file). If you filled it in, check it with: \
         cargo test --release -p exercises --features learner --test ex3_completion_update"
    );
    let outcomes = run_checks(&LEARNER);
    assert_eq!(outcomes.len(), exercises::checks::CHECKS.len());
    for o in &outcomes {
        let why = o.failure.as_deref().unwrap_or_else(|| panic!("{} passes on the unfilled file", o.check));
        assert!(why.contains("not yet implemented"), "{}: {why}", o.check);
    }
}

// The usual mistakes, each made on one half of the library's updates, the other half
// kept right. They wrap the answer key rather than copy it.

fn cem_without_the_floor(s: ndarray::ArrayView3<f64>, c: ndarray::ArrayView1<f64>, k: usize) -> (Array2, Array2) {
    let (mean, std) = mpc_core::cem_update(s, c, k);
    (mean, std - mpc_core::planner::CEM_STD_FLOOR)
}

fn cem_keeping_the_highest_costs(
    s: ndarray::ArrayView3<f64>,
    c: ndarray::ArrayView1<f64>,
    k: usize,
) -> (Array2, Array2) {
    mpc_core::cem_update(s, c.mapv(|c| -c).view(), k)
}

fn cem_with_the_sample_std(s: ndarray::ArrayView3<f64>, c: ndarray::ArrayView1<f64>, k: usize) -> (Array2, Array2) {
    let floor = mpc_core::planner::CEM_STD_FLOOR;
    let (mean, std) = mpc_core::cem_update(s, c, k);
    (mean, (std - floor) * (k as f64 / (k as f64 - 1.0)).sqrt() + floor) // divides by k - 1
}

fn mppi_unnormalised(s: ndarray::ArrayView3<f64>, c: ndarray::ArrayView1<f64>, t: f64) -> Array2 {
    let min = c.fold(f64::INFINITY, |m, &c| m.min(c));
    mpc_core::mppi_update(s, c, t) * c.mapv(|c| (-(c - min) / t).exp()).sum()
}

fn mppi_without_subtracting_the_min(s: ndarray::ArrayView3<f64>, c: ndarray::ArrayView1<f64>, t: f64) -> Array2 {
    let weights = c.mapv(|c| (-c / t).exp());
    let weights = &weights / weights.sum();
    let mut mean = Array2::zeros((s.dim().1, s.dim().2));
    for (w, seq) in weights.iter().zip(s.outer_iter()) {
        mean.scaled_add(*w, &seq);
    }
    mean
}

fn mppi_favouring_high_costs(s: ndarray::ArrayView3<f64>, c: ndarray::ArrayView1<f64>, t: f64) -> Array2 {
    mpc_core::mppi_update(s, c.mapv(|c| -c).view(), t)
}

type Array2 = ndarray::Array2<f64>;

#[test]
fn ex3_the_checks_catch_the_usual_mistakes() {
    let cem = |name, cem_update| Updates { name, cem_update, mppi_update: mpc_core::mppi_update };
    let mppi = |name, mppi_update| Updates { name, cem_update: mpc_core::cem_update, mppi_update };
    let mistakes: [(Updates, &[&str]); 6] = [
        (
            cem("CEM without the floor", cem_without_the_floor),
            &["cem_std_includes_the_floor", "cem_matches_the_reference"],
        ),
        (
            cem("CEM keeping the highest costs", cem_keeping_the_highest_costs),
            &[
                "cem_keeps_the_lowest_cost_samples",
                "cem_with_one_elite_and_cold_mppi_agree",
                "a_diverged_rollout_never_counts",
            ],
        ),
        (cem("CEM with the sample std (k - 1)", cem_with_the_sample_std), &["cem_keeps_the_lowest_cost_samples"]),
        (
            mppi("MPPI without normalising", mppi_unnormalised),
            &["mppi_with_equal_costs_is_the_plain_average", "mppi_weights_are_a_softmax_of_negative_cost"],
        ),
        (
            mppi("MPPI without subtracting the min", mppi_without_subtracting_the_min),
            &["mppi_with_equal_costs_is_the_plain_average", "mppi_ignores_a_shift_of_every_cost"],
        ),
        (
            mppi("MPPI favouring high costs", mppi_favouring_high_costs),
            &["mppi_weights_are_a_softmax_of_negative_cost", "cem_with_one_elite_and_cold_mppi_agree"],
        ),
    ];
    for (updates, caught_by) in mistakes {
        let outcomes = run_checks(&updates);
        let report = report(&updates, &outcomes);
        for check in caught_by {
            let outcome = outcomes.iter().find(|o| o.check == *check).expect("a known check");
            assert!(outcome.failure.is_some(), "{check} misses the mistake: {report}");
        }
        // a mistake in one update leaves the checks of the other alone
        let other = if updates.name.starts_with("CEM") { "mppi_" } else { "cem_" };
        for o in outcomes.iter().filter(|o| o.check.starts_with(other) && !o.check.ends_with("_agree")) {
            assert!(o.failure.is_none(), "{} fails on a mistake in the other update: {report}", o.check);
        }
    }
}
