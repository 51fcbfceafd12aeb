//! Robust planning over an ensemble: one member is the plain planner bit for bit; K
//! members cost K times the model work and repeat bit for bit on any thread count; the
//! ensemble holds the pole where a plan through one wrong model drops it; bad ensemble
//! flags are one clear error before any work.

mod common;

use common::{assert_each_fails, asset, run_json};
use mpc_core::{run_mpc, Cartpole, Data, Episode, Model, Parameter, PlannerConfig, Risk, Sim};

fn cartpole() -> Model {
    Model::from_xml(asset("cartpole.xml")).unwrap()
}

/// The cartpole with its pole's length scaled by `factor`.
fn stretched(factor: f64) -> Model {
    let mut model = cartpole();
    let pole = model.body_index("pole").unwrap();
    model.scale(Parameter::BodyLength(pole), factor).unwrap();
    model
}

fn episode<'a>(world: &'a Model, sim: &mut Sim<&'a Model>, config: &PlannerConfig, steps: usize) -> Episode {
    let task = Cartpole::new(world).unwrap();
    let mut env = Data::new(world).unwrap();
    run_mpc(&mut env, sim, &task, config, steps, 0, &mut ()).unwrap()
}

#[test]
fn one_member_is_the_plain_planner_and_k_members_repeat_on_any_thread_count() {
    let world = cartpole();
    let config = PlannerConfig { samples: 16, ..PlannerConfig::default() };
    let plain = episode(&world, &mut Sim::new(&world, 2).unwrap(), &config, 30);
    for risk in [Risk::Mean, Risk::Worst, Risk::Cvar(0.5)] {
        let mut one = Sim::ensemble(vec![&world], 2, risk).unwrap();
        assert_eq!(episode(&world, &mut one, &config, 30), plain, "{risk}");
    }
    let members: Vec<Model> = [0.7, 1.3, 1.6].into_iter().map(stretched).collect();
    let refs: Vec<&Model> = members.iter().collect();
    let three = episode(&world, &mut Sim::ensemble(refs.clone(), 1, Risk::Worst).unwrap(), &config, 30);
    assert_eq!(three.sim_mj_steps, 3 * plain.sim_mj_steps, "K members, K times the model work");
    assert_ne!(three, plain);
    for threads in [2, 3] {
        let mut sim = Sim::ensemble(refs.clone(), threads, Risk::Worst).unwrap();
        assert_eq!(episode(&world, &mut sim, &config, 30), three, "{threads} threads");
    }
    let mean = episode(&world, &mut Sim::ensemble(refs, 2, Risk::Mean).unwrap(), &config, 30);
    assert_ne!(mean, three, "the risk measure matters");
}

#[test]
fn members_of_another_shape_or_none_are_errors() {
    let world = cartpole();
    let pendulum = Model::from_xml(asset("pendulum.xml")).unwrap();
    assert!(Sim::ensemble(vec![&world, &pendulum], 1, Risk::Mean).is_err());
    assert!(Sim::<&Model>::ensemble(vec![], 1, Risk::Mean).is_err());
    assert!(Sim::ensemble(vec![&world], 1, Risk::Cvar(0.0)).is_err());
}

#[test]
fn the_ensemble_holds_the_pole_where_one_wrong_model_drops_it() {
    // MPPI believing the pole 2x too long drops it; members at 0.6, 0.93, 1.27, 1.6 of
    // the true length (the truth is none of them) hold it.
    let wrong = ["--method", "mppi", "--model-error", "pole-length=2", "--no-rrd"];
    let plain = run_json(&wrong);
    assert!(plain["mpc"]["upright_frac"].as_f64().unwrap() < 0.5, "{plain}");
    let robust = run_json(&[&wrong[..], &["--ensemble", "pole-length=0.3..0.8", "--members", "4"]].concat());
    assert_eq!(robust["mpc"]["upright_frac"], 1.0, "{robust}");
    assert_eq!(robust["sim_mj_steps"].as_u64(), Some(4 * plain["sim_mj_steps"].as_u64().unwrap()));
    assert_eq!((robust["members"].as_u64(), robust["risk"].as_str()), (Some(4), Some("mean")));
}

#[test]
fn bad_ensemble_flags_are_one_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], i32, &str)] = &[
        (&["--ensemble", "pole-width=0.5..2"][..], 2, "unknown parameter `pole-width`"),
        (&["--ensemble", "pole-length=2..0.5"], 2, "inverted"),
        (&["--ensemble", "pole-length=0..2"], 2, "must be finite, > 0"),
        (&["--ensemble", "pole-length=0.5"], 2, "is not a range"),
        (&["--ensemble", "pole-length=0.5..2", "--members", "0"], 1, "at least one member"),
        (&["--ensemble", "pole-length=0.5..2", "--risk", "cvar:1.5"], 2, "in (0, 1]"),
        (&["--ensemble", "pole-length=0.5..2", "--risk", "max"], 2, "unknown risk measure"),
        (&["--risk", "worst"], 2, "--ensemble"),
    ];
    assert_each_fails(dir.path(), cases, &["--steps", "3", "--samples", "4", "--no-rrd"]);
}
