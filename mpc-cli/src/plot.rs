//! The chapter's "see it work" poster, drawn from the run's own data with plotters: the
//! fan-out of sampled plans at one plan step, and the realised swing-up.

use mpc_core::Episode;
use plotters::prelude::*;

use crate::capture::StepFan;
use crate::output::PendingFile;
use crate::report::Report;
use crate::scene::Scene;

fn err(e: impl std::fmt::Display) -> String {
    format!("cannot draw the poster: {e}")
}

/// Writes the poster to `file` (SVG), renamed into place once complete.
pub fn poster(
    file: PendingFile,
    scene: &Scene,
    mpc: &Episode,
    random: &Episode,
    fan: &StepFan,
    plan_step: usize,
    report: &Report,
) -> Result<(), String> {
    let threshold = 0.9;
    {
        let root = SVGBackend::new(file.temp_path(), (1200, 460)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (left, right) = root.split_horizontally(480);
        let upright_cos = |q: ndarray::ArrayView1<f64>| scene.task_cos(q.as_slice().expect("contiguous row"));

        // Left: what the planner imagined at one step, each sampled plan's predicted upright cos.
        let h = fan.best.nrows();
        let mut chart = ChartBuilder::on(&left)
            .caption(
                format!("the fan-out · plan step {plan_step} · {} samples · H={h}", fan.fan.len()),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(0f64..h as f64, -1.05f64..1.05)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("steps ahead")
            .y_desc("predicted upright cos")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{:.1}", if v.abs() < 1e-9 { 0.0 } else { *v })) // no "-0.0"
            .draw()
            .map_err(err)?;
        let start = scene.task_cos(&fan.start_qpos);
        let series = |path: &ndarray::Array2<f64>| -> Vec<(f64, f64)> {
            std::iter::once((0.0, start))
                .chain(path.outer_iter().enumerate().map(|(k, q)| ((k + 1) as f64, upright_cos(q))))
                .collect()
        };
        for path in &fan.fan {
            chart.draw_series(LineSeries::new(series(path), RGBColor(150, 150, 150).mix(0.6))).map_err(err)?;
        }
        chart
            .draw_series(LineSeries::new(series(&fan.best), RED.stroke_width(3)))
            .map_err(err)?
            .label("best sampled plan")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(3)));
        chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.8)).draw().map_err(err)?;

        // Right: the realised episode against the no-plan baseline.
        let n = mpc.steps.len();
        let first = report.mpc.first_upright_step;
        let title = match first {
            Some(t) => format!("the swing-up · {} · upright @ step {t}", report.method.to_uppercase()),
            None => format!("the swing-up · {} · never upright", report.method.to_uppercase()),
        };
        let mut chart = ChartBuilder::on(&right)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(0f64..n as f64, -1.05f64..1.05)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("control step")
            .y_desc("upright cos")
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
            .label(format!(
                "{}: cost {:.3}, upright frac {:.2}",
                report.method.to_uppercase(),
                report.mpc.mean_cost,
                report.mpc.upright_frac
            ))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(235, 120, 30).stroke_width(3)));
        chart
            .draw_series(DashedLineSeries::new([(0.0, threshold), (n as f64, threshold)], 6, 4, RED.stroke_width(1)))
            .map_err(err)?
            .label("upright (cos >= 0.9)")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
        // where the fan-out on the left was planned
        chart
            .draw_series(DashedLineSeries::new(
                [(plan_step as f64, -1.05), (plan_step as f64, 1.05)],
                2,
                3,
                RGBColor(50, 100, 200).stroke_width(1),
            ))
            .map_err(err)?
            .label(format!("plan step {plan_step} (left)"))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(50, 100, 200)));
        if let Some(t) = first {
            chart
                .draw_series(DashedLineSeries::new([(t as f64, -1.05), (t as f64, 1.05)], 4, 4, BLACK.stroke_width(1)))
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
