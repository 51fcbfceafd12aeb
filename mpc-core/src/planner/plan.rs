//! The one function MPC turns on: [`plan`].
//!
//! Given the current true state and a warm-started mean plan, it samples N action
//! sequences, rolls each through the MODEL (`sim`), scores them, and refines the
//! sampling distribution `iters` times. CEM and MPPI differ ONLY in how the scores
//! update the mean ([`cem_update`] and [`mppi_update`], side by side below, with MJPC's
//! predictive sampling, [`ps_update`], as a third); everything around them is
//! identical: the course's "same file, one idea differs". The opt-in settings (colored
//! noise, kept elites, the nominal, spline knots) change what is sampled and remembered,
//! not the loop; `gradient_iters` adds iLQR steps on the result ([`crate::planner::ilqr`]).

use std::ops::Deref;

use ndarray::{s, Array1, Array2, Array3, ArrayView1, ArrayView3, Axis};

use crate::engine::data::State;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::planner::config::{Method, PlannerConfig, StdScale};
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::{Iteration, Observer};
use crate::planner::sim::Sim;
use crate::planner::warm::{Plan, WarmStart};
use crate::task::task_trait::Task;

// region: planner
/// The std floor of CEM's refit: keeps the search from collapsing to zero width.
pub const CEM_STD_FLOOR: f64 = 0.05;

/// With [`PlannerConfig::wide_std`], every this-many-th sample is drawn wide: MJPC's 20%.
pub const WIDE_EVERY: usize = 5;

/// Returns the refined plan for ONE control step from `start`. `warm` is last step's
/// plan (and any elites it kept), shifted one tick: most of the thinking carries over,
/// so a couple of iterations is enough. The planner only ever touches `sim`.
pub fn plan<M, T>(
    sim: &mut Sim<M>,
    task: &T,
    start: &State,
    warm: &WarmStart,
    config: &PlannerConfig,
    noise: &mut dyn NoiseSource,
    observer: &mut dyn Observer,
) -> Result<Plan>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    let (n, h, nu, nq) = (config.samples, config.horizon, sim.model().nu(), sim.model().nq());
    config.validate_for(nu, nq)?;
    warm.check(h, nu)?;
    let spline = config.spline()?; // a sequence's knots -> its H actions (every step a knot by default)
    let mut mean = warm.mean.clone();
    let mut std = initial_std(config.init_std, config.std_scale, sim.model(), h); // re-initialised every call
                                                                                  // opt-in: MJPC's second width, at the same scale
    let wide = (config.wide_std > 0.0)
        .then(|| spline.knots_of(initial_std(config.wide_std, config.std_scale, sim.model(), h).view()));
    let mut kept = warm.elites.slice(s![..config.n_kept().min(warm.kept()), .., ..]).to_owned();
    let mut draws = Array3::zeros((n, spline.len(h), nu));
    let mut costs = Array1::zeros(n);
    let mut paths = Array3::zeros(if observer.wants_rollout_paths() { (n, h, nq) } else { (0, 0, 0) });
    let mut first_samples = None;
    let mut diverged = 0;
    for index in 0..config.iters {
        // sample N sequences around the current mean (at its knots), clipped to the actuator range
        noise.fill(draws.view_mut());
        if config.uses_nominal() {
            draws.index_axis_mut(Axis(0), 0).fill(0.0); // the un-noised mean is always a candidate
        }
        let mut offsets = &spline.knots_of(std.view()) * &draws;
        if let Some(wide) = &wide {
            // every fifth sample drawn wider, in every iteration
            for i in (WIDE_EVERY - 1..n).step_by(WIDE_EVERY) {
                let wider = wide * &draws.index_axis(Axis(0), i);
                offsets.index_axis_mut(Axis(0), i).assign(&wider);
            }
        }
        let mut knots = clip_to_ctrl_range(&spline.knots_of(mean.view()) + &offsets, sim.model());
        // memory: the elites kept from the last iteration (or step, shifted) take the last slots
        knots.slice_mut(s![n - kept.len_of(Axis(0)).., .., ..]).assign(&spline.knots_of_all(kept.view()));
        let samples = spline.actions_of(knots);
        // (N,) score each plan, across the worker threads
        sim.rollout_costs(task, start, samples.view(), as_slice(&mut costs), as_slice(&mut paths))?;
        diverged += costs.iter().filter(|c| c.is_infinite()).count();
        if costs.iter().all(|c| c.is_infinite()) {
            return Err(Error::AllRolloutsDiverged);
        }
        kept = samples.select(Axis(0), &elite_indices(costs.view(), config.n_kept()));
        match config.method {
            Method::Cem => (mean, std) = cem_update(samples.view(), costs.view(), config.n_elite()),
            Method::Mppi => mean = mppi_update(samples.view(), costs.view(), config.temperature),
            Method::Ps => mean = ps_update(samples.view(), costs.view()),
        }
        let paths = (!paths.is_empty()).then(|| paths.view());
        let (samples_v, costs_v, mean_v, std_v) = (samples.view(), costs.view(), mean.view(), std.view());
        observer.on_iteration(&Iteration {
            index,
            samples: samples_v,
            costs: costs_v,
            paths,
            mean: mean_v,
            std: std_v,
        });
        first_samples.get_or_insert(samples);
    }
    let first_samples = first_samples.expect("validate() guarantees iters >= 1");
    if config.gradient_iters > 0 {
        // opt-in: iLQR steps from where the sampling ended (its derivatives across the
        // threads, gathered by index, so thread-count free)
        let task = sim.planning_task(task).planned_at(start.time);
        let step = crate::planner::ilqr::GradientStep::of(config);
        mean = crate::planner::ilqr::refine(sim, &task, start, mean.view(), step)?;
    }
    Ok(Plan { mean, elites: kept, first_samples, diverged })
}

/// A sampling std `(H, nu)` of `width`: `width` everywhere, or with
/// [`StdScale::CtrlRange`] times each actuator's half range (`init_std`, where a plan
/// call starts; `wide_std`, for its wide samples).
fn initial_std(width: f64, scale: StdScale, model: &Model, h: usize) -> Array2<f64> {
    let per_actuator: Vec<f64> = match scale {
        StdScale::Uniform => vec![width; model.nu()],
        StdScale::CtrlRange => model
            .ctrl_ranges()
            .iter()
            .map(|&(lo, hi)| if lo.is_finite() && hi.is_finite() { 0.5 * (hi - lo) } else { 1.0 })
            .map(|half_range| width * half_range)
            .collect(),
    };
    Array2::from_shape_fn((h, model.nu()), |(_, j)| per_actuator[j])
}

fn as_slice<D: ndarray::Dimension>(a: &mut ndarray::Array<f64, D>) -> &mut [f64] {
    a.as_slice_mut().expect("freshly made arrays are contiguous")
}

/// CEM: keep the ELITE (the `n_elite` lowest-cost plans) and refit the Gaussian to
/// them. The mean marches toward the elites; the std shrinks as they agree, so the
/// search focuses in on the good region. Returns `(mean, std)`, each `(H, nu)`.
pub fn cem_update(samples: ArrayView3<f64>, costs: ArrayView1<f64>, n_elite: usize) -> (Array2<f64>, Array2<f64>) {
    let elite = samples.select(Axis(0), &elite_indices(costs, n_elite));
    let mean = elite.mean_axis(Axis(0)).expect("n_elite >= 1");
    let std = elite.std_axis(Axis(0), 0.0) + CEM_STD_FLOOR; // floor keeps it from collapsing
    (mean, std)
}

/// MPPI: no hard cutoff. Weight EVERY sample by exp(-(cost - min) / temperature), a
/// softmax over negative cost, and take the weighted average. Good plans dominate
/// smoothly; nothing is thrown away. Returns the new mean `(H, nu)`.
pub fn mppi_update(samples: ArrayView3<f64>, costs: ArrayView1<f64>, temperature: f64) -> Array2<f64> {
    let weights = mppi_weights(costs, temperature);
    let (_, h, nu) = samples.dim();
    let mut mean = Array2::zeros((h, nu));
    for (w, seq) in weights.iter().zip(samples.outer_iter()) {
        mean.scaled_add(*w, &seq);
    }
    mean
}

/// Predictive sampling (MJPC's default): the nominal plan is always a candidate, and
/// the best candidate simply becomes the new mean. No refit, no averaging.
pub fn ps_update(samples: ArrayView3<f64>, costs: ArrayView1<f64>) -> Array2<f64> {
    samples.index_axis(Axis(0), elite_indices(costs, 1)[0]).to_owned()
}

/// Indices of the `n_elite` lowest costs, best first (ties keep sample order).
pub fn elite_indices(costs: ArrayView1<f64>, n_elite: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]));
    order.truncate(n_elite);
    order
}

/// MPPI's normalised weights, exp(-(cost - min) / temperature) / sum.
pub fn mppi_weights(costs: ArrayView1<f64>, temperature: f64) -> Array1<f64> {
    let best = costs.fold(f64::INFINITY, |m, &c| m.min(c));
    let weights = costs.mapv(|c| (-(c - best) / temperature).exp());
    let total = weights.sum();
    weights / total
}
// endregion: planner

/// What the observer sees of an iteration, in the methods' own terms.
impl Iteration<'_> {
    /// The elites CEM refit to this iteration: the `n_elite` lowest costs, best first.
    pub fn elites(&self, n_elite: usize) -> Vec<usize> {
        elite_indices(self.costs, n_elite)
    }

    /// The weights MPPI gave each sample this iteration, at `temperature`.
    pub fn weights(&self, temperature: f64) -> ndarray::Array1<f64> {
        mppi_weights(self.costs, temperature)
    }
}

/// Clips every action of `samples` `(N, H, nu)` to its actuator's `ctrlrange`.
fn clip_to_ctrl_range(mut samples: Array3<f64>, model: &Model) -> Array3<f64> {
    for (u, &(lo, hi)) in model.ctrl_ranges().iter().enumerate() {
        samples.index_axis_mut(Axis(2), u).mapv_inplace(|a| a.clamp(lo, hi));
    }
    samples
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::data::Data;
    use crate::planner::noise::white::SeededNoise;
    use crate::task::builtin::cartpole::Cartpole;
    use crate::task::builtin::TaskName;

    /// Each iteration as the observer saw it, owned.
    #[derive(Default)]
    struct Seen(Vec<(Array3<f64>, Array1<f64>, Array2<f64>)>);
    impl Observer for Seen {
        fn on_iteration(&mut self, it: &Iteration<'_>) {
            self.0.push((it.samples.to_owned(), it.costs.to_owned(), it.mean.to_owned()));
        }
    }

    fn setup() -> (Model, State) {
        let model = TaskName::Cartpole.model().unwrap();
        let task = Cartpole::new(&model).unwrap();
        let start = {
            let mut data = Data::new(&model).unwrap();
            task.reset(&mut data).unwrap();
            data.snapshot()
        };
        (model, start)
    }

    fn call(model: &Model, start: &State, config: &PlannerConfig, threads: usize, observer: &mut dyn Observer) -> Plan {
        let task = Cartpole::new(model).unwrap();
        let mut sim = Sim::new(model, threads).unwrap();
        let warm = WarmStart::zeros(config.horizon, model.nu());
        plan(&mut sim, &task, start, &warm, config, &mut SeededNoise::new(7), observer).unwrap()
    }

    #[test]
    fn a_wide_std_widens_every_fifth_sample_and_no_other() {
        let (model, start) = setup();
        let narrow = PlannerConfig {
            method: Method::Ps,
            samples: 12,
            horizon: 6,
            iters: 1,
            init_std: 0.1,
            ..PlannerConfig::default()
        };
        let wide = PlannerConfig { wide_std: 0.4, ..narrow.clone() };
        let (a, b) = (call(&model, &start, &narrow, 1, &mut ()), call(&model, &start, &wide, 1, &mut ()));
        for i in 0..12 {
            let (x, y) = (a.first_samples.index_axis(Axis(0), i), b.first_samples.index_axis(Axis(0), i));
            if i % WIDE_EVERY == WIDE_EVERY - 1 {
                // the same draws at four times the width, from the same (zero) mean, where no clip binds
                let scaled = x.mapv(|v| 4.0 * v);
                assert!(y.iter().zip(&scaled).all(|(p, q)| (p - q).abs() < 1e-12), "sample {i}: {y} against 4 x {x}");
            } else {
                assert_eq!(x, y, "sample {i} is drawn as without the setting");
            }
        }
    }

    #[test]
    fn each_method_updates_the_mean_from_its_own_iteration_and_the_observer_sees_each() {
        let (model, start) = setup();
        for method in [Method::Cem, Method::Mppi, Method::Ps] {
            let config = PlannerConfig { method, samples: 12, horizon: 6, iters: 3, ..PlannerConfig::default() };
            let mut seen = Seen::default();
            let planned = call(&model, &start, &config, 2, &mut seen);
            assert_eq!(seen.0.len(), 3, "{method:?}: one look per iteration");
            assert_eq!(planned.first_samples, seen.0[0].0, "{method:?}: the first iteration's samples");
            let (samples, costs, mean) = seen.0.last().unwrap();
            assert_eq!(&planned.mean, mean, "{method:?}: the plan is the last iteration's mean");
            let expected = match method {
                Method::Cem => cem_update(samples.view(), costs.view(), config.n_elite()).0,
                Method::Mppi => mppi_update(samples.view(), costs.view(), config.temperature),
                Method::Ps => samples.index_axis(Axis(0), elite_indices(costs.view(), 1)[0]).to_owned(),
            };
            assert_eq!(planned.mean, expected, "{method:?}: its own update, and nothing else");
            assert!(samples.iter().all(|a| (-1.0..=1.0).contains(a)), "{method:?}: clipped to the ctrlrange");
        }
    }

    #[test]
    fn predictive_sampling_always_tries_the_plan_it_was_given() {
        let (model, start) = setup();
        let config = PlannerConfig { method: Method::Ps, samples: 6, horizon: 4, iters: 1, ..PlannerConfig::default() };
        let planned = call(&model, &start, &config, 1, &mut ());
        assert!(
            planned.first_samples.index_axis(Axis(0), 0).iter().all(|&a| a == 0.0),
            "the warm (zero) plan, un-noised"
        );
        assert!(planned.first_samples.index_axis(Axis(0), 1).iter().any(|&a| a != 0.0), "the others are drawn");
    }

    #[test]
    fn a_plan_is_the_same_bits_on_any_thread_count_and_changes_with_the_noise() {
        let (model, start) = setup();
        let config = PlannerConfig { samples: 16, horizon: 8, ..PlannerConfig::default() };
        let one = call(&model, &start, &config, 1, &mut ());
        let three = call(&model, &start, &config, 3, &mut ());
        assert_eq!(one.mean, three.mean);
        let task = Cartpole::new(&model).unwrap();
        let mut sim = Sim::new(&model, 1).unwrap();
        let warm = WarmStart::zeros(config.horizon, model.nu());
        let other = plan(&mut sim, &task, &start, &warm, &config, &mut SeededNoise::new(8), &mut ()).unwrap();
        assert_ne!(one.mean, other.mean, "another seed, another plan");
    }
}
