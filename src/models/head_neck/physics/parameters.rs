//! The model's parameters (spec §5, §7) with their defaults, and the checks that involve more
//! than one of them. Single-value ranges are declared in the variable table.

use super::head_contact::ContactParameters;
use super::joint_law::{Damping, Stiffness};
use super::range_of_motion::RangeOfMotion;

/// Which built-in pulse drives T1 (spec §8).
pub const PULSE_NONE: i32 = 0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameters {
    pub stiffness: Stiffness,
    pub damping: Damping,
    /// m/s², along −z of the (tilted) sled frame.
    pub gravity: f64,
    /// Nose-up tilt of the sled x axis, rad.
    pub sled_pitch: f64,
    pub gravity_preload: bool,
    /// Initial T1 rotation relative to S, rad, extension +.
    pub t1_angle0: f64,
    /// 0 none, 1 Stemper 1.83 m/s, 2 Stemper 2.58 m/s.
    pub pulse: i32,
    /// End of the NICmax window, s.
    pub nic_window: f64,
    /// A joint rotating further than this (rad, either way) ends the step with a discard.
    pub joint_angle_limit: f64,
    /// κ of the muscle tone that holds the posture (src/models/head_neck/physics/posture.rs); acts with muscle activity.
    pub tone_factor: f64,
    /// Physiological ranges of motion and the end-range stiffening.
    pub range_of_motion: RangeOfMotion,
    /// Each joint's stiffness curve scaled by the inverse of its range of motion (a living-neck
    /// addition: the paper gives every joint the same curve).
    pub level_specific_stiffness: bool,
    /// With level-specific stiffness: the subaxial joints' (C2–C3 … C7–T1) flexion weight over
    /// their extension weight.
    pub subaxial_flexion_factor: f64,
    /// true: exactly the paper's joint law, none of the living-neck additions (tone, end-range).
    pub paper_model: bool,
    /// Where a force on the head acts, and when it counts as contact.
    pub contact: ContactParameters,
}

impl Default for Parameters {
    /// The paper's volunteer (scale 0.75, muscle activity on) on the project's calibrated cadaver
    /// curve and passive damping (docs/validation/calibration.json), the subaxial flexion weight
    /// and the active damping peak calibrated on rear and frontal data together (front 4 of
    /// docs/validation/calibration-muscle.json). Provenance table: docs/model.md.
    fn default() -> Self {
        Parameters {
            stiffness: Stiffness {
                scale: 0.75,
                flexion_a: 0.4245110000616569,
                flexion_b: 11.079880655000535,
                extension_a: 14.904595414726018,
                extension_b: 1.2415682963563963,
            },
            damping: Damping {
                passive: 0.7524480223141776,
                peak: 16.09294195648983,
                t_on: 0.075,
                t_peak: 0.100,
                t_hold: 0.150,
                t_off: 0.250,
                t_impact: 0.0,
                muscle_activity: true,
            },
            gravity: 9.81,
            sled_pitch: 0.0,
            gravity_preload: true,
            t1_angle0: 0.0,
            pulse: 2,
            nic_window: 0.150,
            joint_angle_limit: std::f64::consts::FRAC_PI_2,
            tone_factor: 2.859713173826009,
            range_of_motion: RangeOfMotion::default(),
            level_specific_stiffness: true,
            subaxial_flexion_factor: 1.8553038334773735,
            paper_model: false,
            contact: ContactParameters::default(),
        }
    }
}

impl Parameters {
    /// Checks that combine parameters; each message names the variables involved.
    pub fn check_consistency(&self) -> Result<(), String> {
        let d = &self.damping;
        let phases = [("damping.tOn", d.t_on), ("damping.tPeak", d.t_peak), ("damping.tHold", d.t_hold), ("damping.tOff", d.t_off)];
        for pair in phases.windows(2) {
            let ((a, ta), (b, tb)) = (pair[0], pair[1]);
            if ta > tb {
                return Err(format!("impossible damping timing: {a} = {ta} s is after {b} = {tb} s (need tOn <= tPeak <= tHold <= tOff); set the four times in that order"));
            }
        }
        Ok(())
    }

    /// Whether the muscle tone acts: a living neck (muscle activity on) outside the paper's law.
    pub fn muscle_tone_on(&self) -> bool {
        self.damping.muscle_activity && !self.paper_model && self.tone_factor > 0.0
    }
}
