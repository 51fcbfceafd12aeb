//! Generates the agent's and the state estimator's messages and services (servers and
//! clients) from `proto/agent.proto` and `proto/filter.proto`, with the system's `protoc` (Debian's protobuf-compiler).

fn main() {
    println!("cargo:rerun-if-changed=proto/agent.proto");
    println!("cargo:rerun-if-changed=proto/filter.proto");
    let protos = ["proto/agent.proto", "proto/filter.proto"];
    if let Err(e) = tonic_prost_build::configure().compile_protos(&protos, &["proto"]) {
        panic!("mpc-agent: cannot compile its protos ({e}); is protoc installed (apt-get install protobuf-compiler)?");
    }
}
