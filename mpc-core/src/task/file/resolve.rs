//! Resolving a quantity of a task file against a model: the one source it names (a
//! sensor, body, site, joint, goal, gait or the control), what it reads of it, the components
//! it keeps; and a target, which must be as long as its residual.

use toml::Spanned;

use crate::engine::{Model, NameKind};
use crate::error::Result;
use crate::task::file::load::{Sources, TaskFile};
use crate::task::file::quantity::{Quantity, Reading};
use crate::task::file::schema::{RawIndex, RawQuantity, RawTarget};

impl TaskFile {
    pub(super) fn quantity(
        &self,
        raw: &Spanned<RawQuantity>,
        key: &str,
        model: &Model,
        sources: &Sources,
    ) -> Result<Quantity> {
        self.quantity_of(raw.get_ref(), raw.span(), key, model, sources)
    }

    fn quantity_of(
        &self,
        q: &RawQuantity,
        span: std::ops::Range<usize>,
        key: &str,
        model: &Model,
        sources: &Sources,
    ) -> Result<Quantity> {
        let given = [
            q.sensor.as_ref().map(|s| ("sensor", s)),
            q.body.as_ref().map(|s| ("body", s)),
            q.site.as_ref().map(|s| ("site", s)),
            q.joint.as_ref().map(|s| ("joint", s)),
            q.goal.as_ref().map(|s| ("goal", s)),
            q.gait.as_ref().map(|s| ("gait", s)),
        ];
        let named: Vec<_> = given.into_iter().flatten().collect();
        let control = q.control.as_ref().is_some_and(|c| *c.get_ref());
        if named.len() + usize::from(control) != 1 {
            return self.error(
                span.clone(),
                key,
                "give exactly one of sensor, body, site, joint, goal, gait or control = true",
            );
        }
        let what = q.quantity.as_ref().map(|s| (s.get_ref().as_str(), s.span()));
        let quantity_key = format!("{key}.quantity");
        let unknown = |what: &str, span, allowed: &str| {
            self.error::<Quantity>(span, &quantity_key, format!("`{what}` is not one of {allowed}"))
        };
        let mut subtree = Vec::new();
        let mut gait = None;
        let (reading, full_len) = if control {
            if let Some((_, span)) = what {
                return self.error(span, &quantity_key, "the control has no quantity to choose");
            }
            (Reading::Control, model.nu())
        } else {
            let (source, name) = named[0];
            let at = |kind| {
                model
                    .find(kind, name.get_ref())
                    .or_else(|e| self.error(name.span(), &format!("{key}.{source}"), e.to_string()))
            };
            match source {
                "sensor" => {
                    at(NameKind::Sensor)?;
                    if let Some((_, span)) = what {
                        return self.error(
                            span,
                            &quantity_key,
                            "a sensor reads what its type says: leave out quantity",
                        );
                    }
                    let sensor = model.sensor(name.get_ref())?;
                    (Reading::Sensor(sensor), sensor.dim)
                }
                "body" => {
                    let b = at(NameKind::Body)?;
                    let allowed = "position, xaxis, yaxis, zaxis, subtree-com, linvel, angvel, subtree-linvel";
                    match what.unwrap_or(("position", span.clone())) {
                        ("position", _) => (Reading::BodyPosition(b), 3),
                        ("xaxis", _) => (Reading::BodyAxis(b, 0), 3),
                        ("yaxis", _) => (Reading::BodyAxis(b, 1), 3),
                        ("zaxis", _) => (Reading::BodyAxis(b, 2), 3),
                        ("subtree-com", _) => (Reading::SubtreeCom(b), 3),
                        ("linvel", _) => (Reading::BodyLinvel(b), 3),
                        ("angvel", _) => (Reading::BodyAngvel(b), 3),
                        ("subtree-linvel", _) => {
                            subtree = subtree_of(model, b);
                            (Reading::SubtreeLinvel(b), 3)
                        }
                        (other, span) => return unknown(other, span, allowed),
                    }
                }
                "site" => {
                    let s = at(NameKind::Site)?;
                    match what.unwrap_or(("position", span.clone())) {
                        ("position", _) => (Reading::SitePosition(s), 3),
                        ("xaxis", _) => (Reading::SiteAxis(s, 0), 3),
                        ("yaxis", _) => (Reading::SiteAxis(s, 1), 3),
                        ("zaxis", _) => (Reading::SiteAxis(s, 2), 3),
                        (other, span) => return unknown(other, span, "position, xaxis, yaxis, zaxis"),
                    }
                }
                "joint" => {
                    at(NameKind::Joint)?;
                    let slots = model.joint_slots(name.get_ref())?;
                    match what.unwrap_or(("position", span.clone())) {
                        ("position", _) => {
                            (Reading::JointPosition { adr: slots.qpos, len: slots.qpos_len }, slots.qpos_len)
                        }
                        ("velocity", _) => {
                            (Reading::JointVelocity { adr: slots.dof, len: slots.dof_len }, slots.dof_len)
                        }
                        (other, span) => return unknown(other, span, "position, velocity"),
                    }
                }
                "gait" => {
                    let Some(found) = sources.gaits.iter().find(|g| &g.name == name.get_ref()) else {
                        let have: Vec<_> = sources.gaits.iter().map(|g| g.name.as_str()).collect();
                        let have = if have.is_empty() { "none".to_string() } else { have.join(", ") };
                        return self.error(
                            name.span(),
                            &format!("{key}.gait"),
                            format!("no gait `{}` in this file (its gaits: {have})", name.get_ref()),
                        );
                    };
                    let feet = found.phases.len();
                    gait = Some(found.clone());
                    match what.unwrap_or(("height", span.clone())) {
                        ("height", _) => (Reading::GaitHeight, feet),
                        (other, span) => return unknown(other, span, "height"),
                    }
                }
                _ => {
                    let Some(g) = sources.goals.iter().position(|g| &g.name == name.get_ref()) else {
                        let have: Vec<_> = sources.goals.iter().map(|g| g.name.as_str()).collect();
                        let have = if have.is_empty() { "none".to_string() } else { have.join(", ") };
                        return self.error(
                            name.span(),
                            &format!("{key}.goal"),
                            format!("no goal `{}` in this file (its goals: {have})", name.get_ref()),
                        );
                    };
                    match what.unwrap_or(("position", span.clone())) {
                        ("position", _) => (Reading::GoalPosition(g), 3),
                        ("heading", _) => (Reading::GoalHeading(g), 3),
                        (other, span) => return unknown(other, span, "position, heading"),
                    }
                }
            }
        };
        let index = match &q.index {
            None => Vec::new(),
            Some(index) => {
                let all = match index.get_ref() {
                    RawIndex::One(i) => vec![*i],
                    RawIndex::Many(v) => v.clone(),
                };
                if all.is_empty() {
                    return self.error(index.span(), &format!("{key}.index"), "an empty index keeps nothing");
                }
                let mut out = Vec::new();
                for i in all {
                    match usize::try_from(i) {
                        Ok(i) if i < full_len => out.push(i),
                        _ => {
                            return self.error(
                                index.span(),
                                &format!("{key}.index"),
                                format!("index {i} is out of range for a quantity of {full_len} values"),
                            )
                        }
                    }
                }
                out
            }
        };
        Ok(Quantity { reading, index, constant: Vec::new(), full_len, subtree, gait })
    }

    pub(super) fn target(
        &self,
        raw: Option<&Spanned<RawTarget>>,
        residual: &Quantity,
        key: &str,
        model: &Model,
        sources: &Sources,
    ) -> Result<Quantity> {
        let Some(raw) = raw else { return Ok(Quantity::constant(vec![0.0; residual.len()])) };
        let target = match raw.get_ref() {
            RawTarget::Numbers(numbers) => Quantity::constant(numbers.clone()),
            RawTarget::Quantity(q) => self.quantity_of(q.as_ref(), raw.span(), key, model, sources)?,
        };
        if target.len() != residual.len() {
            return self.error(
                raw.span(),
                key,
                format!("a target of {} values for a residual of {}", target.len(), residual.len()),
            );
        }
        Ok(target)
    }

    pub(super) fn scalar(
        &self,
        raw: &Spanned<RawQuantity>,
        key: &str,
        model: &Model,
        sources: &Sources,
    ) -> Result<Quantity> {
        let q = self.quantity(raw, key, model, sources)?;
        if q.len() != 1 {
            return self.error(
                raw.span(),
                key,
                format!("a check reads one number, this quantity has {} (choose one with index)", q.len()),
            );
        }
        if matches!(q.reading, Reading::Control) {
            return self.error(raw.span(), key, "a check reads the recorded state, not the control");
        }
        Ok(q)
    }
}

/// Every body of the subtree rooted at `root`, with its mass.
fn subtree_of(model: &Model, root: usize) -> Vec<(usize, f64)> {
    let parents = model.body_parents();
    let masses = model.body_masses();
    (0..parents.len())
        .filter(|&b| {
            let mut at = b;
            loop {
                if at == root {
                    return true;
                }
                if at == 0 {
                    return false;
                }
                at = parents[at];
            }
        })
        .map(|b| (b, masses[b]))
        .collect()
}
