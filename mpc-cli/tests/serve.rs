//! `mpc serve` over real loopback sockets: four clients at once each play their own
//! world and get exactly the answers of their own agent; malformed lines get error
//! replies and the server keeps answering correctly; a client that vanishes mid-line,
//! or one too many, does not disturb the others; Ctrl-C exits 130; and a task whose
//! own default compensates for latency is served for the state it is sent.

mod common;

use std::io::{BufRead, BufReader, Write};
use std::net::TcpStream;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{asset, mpc_binary, ChildGuard};
use mpc_core::{Cartpole, Controller, Data, Model, PlannerConfig, SeededNoise, Sim, Task, TaskFile};
use serde_json::{json, Value};

/// The server's small planner, as flags and as the library's configuration.
const FLAGS: [&str; 6] = ["--samples", "4", "--horizon", "6", "--iters", "1"];
fn config() -> PlannerConfig {
    PlannerConfig { samples: 4, horizon: 6, iters: 1, ..PlannerConfig::default() }
}

/// Starts `mpc serve` on a free loopback port; returns the guard and the port.
fn server(extra: &[&str]) -> (ChildGuard, u16) {
    let mut guard = ChildGuard::spawn(
        Command::new(mpc_binary())
            .args(["serve", "--listen", "127.0.0.1:0"])
            .args(FLAGS)
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped()),
    );
    let mut first = String::new();
    BufReader::new(guard.take_stdout()).read_line(&mut first).unwrap();
    let port = first.trim().rsplit(':').next().and_then(|p| p.parse().ok()).unwrap_or_else(|| panic!("{first}"));
    (guard, port)
}

struct Client {
    reader: BufReader<TcpStream>,
    writer: TcpStream,
}

impl Client {
    fn connect(port: u16) -> Client {
        let stream = TcpStream::connect(("127.0.0.1", port)).unwrap();
        stream.set_read_timeout(Some(Duration::from_secs(30))).unwrap();
        stream.set_nodelay(true).unwrap();
        Client { writer: stream.try_clone().unwrap(), reader: BufReader::new(stream) }
    }
    fn send_raw(&mut self, bytes: &[u8]) {
        self.writer.write_all(bytes).unwrap();
    }
    fn reply(&mut self) -> Value {
        let mut line = String::new();
        self.reader.read_line(&mut line).unwrap();
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("`{line}`: {e}"))
    }
    fn ask(&mut self, request: &Value) -> Value {
        self.send_raw(format!("{request}\n").as_bytes());
        self.reply()
    }
}

fn state_json(data: &Data<&Model>) -> Value {
    json!({ "time": data.time(), "qpos": data.qpos(), "qvel": data.qvel() })
}

/// A client playing its own world for `steps` steps (starting with the pole at `angle`),
/// checking every answer against its own local agent fed the same states.
fn play_world(port: u16, angle: f64, steps: usize) {
    let model = Model::from_xml(asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    world.qpos_mut()[task.hinge] = angle;
    let mut sim = Sim::new(&model, 1).unwrap();
    let mut local = Controller::new(&mut sim, &task, config(), SeededNoise::new(0)).unwrap();
    let mut client = Client::connect(port);
    for step in 0..steps {
        // what the server sees is what the client measured: its state, as JSON numbers
        let sent = state_json(&world);
        let reply = client.ask(&sent);
        let action: Vec<f64> = serde_json::from_value(reply["action"].clone()).unwrap_or_else(|_| panic!("{reply}"));
        let measured = mpc_core::State {
            time: sent["time"].as_f64().unwrap(),
            qpos: serde_json::from_value(sent["qpos"].clone()).unwrap(),
            qvel: serde_json::from_value(sent["qvel"].clone()).unwrap(),
            act: vec![],
            qacc_warmstart: vec![0.0; model.nv()],
        };
        assert_eq!(
            action,
            local.act(&measured, &mut ()).unwrap(),
            "client starting at {angle} rad, step {step}: not its own agent's answer"
        );
        mpc_core::step_task(&mut world, &task, &action).unwrap();
    }
}

#[test]
fn four_clients_at_once_each_get_their_own_agents_answers() {
    let (_server, port) = server(&[]);
    let start = Instant::now();
    std::thread::scope(|scope| {
        for angle in [3.1, 3.0, 2.5, -2.9] {
            scope.spawn(move || play_world(port, angle, 1000));
        }
    });
    assert!(start.elapsed() < Duration::from_secs(120), "4 x 1000 requests took {:?}", start.elapsed());
}

#[test]
fn malformed_lines_get_error_replies_and_the_server_keeps_answering() {
    let (_server, port) = server(&[]);
    let mut client = Client::connect(port);
    let good = json!({ "time": 0.0, "qpos": [0.0, 3.0], "qvel": [0.0, 0.0] });
    let first = client.ask(&good);
    assert!(first["action"].is_array(), "{first}");
    let mut bad: Vec<String> = vec![
        "".into(),
        "{".into(),
        "null".into(),
        "[1,2,3]".into(),
        r#"{"time": 0}"#.into(),
        r#"{"time": 1, "qpos": [0, 3], "qvel": [0]}"#.into(),
        r#"{"time": 1, "qpos": [0, 3, 4], "qvel": [0, 0]}"#.into(),
        r#"{"time": 1, "qpos": [0, NaN], "qvel": [0, 0]}"#.into(),
        r#"{"time": 1, "qpos": [0, 1e999], "qvel": [0, 0]}"#.into(),
        r#"{"time": -5, "qpos": [0, 3], "qvel": [0, 0]}"#.into(),
        r#"{"time": 1, "qpos": [0, 3], "qvel": [0, 0], "extra": 1}"#.into(),
        r#"{"time": 1, "qpos": [0, 3], "qvel": [0, 0], "act": [1]}"#.into(),
        r#"{"time": "soon", "qpos": [0, 3], "qvel": [0, 0]}"#.into(),
    ];
    // and a few hundred more: every prefix of a good line, and shuffled garbage
    let text = good.to_string();
    bad.extend((1..text.len()).map(|n| text[..n].to_string()));
    bad.extend((0..200).map(|i| format!("{{\"time\": {i}, \"qpos\": [{}], \"qvel\": []}}", "9,".repeat(i % 7))));
    for line in &bad {
        client.send_raw(format!("{line}\n").as_bytes());
        let reply = client.reply();
        assert!(reply["error"].is_string(), "`{line}` got {reply}");
    }
    let later = json!({ "time": 0.5, "qpos": [0.0, 3.0], "qvel": [0.0, 0.0] });
    assert!(client.ask(&later)["action"].is_array(), "still answering after {} bad lines", bad.len());
}

#[test]
fn a_vanishing_client_or_one_too_many_does_not_disturb_the_others() {
    let (_server, port) = server(&["--max-clients", "2"]);
    let mut steady = Client::connect(port);
    let state = json!({ "time": 0.0, "qpos": [0.0, 3.0], "qvel": [0.0, 0.0] });
    assert!(steady.ask(&state)["action"].is_array());
    {
        let mut vanishing = Client::connect(port);
        vanishing.send_raw(br#"{"time": 0.0, "qpos": [0.0,"#); // then gone, mid-line
    }
    std::thread::sleep(Duration::from_millis(300));
    let _second = Client::connect(port);
    std::thread::sleep(Duration::from_millis(300));
    let mut third = Client::connect(port);
    let refusal = third.reply();
    assert!(refusal["error"].as_str().unwrap().contains("full"), "{refusal}");
    let state = json!({ "time": 0.1, "qpos": [0.0, 3.0], "qvel": [0.0, 0.0] });
    assert!(steady.ask(&state)["action"].is_array(), "the steady client is still served");
}

#[cfg(unix)]
#[test]
fn ctrl_c_stops_the_server_with_130_and_every_thread_joined() {
    let (server, port) = server(&[]);
    let mut client = Client::connect(port);
    assert!(client.ask(&json!({ "time": 0.0, "qpos": [0.0, 3.0], "qvel": [0.0, 0.0] }))["action"].is_array());
    server.interrupt();
    let out = server.wait_with_output();
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("interrupted"));
}

#[test]
fn an_async_server_answers_from_its_agents_newest_plan_with_that_plans_age() {
    let (_server, port) = server(&["--async"]);
    let model = Model::from_xml(asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut sim = Sim::new(&model, 1).unwrap();
    let first = Controller::new(&mut sim, &task, config(), SeededNoise::new(0))
        .unwrap()
        .act(&world.snapshot(), &mut ())
        .unwrap();
    let mut client = Client::connect(port);
    for step in 0..40 {
        let reply = client.ask(&state_json(&world));
        let action: Vec<f64> = serde_json::from_value(reply["action"].clone()).unwrap_or_else(|_| panic!("{reply}"));
        let age_s = reply["plan_age_s"].as_f64().unwrap();
        let ticks = age_s / 0.02;
        assert!(ticks >= 0.0 && (ticks - ticks.round()).abs() < 1e-9, "step {step}: age {age_s} s is not whole ticks");
        if step == 0 {
            assert_eq!(
                (action.clone(), age_s),
                (first.clone(), 0.0),
                "the first answer waits for the first plan, from this state"
            );
        }
        assert!(action.iter().all(|a| (-1.0..=1.0).contains(a)));
        mpc_core::step_task(&mut world, &task, &action).unwrap();
    }
}

/// go1-walk compensates by default, for its episodes against the clock; a server answers
/// for the state it is sent, so its first answer is a plan from that state, at age 0,
/// not one stamped a tick later (which no answer for this tick could read).
#[test]
fn an_async_server_over_a_task_that_compensates_answers_for_the_state_it_is_sent() {
    let (_server, port) = server(&["--async", "--task", "go1-walk"]);
    let file = TaskFile::read(concat!(env!("CARGO_MANIFEST_DIR"), "/../mpc-core/tasks/go1-walk.toml")).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    assert!(task.defaults().unwrap().config.compensate_latency, "go1-walk compensates by default");
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut client = Client::connect(port);
    let reply = client.ask(&state_json(&world));
    let action = reply["action"].as_array().unwrap_or_else(|| panic!("{reply}"));
    assert_eq!((action.len(), reply["plan_age_s"].as_f64()), (model.nu(), Some(0.0)), "{reply}");
}
