//! The state estimator over the wire (`StateEstimation`, MJPC's `filter.proto`) on a real
//! socket of loopback: its errors, its state, covariance and noise, and updates that give
//! the library's estimator's very bits.

use mpc_agent::proto::filter::{self as wire, state_estimation_client::StateEstimationClient};
use mpc_agent::{bind, serve, AgentOptions};
use mpc_core::{Data, Estimator, EstimatorConfig, Model};
use tonic::transport::Channel;
use tonic::Code;

/// The cartpole with sensors as one MJCF text: its `<include>` put inline.
fn cartpole_with_sensors() -> String {
    let models = concat!(env!("CARGO_MANIFEST_DIR"), "/../mpc-core/models/");
    let with = std::fs::read_to_string(format!("{models}cartpole-sensors.xml")).unwrap();
    let cartpole = std::fs::read_to_string(format!("{models}cartpole.xml")).unwrap();
    let inner = &cartpole[cartpole.find("<mujoco model=\"cartpole\">").unwrap() + "<mujoco model=\"cartpole\">".len()
        ..cartpole.rfind("</mujoco>").unwrap()];
    with.replace("<include file=\"cartpole.xml\"/>", inner)
}

async fn filter() -> StateEstimationClient<Channel> {
    let (listeners, port) = bind(0).await.unwrap();
    tokio::spawn(serve(listeners, AgentOptions { workers: 1, seed: 0 }, std::future::pending()));
    StateEstimationClient::connect(format!("http://127.0.0.1:{port}")).await.unwrap()
}

fn init(xml: Option<String>) -> wire::InitRequest {
    wire::InitRequest { model: Some(wire::MjModel { mjb: None, xml }) }
}

#[tokio::test]
async fn calls_before_init_and_bad_ones_get_their_codes() {
    let mut f = filter().await;
    assert_eq!(f.reset(wire::ResetRequest {}).await.unwrap_err().code(), Code::FailedPrecondition);
    assert_eq!(f.init(init(None)).await.unwrap_err().code(), Code::InvalidArgument, "no model");
    let plain = mpc_core::TaskName::Cartpole.mjcf().to_string();
    let no_sensors = f.init(init(Some(plain))).await.unwrap_err();
    assert!(no_sensors.message().contains("no sensors"), "{}", no_sensors.message());
    f.init(init(Some(cartpole_with_sensors()))).await.unwrap();
    let short = wire::UpdateRequest { ctrl: vec![0.0], sensor: vec![0.0; 3], mode: None };
    assert_eq!(f.update(short).await.unwrap_err().code(), Code::InvalidArgument);
    let state = |state: Vec<f64>| wire::StateRequest { state: Some(wire::State { state, time: None, qfrc: vec![] }) };
    assert_eq!(f.state(state(vec![0.0; 3])).await.unwrap_err().code(), Code::InvalidArgument);
    let covariance =
        wire::CovarianceRequest { covariance: Some(wire::Covariance { covariance: vec![1.0; 3], dimension: None }) };
    assert_eq!(f.covariance(covariance).await.unwrap_err().code(), Code::InvalidArgument);
    let noise = wire::NoiseRequest { noise: Some(wire::Noise { process: vec![], sensor: vec![0.0; 4] }) };
    assert_eq!(f.noise(noise).await.unwrap_err().code(), Code::InvalidArgument, "a reading with no noise at all");
}

#[tokio::test]
async fn updates_over_the_wire_give_the_librarys_estimate_bit_for_bit() {
    let xml = cartpole_with_sensors();
    let model = Model::from_xml_str("cartpole-sensors.xml", &xml).unwrap();
    let mut f = filter().await;
    f.init(init(Some(xml))).await.unwrap();
    let start = vec![0.0, 2.0, 0.0, 0.0];
    let set = wire::StateRequest { state: Some(wire::State { state: start.clone(), time: Some(0.0), qfrc: vec![] }) };
    assert_eq!(f.state(set).await.unwrap().into_inner().state.unwrap().state, start);

    let mut world = Data::new(&model).unwrap();
    world.qpos_mut()[1] = 2.0;
    world.forward().unwrap();
    let mut library = Estimator::new(&model, &world.snapshot(), 1, EstimatorConfig::default()).unwrap();
    for k in 0..50 {
        let ctrl = vec![(k as f64 * 0.2).sin()];
        world.set_ctrl_clipped(&ctrl);
        world.step(1).unwrap();
        world.forward().unwrap();
        let readings: Vec<f64> = world.sensordata().iter().map(|r| r + 0.003 * ((k * 7 % 5) as f64 - 2.0)).collect();
        library.update(&ctrl, &readings).unwrap();
        f.update(wire::UpdateRequest { ctrl, sensor: readings, mode: None }).await.unwrap();
    }
    let ours = f.state(wire::StateRequest { state: None }).await.unwrap().into_inner().state.unwrap();
    let theirs = library.state();
    assert_eq!(ours.state, [&theirs.qpos[..], &theirs.qvel[..]].concat(), "the same bits");
    assert_eq!(ours.time, Some(theirs.time));
    assert!(ours.qfrc.is_empty(), "no forces estimated");
    let p = f.covariance(wire::CovarianceRequest { covariance: None }).await.unwrap().into_inner().covariance.unwrap();
    assert_eq!(p.dimension, Some(4));
    assert_eq!(p.covariance, library.covariance().transpose().as_slice(), "row-major, the same bits");

    let noise = f.noise(wire::NoiseRequest { noise: None }).await.unwrap().into_inner().noise.unwrap();
    assert_eq!(noise.sensor, [0.01f64 * 0.01, 0.01 * 0.01, 0.2 * 0.2, 0.2 * 0.2], "each sensor's noise, squared");
    assert_eq!(noise.process.len(), 4);
    let louder = wire::NoiseRequest { noise: Some(wire::Noise { process: vec![], sensor: vec![1.0; 4] }) };
    let now = f.noise(louder).await.unwrap().into_inner().noise.unwrap();
    assert_eq!((now.sensor, now.process), (vec![1.0; 4], noise.process), "sensor noise set, process kept");
    f.reset(wire::ResetRequest {}).await.unwrap();
    let reset = f.state(wire::StateRequest { state: None }).await.unwrap().into_inner().state.unwrap();
    assert_eq!(reset.state, vec![0.0; 4], "the model's default state, as Init left it");
}
