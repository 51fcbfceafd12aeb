//! `mpc --estimate`: the planner planning from the world's noisy sensors. The JSON says
//! what it planned from and how far off that was; the sensors leave the chapter's bits
//! alone; bad input is one clear error.

mod common;

use common::{assert_each_fails, asset, run_json};

#[test]
fn the_json_says_what_was_planned_from_and_sensors_leave_the_chapters_bits() {
    let model = asset("cartpole-sensors.xml");
    let model = model.to_str().unwrap();
    let common = ["--model", model, "--steps", "40", "--no-rrd"];
    let filter = run_json(&[&common[..], &["--estimate", "filter"]].concat());
    let readings = run_json(&[&common[..], &["--estimate", "readings", "--sensor-noise", "2"]].concat());
    assert_eq!(filter["estimate"]["plan_from"], "filter");
    assert_eq!(readings["estimate"]["sensor_noise"], 2.0);
    let rms = |v: &serde_json::Value| v["estimate"]["rms_qvel"].as_f64().unwrap();
    assert!(rms(&filter) > 0.0 && rms(&filter) < rms(&readings), "{} against {}", rms(&filter), rms(&readings));
    let exact = run_json(&[&common[..], &["--estimate", "readings", "--sensor-noise", "0"]].concat());
    assert_eq!(rms(&exact), 0.0, "exact readings are the state");
    let with_sensors = run_json(&common);
    let chapter = run_json(&["--steps", "40", "--no-rrd"]);
    assert!(with_sensors.get("estimate").is_none(), "absent without --estimate");
    assert_eq!(with_sensors["mpc"], chapter["mpc"], "sensors change no physics");
    assert_eq!(exact["mpc"], chapter["mpc"], "planned from exact readings: the chapter's episode");
}

#[test]
fn estimating_without_sensors_or_with_bad_noise_is_one_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let model = asset("cartpole-sensors.xml");
    let model = model.to_str().unwrap();
    assert_each_fails(
        dir.path(),
        &[
            (&["--estimate", "filter"], 1, "state estimation: the model has no sensors"),
            (&["--estimate", "readings", "--task", "acrobot"], 1, "state estimation: readings taken as the state need"),
            (
                &["--estimate", "filter", "--model", model, "--sensor-noise=-1"],
                1,
                "--sensor-noise must be finite and >= 0",
            ),
            (&["--estimate", "filter", "--model", model, "--sensor-noise", "nan"], 1, "--sensor-noise must be finite"),
            (&["--sensor-noise", "2"], 2, "--estimate"),
            (&["--estimate", "filter", "--realtime"], 2, "cannot be used with"),
        ],
        &["--steps", "3", "--no-rrd"],
    );
}
