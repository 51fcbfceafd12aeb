//! Generates the agent's messages and its service (server and client) from
//! `proto/agent.proto`, with the system's `protoc` (Debian's protobuf-compiler).

fn main() {
    println!("cargo:rerun-if-changed=proto/agent.proto");
    if let Err(e) = tonic_prost_build::configure().compile_protos(&["proto/agent.proto"], &["proto"]) {
        panic!("mpc-agent: cannot compile proto/agent.proto ({e}); is protoc installed (apt-get install protobuf-compiler)?");
    }
}
