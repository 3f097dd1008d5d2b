//! Whiplash injury criteria from the model's own unfiltered signals (spec §7): NIC (Boström et al.
//! 1996) and Nkm (Schmitt et al. 2002). Running maxima are updated at every accepted integrator
//! step, so they do not depend on the master's communication step.

/// NIC lever: NIC = 0.2 m · a_rel + v_rel².
pub const NIC_LENGTH: f64 = 0.2;
/// Nkm intercepts (Schmitt et al. 2002): shear force N, flexion and extension moments N·m.
pub const NKM_FORCE: f64 = 845.0;
pub const NKM_MOMENT_FLEXION: f64 = 88.1;
pub const NKM_MOMENT_EXTENSION: f64 = 47.5;

/// NIC at one instant from the relative acceleration and velocity (T1 minus OC, along T1 x).
#[inline]
pub fn nic(a_rel: f64, v_rel: f64) -> f64 {
    NIC_LENGTH * a_rel + v_rel * v_rel
}

/// Running maxima of the criteria.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct InjuryCriteria {
    pub nic_max: f64,
    /// NFA, NFP, NEA, NEP.
    pub nkm: [f64; 4],
}

impl InjuryCriteria {
    /// Starts the maxima from the first sample.
    pub fn start(t: f64, nic_now: f64, upper_fx: f64, upper_my: f64, nic_window_end: f64) -> Self {
        let mut c = InjuryCriteria { nic_max: f64::NEG_INFINITY, nkm: [0.0; 4] };
        c.update(t, nic_now, upper_fx, upper_my, nic_window_end);
        if c.nic_max == f64::NEG_INFINITY {
            c.nic_max = 0.0;
        }
        c
    }

    /// Folds in one sample: NIC while t is inside the window, Nkm into the load case of (Fx, My).
    pub fn update(&mut self, t: f64, nic_now: f64, upper_fx: f64, upper_my: f64, nic_window_end: f64) {
        if t <= nic_window_end {
            self.nic_max = self.nic_max.max(nic_now);
        }
        let (moment_case, intercept) = if upper_my > 0.0 {
            (0, NKM_MOMENT_FLEXION)
        } else if upper_my < 0.0 {
            (2, NKM_MOMENT_EXTENSION)
        } else {
            return;
        };
        let shear_case = if upper_fx > 0.0 {
            0
        } else if upper_fx < 0.0 {
            1
        } else {
            return;
        };
        let value = upper_fx.abs() / NKM_FORCE + upper_my.abs() / intercept;
        let slot = &mut self.nkm[moment_case + shear_case];
        *slot = slot.max(value);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nkm_sorts_samples_into_the_four_load_cases() {
        let mut c = InjuryCriteria::start(0.0, 0.0, 0.0, 0.0, 0.15);
        c.update(0.01, 1.0, 84.5, 8.81, 0.15); // flexion, anterior: 0.1 + 0.1
        c.update(0.02, 2.0, -169.0, 4.75, 0.15); // flexion, posterior: 0.2 + 0.0539
        c.update(0.03, 3.0, 84.5, -4.75, 0.15); // extension, anterior: 0.1 + 0.1
        c.update(0.04, 9.0, -84.5, -9.5, 0.15); // extension, posterior: 0.1 + 0.2
        c.update(0.20, 99.0, -8.45, -0.475, 0.15); // after the NIC window, smaller Nkm
        println!("{c:?}");
        assert!((c.nkm[0] - 0.2).abs() < 1e-12);
        assert!((c.nkm[1] - (0.2 + 4.75 / 88.1)).abs() < 1e-12);
        assert!((c.nkm[2] - 0.2).abs() < 1e-12);
        assert!((c.nkm[3] - 0.3).abs() < 1e-12);
        assert_eq!(c.nic_max, 9.0);
        assert!((nic(10.0, 2.0) - 6.0).abs() < 1e-15);
    }
}
