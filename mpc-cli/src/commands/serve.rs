//! `mpc serve`: the planner for an outside world, over TCP (loopback by default). The
//! client sends its measured state, one JSON object per line,
//! `{"time": T, "qpos": [...], "qvel": [...], "act": [...]}` (`act` only for a model
//! with activations), and gets one line back: `{"action": [...], "time": T,
//! "plan_age_s": 0.0}`, or `{"error": "..."}` for a bad message, after which the
//! connection stays open. Each client gets its own agent with its own model data and
//! noise stream, seeded by `--seed`, so no answer is ever planned from another client's
//! world: a lock-step [`Controller`] that plans from each request's state (plan age 0),
//! or with `--async` an [`Agent`] that re-plans on its own thread from the newest state
//! and answers from its newest finished plan; at most `--max-clients` are served at once, and
//! one more is answered with an error line and closed. A line over 1 MiB, or bytes that
//! are not UTF-8, close that connection with an error line. Ctrl-C stops accepting,
//! lets every connection finish its request, joins every thread and exits 130.

use std::io::{BufRead, BufReader, ErrorKind, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use clap::Args as ClapArgs;
use mpc_core::{with_agent, Agent, Controller, Method, State, Task};
use serde::Deserialize;
use serde_json::json;

use crate::episode_args::EpisodeArgs;
use crate::output::shutting_down;
use crate::play::{validated_config, Setup};

/// Serve the planner over TCP, one agent per client.
#[derive(Debug, ClapArgs)]
pub struct ServeArgs {
    /// Address to listen on (port 0 picks a free one; the bound address is printed first).
    #[arg(long, default_value = "127.0.0.1:7878")]
    pub listen: String,
    /// How scores update the sampling mean [default: the task's; cem].
    #[arg(long, value_enum)]
    pub method: Option<Method>,
    /// Seed of every client's planner noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Clients served at once; one more is refused with an error line.
    #[arg(long, default_value_t = 8)]
    pub max_clients: usize,
    /// Give each client an asynchronous agent that re-plans on its own thread from the
    /// newest state it sent; a reply is the newest finished plan's action for the
    /// request's time (its tick: time / control period), with that plan's age.
    #[arg(long = "async")]
    pub asynchronous: bool,
    #[command(flatten)]
    pub episode: EpisodeArgs,
}

/// Longest request line, bytes.
const MAX_LINE: u64 = 1 << 20;

/// How often a waiting thread looks whether Ctrl-C asked it to stop.
const POLL: Duration = Duration::from_millis(50);

/// One request: the client's measured state.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    time: f64,
    qpos: Vec<f64>,
    qvel: Vec<f64>,
    #[serde(default)]
    act: Vec<f64>,
}

pub fn run(args: &ServeArgs) -> anyhow::Result<()> {
    let method: Method = args.episode.method(args.method)?;
    let mut config = validated_config(&args.episode, method)?;
    if args.episode.planner.compensate_latency == Some(true) {
        return Err(anyhow::anyhow!(
            "mpc serve answers with plans for the state it is sent: --compensate-latency is for an episode"
        ));
    }
    // a task's own default to compensate (go1-walk's) is for its episodes: a plan served
    // is for the state the client sent
    config.compensate_latency = false;
    if args.max_clients == 0 {
        return Err(anyhow::anyhow!("invalid configuration: max_clients must be at least 1"));
    }
    let setup = Setup::load(&args.episode)?.with_plan_model(&args.episode)?;
    let listener =
        TcpListener::bind(&args.listen).map_err(|e| anyhow::anyhow!("cannot listen on {}: {e}", args.listen))?;
    let address = listener.local_addr()?;
    listener.set_nonblocking(true)?;
    outln!("listening on {address}");
    let _ = std::io::stdout().flush();
    let clients = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        while !shutting_down() {
            let (stream, peer) = match listener.accept() {
                Ok(accepted) => accepted,
                Err(e) if e.kind() == ErrorKind::WouldBlock => {
                    std::thread::sleep(POLL / 5);
                    continue;
                }
                Err(e) => {
                    eprintln!("serve: accept failed: {e}");
                    continue;
                }
            };
            let _ = stream.set_nonblocking(false);
            if clients.fetch_add(1, Ordering::SeqCst) >= args.max_clients {
                clients.fetch_sub(1, Ordering::SeqCst);
                refuse(stream, args.max_clients);
                eprintln!("serve: refused {peer}: {} clients already", args.max_clients);
                continue;
            }
            let (setup, config, clients) = (&setup, &config, &clients);
            scope.spawn(move || {
                if let Err(e) = serve_client(stream, setup, config, args) {
                    eprintln!("serve: {peer}: {e}");
                }
                clients.fetch_sub(1, Ordering::SeqCst);
            });
        }
    });
    Err(anyhow::anyhow!("interrupted; every connection closed"))
}

fn refuse(mut stream: TcpStream, max: usize) {
    let _ = writeln!(stream, "{}", json!({ "error": format!("the server is full ({max} clients); try again later") }));
}

/// Answers one client's requests until it disconnects, sends an unreadable line, or Ctrl-C.
fn serve_client(
    stream: TcpStream,
    setup: &Setup,
    config: &mpc_core::PlannerConfig,
    args: &ServeArgs,
) -> anyhow::Result<()> {
    stream.set_read_timeout(Some(POLL))?;
    // a client that stops reading cannot hold its thread (or Ctrl-C) forever
    stream.set_write_timeout(Some(Duration::from_secs(5)))?;
    // one small reply per request: send it now, not after Nagle's wait for more
    stream.set_nodelay(true)?;
    let writer = stream.try_clone()?;
    let reader = BufReader::new(stream);
    let model = setup.planner_model();
    let dims = (model.nq(), model.nv(), model.na());
    let mut sim = setup.sim(&args.episode)?; // its ensemble and planning timestep, as an episode's
    let noise = config.noise.seeded(args.seed, config.beta);
    if !args.asynchronous {
        let mut agent = Controller::new(&mut sim, &setup.task, config.clone(), noise)?;
        let mut answer = |state: State| agent.act(&state, &mut ()).map(|a| (a, 0.0)).map_err(anyhow::Error::from);
        return requests(reader, writer, dims, &mut answer);
    }
    let period = setup.model.timestep() * setup.task.frame_skip() as f64; // the world's control period
    let served = with_agent(&mut sim, &setup.task, config, noise, |agent| {
        let mut answer = |state: State| -> anyhow::Result<(Vec<f64>, f64)> {
            let tick = (state.time.max(0.0) / period).round() as usize;
            let newest = agent.action_at(tick); // read before this state is handed over
            agent.observe(tick, state);
            let (action, age) = match newest {
                Some(found) => found,
                None => first_plan_for(agent, tick)?,
            };
            Ok((action, age as f64 * period))
        };
        requests(reader, writer, dims, &mut answer)
    });
    served?.0
}

/// With no plan covering `tick` yet, waits for the agent's plan from the state at `tick`.
fn first_plan_for(agent: &Agent<'_>, tick: usize) -> anyhow::Result<(Vec<f64>, usize)> {
    let t0 = std::time::Instant::now();
    loop {
        if let Some(found) = agent.action_at(tick).filter(|_| agent.newest_plan_tick() >= Some(tick)) {
            return Ok(found);
        }
        if agent.failed() || shutting_down() || t0.elapsed() > Duration::from_secs(30) {
            return Err(anyhow::anyhow!("the agent has no plan for this time"));
        }
        std::thread::sleep(Duration::from_millis(1));
    }
}

/// Reads request lines and writes one reply each, with `answer` turning a state into
/// `(action, plan age in seconds)`.
fn requests(
    mut reader: BufReader<TcpStream>,
    mut writer: TcpStream,
    dims: (usize, usize, usize),
    answer: &mut dyn FnMut(State) -> anyhow::Result<(Vec<f64>, f64)>,
) -> anyhow::Result<()> {
    let mut last_time = f64::NEG_INFINITY;
    let mut line = Vec::new();
    loop {
        if shutting_down() {
            return Ok(());
        }
        match (&mut reader).take(MAX_LINE + 1 - line.len() as u64).read_until(b'\n', &mut line) {
            Ok(0) if line.is_empty() => return Ok(()), // the client closed between requests
            Ok(0) => return Err(anyhow::anyhow!("disconnected in the middle of a line")),
            Ok(_) if !line.ends_with(b"\n") && line.len() as u64 > MAX_LINE => {
                let _ = writeln!(writer, "{}", json!({ "error": "line over 1 MiB; closing" }));
                return Err(anyhow::anyhow!("a line over 1 MiB"));
            }
            Ok(_) if !line.ends_with(b"\n") => continue, // more of this line to come
            Ok(_) => {}
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => continue,
            Err(e) => return Err(e.into()),
        }
        let Ok(text) = std::str::from_utf8(&line) else {
            let _ = writeln!(writer, "{}", json!({ "error": "the line is not UTF-8; closing" }));
            return Err(anyhow::anyhow!("a line that is not UTF-8"));
        };
        let reply = match parse(text.trim(), dims, last_time) {
            Ok(state) => {
                let time = state.time;
                match answer(state) {
                    Ok((action, age_s)) => {
                        last_time = time;
                        json!({ "action": action, "time": time, "plan_age_s": age_s })
                    }
                    Err(e) => json!({ "error": e.to_string() }),
                }
            }
            Err(e) => json!({ "error": e.to_string() }),
        };
        line.clear();
        writeln!(writer, "{reply}")?;
    }
}

/// The state a request line holds, checked against the model's sizes and the client's clock.
fn parse(text: &str, (nq, nv, na): (usize, usize, usize), last_time: f64) -> anyhow::Result<State> {
    let request: Request = serde_json::from_str(text).map_err(|e| anyhow::anyhow!("not a state: {e}"))?;
    for (name, values, n) in [("qpos", &request.qpos, nq), ("qvel", &request.qvel, nv), ("act", &request.act, na)] {
        if values.len() != n {
            return Err(anyhow::anyhow!("{name} has {} values, the model has {n}", values.len()));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(anyhow::anyhow!("{name}[{i}] is not a finite number"));
        }
    }
    if !request.time.is_finite() {
        return Err(anyhow::anyhow!("time is not a finite number"));
    }
    if request.time < last_time {
        return Err(anyhow::anyhow!("time went backwards: {} after {last_time}", request.time));
    }
    Ok(State {
        time: request.time,
        qpos: request.qpos,
        qvel: request.qvel,
        act: request.act,
        qacc_warmstart: vec![0.0; nv],
    })
}
