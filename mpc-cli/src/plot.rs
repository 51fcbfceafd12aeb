//! The chapter's "see it work" poster, drawn from the run's own data with plotters: the
//! fan-out of sampled plans at one plan step, and the realised episode. For every task:
//! the plots are of its own progress readout ([`Readout`]).

use mpc_core::{AnyTask, Data, Episode, Model, Task, TaskName};
use plotters::prelude::*;

use crate::capture::StepFan;
use crate::output::PendingFile;
use crate::report::Report;

/// The task's progress readout at one plan step, as the planner predicted it and as the
/// poster labels it.
#[derive(Debug, Clone, PartialEq)]
pub struct Readout {
    /// Each sampled plan's predicted progress: the start's, then after every step ahead.
    pub fan: Vec<Vec<f64>>,
    /// The same for the plan the planner leaned on.
    pub best: Vec<f64>,
    /// The threshold of success.
    pub threshold: f64,
    /// The built-in task, if it is one (the cartpole keeps the chapter's poster).
    pub task: Option<TaskName>,
    /// The task's name, for the titles.
    pub label: String,
    /// What its progress readout measures.
    pub progress_name: String,
}

impl Readout {
    /// `task.progress` along `fan`'s predicted positions, with the goal of a moving-goal
    /// task where the episode has it after each step (`before_step` at the time that
    /// step began: one control period before the start for the start itself), and
    /// velocities zero (the paths hold positions only).
    pub fn of(model: &Model, task: &AnyTask, fan: &StepFan) -> mpc_core::Result<Readout> {
        let mut data = Data::new(model)?;
        task.reset(&mut data)?; // what the task sets once (a fixed goal, say) is set here too
        let period = model.timestep() * task.frame_skip() as f64;
        let mut state = data.snapshot();
        // `steps_in`: how many control steps after the start the step that led here began.
        let mut progress = |steps_in: f64, qpos: &[f64]| -> mpc_core::Result<f64> {
            state.time = fan.start_time + steps_in * period;
            state.qpos.copy_from_slice(qpos);
            data.restore(&state)?;
            task.before_step(&mut data);
            data.forward()?;
            Ok(task.progress(&data))
        };
        let start = progress(-1.0, &fan.start_qpos)?;
        let mut series = |path: &ndarray::Array2<f64>| -> mpc_core::Result<Vec<f64>> {
            let ahead =
                path.outer_iter().enumerate().map(|(k, q)| progress(k as f64, q.as_slice().expect("contiguous row")));
            std::iter::once(Ok(start)).chain(ahead).collect()
        };
        let fans = fan.fan.iter().map(&mut series).collect::<mpc_core::Result<Vec<_>>>()?;
        let best = series(&fan.best)?;
        let (label, progress_name) = (task.label(), task.progress_name());
        Ok(Readout { fan: fans, best, threshold: task.success_threshold(), task: task.builtin(), label, progress_name })
    }

    /// Whether this is the cartpole's poster, which keeps the chapter's words and its
    /// fixed cos axis.
    fn chapter(&self) -> bool {
        self.task == Some(TaskName::Cartpole)
    }

    /// The y range: the cartpole's cos from -1 to 1; any other task's, what it plots.
    fn y_range(&self, mpc: &Episode, random: &Episode) -> (f64, f64) {
        if self.chapter() {
            return (-1.05, 1.05);
        }
        let values = (self.fan.iter().flatten().chain(&self.best).copied())
            .chain(mpc.steps.iter().chain(&random.steps).map(|r| r.progress))
            .chain([self.threshold])
            .filter(|v| v.is_finite());
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if !(lo.is_finite() && hi.is_finite()) {
            return (-1.0, 1.0); // nothing finite to plot: any range shows that
        }
        let pad = 0.05 * (hi - lo).max(1e-6);
        (lo - pad, hi + pad)
    }
}

fn err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("cannot draw the poster: {e}")
}

/// Writes the poster to `file` (SVG), renamed into place once complete.
pub fn poster(
    file: PendingFile,
    readout: &Readout,
    mpc: &Episode,
    random: &Episode,
    plan_step: usize,
    report: &Report,
) -> anyhow::Result<()> {
    let threshold = readout.threshold;
    let (lo, hi) = readout.y_range(mpc, random);
    let method = report.method.to_uppercase();
    let realised = readout.progress_name.as_str();
    let predicted = format!("predicted {realised}");
    {
        let root = SVGBackend::new(file.temp_path(), (1200, 460)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (left, right) = root.split_horizontally(480);

        // Left: what the planner imagined at one step, each sampled plan's predicted progress.
        let h = readout.best.len() - 1;
        let mut chart = ChartBuilder::on(&left)
            .caption(
                format!("the fan-out · plan step {plan_step} · {} samples · H={h}", readout.fan.len()),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(0f64..h as f64, lo..hi)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("steps ahead")
            .y_desc(&predicted)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{:.1}", if v.abs() < 1e-9 { 0.0 } else { *v })) // no "-0.0"
            .draw()
            .map_err(err)?;
        let series =
            |path: &[f64]| -> Vec<(f64, f64)> { path.iter().enumerate().map(|(k, &v)| (k as f64, v)).collect() };
        for path in &readout.fan {
            chart.draw_series(LineSeries::new(series(path), RGBColor(150, 150, 150).mix(0.6))).map_err(err)?;
        }
        chart
            .draw_series(LineSeries::new(series(&readout.best), RED.stroke_width(3)))
            .map_err(err)?
            .label("best sampled plan")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(3)));
        chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.8)).draw().map_err(err)?;

        // Right: the realised episode against the no-plan baseline.
        let n = mpc.steps.len();
        let first = report.mpc.first_upright_step;
        let title = match (readout.chapter(), first) {
            (true, Some(t)) => format!("the swing-up · {method} · upright @ step {t}"),
            (true, None) => format!("the swing-up · {method} · never upright"),
            (false, Some(t)) => format!("the {} · {method} · at threshold @ step {t}", readout.label),
            (false, None) => format!("the {} · {method} · never at threshold", readout.label),
        };
        let mut chart = ChartBuilder::on(&right)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(0f64..n as f64, lo..hi)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("control step")
            .y_desc(realised)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{:.1}", if v.abs() < 1e-9 { 0.0 } else { *v }))
            .draw()
            .map_err(err)?;
        let line = |e: &Episode| e.steps.iter().enumerate().map(|(t, r)| (t as f64, r.progress)).collect::<Vec<_>>();
        chart
            .draw_series(LineSeries::new(line(random), RGBColor(150, 150, 150).stroke_width(2)))
            .map_err(err)?
            .label(format!("random (no plan): cost {:.3}", report.random.mean_cost))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(150, 150, 150).stroke_width(2)));
        chart
            .draw_series(LineSeries::new(line(mpc), RGBColor(235, 120, 30).stroke_width(3)))
            .map_err(err)?
            .label(if readout.chapter() {
                format!("{method}: cost {:.3}, upright frac {:.2}", report.mpc.mean_cost, report.mpc.upright_frac)
            } else {
                let success = if report.success { "success" } else { "no success" };
                format!("{method}: cost {:.3}, {success}", report.mpc.mean_cost)
            })
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(235, 120, 30).stroke_width(3)));
        chart
            .draw_series(DashedLineSeries::new([(0.0, threshold), (n as f64, threshold)], 6, 4, RED.stroke_width(1)))
            .map_err(err)?
            .label(if readout.chapter() {
                "upright (cos >= 0.9)".to_string()
            } else {
                format!("threshold ({threshold})")
            })
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
        // where the fan-out on the left was planned
        chart
            .draw_series(DashedLineSeries::new(
                [(plan_step as f64, lo), (plan_step as f64, hi)],
                2,
                3,
                RGBColor(50, 100, 200).stroke_width(1),
            ))
            .map_err(err)?
            .label(format!("plan step {plan_step} (left)"))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(50, 100, 200)));
        if let Some(t) = first {
            chart
                .draw_series(DashedLineSeries::new([(t as f64, lo), (t as f64, hi)], 4, 4, BLACK.stroke_width(1)))
                .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.8))
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    file.commit()
}

#[cfg(test)]
mod tests {
    use mpc_core::{run_mpc, Method, PlannerConfig, Sim};

    use super::*;
    use crate::capture::FanOutCapture;

    #[test]
    fn the_posters_predictions_are_the_progress_the_episode_records() {
        // The particle's goal moves with time: a prediction read at the wrong time is off
        // by a step of the goal's path. Predictive sampling at one iteration executes the
        // best sample, so that plan's first step is the realised one, bit for bit.
        let task_name = TaskName::Particle;
        let model = task_name.model().unwrap();
        let task = mpc_core::AnyTask::Builtin(task_name.build(&model).unwrap());
        let config = PlannerConfig { method: Method::Ps, samples: 8, iters: 1, ..task_name.defaults().config };
        let mut capture = FanOutCapture::new(4);
        let (mut env, mut sim) = (Data::new(&model).unwrap(), Sim::new(&model, 1).unwrap());
        let mpc = run_mpc(&mut env, &mut sim, &task, &config, 12, 0, &mut capture).unwrap();
        for step in [0, 5, 11] {
            let readout = Readout::of(&model, &task, &capture.steps[step]).unwrap();
            assert_eq!(readout.fan.len(), 4);
            assert!(readout.fan.iter().chain([&readout.best]).all(|p| p.len() == config.horizon + 1));
            if step > 0 {
                assert_eq!(readout.best[0], mpc.steps[step - 1].progress, "the start, at step {step}");
            }
            assert_eq!(readout.best[1], mpc.steps[step].progress, "one step ahead, at step {step}");
        }
    }
}
