//! The default model is the one built into the library and the binary: it needs no
//! file, a stray `assets/cartpole.xml` near the working directory is not taken, it runs
//! the chapter's bits exactly as the shipped file does, and the run says which model it
//! used and where its recording went.

mod common;

use std::fs;

use common::{asset, run_mpc_in};
use mpc_core::{run_mpc, Data, Error, Model, PlannerConfig, Sim, TaskName};

#[test]
fn every_built_in_model_is_the_shipped_file_bit_for_bit() {
    let config = PlannerConfig { samples: 8, ..PlannerConfig::default() };
    for task in TaskName::ALL {
        assert_eq!(task.mjcf(), fs::read_to_string(asset(task.asset())).unwrap(), "{task}");
        let episode = |model: &Model| {
            let built = task.build(model).unwrap();
            let mut env = Data::new(model).unwrap();
            let mut sim = Sim::new(model, 1).unwrap();
            run_mpc(&mut env, &mut sim, &built, &config, 15, 4, &mut ()).unwrap()
        };
        let from_file = Model::from_xml(asset(task.asset())).unwrap();
        assert_eq!(episode(&task.model().unwrap()), episode(&from_file), "{task}");
    }
}

#[test]
fn bad_text_in_memory_is_a_load_error_that_names_it() {
    let err = Model::from_xml_str("mine.xml", "<mujoco><worldbody><body></mujoco>").unwrap_err();
    assert!(matches!(&err, Error::Load { path, .. } if path.to_str() == Some("mine.xml")), "{err}");
    assert!(err.to_string().starts_with("cannot load model mine.xml: "), "{err}");
    let nul = Model::from_xml_str("a\0b.xml", "<mujoco/>").unwrap_err();
    assert!(nul.to_string().contains("NUL"), "{nul}");
    for empty in ["", " \n"] {
        let err = Model::from_xml_str("empty.xml", empty).unwrap_err();
        assert!(err.to_string().contains("empty"), "{err}");
    }
}

#[test]
fn a_stray_assets_cartpole_is_not_taken_and_the_run_names_its_model_and_recording() {
    let dir = tempfile::tempdir().unwrap();
    fs::create_dir(dir.path().join("assets")).unwrap();
    fs::write(dir.path().join("assets/cartpole.xml"), "<mujoco><broken").unwrap();
    let out = run_mpc_in(dir.path(), &["--steps", "3", "--samples", "4", "--json"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is the JSON object alone");
    assert_eq!(v["model"], "built-in cartpole.xml");
    let rrd = "outputs/ch3.9-mpc/mpc.rrd";
    assert!(dir.path().join(rrd).is_file());
    assert!(err.contains(&format!("wrote the recording {rrd}; open it with: rerun {rrd}")), "{err}");

    let out = run_mpc_in(dir.path(), &["--steps", "3", "--samples", "4", "--no-rrd"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("model: built-in cartpole.xml"), "{text}");
    assert!(!String::from_utf8_lossy(&out.stderr).contains("recording"), "no recording, no line about one");

    // --model is the only way to another file, and then the file is what it names.
    let out = run_mpc_in(dir.path(), &["--model", "assets/cartpole.xml", "--steps", "3", "--no-rrd"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot load model assets/cartpole.xml"));
}

#[test]
fn sweep_and_budget_take_no_rrd_as_mpc_does() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_mpc_in(dir.path(), &["sweep", "--seeds", "0", "--methods", "cem", "--steps", "3", "--no-rrd"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 2, "a header and one row");
    let budget = [
        "budget",
        "--seeds",
        "0",
        "--methods",
        "cem",
        "--presets",
        "icem",
        "--sample-grid",
        "2",
        "--iter-grid",
        "1",
        "--no-default",
        "--steps",
        "3",
        "--no-rrd",
    ];
    let out = run_mpc_in(dir.path(), &budget);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!dir.path().join("outputs").exists(), "neither wrote a recording");
}
