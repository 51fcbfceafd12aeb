//! The gradient step: iLQR on the plan the sampler found (MJPC's "sample gradient").
//!
//! Sampling finds where to go, but it cannot aim finely enough to stay balanced where
//! the motor barely outweighs gravity (the acrobot at its top: docs/tasks.md and
//! docs/experiments.md). A gradient step can. Around the plan it
//!
//! 1. **linearises** each control step of the model, `dx' = A dx + B du`, by forward
//!    differences through the task's step, or with [`Derivatives::Mujoco`] MuJoCo's own
//!    (`mjd_transitionFD`, one per physics step of the control step, chained); positions
//!    in the tangent space, so any joint works;
//! 2. **fits a quadratic** to the task's cost after each step: by differencing the cost
//!    itself, its Hessian made convex, or with [`Derivatives::Mujoco`] and a cost written
//!    as residuals (a task file's) by Gauss-Newton, the residuals' Jacobian through each
//!    norm's own curvature;
//! 3. **solves backward** (the Riccati recursion) for a change of every action and a
//!    feedback gain on the state, clamped where an action would leave its range;
//! 4. **keeps** the change only if the plan rolled out with that feedback costs less,
//!    trying shorter steps (a line search) when it does not.
//!
//! The result is the applied actions of the accepted rollout: a plan like any other,
//! executed and shifted as the sampler's is. Steps 1 and 2 of every horizon step are
//! independent of each other and fan out over the planner's threads, each from a
//! restored state and gathered by index; the line search's rollouts run on one data, in
//! order, or with [`crate::PlannerConfig::line_search_batch`] a round of step lengths at
//! a time across the threads, the first in order that lowers the cost kept; so its bits
//! do not depend on the thread count, nor on the batch. Opt-in: [`crate::PlannerConfig::gradient_iters`]
//! is 0 by default, and [`crate::plan`] then never calls it.

use std::ops::Deref;

use nalgebra::{DMatrix, DVector};
use ndarray::{Array2, ArrayView2};

use crate::engine::data::{Data, Stages, State};
use crate::engine::model::Model;
use crate::error::Result;
use crate::planner::config::{Derivatives, PlannerConfig};
use crate::planner::sim::Sim;
use crate::task::cost::{Residuals, ResidualsRead};
use crate::task::step::clipped;
use crate::task::step::step_task;
use crate::task::task_trait::Task;

/// Step of the forward differences through the dynamics.
const DYNAMICS_EPS: f64 = 1e-6;
/// Step of the finite differences of the cost (its Hessian is a second difference).
const COST_EPS: f64 = 1e-4;
/// Added to the actions' Hessian before it is inverted; grown tenfold while that fails.
const REGULARISATION: f64 = 1e-2;
/// Past this regularisation the step is given up: the plan stays as it is.
const MAX_REGULARISATION: f64 = 1e8;
/// The line search's step lengths, longest first.
const STEP_LENGTHS: [f64; 6] = [1.0, 0.5, 0.25, 0.1, 0.03, 0.01];

/// How the gradient step runs: the settings of [`PlannerConfig`] it reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GradientStep {
    /// iLQR iterations ([`crate::PlannerConfig::gradient_iters`]).
    pub iters: usize,
    /// How the dynamics and the cost are differentiated.
    pub derivatives: Derivatives,
    /// The dynamics linearised at every `derivative_skip + 1`-th step and the last.
    pub derivative_skip: usize,
    /// Step lengths the line search tries at once ([`crate::PlannerConfig::line_search_batch`]).
    pub line_search_batch: usize,
}

impl GradientStep {
    /// `iters` iterations differentiated by `derivatives` at every step, the line search
    /// one step length at a time.
    pub fn new(iters: usize, derivatives: Derivatives) -> GradientStep {
        GradientStep { iters, derivatives, derivative_skip: 0, line_search_batch: 1 }
    }

    /// The gradient step `config` asks for.
    pub fn of(config: &PlannerConfig) -> GradientStep {
        GradientStep {
            iters: config.gradient_iters,
            derivatives: config.derivatives,
            derivative_skip: config.derivative_skip,
            line_search_batch: config.line_search_batch,
        }
    }
}

/// `step.iters` iLQR iterations on `plan` `(H, nu)` from `start`, through `sim` (the
/// planner's model: the rollouts on its first data, the derivatives on all of them)
/// for `task`, its dynamics linearised at every `derivative_skip + 1`-th step and the
/// last ([`crate::PlannerConfig::derivative_skip`]). Returns the improved plan, within the actuators'
/// ranges; an iteration that finds no cheaper plan ends the refinement early, and a
/// plan whose rollout diverges is returned clipped but otherwise unchanged.
pub fn refine<M, T>(
    sim: &mut Sim<M>,
    task: &T,
    start: &State,
    plan: ArrayView2<f64>,
    step: GradientStep,
) -> Result<Array2<f64>>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    let mut nominal = rollout(sim.data_mut(), task, start, plan, None)?;
    for _ in 0..step.iters {
        if !nominal.cost.is_finite() {
            break;
        }
        let Some(policy) = backward(sim, task, &nominal, step.derivatives, step.derivative_skip)? else { break };
        match line_search(sim, task, start, &nominal, &policy, step.line_search_batch)? {
            Some(candidate) => nominal = candidate,
            None => break,
        }
    }
    Ok(nominal.actions)
}

/// The rollout with `policy` at the longest of [`STEP_LENGTHS`] that costs less than
/// `nominal`, or `None`. One at a time on the first data with a `batch` of 1; else
/// `batch` step lengths a round, across the threads, each from a restore of `start`:
/// the same rollout either way, so the plan does not depend on the batch or the threads.
fn line_search<M, T>(
    sim: &mut Sim<M>,
    task: &T,
    start: &State,
    nominal: &Rollout,
    policy: &Policy,
    batch: usize,
) -> Result<Option<Rollout>>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    let try_at = |data: &mut Data<M>, alpha: f64| {
        rollout(data, task, start, nominal.actions.view(), Some((nominal, policy, alpha)))
    };
    if batch <= 1 {
        for alpha in STEP_LENGTHS {
            let candidate = try_at(sim.data_mut(), alpha)?;
            if candidate.cost < nominal.cost {
                return Ok(Some(candidate));
            }
        }
        return Ok(None);
    }
    for round in STEP_LENGTHS.chunks(batch) {
        let tried = sim.map_indices(round.len(), |data, i| try_at(data, round[i]))?;
        if let Some(candidate) = tried.into_iter().find(|c| c.cost < nominal.cost) {
            return Ok(Some(candidate));
        }
    }
    Ok(None)
}

/// A plan rolled out through the model.
struct Rollout {
    /// The state before every step, and after the last: H + 1, `start` first.
    states: Vec<State>,
    /// The actions applied, `(H, nu)`.
    actions: Array2<f64>,
    /// Their total cost, as the sampler scores a rollout; `+inf` if it diverged.
    cost: f64,
}

/// The backward pass's result: action t is `u_t + alpha offsets[t] + gains[t] dx_t`,
/// `dx_t` the state's deviation from the nominal rollout's.
struct Policy {
    offsets: Vec<DVector<f64>>,
    gains: Vec<DMatrix<f64>>,
}

/// Rolls `actions` out from `start`, each clipped to its range. With `feedback`
/// (nominal, policy, step length) every action is first moved by the policy.
fn rollout<M, T>(
    data: &mut Data<M>,
    task: &T,
    start: &State,
    actions: ArrayView2<f64>,
    feedback: Option<(&Rollout, &Policy, f64)>,
) -> Result<Rollout>
where
    M: Deref<Target = Model>,
    T: Task,
{
    let ranges = data.model().ctrl_ranges().to_vec();
    let mut applied = actions.to_owned();
    let mut states = Vec::with_capacity(applied.nrows() + 1);
    let mut deviation = vec![0.0; state_len(data.model())];
    let mut cost = 0.0;
    data.restore(start)?;
    states.push(start.clone());
    for t in 0..applied.nrows() {
        if let Some((nominal, policy, alpha)) = feedback {
            difference(data.model(), &nominal.states[t], &states[t], &mut deviation)?;
            let change = &policy.offsets[t] * alpha + &policy.gains[t] * DVector::from_column_slice(&deviation);
            for (u, du) in applied.row_mut(t).iter_mut().zip(change.iter()) {
                *u += du;
            }
        }
        let action = clipped(applied.row(t), &ranges);
        applied.row_mut(t).assign(&ndarray::ArrayView1::from(&action));
        step_task(data, task, &action)?;
        cost += task.state_cost(data, &action);
        states.push(data.snapshot());
    }
    if data.diverged() || cost.is_nan() {
        cost = f64::INFINITY;
    }
    Ok(Rollout { states, actions: applied, cost })
}

/// The Riccati recursion over the nominal rollout's linearisation and cost fit, or
/// `None` if the actions' Hessian stays singular however it is regularised.
fn backward<M, T>(
    sim: &mut Sim<M>,
    task: &T,
    nominal: &Rollout,
    derivatives: Derivatives,
    derivative_skip: usize,
) -> Result<Option<Policy>>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    let (h, nu) = nominal.actions.dim();
    let nx = state_len(sim.model());
    let ranges = sim.model().ctrl_ranges().to_vec();
    // every horizon step's cost fit, and the linearisation at the steps the skip keeps,
    // on whichever thread is free
    let period = derivative_skip.saturating_add(1);
    let linearised = |t: usize| t % period == 0 || t + 1 == h;
    let fitted = sim.map_indices(h, |data, t| {
        let action = nominal.actions.row(t).to_vec();
        let (state, after) = (&nominal.states[t], &nominal.states[t + 1]);
        let (dynamics, (gradient, hessian)) = match derivatives {
            Derivatives::TaskStep => (
                linearised(t).then(|| linearise_by_steps(data, task, state, &action)).transpose()?,
                fit_by_differences(data, task, after, &action)?,
            ),
            Derivatives::Mujoco => (
                linearised(t).then(|| linearise_with_mujoco(data, task, state, &action)).transpose()?,
                fit_cost(data, task, after, &action)?,
            ),
        };
        Ok((dynamics, gradient, hessian))
    })?;
    let steps = between_linearised(fitted, derivative_skip);
    let mut mu = REGULARISATION;
    'regularise: while mu <= MAX_REGULARISATION {
        let (mut vx, mut vxx) = (DVector::zeros(nx), DMatrix::zeros(nx, nx));
        let mut offsets = vec![DVector::zeros(nu); h];
        let mut gains = vec![DMatrix::zeros(nu, nx); h];
        for t in (0..h).rev() {
            let (a, b, c, cc) = &steps[t];
            // the cost after the step, c(y, u), and the value beyond it, V(y), y = A dx + B du
            let g = c.rows(0, nx) + &vx;
            let gg = cc.view((0, 0), (nx, nx)) + &vxx;
            let (cu, cuu, cyu) = (c.rows(nx, nu), cc.view((nx, nx), (nu, nu)), cc.view((0, nx), (nx, nu)));
            let qx = a.transpose() * &g;
            let qu = cu + b.transpose() * &g;
            let qxx = a.transpose() * &gg * a;
            let quu = cuu
                + b.transpose() * &gg * b
                + b.transpose() * cyu
                + cyu.transpose() * b
                + DMatrix::identity(nu, nu) * mu;
            let qux = b.transpose() * &gg * a + cyu.transpose() * a;
            let Some(cholesky) = quu.clone().cholesky() else {
                mu *= 10.0;
                continue 'regularise;
            };
            let mut k = -cholesky.solve(&qu);
            let mut gain = -cholesky.solve(&qux);
            // an action the step would push out of its range is held at the bound, without feedback
            for (j, &(lo, hi)) in ranges.iter().enumerate() {
                let u = nominal.actions[[t, j]];
                if !(lo..=hi).contains(&(u + k[j])) {
                    k[j] = (u + k[j]).clamp(lo, hi) - u;
                    gain.row_mut(j).fill(0.0);
                }
            }
            vx = &qx + gain.transpose() * &quu * &k + gain.transpose() * &qu + qux.transpose() * &k;
            let v = &qxx + gain.transpose() * &quu * &gain + gain.transpose() * &qux + qux.transpose() * &gain;
            vxx = (&v + v.transpose()) * 0.5;
            offsets[t] = k;
            gains[t] = gain;
        }
        return Ok(Some(Policy { offsets, gains }));
    }
    Ok(None)
}

/// Each step's `(A, B, gradient, Hessian)`: its own linearisation where it has one, else
/// the straight line between the linearised steps around it (every `skip + 1`-th and the
/// last), as MJPC interpolates its skipped derivatives.
#[allow(clippy::type_complexity)]
fn between_linearised(
    fitted: Vec<(Option<(DMatrix<f64>, DMatrix<f64>)>, DVector<f64>, DMatrix<f64>)>,
    skip: usize,
) -> Vec<(DMatrix<f64>, DMatrix<f64>, DVector<f64>, DMatrix<f64>)> {
    let h = fitted.len();
    let period = skip.saturating_add(1);
    let dynamics_at = |t: usize| fitted[t].0.as_ref().expect("linearised at every skip + 1-th step and the last");
    // the lines first, from the linearisations by reference; then every step moves its own out
    let lines: Vec<_> = (0..h)
        .map(|t| {
            fitted[t].0.is_none().then(|| {
                let before = t - t % period;
                let after = before.saturating_add(period).min(h - 1);
                let w = (t - before) as f64 / (after - before) as f64;
                let ((a0, b0), (a1, b1)) = (dynamics_at(before), dynamics_at(after));
                (a0 * (1.0 - w) + a1 * w, b0 * (1.0 - w) + b1 * w)
            })
        })
        .collect();
    fitted
        .into_iter()
        .zip(lines)
        .map(|((own, gradient, hessian), line)| {
            let (a, b) = own.or(line).expect("a step is linearised or on a line");
            (a, b, gradient, hessian)
        })
        .collect()
}

/// `A` `(nx, nx)` and `B` `(nx, nu)` of one control step from `state` under `action`:
/// MuJoCo's transition of each of its physics steps (`mjd_transitionFD`, forward
/// differences), chained along the step as the action is held, `A = A_k ... A_1` and
/// `B = sum_i A_k ... A_(i+1) B_i`.
fn linearise_with_mujoco<M, T>(
    data: &mut Data<M>,
    task: &T,
    state: &State,
    action: &[f64],
) -> Result<(DMatrix<f64>, DMatrix<f64>)>
where
    M: Deref<Target = Model>,
    T: Task,
{
    let (nx, nu) = (state_len(data.model()), action.len());
    data.restore(state)?;
    task.before_step(data);
    data.set_ctrl_clipped(action);
    let (mut a, mut b) = (DMatrix::identity(nx, nx), DMatrix::zeros(nx, nu));
    let (mut a_step, mut b_step) = (vec![0.0; nx * nx], vec![0.0; nx * nu]);
    for _ in 0..task.frame_skip() {
        data.transition_derivatives(DYNAMICS_EPS, false, &mut a_step, &mut b_step)?;
        let a_i = DMatrix::from_row_slice(nx, nx, &a_step);
        b = &a_i * b + DMatrix::from_row_slice(nx, nu, &b_step);
        a = a_i * a;
        data.step(1)?;
    }
    Ok((a, b))
}

/// [`linearise_with_mujoco`] by forward differences through the task's whole control step: a
/// restore and a step of the task for every state and action dimension.
fn linearise_by_steps<M, T>(
    data: &mut Data<M>,
    task: &T,
    state: &State,
    action: &[f64],
) -> Result<(DMatrix<f64>, DMatrix<f64>)>
where
    M: Deref<Target = Model>,
    T: Task,
{
    let (nx, nu) = (state_len(data.model()), action.len());
    let ranges = data.model().ctrl_ranges().to_vec();
    // the unperturbed step, taken as every perturbed one is (from a restore), so each
    // column differs from it by the perturbation alone
    data.restore(state)?;
    step_task(data, task, action)?;
    let next = data.snapshot();
    let mut column = vec![0.0; nx];
    let mut a = DMatrix::zeros(nx, nx);
    let mut tangent = vec![0.0; nx];
    for j in 0..nx {
        tangent.fill(0.0);
        tangent[j] = DYNAMICS_EPS;
        data.restore(&perturbed(data.model(), state, &tangent)?)?;
        step_task(data, task, action)?;
        difference(data.model(), &next, &data.snapshot(), &mut column)?;
        a.column_mut(j).copy_from_slice(&column);
    }
    a /= DYNAMICS_EPS;
    let mut b = DMatrix::zeros(nx, nu);
    for (j, &(_, hi)) in ranges.iter().enumerate().take(nu) {
        // step inward from a bound, so the difference sees the motor, not the clip
        let eps = if action[j] + DYNAMICS_EPS > hi { -DYNAMICS_EPS } else { DYNAMICS_EPS };
        let mut pushed = action.to_vec();
        pushed[j] += eps;
        data.restore(state)?;
        step_task(data, task, &pushed)?;
        difference(data.model(), &next, &data.snapshot(), &mut column)?;
        b.column_mut(j).copy_from_slice(&column);
        b.column_mut(j).unscale_mut(eps);
    }
    Ok((a, b))
}

/// Gradient and convex Hessian of the cost after a step, `state_cost(y, u)`, in
/// `z = (dy, du)` around the state `after` and `action`: by Gauss-Newton where the task
/// gives residuals ([`fit_residuals`]), else central differences of the cost for the
/// gradient and the Hessian's diagonal, forward ones across it (1 + 2 nz + nz(nz - 1)/2
/// evaluations, each a restore of a moved state). A restore recomputes what the cost
/// reads (`mj_forward`) at the moved state itself, where a rollout scores the data as
/// `mj_step` leaves it, its derived quantities (site positions, energy) one physics step
/// old: the fit is of the cost at the state, and the line search judges by the rollout's.
fn fit_cost<M, T>(data: &mut Data<M>, task: &T, after: &State, action: &[f64]) -> Result<(DVector<f64>, DMatrix<f64>)>
where
    M: Deref<Target = Model>,
    T: Task,
{
    match fit_residuals(data, task, after, action)? {
        Some(fit) => Ok(fit),
        None => fit_by_differences(data, task, after, action),
    }
}

/// [`fit_cost`] of a cost that is a number only: its own finite differences.
fn fit_by_differences<M, T>(
    data: &mut Data<M>,
    task: &T,
    after: &State,
    action: &[f64],
) -> Result<(DVector<f64>, DMatrix<f64>)>
where
    M: Deref<Target = Model>,
    T: Task,
{
    let nx = state_len(data.model());
    let nz = nx + action.len();
    let mut z = vec![0.0; nz];
    let mut cost_at = |z: &[f64]| -> Result<f64> {
        data.restore(&perturbed(data.model(), after, &z[..nx])?)?;
        let pushed: Vec<f64> = action.iter().zip(&z[nx..]).map(|(u, du)| u + du).collect();
        Ok(task.state_cost(data, &pushed))
    };
    let h = COST_EPS;
    let centre = cost_at(&z)?;
    let (mut up, mut down) = (vec![0.0; nz], vec![0.0; nz]);
    for i in 0..nz {
        z[i] = h;
        up[i] = cost_at(&z)?;
        z[i] = -h;
        down[i] = cost_at(&z)?;
        z[i] = 0.0;
    }
    let gradient = DVector::from_fn(nz, |i, _| (up[i] - down[i]) / (2.0 * h));
    let mut hessian =
        DMatrix::from_fn(nz, nz, |i, j| if i == j { (up[i] - 2.0 * centre + down[i]) / (h * h) } else { 0.0 });
    for i in 0..nz {
        for j in i + 1..nz {
            (z[i], z[j]) = (h, h);
            let value = (cost_at(&z)? - up[i] - up[j] + centre) / (h * h);
            (z[i], z[j]) = (0.0, 0.0);
            hessian[(i, j)] = value;
            hessian[(j, i)] = value;
        }
    }
    Ok((gradient, convex(hessian)))
}

/// The Gauss-Newton fit of a cost written as residuals, `c = sum_i w_i n_i(r_i(z))`:
/// gradient `J^T g` and Hessian `J^T H J`, with `g` and `H` each norm's own ([`crate::cost::Norm::add_derivatives`],
/// positive semi-definite) and `J` the residuals' Jacobian in `z = (dy, du)` by central
/// differences: two restores a state dimension, none for the actions (the state does
/// not move with them); only the dimensions the residuals read, and each moved state
/// recomputed only as far as they read, where that is less than everything
/// ([`Task::residuals_read`]). `None` when the task's cost is a number only.
fn fit_residuals<M, T>(
    data: &mut Data<M>,
    task: &T,
    after: &State,
    action: &[f64],
) -> Result<Option<(DVector<f64>, DMatrix<f64>)>>
where
    M: Deref<Target = Model>,
    T: Task,
{
    let nx = state_len(data.model());
    let nz = nx + action.len();
    let mut centre = Residuals::default();
    // whether the cost is residuals does not depend on the state: ask before restoring
    if !task.residuals(data, action, &mut centre) {
        return Ok(None);
    }
    data.restore(after)?;
    task.residuals(data, action, &mut centre);
    let nr = centre.values.len();
    let h = COST_EPS;
    let mut jacobian = DMatrix::zeros(nr, nz);
    let (mut up, mut down) = (Residuals::default(), Residuals::default());
    let mut difference = |column: usize, up: &Residuals, down: &Residuals| {
        let pairs = up.values.iter().zip(&down.values);
        jacobian.column_mut(column).iter_mut().zip(pairs).for_each(|(j, (u, d))| *j = (u - d) / (2.0 * h));
    };
    // the actions first, at the state restored above: they move only what the cost reads of them
    let mut pushed = action.to_vec();
    for i in 0..action.len() {
        for (sign, out) in [(1.0, &mut up), (-1.0, &mut down)] {
            pushed[i] = action[i] + sign * h;
            task.residuals(data, &pushed, out);
        }
        pushed[i] = action[i];
        difference(nx + i, &up, &down);
    }
    // the state's columns: the positions', the velocities' and the activations', each
    // only if the residuals read it (the columns of what they never read are zero, as
    // differencing gives), every moved state recomputed only as far as they read
    let reads = task.residuals_read();
    let nv = data.model().nv();
    let (moving, stages) = match reads {
        ResidualsRead::Poses => (nv, Some(Stages::Poses)),
        ResidualsRead::Positions => (nv, Some(Stages::CentresOfMass)),
        ResidualsRead::Velocities => (2 * nv, Some(Stages::Velocities)),
        ResidualsRead::Everything => (nx, None),
    };
    let mut tangent = vec![0.0; nx];
    for i in 0..moving {
        for (sign, out) in [(1.0, &mut up), (-1.0, &mut down)] {
            tangent[i] = sign * h;
            let moved = perturbed(data.model(), after, &tangent)?;
            match stages {
                Some(stages) => data.restore_stages(&moved, stages)?,
                None => data.restore(&moved)?,
            }
            task.residuals(data, action, out);
        }
        tangent[i] = 0.0;
        difference(i, &up, &down);
    }
    let (mut gradient, mut hessian) = (DVector::zeros(nz), DMatrix::zeros(nz, nz));
    let mut at = 0;
    for term in &centre.terms {
        let (mut g, mut hh) = (vec![0.0; term.len], vec![0.0; term.len * term.len]);
        term.norm.add_derivatives(&centre.values[at..at + term.len], term.weight, &mut g, &mut hh);
        let j = jacobian.rows(at, term.len);
        gradient += j.transpose() * DVector::from_column_slice(&g);
        hessian += j.transpose() * DMatrix::from_row_slice(term.len, term.len, &hh) * j;
        at += term.len;
    }
    Ok(Some((gradient, (&hessian + hessian.transpose()) * 0.5)))
}

/// The nearest positive semi-definite matrix: negative eigenvalues set to 0.
fn convex(hessian: DMatrix<f64>) -> DMatrix<f64> {
    let eigen = hessian.symmetric_eigen();
    let clipped = eigen.eigenvalues.map(|l| l.max(0.0));
    &eigen.eigenvectors * DMatrix::from_diagonal(&clipped) * eigen.eigenvectors.transpose()
}

/// Length of a state deviation: nv positions (tangent), nv velocities, na activations.
fn state_len(model: &Model) -> usize {
    2 * model.nv() + model.na()
}

/// `to - from` in the tangent space, into `out` (length [`state_len`]).
fn difference(model: &Model, from: &State, to: &State, out: &mut [f64]) -> Result<()> {
    let nv = model.nv();
    model.differentiate_pos(&mut out[..nv], 1.0, &from.qpos, &to.qpos)?;
    for (o, (a, b)) in out[nv..2 * nv].iter_mut().zip(from.qvel.iter().zip(&to.qvel)) {
        *o = b - a;
    }
    for (o, (a, b)) in out[2 * nv..].iter_mut().zip(from.act.iter().zip(&to.act)) {
        *o = b - a;
    }
    Ok(())
}

/// `state` moved by `tangent` (length [`state_len`]).
fn perturbed(model: &Model, state: &State, tangent: &[f64]) -> Result<State> {
    let nv = model.nv();
    let mut moved = state.clone();
    model.integrate_pos(&mut moved.qpos, &tangent[..nv], 1.0)?;
    for (v, d) in moved.qvel.iter_mut().zip(&tangent[nv..2 * nv]) {
        *v += d;
    }
    for (a, d) in moved.act.iter_mut().zip(&tangent[2 * nv..]) {
        *a += d;
    }
    Ok(moved)
}

#[cfg(test)]
mod tests {
    use ndarray::Array2;

    use super::*;
    use crate::{rollout_cost, Acrobot, TaskName};

    /// The acrobot at rest `shoulder` rad off its top.
    fn acrobot_at(model: &Model, shoulder: f64) -> (Acrobot, State) {
        let task = Acrobot::new(model).unwrap();
        let mut data = Data::new(model).unwrap();
        task.reset(&mut data).unwrap();
        data.qpos_mut()[0] = shoulder;
        data.forward().unwrap();
        (task, data.snapshot())
    }

    #[test]
    fn a_gradient_step_lowers_the_plans_cost_within_the_motors_range() {
        let model = TaskName::Acrobot.model().unwrap();
        let (task, start) = acrobot_at(&model, 0.3);
        let mut data = Data::new(&model).unwrap();
        let zero = Array2::zeros((50, 1));
        let before = rollout_cost(&mut data, &task, &start, zero.view()).unwrap();
        let mut plans = Vec::new();
        for d in [Derivatives::TaskStep, Derivatives::Mujoco] {
            let mut sim = crate::Sim::new(&model, 1).unwrap();
            let once = refine(&mut sim, &task, &start, zero.view(), GradientStep::new(1, d)).unwrap();
            let after = rollout_cost(&mut data, &task, &start, once.view()).unwrap();
            assert!(after < 0.99 * before, "{d}, one step: {before} -> {after}");
            assert!(once.iter().all(|u| (-1.0..=1.0).contains(u)) && once.iter().any(|u| u.abs() > 0.1), "{once}");
            assert_eq!(
                refine(&mut sim, &task, &start, zero.view(), GradientStep::new(1, d)).unwrap(),
                once,
                "{d}: the same bits again"
            );
            let mut three = crate::Sim::new(&model, 3).unwrap();
            assert_eq!(
                refine(&mut three, &task, &start, zero.view(), GradientStep::new(1, d)).unwrap(),
                once,
                "{d}: bits on 3 threads"
            );
            let thrice = refine(&mut sim, &task, &start, zero.view(), GradientStep::new(3, d)).unwrap();
            assert!(rollout_cost(&mut data, &task, &start, thrice.view()).unwrap() < after, "{d}");
            plans.push(once);
        }
        assert_ne!(plans[0], plans[1], "two ways to differentiate, two plans");
    }

    /// With a skip of 2 over 6 steps the dynamics are MuJoCo's at steps 0, 3 and 5, and on
    /// the straight lines between them elsewhere; the cost's fit is every step's own.
    #[test]
    fn a_skip_linearises_every_skip_plus_one_th_step_and_the_last_and_draws_lines_between() {
        let m = |x: f64| DMatrix::from_element(1, 1, x);
        let fitted = (0..6)
            .map(|t| {
                let own = [0, 3, 5].contains(&t).then(|| (m(10.0 * t as f64), m(-(t as f64))));
                (own, DVector::from_element(1, t as f64), m(100.0 + t as f64))
            })
            .collect();
        let steps = between_linearised(fitted, 2);
        for (t, (a, b, gradient, hessian)) in steps.iter().enumerate() {
            assert!((a[(0, 0)] - 10.0 * t as f64).abs() < 1e-12 && (b[(0, 0)] + t as f64).abs() < 1e-12, "step {t}");
            assert_eq!((gradient[0], hessian[(0, 0)]), (t as f64, 100.0 + t as f64), "step {t}: its own fit");
        }
    }

    /// One iteration on MuJoCo's derivatives, linearised at every `skip + 1`-th step.
    fn skipping(skip: usize) -> GradientStep {
        GradientStep { derivative_skip: skip, ..GradientStep::new(1, Derivatives::Mujoco) }
    }

    /// A batched line search tries its step lengths a round at a time across the
    /// threads and keeps the same rollout as one at a time: the same plan for a batch of
    /// 1, 2 and 6 on 1 and 3 threads, at no less work (a round finishes what it started).
    #[test]
    fn a_batched_line_search_keeps_the_plan_of_one_at_a_time() {
        let model = TaskName::Acrobot.model().unwrap();
        let (task, start) = acrobot_at(&model, 0.3);
        let zero = Array2::zeros((50, 1));
        let run = |threads: usize, batch: usize| {
            let mut sim = crate::Sim::new(&model, threads).unwrap();
            let step = GradientStep { line_search_batch: batch, ..GradientStep::new(2, Derivatives::Mujoco) };
            let plan = refine(&mut sim, &task, &start, zero.view(), step).unwrap();
            (plan, sim.mj_steps())
        };
        let (one_at_a_time, steps) = run(1, 1);
        for threads in [1, 3] {
            for batch in [2, 6] {
                let (plan, batched_steps) = run(threads, batch);
                assert_eq!(plan, one_at_a_time, "a batch of {batch} on {threads} threads");
                assert!(batched_steps >= steps, "a batch of {batch}: {batched_steps} < {steps} mj_steps");
            }
        }
        let (_, all_at_once) = run(3, 6);
        let rollout = 50 * task.frame_skip() as u64;
        assert!(all_at_once > steps, "six tries a round: {all_at_once} mj_steps, one at a time {steps}");
        assert_eq!(all_at_once, run(1, 6).1, "the work does not depend on the threads");
        assert_eq!((all_at_once - steps) % rollout, 0, "whole rollouts more");
    }

    /// A skip saves MuJoCo's derivatives at the steps it skips (the acrobot's 50 steps,
    /// a skip of 4: linearised at 0, 5, ..., 45 and 49, 11 of them), still lowers the
    /// plan's cost, and keeps its bits on any thread count.
    #[test]
    fn a_gradient_step_with_a_derivative_skip_differentiates_less_and_still_lowers_the_cost() {
        let model = TaskName::Acrobot.model().unwrap();
        let (task, start) = acrobot_at(&model, 0.3);
        let mut data = Data::new(&model).unwrap();
        let zero = Array2::zeros((50, 1));
        let before = rollout_cost(&mut data, &task, &start, zero.view()).unwrap();
        let mut sim = crate::Sim::new(&model, 1).unwrap();
        let mut steps_of = |skip: usize| {
            let steps = sim.mj_steps();
            let plan = refine(&mut sim, &task, &start, zero.view(), skipping(skip)).unwrap();
            (plan, sim.mj_steps() - steps)
        };
        let ((every, every_steps), (skipped, skipped_steps)) = (steps_of(0), steps_of(4));
        // a linearisation: per physics step, MuJoCo's 1 + nx + nu and the step itself; the
        // two line searches may try a different number of rollouts
        let linearisation = (task.frame_skip() * (2 + state_len(&model) + model.nu())) as i64;
        let (rollout, saved) = (50 * task.frame_skip() as i64, every_steps as i64 - skipped_steps as i64);
        let tries = (-6..=6).find(|k| saved == (50 - 11) * linearisation + k * rollout);
        assert!(tries.is_some(), "{saved} steps saved: 39 linearisations of {linearisation}, give or take rollouts");
        assert_ne!(every, skipped, "interpolated dynamics, another plan");
        let after = rollout_cost(&mut data, &task, &start, skipped.view()).unwrap();
        assert!(after < 0.99 * before, "a skip of 4: {before} -> {after}");
        let mut three = crate::Sim::new(&model, 3).unwrap();
        let on_three = refine(&mut three, &task, &start, zero.view(), skipping(4)).unwrap();
        assert_eq!(on_three, skipped, "bits on 3 threads");
        // any skip past the horizon linearises the first step and the last, nothing overflows
        let (past, _) = steps_of(49);
        assert_eq!(steps_of(usize::MAX).0, past, "a skip of usize::MAX is one of 49 on 50 steps");
    }

    #[test]
    fn the_linearisation_predicts_where_a_small_change_lands() {
        for task_name in [TaskName::Acrobot, TaskName::DoubleCartpole] {
            let model = task_name.model().unwrap();
            let task = task_name.build(&model).unwrap();
            let mut data = Data::new(&model).unwrap();
            task.reset(&mut data).unwrap();
            data.qpos_mut().iter_mut().enumerate().for_each(|(i, q)| *q += 0.4 + 0.3 * i as f64);
            data.qvel_mut().iter_mut().enumerate().for_each(|(i, v)| *v = 0.5 - 0.4 * i as f64);
            data.forward().unwrap();
            let (state, action) = (data.snapshot(), vec![0.3; model.nu()]);
            let ours = linearise_by_steps(&mut data, &task, &state, &action).unwrap();
            let mujocos = linearise_with_mujoco(&mut data, &task, &state, &action).unwrap();
            let nx = state_len(&model);
            data.restore(&state).unwrap();
            step_task(&mut data, &task, &action).unwrap();
            let next = data.snapshot();
            let dx: Vec<f64> = (0..nx).map(|i| 1e-4 * (1.0 + i as f64).sin()).collect();
            let du: Vec<f64> = (0..model.nu()).map(|j| 1e-4 * (2.0 + j as f64).cos()).collect();
            data.restore(&perturbed(&model, &state, &dx).unwrap()).unwrap();
            let pushed: Vec<f64> = action.iter().zip(&du).map(|(u, d)| u + d).collect();
            step_task(&mut data, &task, &pushed).unwrap();
            let mut moved = vec![0.0; nx];
            difference(&model, &next, &data.snapshot(), &mut moved).unwrap();
            let moved = DVector::from_column_slice(&moved);
            for (how, (a, b)) in [("through the task's step", ours), ("MuJoCo's", mujocos)] {
                let predicted = &a * DVector::from_column_slice(&dx) + &b * DVector::from_column_slice(&du);
                assert!(
                    (&moved - &predicted).norm() < 1e-3 * moved.norm(),
                    "{task_name}, {how}: {moved} vs {predicted}"
                );
                // a wrong column would show: the prediction without B misses by far more
                let without_b = (&moved - &a * DVector::from_column_slice(&dx)).norm();
                assert!(without_b > 1e-2 * moved.norm(), "{task_name}, {how}");
            }
        }
    }

    /// The count in docs/tasks.md (the gradient step): per horizon step, nx + nu + 1
    /// restores for the dynamics through the task's step (one with MuJoCo's, which steps
    /// inside and restores nothing) and 1 + 2 nz + nz (nz - 1) / 2 for a cost that is a
    /// number only (acrobot: 6 + 21, or 1 + 21), one for the nominal rollout and one per
    /// line-search try; a sampling rollout restores once.
    #[test]
    fn the_planners_forwards_are_counted_as_the_readme_counts_them() {
        let model = TaskName::Acrobot.model().unwrap();
        let (task, start) = acrobot_at(&model, 0.3);
        let mut sim = crate::Sim::new(&model, 2).unwrap();
        let config = crate::PlannerConfig { samples: 8, iters: 2, horizon: 20, ..Default::default() };
        let warm = crate::WarmStart::zeros(20, 1);
        let mut noise = crate::SeededNoise::new(0);
        crate::plan(&mut sim, &task, &start, &warm, &config, &mut noise, &mut ()).unwrap();
        assert_eq!(sim.mj_forwards(), 16, "one restore a rollout");
        let with_gradient = crate::PlannerConfig { gradient_iters: 1, ..config };
        crate::plan(&mut sim, &task, &start, &warm, &with_gradient, &mut noise, &mut ()).unwrap();
        let spent = sim.mj_forwards() - 16 - 16;
        let tries = spent - 1 - 20 * (6 + 21);
        assert!((1..=STEP_LENGTHS.len() as u64).contains(&tries), "{spent} forwards: {tries} line-search tries");
        let mujoco = crate::PlannerConfig { derivatives: Derivatives::Mujoco, ..with_gradient };
        let before = sim.mj_forwards();
        crate::plan(&mut sim, &task, &start, &warm, &mujoco, &mut noise, &mut ()).unwrap();
        let tries = sim.mj_forwards() - before - 16 - 1 - 20 * (1 + 21);
        assert!((1..=STEP_LENGTHS.len() as u64).contains(&tries), "MuJoCo's derivatives: {tries} line-search tries");
    }

    /// A task file's cost is residuals: its Gauss-Newton fit has the cost's own gradient
    /// (what differencing the number gives) and a positive semi-definite Hessian, from
    /// one restore and 2 nx partial recomputes (the walker's residuals read positions and
    /// velocities) where differencing the number takes 1 + 2 nz + nz (nz - 1) / 2 restores.
    #[test]
    fn the_gauss_newton_fit_of_a_task_file_has_the_costs_own_gradient() {
        let shipped = crate::Shipped::find("walker-file").unwrap();
        let model = shipped.model().unwrap();
        let task = shipped.file().unwrap().build(&model).unwrap();
        let mut data = Data::new(&model).unwrap();
        task.reset(&mut data).unwrap();
        let action = vec![0.3; model.nu()];
        for _ in 0..10 {
            step_task(&mut data, &task, &action).unwrap();
        }
        let after = data.snapshot();
        let forwards = data.mj_forwards();
        let (g, hessian) =
            fit_residuals(&mut data, &task, &after, &action).unwrap().expect("a task file has residuals");
        assert_eq!(data.mj_forwards() - forwards, 1);
        let (fd, _) = fit_by_differences(&mut data, &task, &after, &action).unwrap();
        assert!(g.norm() > 1e-3, "a cost that moves: {g}");
        assert!((&g - &fd).norm() < 1e-4 * fd.norm(), "Gauss-Newton {g} vs differences {fd}");
        let lowest = hessian.clone().symmetric_eigen().eigenvalues.min();
        assert!(lowest > -1e-9 * hessian.norm(), "positive semi-definite: lowest eigenvalue {lowest}");
        let mut residuals = Residuals::default();
        data.restore(&after).unwrap();
        assert!(task.residuals(&data, &action, &mut residuals));
        assert_eq!(residuals.cost(), task.state_cost(&data, &action), "the residuals make the very cost");
    }

    /// The task inside, saying its residuals read everything: the fit the long way.
    struct ReadingEverything<'a, T>(&'a T);

    impl<T: Task> Task for ReadingEverything<'_, T> {
        fn frame_skip(&self) -> usize {
            self.0.frame_skip()
        }
        fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
            self.0.reset(data)
        }
        fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
            self.0.state_cost(data, action)
        }
        fn residuals<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], out: &mut Residuals) -> bool {
            self.0.residuals(data, action, out)
        }
        fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
            self.0.progress(data)
        }
        fn success_threshold(&self) -> f64 {
            self.0.success_threshold()
        }
    }

    /// go1-walk's cost reads poses only: its fit differences the positions alone and
    /// recomputes only the poses; go1-stand's, the H1's and the walker's read velocities
    /// too (the trunk's, the centre of mass's, the joints'): theirs differences positions
    /// and velocities and recomputes the poses, the centres of mass and the bodies'
    /// velocities. Each is one `mj_forward` where the long way takes 1 + 2 nx, and the
    /// long way's fit bit for bit.
    #[test]
    fn a_fit_that_recomputes_only_what_the_residuals_read_is_the_long_fits_bits_for_one_forward() {
        for (name, reads) in [
            ("go1-walk", ResidualsRead::Poses),
            ("go1-stand", ResidualsRead::Velocities),
            ("h1-balance", ResidualsRead::Velocities),
            ("walker-file", ResidualsRead::Velocities),
        ] {
            let shipped = crate::Shipped::find(name).unwrap();
            let model = shipped.model().unwrap();
            let task = shipped.file().unwrap().build(&model).unwrap();
            assert_eq!(task.residuals_read(), reads, "{name}");
            let mut data = Data::new(&model).unwrap();
            task.reset(&mut data).unwrap();
            let action: Vec<f64> = (0..model.nu()).map(|j| 0.3 * (j as f64).sin()).collect();
            for _ in 0..5 {
                step_task(&mut data, &task, &action).unwrap();
            }
            let after = data.snapshot();
            let forwards = data.mj_forwards();
            let short = fit_residuals(&mut data, &task, &after, &action).unwrap().expect("residuals");
            assert_eq!(data.mj_forwards() - forwards, 1, "{name}");
            let forwards = data.mj_forwards();
            let long =
                fit_residuals(&mut data, &ReadingEverything(&task), &after, &action).unwrap().expect("residuals");
            assert_eq!(data.mj_forwards() - forwards, 1 + 2 * state_len(&model) as u64, "{name}");
            assert!(short.0.norm() > 1e-3, "{name}: a cost that moves: {}", short.0);
            assert_eq!(short, long, "{name}: the same fit, bit for bit");
        }
    }

    #[test]
    fn the_cost_fit_is_made_convex_and_left_alone_when_it_is() {
        let saddle = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -2.0]);
        let fixed = convex(saddle);
        assert!((fixed - DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 0.0])).norm() < 1e-12);
        let bowl = DMatrix::from_row_slice(2, 2, &[2.0, 0.5, 0.5, 1.0]);
        assert!((convex(bowl.clone()) - bowl).norm() < 1e-12);
    }
}
