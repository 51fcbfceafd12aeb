//! Any bytes as an MJCF file: loading, making data and stepping must return `Ok` or
//! `Err`, never crash, abort, hang or leak.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mpc_core::{step_model, Cartpole, Data, Error, Model, Task};
use mpc_fuzz::{bucket, mark, scratch_file, shape_of};

fuzz_target!(|bytes: &[u8]| {
    let path = scratch_file("model.xml");
    std::fs::write(&path, bytes).expect("the scratch file is writable");
    let model = match Model::from_xml(&path) {
        Ok(model) => model,
        Err(Error::Load { message, .. }) => {
            assert!(!message.is_empty(), "a load error without a message");
            mark(("load error", shape_of(&message)));
            return;
        }
        Err(other) => panic!("Model::from_xml failed with a non-load error: {other}"),
    };
    let (nq, nv, nu, na) = (model.nq(), model.nv(), model.nu(), model.na());
    mark(("loaded", bucket(nq), bucket(nv), bucket(nu), bucket(na)));
    // MuJoCo accepts a NaN, zero or negative timestep; the divergence checks catch NaN
    mark(("timestep", model.timestep().is_finite(), model.timestep() > 0.0));
    for &(lo, hi) in model.ctrl_ranges() {
        mark(("ctrl range", lo.is_finite(), hi.is_finite(), lo < hi));
    }

    let mut data = match Data::new(&model) {
        Ok(data) => data,
        Err(e) => {
            mark(("make data error", shape_of(&e.to_string())));
            return;
        }
    };
    assert_eq!((data.qpos().len(), data.qvel().len(), data.ctrl().len(), data.act().len()), (nq, nv, nu, na));

    // a few steps with every control pushed to +0.5 (clipped to its range), then a rewind
    let action = vec![0.5; nu];
    let start = data.snapshot();
    for _ in 0..4 {
        match step_model(&mut data, &action, 2) {
            Ok(()) => mark(("stepped", data.diverged())),
            Err(e) => mark(("step error", shape_of(&e.to_string()))),
        }
    }
    if let Err(e) = data.restore(&start) {
        mark(("restore error", shape_of(&e.to_string())));
    }
    assert_eq!(data.qpos().len(), nq);

    // and, where the model has the cartpole's joints, the task on it
    match Cartpole::new(&model) {
        Ok(task) => {
            let reset = task.reset(&mut data);
            mark(("cartpole reset", reset.is_ok()));
            if reset.is_ok() {
                let stepped = step_model(&mut data, &action, task.frame_skip());
                let cost = task.state_cost(&data, &action);
                mark(("cartpole step", stepped.is_ok(), cost.is_finite(), task.progress(&data).is_finite()));
            }
        }
        Err(e) => mark(("not a cartpole", shape_of(&e.to_string()))),
    }
});
