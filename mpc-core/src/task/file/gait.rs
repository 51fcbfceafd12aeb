//! A gait: a phase clock that says, at every time, how high each foot should be. MJPC's
//! quadruped puts its gait in the cost this way (`quadruped.cc`, `StepHeight`): the clock
//! turns `cadence` times a second; a foot swings once a cycle, centred on its own phase,
//! for the share `1 - duty` of the cycle, and its target rises as a cosine bump to
//! `amplitude` over `ground`. While a foot stands, the gait asks nothing of it: a cost
//! term whose target is a gait's height counts only while that foot swings.
//!
//! ```toml
//! [gait.trot]                 # MJPC's trot: FL and HR together, then FR and HL
//! cadence = 2.0               # cycles a second
//! duty = 0.45                 # the share of a cycle a foot stands
//! amplitude = 0.03            # m: the swing's height at its middle, over `ground`
//! ground = 0.023              # m: the foot's height standing (the foot's radius, flat floor)
//! phases = [0.5, 0.0, 0.0, 0.5]   # one per foot, in cycles: the middle of its swing
//!
//! [[cost]]
//! name = "FR foot height - the trot's"
//! residual = { site = "FR", quantity = "position", index = 2 }
//! target = { gait = "trot", quantity = "height", index = 0 }
//! weight = 10
//! ```
//!
//! The clock reads the data's own time, so a rollout sees the gait as it will be: a gait
//! is always previewed, unlike a goal with `preview = false`.

use std::f64::consts::PI;

/// A resolved `[gait.NAME]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Gait {
    /// Its name in the file.
    pub name: String,
    /// Cycles a second, > 0.
    pub cadence: f64,
    /// The share of a cycle a foot stands, in (0, 1]; 1 never swings.
    pub duty: f64,
    /// Height of the swing's middle over `ground`, m, >= 0.
    pub amplitude: f64,
    /// A standing foot's height, m.
    pub ground: f64,
    /// Each foot's phase, in cycles, in [0, 1): when the middle of its swing comes.
    pub phases: Vec<f64>,
}

impl Gait {
    /// How far into its swing foot `foot` is at time `t`, normalised: 0 while it stands,
    /// rising as a cosine to 1 at the middle of its swing (MJPC's `StepHeight`).
    pub fn swing(&self, t: f64, foot: usize) -> f64 {
        if self.duty >= 1.0 {
            return 0.0;
        }
        // the foot's own clock angle in [-pi, pi), 0 at the middle of its swing
        let cycles = self.cadence * t - self.phases[foot] + 0.5;
        let angle = 2.0 * PI * (cycles - cycles.floor()) - PI;
        let value = (angle * 0.5 / (1.0 - self.duty)).clamp(-PI / 2.0, PI / 2.0).cos();
        if value.abs() < 1e-6 {
            0.0
        } else {
            value
        }
    }

    /// Foot `foot`'s target height at time `t`: `ground + amplitude * swing`.
    pub fn height(&self, t: f64, foot: usize) -> f64 {
        self.ground + self.amplitude * self.swing(t, foot)
    }

    /// Whether foot `foot` swings at time `t` (its target above the ground).
    pub fn swings(&self, t: f64, foot: usize) -> bool {
        self.swing(t, foot) != 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn trot() -> Gait {
        Gait {
            name: "trot".into(),
            cadence: 2.0,
            duty: 0.45,
            amplitude: 0.03,
            ground: 0.02,
            phases: vec![0.5, 0.0, 0.0, 0.5],
        }
    }

    #[test]
    fn a_foot_peaks_at_its_phase_and_stands_for_its_duty() {
        let gait = trot();
        // foot 1 (phase 0) peaks at t = 0 and every half second; foot 0 (phase 0.5) a
        // quarter second later
        assert!((gait.height(0.0, 1) - 0.05).abs() < 1e-12);
        assert!((gait.height(0.5, 1) - 0.05).abs() < 1e-12);
        assert!((gait.height(0.25, 0) - 0.05).abs() < 1e-12);
        assert_eq!(gait.height(0.25, 1), 0.02, "foot 1 stands while foot 0 swings");
        // over one cycle, sampled finely, each foot swings 1 - duty of it
        let n = 100_000;
        let swinging = (0..n).filter(|&k| gait.swings(k as f64 * 0.5 / n as f64, 0)).count();
        assert!(((swinging as f64 / n as f64) - 0.55).abs() < 1e-3, "{swinging}");
    }

    #[test]
    fn the_swing_rises_as_a_cosine_and_a_duty_of_one_never_swings() {
        let gait = trot();
        // a swing lasts 0.55 of a 0.5 s cycle; a tenth of a swing past its middle, the bump
        // (-pi/2 to pi/2 over the swing) is at cos(pi / 10)
        let t = 0.1 * 0.55 * 0.5;
        assert!((gait.swing(t, 1) - (PI * 0.1).cos()).abs() < 1e-9);
        let standing = Gait { duty: 1.0, ..trot() };
        assert!((0..50).all(|k| standing.swing(k as f64 * 0.01, 0) == 0.0));
    }
}
