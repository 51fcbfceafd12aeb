//! The agent server on a real socket of loopback, driven by the client generated from
//! the same proto: every call, its errors, and a cartpole swung up over the wire.

use mpc_agent::proto::{self, agent_client::AgentClient};
use mpc_agent::{bind, serve, AgentOptions};
use mpc_core::{Data, Task, TaskName};
use tonic::transport::Channel;
use tonic::Code;

/// A server on a free port with its own agent, and a client of it.
async fn server(workers: usize) -> (AgentClient<Channel>, u16) {
    let (listeners, port) = bind(0).await.expect("bind loopback");
    tokio::spawn(serve(listeners, AgentOptions { workers, seed: 0 }, std::future::pending()));
    (client(port).await, port)
}

async fn client(port: u16) -> AgentClient<Channel> {
    AgentClient::connect(format!("http://127.0.0.1:{port}")).await.expect("connect")
}

fn init(task: &str) -> proto::InitRequest {
    proto::InitRequest { task_id: Some(task.into()), model: None, real_time_speed: None }
}

fn state(time: Option<f64>, qpos: &[f64], qvel: &[f64]) -> proto::SetStateRequest {
    let state = proto::State { time, qpos: qpos.to_vec(), qvel: qvel.to_vec(), ..Default::default() };
    proto::SetStateRequest { state: Some(state) }
}

async fn get_state(agent: &mut AgentClient<Channel>) -> proto::State {
    agent.get_state(proto::GetStateRequest {}).await.unwrap().into_inner().state.unwrap()
}

#[tokio::test]
async fn calls_before_init_are_refused_and_bad_inits_name_their_fault() {
    let (mut agent, _) = server(1).await;
    let before = agent.get_state(proto::GetStateRequest {}).await.unwrap_err();
    assert_eq!(before.code(), Code::FailedPrecondition);
    assert!(before.message().contains("Init"), "{}", before.message());
    let planned = agent.planner_step(proto::PlannerStepRequest {}).await.unwrap_err();
    assert_eq!(planned.code(), Code::FailedPrecondition);

    let unknown = agent.init(init("unicycle")).await.unwrap_err();
    assert_eq!(unknown.code(), Code::NotFound);
    assert!(unknown.message().contains("cartpole") && unknown.message().contains("go1-walk"), "{}", unknown.message());

    let with = |mjb: Option<Vec<u8>>, xml: Option<&str>| proto::InitRequest {
        model: Some(proto::MjModel { mjb, xml: xml.map(str::to_string) }),
        ..init("cartpole")
    };
    let bad_xml = agent.init(with(None, Some("<mujoco><worldbody><body>"))).await.unwrap_err();
    assert_eq!(bad_xml.code(), Code::InvalidArgument, "{}", bad_xml.message());
    let bad_mjb = agent.init(with(Some(b"not a model".to_vec()), None)).await.unwrap_err();
    assert_eq!(bad_mjb.code(), Code::InvalidArgument);
    assert!(bad_mjb.message().contains("not an MJB of MuJoCo"), "{}", bad_mjb.message());
    let both = agent.init(with(Some(vec![1]), Some("<mujoco/>"))).await.unwrap_err();
    assert_eq!(both.code(), Code::InvalidArgument);
    let no_slider = agent.init(with(None, Some(TaskName::Acrobot.mjcf()))).await.unwrap_err();
    assert_eq!(no_slider.code(), Code::InvalidArgument, "the cartpole over a model without its joints");

    // the model as MJB of this release loads, and a failed Init keeps the agent there is
    let mjb = TaskName::Cartpole.model().unwrap().to_mjb().unwrap();
    agent.init(with(Some(mjb), None)).await.unwrap();
    assert!(agent.init(init("unicycle")).await.is_err());
    assert_eq!(get_state(&mut agent).await.qpos.len(), 2, "the cartpole still served");
}

#[tokio::test]
async fn set_state_keeps_what_it_is_not_sent_and_refuses_a_wrong_size() {
    let (mut agent, _) = server(1).await;
    agent.init(init("cartpole")).await.unwrap();
    let start = get_state(&mut agent).await;
    assert_eq!(start.qpos, vec![0.0, std::f64::consts::PI], "the task's start: hanging down");
    agent.set_state(state(Some(1.5), &[0.1, 3.0], &[])).await.unwrap();
    let after = get_state(&mut agent).await;
    assert_eq!((after.time, after.qpos.clone(), after.qvel.clone()), (Some(1.5), vec![0.1, 3.0], start.qvel.clone()));
    agent.set_state(state(None, &[], &[0.5, -0.5])).await.unwrap();
    let after = get_state(&mut agent).await;
    assert_eq!((after.time, after.qpos, after.qvel), (Some(1.5), vec![0.1, 3.0], vec![0.5, -0.5]));

    let wrong = agent.set_state(state(Some(9.0), &[1.0, 2.0, 3.0], &[])).await.unwrap_err();
    assert_eq!(wrong.code(), Code::InvalidArgument);
    assert!(wrong.message().contains("qpos has 3 numbers; this model takes 2"), "{}", wrong.message());
    let nan = agent.set_state(state(None, &[f64::NAN, 0.0], &[])).await.unwrap_err();
    assert_eq!(nan.code(), Code::InvalidArgument);
    assert_eq!(get_state(&mut agent).await.time, Some(1.5), "a refused state writes nothing");
}

#[tokio::test]
async fn a_plan_is_read_by_time_rolled_out_stepped_and_reset() {
    let (mut agent, _) = server(2).await;
    agent.init(init("cartpole")).await.unwrap();
    let start = get_state(&mut agent).await;
    let no_plan = agent.get_best_trajectory(proto::GetBestTrajectoryRequest {}).await.unwrap_err();
    assert_eq!(no_plan.code(), Code::FailedPrecondition);
    agent.set_state(state(Some(2.0), &[], &[])).await.unwrap();
    agent.planner_step(proto::PlannerStepRequest {}).await.unwrap();

    let action = |time: Option<f32>, averaging: Option<f32>| proto::GetActionRequest {
        time,
        averaging_duration: averaging,
        nominal_action: None,
    };
    let now = agent.get_action(action(None, None)).await.unwrap().into_inner().action;
    let at_two = agent.get_action(action(Some(2.0), None)).await.unwrap().into_inner().action;
    assert_eq!(now, at_two, "no time: the state's");
    let trajectory = agent.get_best_trajectory(proto::GetBestTrajectoryRequest {}).await.unwrap().into_inner();
    let horizon = mpc_core::PlannerConfig::default().horizon;
    assert_eq!(trajectory.steps as usize, horizon);
    assert_eq!(trajectory.actions.len(), horizon, "one actuator");
    assert_eq!(trajectory.states.len(), (horizon + 1) * 4, "qpos and qvel of 2, each step and the start");
    assert_eq!(trajectory.times[0], 2.0);
    assert!((trajectory.times[1] - 2.02).abs() < 1e-12, "one control period, 2 x 10 ms");
    assert_eq!(now, vec![trajectory.actions[0] as f32], "the action now is the plan's first");
    let next = agent.get_action(action(Some(2.025), None)).await.unwrap().into_inner().action;
    assert_eq!(next, vec![trajectory.actions[1] as f32], "each row held for its period");
    let averaged = agent.get_action(action(Some(2.0), Some(0.04))).await.unwrap().into_inner().action;
    let mean = (trajectory.actions[0] + trajectory.actions[1]) / 2.0;
    assert!((f64::from(averaged[0]) - mean).abs() < 1e-5, "{averaged:?} against {mean}");

    agent.step(proto::StepRequest { use_previous_policy: false }).await.unwrap();
    let stepped = get_state(&mut agent).await;
    assert!((stepped.time.unwrap() - 2.01).abs() < 1e-12, "one physics step: {:?}", stepped.time);
    assert!(stepped.qvel != start.qvel, "the action moved the cart");
    agent.reset(proto::ResetRequest {}).await.unwrap();
    assert_eq!(get_state(&mut agent).await, start, "back to the task's start");
    let gone = agent.get_best_trajectory(proto::GetBestTrajectoryRequest {}).await.unwrap_err();
    assert_eq!(gone.code(), Code::FailedPrecondition, "no plan after a reset");

    assert_eq!(agent.get_all_modes(proto::GetAllModesRequest {}).await.unwrap().into_inner().mode_names, ["default"]);
    agent.set_mode(proto::SetModeRequest { mode: "default".into() }).await.unwrap();
    let walk = agent.set_mode(proto::SetModeRequest { mode: "walk".into() }).await.unwrap_err();
    assert_eq!(walk.code(), Code::InvalidArgument);
    assert_eq!(agent.get_mode(proto::GetModeRequest {}).await.unwrap().into_inner().mode, "default");
}

/// The world on this side: a MuJoCo data of its own, stepped with the actions the
/// server sends back for the states it is sent. Returns the actions and the world's
/// upright cos at every step.
async fn swing_up(agent: &mut AgentClient<Channel>, steps: usize) -> (Vec<f32>, Vec<f64>) {
    let model = TaskName::Cartpole.model().unwrap();
    let task = mpc_core::Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let (mut actions, mut upright) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        agent.set_state(state(Some(world.time()), world.qpos(), world.qvel())).await.unwrap();
        agent.planner_step(proto::PlannerStepRequest {}).await.unwrap();
        let request = proto::GetActionRequest { time: None, averaging_duration: None, nominal_action: None };
        let action = agent.get_action(request).await.unwrap().into_inner().action;
        let applied: Vec<f64> = action.iter().map(|&a| f64::from(a)).collect();
        mpc_core::step_model(&mut world, &applied, task.frame_skip()).unwrap();
        actions.extend(action);
        upright.push(task.upright_cos(&world));
    }
    (actions, upright)
}

#[tokio::test]
async fn the_chapters_cartpole_swings_up_over_the_wire_with_the_same_bits_on_any_thread_count() {
    let (mut one, _) = server(1).await;
    one.init(init("cartpole")).await.unwrap();
    let (actions, upright) = swing_up(&mut one, 120).await;
    let settle = &upright[90..];
    assert!(settle.iter().all(|&c| c > 0.9), "up and held over the last quarter: {settle:?}");
    let (mut three, _) = server(3).await;
    three.init(init("cartpole")).await.unwrap();
    assert_eq!(swing_up(&mut three, 120).await.0, actions, "1 and 3 threads: the same actions");
}

#[tokio::test]
async fn a_task_files_cost_terms_and_parameters_go_by_name() {
    let (mut agent, _) = server(1).await;
    agent.init(init("walker-file")).await.unwrap();
    let terms = |r: proto::GetCostValuesAndWeightsResponse| {
        let mut v: Vec<(String, f64)> = r.values_weights.into_iter().map(|(k, v)| (k, v.weight)).collect();
        v.sort_by(|a, b| a.0.cmp(&b.0));
        v
    };
    let weights =
        terms(agent.get_cost_values_and_weights(proto::GetCostValuesAndWeightsRequest {}).await.unwrap().into_inner());
    let names: Vec<&str> = weights.iter().map(|w| w.0.as_str()).collect();
    assert_eq!(names, ["1 - torso upright cos", "control", "forward speed - 1 m/s", "torso height below 1.2 m"]);
    assert_eq!(weights[3].1, 30.0, "the file's weight");

    let set = |weights: &[(&str, f64)], reset: bool| proto::SetCostWeightsRequest {
        reset_to_defaults: reset,
        cost_weights: weights.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
    };
    agent.set_cost_weights(set(&[("control", 0.5)], false)).await.unwrap();
    let now =
        terms(agent.get_cost_values_and_weights(proto::GetCostValuesAndWeightsRequest {}).await.unwrap().into_inner());
    assert_eq!(now[1], ("control".to_string(), 0.5));
    let unknown = agent.set_cost_weights(set(&[("effort", 1.0)], false)).await.unwrap_err();
    assert_eq!(unknown.code(), Code::InvalidArgument);
    assert!(unknown.message().contains("torso height below 1.2 m"), "the names it has: {}", unknown.message());
    let negative = agent.set_cost_weights(set(&[("control", -1.0)], false)).await.unwrap_err();
    assert_eq!(negative.code(), Code::InvalidArgument);
    agent.set_cost_weights(set(&[], true)).await.unwrap();
    let back =
        terms(agent.get_cost_values_and_weights(proto::GetCostValuesAndWeightsRequest {}).await.unwrap().into_inner());
    assert_eq!(back, weights, "reset_to_defaults: the file's weights again");

    let height = "torso height below 1.2 m";
    let parameters =
        agent.get_task_parameters(proto::GetTaskParametersRequest {}).await.unwrap().into_inner().parameters;
    let numeric = |v: &proto::TaskParameterValue| match v.value {
        Some(proto::task_parameter_value::Value::Numeric(x)) => x,
        _ => panic!("not a number"),
    };
    assert_eq!(numeric(&parameters[height]), 1.2);
    let residual = |r: proto::GetResidualsResponse| r.values[height].values.clone();
    let before = residual(agent.get_residuals(proto::GetResidualsRequest {}).await.unwrap().into_inner());
    assert_eq!(before, [0.0], "the walker starts above its 1.2 m floor");
    let value = |x: f64| proto::TaskParameterValue { value: Some(proto::task_parameter_value::Value::Numeric(x)) };
    let mut floor_at = Vec::new();
    for floor in [1.5, 2.0] {
        let request = proto::SetTaskParametersRequest { parameters: [(height.to_string(), value(floor))].into() };
        agent.set_task_parameters(request).await.unwrap();
        let parameters = agent.get_task_parameters(proto::GetTaskParametersRequest {}).await.unwrap().into_inner();
        assert_eq!(numeric(&parameters.parameters[height]), floor);
        floor_at.push(residual(agent.get_residuals(proto::GetResidualsRequest {}).await.unwrap().into_inner())[0]);
    }
    assert!(floor_at[1] < floor_at[0] && floor_at[0] < 0.0, "{floor_at:?}");
    assert!((floor_at[0] - floor_at[1] - 0.5).abs() < 1e-12, "the floor 0.5 m higher: {floor_at:?}");
    let selection =
        proto::TaskParameterValue { value: Some(proto::task_parameter_value::Value::Selection("x".into())) };
    let request = proto::SetTaskParametersRequest { parameters: [(height.to_string(), selection)].into() };
    assert_eq!(agent.set_task_parameters(request).await.unwrap_err().code(), Code::InvalidArgument);

    agent.init(init("cartpole")).await.unwrap();
    let none = agent.get_cost_values_and_weights(proto::GetCostValuesAndWeightsRequest {}).await.unwrap().into_inner();
    assert!(none.values_weights.is_empty(), "a built-in task's cost is one number, with no names");
    let refused = agent.set_cost_weights(set(&[("control", 1.0)], false)).await.unwrap_err();
    assert!(refused.message().contains("this task has none"), "{}", refused.message());
}

const REACH_XML: &str = r#"<mujoco model="reach">
  <compiler autolimits="true"/>
  <option timestep="0.01"/>
  <worldbody>
    <body name="goal" mocap="true" pos="0.5 0 0.5"><geom type="sphere" size="0.05" contype="0" conaffinity="0"/></body>
    <body name="ball" pos="0 0 0.5">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <geom type="sphere" size="0.1" mass="1"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="x" ctrlrange="-1 1"/>
    <motor joint="y" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
"#;

const REACH_TOML: &str = r#"name = "reach"
model = "reach.xml"
frame_skip = 5
steps = 50

[goal.target]
mocap = "goal"
waypoints = [{ at = 0.0, position = [0.5, 0.0, 0.5], heading = 0 }]

[[cost]]
name = "ball - goal"
residual = { body = "ball", quantity = "position" }
target = { goal = "target", quantity = "position" }
weight = 1

[[cost]]
name = "control"
residual = { control = true }
weight = 0.01

[progress]
name = "minus the distance to the goal, m"
residual = { body = "ball", quantity = "position" }
target = { goal = "target", quantity = "position" }
threshold = -0.1
"#;

#[tokio::test]
async fn set_anything_moves_a_goal_by_its_mocap_body_and_checks_every_part_first() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("reach.xml"), REACH_XML).unwrap();
    let file = dir.path().join("reach.toml");
    std::fs::write(&file, REACH_TOML).unwrap();
    let (mut agent, _) = server(1).await;
    agent.init(init(file.to_str().unwrap())).await.unwrap();
    let goal = |r: proto::GetResidualsResponse| r.values["ball - goal"].values.clone();
    assert_eq!(goal(agent.get_residuals(proto::GetResidualsRequest {}).await.unwrap().into_inner()), [-0.5, 0.0, 0.0]);

    let pose = |pos: Vec<f64>| proto::Pose { pos, quat: vec![] };
    let anything = |qpos: Vec<f64>, mocap: &str, pos: Vec<f64>| proto::SetAnythingRequest {
        state: Some(proto::State { qpos, ..Default::default() }),
        mocap: [(mocap.to_string(), pose(pos))].into(),
        ..Default::default()
    };
    let refused = agent.set_anything(anything(vec![0.3, 0.0], "ball", vec![1.0, 2.0, 0.5])).await.unwrap_err();
    assert_eq!(refused.code(), Code::InvalidArgument, "ball is no mocap body: {}", refused.message());
    assert_eq!(get_state(&mut agent).await.qpos, [0.0, 0.0], "nothing set, the state neither");

    agent.set_anything(anything(vec![0.25, 0.0], "goal", vec![1.0, 2.0, 0.5])).await.unwrap();
    let now = get_state(&mut agent).await;
    assert_eq!((now.qpos, &now.mocap_pos[..]), (vec![0.25, 0.0], &[1.0, 2.0, 0.5][..]));
    let moved = goal(agent.get_residuals(proto::GetResidualsRequest {}).await.unwrap().into_inner());
    assert!(
        (moved[0] + 0.75).abs() < 1e-12 && (moved[1] + 2.0).abs() < 1e-12,
        "the goal moved with its body: {moved:?}"
    );
    // the planner chases the moved goal: its plan pushes the ball towards +y
    agent.planner_step(proto::PlannerStepRequest {}).await.unwrap();
    let request = proto::GetActionRequest { time: None, averaging_duration: None, nominal_action: None };
    let action = agent.get_action(request).await.unwrap().into_inner().action;
    assert!(action[1] > 0.0, "{action:?}");
}

#[tokio::test]
async fn many_clients_at_once_and_one_that_leaves_mid_call_leave_it_serving() {
    let (mut agent, port) = server(2).await;
    agent.init(init("cartpole")).await.unwrap();
    let mut clients = Vec::new();
    for i in 0..8 {
        clients.push(tokio::spawn(async move {
            let mut c = client(port).await;
            for k in 0..20 {
                c.set_state(state(Some((i * 100 + k) as f64), &[], &[])).await.unwrap();
                c.get_state(proto::GetStateRequest {}).await.unwrap();
            }
        }));
    }
    // one client asks for plans and goes away in the middle of one
    let leaving = tokio::spawn(async move {
        let mut c = client(port).await;
        loop {
            c.planner_step(proto::PlannerStepRequest {}).await.unwrap();
        }
    });
    tokio::time::sleep(std::time::Duration::from_millis(300)).await;
    leaving.abort();
    for c in clients {
        c.await.expect("every client served");
    }
    let mut next = client(port).await;
    next.planner_step(proto::PlannerStepRequest {}).await.unwrap();
    assert_eq!(get_state(&mut next).await.qpos.len(), 2, "the next client is served");
}
