//! The run's table: a heading naming the task, its model and the settings, mean cost and
//! upright fraction of MPC and random (for a task other than the cartpole, the share at
//! its own progress threshold, the progress named in the task's words), then the first
//! step there, the wall time and the work done. The recording's summary is the same table.

use std::fmt::Write;

use mpc_core::{PlannerConfig, Shown, TaskName};

use mpc_core::run::Report;

/// The opt-in settings that are on, for the table's heading; empty for the chapter's.
fn options(report: &Report) -> String {
    let mut s = String::new();
    if let Some(l) = &report.latency {
        match (l.fixed_steps, l.us_per_mj_step) {
            (Some(steps), _) => _ = write!(s, " latency={steps}"),
            (None, Some(us)) => _ = write!(s, " latency=work({us}us/mj_step)->{}", l.max_steps),
            (None, None) => {}
        }
    }
    if report.realtime.is_some() {
        s += " realtime";
    }
    if let Some(id) = &report.identify {
        let last = id.estimates.last().map(|e| e.1.clone()).unwrap_or_default();
        let last: Vec<String> = last.iter().map(|f| format!("{f:.4}")).collect();
        let _ = write!(s, " identify={}(last {})", id.parameters.join(","), last.join(","));
    }
    if !report.ensemble.is_empty() {
        let (k, risk) = (report.members.unwrap_or(0), report.risk.as_deref().unwrap_or("mean"));
        let _ = write!(s, " ensemble={}(K={k},risk={risk})", report.ensemble.join(","));
    }
    // the planner's: the preset, then each setting off the chapter's default, a few
    // in words of their own (`noise=colored(beta=2)`, `knots=5(linear)`, `nominal`)
    let (planner, chapter) = (&report.planner, PlannerConfig::default().shown(None));
    if let Some(Shown::Name(preset)) = planner.get("preset") {
        let _ = write!(s, " preset={preset}");
    }
    let heading = ["horizon", "samples", "iters", "init_std", "elite_frac", "temperature"];
    let shown_within = ["preset", "beta", "interp"];
    for setting in planner.0.iter().filter(|e| !heading.contains(&e.key) && !shown_within.contains(&e.key)) {
        if chapter.get(setting.key) == Some(setting.value) {
            continue;
        }
        let (key, value, of) = (setting.key, setting.value, |key| planner.get(key).unwrap_or(Shown::Nothing));
        let _ = match (key, value) {
            ("noise", _) => write!(s, " noise={value}(beta={})", of("beta")),
            ("knots", _) => write!(s, " knots={value}({})", of("interp")),
            (_, Shown::Flag(true)) => write!(s, " {key}"),
            _ => write!(s, " {key}={value}"),
        };
    }
    s
}

/// The table: `# mpc TASK (MODEL)  seed=...`, the costs, then the first upright step,
/// the wall time and the work done.
pub fn table(report: &Report) -> String {
    let mut s = String::new();
    let brk = report.break_.map(|b| format!("  --break {b}")).unwrap_or_default();
    let of = |key| report.planner.get(key).unwrap_or(Shown::Nothing);
    let _ = writeln!(
        s,
        "# mpc {} ({})  seed={} method={} H={} N={} iters={} init_std={} elite_frac={} temperature={} steps={}{}{brk}",
        report.task,
        report.model,
        report.seed,
        report.method,
        of("horizon"),
        of("samples"),
        of("iters"),
        of("init_std"),
        of("elite_frac"),
        of("temperature"),
        report.steps,
        options(report)
    );
    let cartpole = report.task == TaskName::Cartpole.name();
    // the cartpole's words are the chapter's; every other task's table names its own
    let share = if cartpole { "upright frac" } else { "settled frac" };
    let _ = writeln!(s, "\n{:24}{:>9}{:>14}", "", "mean cost", share);
    let _ =
        writeln!(s, "{:24}{:9.3}{:14.2}", report.method.to_uppercase(), report.mpc.mean_cost, report.mpc.upright_frac);
    let _ = writeln!(s, "{:24}{:9.3}{:14.2}", "random (no plan)", report.random.mean_cost, report.random.upright_frac);
    let first = report.mpc.first_upright_step.map_or("never".to_string(), |t| t.to_string());
    if cartpole {
        let _ = writeln!(s, "\nupright (cos >= 0.9) first at step: {first}");
    } else {
        let (progress, yes) = (&report.progress, |b: bool| if b { "yes" } else { "no" });
        let _ = writeln!(
            s,
            "\nprogress: {}; \"settled frac\" is the share of the episode's last quarter at or above {}",
            progress.name, progress.threshold
        );
        let _ = writeln!(s, "progress at or above {} first at step: {first}", progress.threshold);
        let _ = writeln!(
            s,
            "success: MPC {}, random {}  ({})",
            yes(report.success),
            yes(report.random_success),
            progress.success
        );
    }
    let _ = writeln!(
        s,
        "MPC episode wall-clock: {:.3} s   mj_step calls: {} (model {} + world {})   {:.3} us per mj_step",
        report.wall_s,
        report.mj_steps,
        report.sim_mj_steps,
        report.env_mj_steps,
        1e6 * report.wall_s / report.mj_steps.max(1) as f64
    );
    if let Some(rt) = &report.realtime {
        let age = |a: Option<usize>| a.map_or("-".into(), |a| a.to_string());
        let ms = |t: Option<f64>| t.map_or("-".into(), |t| format!("{t:.1}"));
        let _ = writeln!(
            s,
            "real time: {} plans ({:.1}/s, each p50 {} p99 {} ms), plan age p50 {} p99 {} control steps (its state's p50 {} p99 {}), {} ticks without a new plan, {} late",
            rt.plans,
            rt.plans_per_s,
            ms(rt.plan_ms_p50),
            ms(rt.plan_ms_p99),
            age(rt.plan_age_p50),
            age(rt.plan_age_p99),
            age(rt.state_age_p50),
            age(rt.state_age_p99),
            rt.ticks_without_new_plan,
            rt.late_ticks
        );
    }
    let plan_model = report.plan_model.as_ref().map(|p| format!("   plan model: {p}")).unwrap_or_default();
    let physics = report.plan_physics.as_ref().map(|p| p.line()).unwrap_or_default();
    let _ = writeln!(s, "model: {}{plan_model}{physics}   MuJoCo {}", report.model, report.mujoco);
    if report.diverged_rollouts > 0 {
        let _ = writeln!(s, "diverged rollouts (scored as infinitely bad): {}", report.diverged_rollouts);
    }
    s
}
