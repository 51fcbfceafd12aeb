//! `SetState` and `GetState`: the wire's `State` against the agent's copy of the world.
//! An empty part of a state sent leaves that part as it was; a part of the wrong size
//! is refused before anything is written.

use mpc_core::Mocap;

use crate::error::AgentError;
use crate::proto;
use crate::session::Session;

/// Checks `state`'s sizes against the session's model, writing nothing.
pub fn check(session: &Session, state: &proto::State) -> Result<(), AgentError> {
    let m = session.model();
    let sizes = [
        ("qpos", state.qpos.len(), m.nq()),
        ("qvel", state.qvel.len(), m.nv()),
        ("act", state.act.len(), m.na()),
        ("mocap_pos", state.mocap_pos.len(), 3 * m.nmocap()),
        ("mocap_quat", state.mocap_quat.len(), 4 * m.nmocap()),
        ("userdata", state.userdata.len(), m.nuserdata()),
    ];
    for (name, sent, wanted) in sizes {
        if sent != 0 && sent != wanted {
            return Err(AgentError::InvalidArgument(format!("{name} has {sent} numbers; this model takes {wanted}")));
        }
    }
    if let Some(time) = state.time {
        if !time.is_finite() {
            return Err(AgentError::InvalidArgument("time must be finite".into()));
        }
    }
    let finite = [&state.qpos, &state.qvel, &state.act, &state.mocap_pos, &state.mocap_quat, &state.userdata];
    if finite.iter().any(|part| part.iter().any(|v| !v.is_finite())) {
        return Err(AgentError::InvalidArgument("a state holds only finite numbers".into()));
    }
    Ok(())
}

/// Writes `state` into the session's world and recomputes it (`mj_forward`).
pub fn set_state(session: &mut Session, state: &proto::State) -> Result<(), AgentError> {
    check(session, state)?;
    let world = session.world_mut();
    if let Some(time) = state.time {
        world.set_time(time);
    }
    copy(&state.qpos, world.qpos_mut());
    copy(&state.qvel, world.qvel_mut());
    copy(&state.act, world.act_mut());
    copy(&state.userdata, world.userdata_mut());
    let nmocap = world.model().nmocap();
    for i in 0..nmocap {
        if !state.mocap_pos.is_empty() {
            let p = &state.mocap_pos[3 * i..3 * i + 3];
            world.set_mocap_pos(Mocap(i), [p[0], p[1], p[2]]);
        }
        if !state.mocap_quat.is_empty() {
            let q = &state.mocap_quat[4 * i..4 * i + 4];
            world.set_mocap_quat(Mocap(i), [q[0], q[1], q[2], q[3]]);
        }
    }
    world.forward().map_err(|e| AgentError::Internal(e.to_string()))
}

fn copy(from: &[f64], to: &mut [f64]) {
    if !from.is_empty() {
        to.copy_from_slice(from);
    }
}

/// The session's world as the wire's `State`.
pub fn get_state(session: &Session) -> proto::State {
    let world = session.world();
    let nmocap = world.model().nmocap();
    proto::State {
        time: Some(world.time()),
        qpos: world.qpos().to_vec(),
        qvel: world.qvel().to_vec(),
        act: world.act().to_vec(),
        mocap_pos: (0..nmocap).flat_map(|i| world.mocap_pos(Mocap(i))).collect(),
        mocap_quat: (0..nmocap).flat_map(|i| world.mocap_quat(Mocap(i))).collect(),
        userdata: world.userdata().to_vec(),
    }
}
