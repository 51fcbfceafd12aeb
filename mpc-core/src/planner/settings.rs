//! Every planner setting a run may change, declared once: [`PlannerSettings`], each one
//! `None` unless given. The same struct is a task file's `[planner]` table and Python's
//! keyword arguments (serde, kebab-case: `init-std`, `init_std=`) and the CLI's flags
//! (clap, with the `clap` feature: `--init-std`); its doc comments are the flags' help.
//!
//! A run's settings resolve in one place, [`TaskDefaults::planner`] (`task_defaults.rs`): the task's own
//! defaults, then a preset, then every setting given. A new setting is a field of
//! [`PlannerConfig`] (`config.rs`: its default and validation) and one here, with its
//! line in [`PlannerSettings::over`] and in the report ([`PlannerConfig::shown`]): two
//! files. Flags, task-file keys, Python's keyword arguments, the JSON and the table
//! follow.
//!
//! [`TaskDefaults::planner`]: crate::planner::task_defaults::TaskDefaults::planner

use serde::Deserialize;

use crate::planner::config::{Derivatives, Method, PlannerConfig, StdScale};
use crate::planner::noise::kind::NoiseKind;
use crate::planner::preset::Preset;
use crate::planner::spline::Interp;

pub mod read;
mod shown;

pub use read::ReadSettings;
pub use shown::{Shown, ShownSetting, ShownSettings};

/// The planner's settings a run changes; each `None` keeps the task's own (or the
/// preset's). The method is the caller's flag (`--method`, or `mpc sweep --methods`).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub struct PlannerSettings {
    /// How the scores update the sampling distribution: cem, mppi or ps.
    #[cfg_attr(feature = "clap", arg(skip))]
    #[serde(default, deserialize_with = "read::named")]
    pub method: Option<Method>,
    /// Look-ahead H, control steps [default: the task's; the cartpole's is 25].
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(default, deserialize_with = "read::count")]
    pub horizon: Option<usize>,
    /// Sampled sequences N per iteration [default: the task's; the cartpole's is 64].
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(default, deserialize_with = "read::count")]
    pub samples: Option<usize>,
    /// Refinement iterations per control step [default: the task's; the cartpole's is 2].
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(default, deserialize_with = "read::count")]
    pub iters: Option<usize>,
    /// Sampling std at the start of every plan call [default: the task's; the cartpole's is 1].
    #[cfg_attr(feature = "clap", arg(long, allow_negative_numbers = true))]
    #[serde(default, deserialize_with = "read::number")]
    pub init_std: Option<f64>,
    /// Every fifth sample (MJPC's 20%) drawn at this std instead, in --init-std's units, in every iteration: MJPC's second exploration width; 0 draws every sample at --init-std [default: the task's; 0].
    #[cfg_attr(feature = "clap", arg(long, allow_negative_numbers = true))]
    #[serde(default, deserialize_with = "read::number")]
    pub wide_std: Option<f64>,
    /// What --init-std is measured in: the actuators' own units (uniform), or a share of each actuator's half ctrlrange, as MJPC scales its noise (ctrl-range) [default: the task's; uniform].
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(default, deserialize_with = "read::named")]
    pub std_scale: Option<StdScale>,
    /// CEM elite fraction, in (0, 1] [default: 0.1].
    #[cfg_attr(feature = "clap", arg(long, allow_negative_numbers = true))]
    #[serde(default, deserialize_with = "read::number")]
    pub elite_frac: Option<f64>,
    /// MPPI softmax temperature, > 0 [default: 0.25].
    #[cfg_attr(feature = "clap", arg(long, allow_negative_numbers = true))]
    #[serde(default, deserialize_with = "read::number")]
    pub temperature: Option<f64>,
    /// Where the planner's draws come from: white (the chapter's), or colored, correlated in time [default: white].
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(default, deserialize_with = "read::named")]
    pub noise: Option<NoiseKind>,
    /// Colored noise: the power spectrum falls as 1/f^beta, beta in [0, 5] (0 white, 1 pink, 2 red) [default: 2].
    #[cfg_attr(feature = "clap", arg(long, allow_negative_numbers = true))]
    #[serde(default, deserialize_with = "read::number")]
    pub beta: Option<f64>,
    /// Share of the elites carried into the next iteration and, shifted one step, into the next control step, in [0, 1] [default: 0].
    #[cfg_attr(feature = "clap", arg(long, allow_negative_numbers = true))]
    #[serde(default, deserialize_with = "read::number")]
    pub keep_elites: Option<f64>,
    /// Always evaluate the warm-started mean as one of the N candidates (`--nominal false` turns a preset's off) [default: false].
    #[cfg_attr(feature = "clap", arg(long, num_args = 0..=1, default_missing_value = "true"))]
    #[serde(default, deserialize_with = "read::flag")]
    pub nominal: Option<bool>,
    /// Knots per sampled sequence over the horizon; 0 is one value per step [default: the task's; the cartpole's is 0].
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(default, deserialize_with = "read::count")]
    pub knots: Option<usize>,
    /// How the actions between knots are filled in: held (zero) or straight lines (linear) [default: linear].
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(default, deserialize_with = "read::named")]
    pub interp: Option<Interp>,
    /// iLQR iterations on the sampled plan at every control step (finite differences through the model); 0 samples only [default: the task's; the cartpole's is 0].
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(default, deserialize_with = "read::count")]
    pub gradient_iters: Option<usize>,
    /// How the gradient step differentiates: finite differences through the task's step and of its cost (task-step), or MuJoCo's own (mjd_transitionFD) with a Gauss-Newton fit of a task file's residuals, about 12x less work on the Go1 (mujoco) [default: the task's; task-step].
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(default, deserialize_with = "read::named")]
    pub derivatives: Option<Derivatives>,
    /// The gradient step linearises the dynamics at every (N+1)-th horizon step and the last, with straight lines between (MJPC's derivative_skip); the cost is fitted at every step; 0 linearises every step [default: the task's; 0].
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    #[serde(default, deserialize_with = "read::count")]
    pub derivative_skip: Option<usize>,
    /// The gradient step's line search tries N step lengths at once, across the threads, and keeps the longest that lowers the cost: the same plan for any N, in fewer rounds, with up to N-1 more rollouts a round; 1 tries them one at a time [default: the task's; 1].
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    #[serde(default, deserialize_with = "read::count")]
    pub line_search_batch: Option<usize>,
    /// With a latency or --realtime: plan from the state predicted for when the plan is used (the world's actions meanwhile rolled through the model), not from the one measured; no effect in lock step [default: the task's; false].
    #[cfg_attr(feature = "clap", arg(long, num_args = 0..=1, default_missing_value = "true"))]
    #[serde(default, deserialize_with = "read::flag")]
    pub compensate_latency: Option<bool>,
}

impl PlannerSettings {
    /// `base` with every setting given here changed.
    pub fn over(&self, base: PlannerConfig) -> PlannerConfig {
        let mut c = base;
        macro_rules! given {
            ($($field:ident),*) => {$(
                if let Some(value) = self.$field {
                    c.$field = value;
                }
            )*};
        }
        given!(method, horizon, samples, iters, init_std, std_scale, elite_frac, temperature, noise, beta);
        given!(keep_elites, nominal, knots, interp, gradient_iters, derivatives, derivative_skip, compensate_latency);
        given!(line_search_batch, wide_std);
        c
    }
}

impl ReadSettings for PlannerSettings {}

impl PlannerConfig {
    /// Every setting but the method, and the preset it started from, as the report
    /// shows them.
    pub fn shown(&self, preset: Option<Preset>) -> ShownSettings {
        let chapter = PlannerConfig::default();
        let (c, d) = (self, &chapter);
        let (count, number, flag, name) = (Shown::Count, Shown::Number, Shown::Flag, Shown::Name);
        // (key, its value here, the chapter's, shown only when it is not the chapter's)
        let all = [
            ("horizon", count(c.horizon), count(d.horizon), false),
            ("samples", count(c.samples), count(d.samples), false),
            ("iters", count(c.iters), count(d.iters), false),
            ("init_std", number(c.init_std), number(d.init_std), false),
            ("std_scale", name(c.std_scale.name()), name(d.std_scale.name()), true),
            ("elite_frac", number(c.elite_frac), number(d.elite_frac), false),
            ("temperature", number(c.temperature), number(d.temperature), false),
            ("preset", preset.map_or(Shown::Nothing, |p| name(p.name())), Shown::Nothing, false),
            ("noise", name(c.noise.name()), name(d.noise.name()), false),
            ("beta", number(c.beta), number(d.beta), false),
            ("keep_elites", number(c.keep_elites), number(d.keep_elites), false),
            ("nominal", flag(c.nominal), flag(d.nominal), false),
            ("knots", count(c.knots), count(d.knots), false),
            ("interp", name(c.interp.name()), name(d.interp.name()), false),
            ("gradient_iters", count(c.gradient_iters), count(d.gradient_iters), false),
            ("derivatives", name(c.derivatives.name()), name(d.derivatives.name()), true),
            ("derivative_skip", count(c.derivative_skip), count(d.derivative_skip), true),
            ("compensate_latency", flag(c.compensate_latency), flag(d.compensate_latency), false),
            ("line_search_batch", count(c.line_search_batch), count(d.line_search_batch), true),
            ("wide_std", number(c.wide_std), number(d.wide_std), true),
        ];
        ShownSettings(
            all.into_iter()
                .map(|(key, value, chapter, opt_in)| ShownSetting { key, value, hidden: opt_in && value == chapter })
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::task_defaults::TaskDefaults;

    #[test]
    fn a_setting_given_wins_over_the_preset_and_the_preset_over_the_tasks() {
        let task = TaskDefaults::new(100, PlannerConfig { horizon: 40, samples: 128, ..PlannerConfig::default() });
        let nothing = task.planner(None, &PlannerSettings::default());
        assert_eq!(nothing, task.config);
        let icem = task.planner(Some(Preset::Icem), &PlannerSettings::default());
        assert_eq!((icem.horizon, icem.samples, icem.noise), (40, 3, NoiseKind::Colored));
        let given = PlannerSettings { samples: Some(9), method: Some(Method::Ps), ..Default::default() };
        let mine = task.planner(Some(Preset::Icem), &given);
        assert_eq!((mine.horizon, mine.samples, mine.method, mine.noise), (40, 9, Method::Ps, NoiseKind::Colored));
    }

    #[test]
    fn every_field_is_a_setting_by_its_kebab_case_name() {
        let names = PlannerSettings::names();
        assert_eq!(names.first(), Some(&"method"));
        assert!(names.contains(&"init-std") && names.contains(&"derivative-skip"), "{names:?}");
        let read = PlannerSettings::read_all([("init-std".into(), toml::Value::Float(0.5))]).unwrap();
        assert_eq!(read, PlannerSettings { init_std: Some(0.5), ..Default::default() });
    }
}
