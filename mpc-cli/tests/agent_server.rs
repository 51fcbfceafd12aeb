//! `mpc agent-server`: the gRPC agent (mpc-agent's own tests drive every call) under the
//! `mpc` binary: it binds loopback and says where, Ctrl-C stops it with 130, and a bad
//! flag is one clear error.

mod common;

use std::io::{BufRead, BufReader};
use std::net::TcpStream;
use std::process::{Command, Stdio};

use common::{mpc_binary, ChildGuard};

#[cfg(unix)]
#[test]
fn it_listens_on_loopback_under_mjpcs_flag_and_ctrl_c_stops_it_with_130() {
    let mut server = ChildGuard::spawn(
        Command::new(mpc_binary())
            .args(["agent-server", "--mjpc_port=0", "--mjpc_workers=1"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped()),
    );
    let mut first = String::new();
    BufReader::new(server.take_stdout()).read_line(&mut first).unwrap();
    let port: u16 = first
        .trim()
        .strip_prefix("listening on 127.0.0.1:")
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("{first}"));
    TcpStream::connect(("127.0.0.1", port)).expect("the port it names takes connections");
    server.interrupt();
    let out = server.wait_with_output();
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("interrupted; the agent server stopped"));
}

#[test]
fn no_workers_is_one_clear_error() {
    let out = Command::new(mpc_binary()).args(["agent-server", "--mjpc_workers=0"]).output().unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.trim(), "error: invalid configuration: --mjpc_workers must be at least 1");
}
