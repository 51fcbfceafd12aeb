//! A run's [`Report`] from its flags: what the run asked for ([`Asked`]) and the sections
//! only some runs have, named as the flags asked for them; the report itself is the run
//! layer's (`mpc_core::run::Report`), the JSON object Python's dict is too.

use mpc_core::run::{Asked, EstimateJson, IdentifyJson, LatencyJson, ModelSource, Played, Report};
use mpc_core::AnyTask;

use crate::episode_args::EpisodeArgs;

/// What the flags `run` asked for, for an episode from `seed`.
fn asked(run: &EpisodeArgs, seed: u64) -> Asked {
    let ensemble = !run.ensemble.is_empty();
    Asked {
        seed,
        steps: run.steps(),
        threads: run.threads(),
        preset: run.preset,
        break_: run.break_.map(|b| b.name()),
        plan_model: run.plan_model.as_ref().map(|p| p.display().to_string()),
        plan_physics: run.plan_physics().unwrap_or_default(),
        model_error: run.model_error.iter().map(|(e, f)| format!("{}={f}", e.name())).collect(),
        ensemble: run.ensemble.iter().map(|(e, lo, hi)| format!("{}={lo}..{hi}", e.name())).collect(),
        members: ensemble.then_some(run.members),
        risk: ensemble.then(|| run.risk.to_string()),
    }
}

/// The report of `played`, the episode from `seed` that the flags `run` asked for.
pub fn of(run: &EpisodeArgs, seed: u64, model: &ModelSource, played: &Played, task: &AnyTask) -> Report {
    let mut report = Report::new(asked(run, seed), model, task, played);
    report.latency =
        played.latency.as_ref().zip(run.latency()).map(|(stats, latency)| LatencyJson::new(latency, stats));
    report.estimate = played.sensed.as_ref().zip(run.estimate).map(|(stats, from)| EstimateJson {
        plan_from: from.name(),
        sensor_noise: run.sensor_noise,
        rms_qpos: stats.rms_qpos,
        rms_qvel: stats.rms_qvel,
    });
    report.identify = played.identified.as_ref().map(|id| {
        let (estimates, work) = (&id.estimates, &id.mj_steps);
        let belief: Vec<f64> = (run.identify.iter())
            .map(|&name| run.model_error.iter().filter(|(e, _)| *e == name).map(|(_, f)| f).product())
            .collect();
        let of_truth =
            (estimates.iter()).map(|(step, f)| (*step, f.iter().zip(&belief).map(|(f, b)| f * b).collect())).collect();
        IdentifyJson {
            parameters: run.identify.iter().map(|e| e.name()).collect(),
            estimates: estimates.clone(),
            estimates_of_truth: of_truth,
            mj_steps: *work,
        }
    });
    report
}
