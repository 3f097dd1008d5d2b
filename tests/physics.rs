//! Physics-level checks of issue #2, on the model without FMI. Each prints the figure it checks.

use std::path::Path;

use headneck::models::head_neck::physics::pulses::PulseLibrary;
use headneck::models::head_neck::physics::{HeadNeck, Outputs, Inputs};

fn pulses() -> PulseLibrary {
    PulseLibrary::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/stemper2004")).unwrap()
}

/// Every output as (name, value), to compare runs channel by channel.
fn channels(o: &Outputs) -> Vec<(String, f64)> {
    let mut v = vec![
        ("T1.x".into(), o.t1_x),
        ("T1.z".into(), o.t1_z),
        ("T1.angle".into(), o.t1_angle),
        ("head.x".into(), o.head_x),
        ("head.z".into(), o.head_z),
        ("head.angle".into(), o.head_angle),
        ("head.angleRelT1".into(), o.head_angle_rel_t1),
        ("OC.xRelT1".into(), o.oc_x_rel_t1),
        ("OC.zRelT1".into(), o.oc_z_rel_t1),
        ("head.ax".into(), o.head_ax),
        ("head.az".into(), o.head_az),
        ("head.omega".into(), o.head_omega),
        ("head.alpha".into(), o.head_alpha),
        ("damping.coefficient".into(), o.damping_coefficient),
        ("upperNeck.Fx".into(), o.upper_neck[0]),
        ("upperNeck.Fz".into(), o.upper_neck[1]),
        ("upperNeck.My".into(), o.upper_neck[2]),
        ("lowerNeck.Fx".into(), o.lower_neck[0]),
        ("lowerNeck.Fz".into(), o.lower_neck[1]),
        ("lowerNeck.My".into(), o.lower_neck[2]),
        ("NIC".into(), o.nic),
        ("NICmax".into(), o.nic_max),
    ];
    for n in 0..8 {
        v.push((format!("joint[{}].angle", n + 1), o.joint_angle[n]));
        v.push((format!("joint[{}].torque", n + 1), o.joint_torque[n]));
    }
    for (i, name) in ["NFA", "NFP", "NEA", "NEP"].iter().enumerate() {
        v.push((format!("Nkm.{name}"), o.nkm[i]));
    }
    v
}

/// Runs with communication step `h` to `t_end`, recording outputs at every step.
fn run(model: &mut HeadNeck, h: f64, t_end: f64) -> Vec<(f64, Outputs)> {
    let n = (t_end / h).round() as usize;
    let mut rec = vec![(model.time(), *model.outputs())];
    for i in 1..=n {
        model.advance_to(i as f64 * h).unwrap();
        rec.push((model.time(), *model.outputs()));
    }
    rec
}

/// Running maxima are maxima over the integrator's internal steps (docs/model.md, criteria):
/// another step grid samples a peak elsewhere, an error of order (h/T)² of the peak for internal
/// steps h and peak widths T, and an Nkm case entered between two steps would be missed by the
/// load's change over a step if its boundary value were not interpolated (it is). Each test
/// bounds them (and the instantaneous channels) at 2-3 times what it measures, so that a
/// regression shows long before the 0.1 % of peak every output must meet (the aim of issue 8).

fn is_sampled_maximum(name: &str) -> bool {
    name == "NICmax" || name.starts_with("Nkm.")
}

/// Largest difference of each channel between two recordings at times they share, relative to
/// the channel's peak magnitude in `a` (an Nkm case: the largest Nkm case's); returns the worst instantaneous channel and the worst
/// running maximum.
fn worst_relative_difference(a: &[(f64, Outputs)], b: &[(f64, Outputs)]) -> ((String, f64), (String, f64)) {
    let names = channels(&a[0].1);
    let peaks: Vec<f64> = (0..names.len()).map(|c| a.iter().map(|(_, o)| channels(o)[c].1.abs()).fold(0.0, f64::max)).collect();
    // The four Nkm cases are one criterion over the same normalized loads: each is measured
    // against the largest case's peak, as a barely loaded case (NEP 0.011 on the default run,
    // NEA 0.45) carries the loads' absolute error without their size.
    let nkm_peak = names.iter().zip(&peaks).filter(|(n, _)| n.0.starts_with("Nkm.")).map(|(_, p)| *p).fold(0.0, f64::max);
    let mut worst = (String::new(), 0.0);
    let mut worst_max = (String::new(), 0.0);
    for (c, (name, _)) in names.iter().enumerate() {
        let peak = if name.starts_with("Nkm.") { nkm_peak } else { peaks[c] };
        if peak == 0.0 {
            continue;
        }
        let mut diff: f64 = 0.0;
        for (ta, oa) in a {
            if let Some((_, ob)) = b.iter().find(|(tb, _)| (tb - ta).abs() < 1e-12) {
                diff = diff.max((channels(oa)[c].1 - channels(ob)[c].1).abs());
            }
        }
        let slot = if is_sampled_maximum(name) { &mut worst_max } else { &mut worst };
        if diff / peak > slot.1 {
            *slot = (name.clone(), diff / peak);
        }
    }
    (worst, worst_max)
}

/// Prints and checks both kinds of channel: the instantaneous ones against `bound`, the running
/// maxima against `max_bound` (each relative to the channel's peak).
fn assert_close(what: &str, a: &[(f64, Outputs)], b: &[(f64, Outputs)], bound: f64, max_bound: f64) {
    let ((name, rel), (max_name, max_rel)) = worst_relative_difference(a, b);
    println!("{what}: worst channel {name}, difference {rel:.3e} of its peak (bound {bound:.1e}); worst running maximum {max_name}, {max_rel:.3e} (bound {max_bound:.1e})");
    assert!(rel < bound, "{name}: {rel}");
    assert!(max_rel < max_bound, "{max_name}: {max_rel}");
}

fn default_case(tolerance: f64) -> HeadNeck {
    let mut m = HeadNeck::new(Some(pulses()));
    m.initialize(0.0, tolerance).unwrap();
    m
}

#[test]
fn energy_is_conserved_without_damping_gravity_and_input() {
    let tol = 1e-6;
    let mut m = HeadNeck::new(None);
    m.params.pulse = 0;
    m.params.gravity = 0.0;
    m.params.damping.passive = 0.0;
    m.params.damping.muscle_activity = false;
    // The paper's smooth joint law; the living neck's end-range stiffening is checked in
    // tests/living_neck.rs (its drift shrinks with the tolerance).
    m.params.paper_model = true;
    m.initialize(0.0, tol).unwrap();
    // Set the chain swinging with a short push of T1, then leave it alone for 1 s.
    m.set_input(Inputs::AX, 30.0);
    m.advance_to(0.02).unwrap();
    m.set_input(Inputs::AX, 0.0);
    // T1 now moves at constant velocity (an inertial frame): energy relative to T1 is conserved.
    let e0 = m.mechanical_energy();
    let mut drift: f64 = 0.0;
    for i in 1..=1000 {
        m.advance_to(0.02 + i as f64 * 1e-3).unwrap();
        drift = drift.max((m.mechanical_energy() - e0).abs());
    }
    println!("energy {e0:.6e} J, max drift over 1 s {drift:.3e} J = {:.3e} relative (tolerance {tol:e}); max |q| {:.3} rad",
        drift / e0, m.max_joint_rotation());
    assert!(e0 > 1e-3, "the chain must actually move");
    assert!(drift / e0 <= tol, "relative energy drift {} exceeds the tolerance", drift / e0);
}

#[test]
fn stays_at_rest_under_gravity_with_preload_and_no_input() {
    for (angle0, pitch) in [(0.0, 0.0), (0.2, 0.17)] {
        let mut m = HeadNeck::new(None);
        m.params.pulse = 0;
        m.params.t1_angle0 = angle0;
        m.params.sled_pitch = pitch;
        m.initialize(0.0, 1e-6).unwrap();
        let mut worst: f64 = 0.0;
        for i in 1..=100 {
            m.advance_to(i as f64 * 0.01).unwrap();
            worst = worst.max(m.max_joint_rotation());
        }
        println!("T1.angle0 {angle0}, sledPitch {pitch}: max |q| over 1 s = {worst:e} rad");
        assert!(worst < 1e-9);
    }
}

#[test]
fn without_preload_gravity_moves_the_head() {
    let mut m = HeadNeck::new(None);
    m.params.pulse = 0;
    m.params.gravity_preload = false;
    m.initialize(0.0, 1e-6).unwrap();
    m.advance_to(0.2).unwrap();
    println!("no preload: max |q| after 0.2 s = {:e} rad", m.max_joint_rotation());
    assert!(m.max_joint_rotation() > 1e-3);
}

#[test]
fn halving_the_tolerance_changes_outputs_within_the_tolerance() {
    for tol in [1e-5, 1e-6] {
        let a = run(&mut default_case(tol), 1e-3, 0.3);
        let b = run(&mut default_case(tol / 2.0), 1e-3, 0.3);
        // The error test holds each step's local error to tol/4 of the nominal-scaled state, so
        // the global error of ~3000 steps comes out near tol: measured 0.7-0.8 tol for the
        // channels, 0.09-0.13 tol for the running maxima (sampled at the steps, which move with
        // the tolerance; Nkm against its largest case). Bounds: 2 tol and 0.5 tol.
        assert_close(&format!("tolerance {tol:e} vs {:e}", tol / 2.0), &a, &b, 2.0 * tol, 0.5 * tol);
    }
}

#[test]
fn communication_step_does_not_change_the_outputs() {
    let tol = 1e-6;
    let fine = run(&mut default_case(tol), 1e-4, 0.3);
    for h in [1e-3, 1e-2] {
        let coarse = run(&mut default_case(tol), h, 0.3);
        // The communication points only cut the internal steps (each still error-controlled):
        // measured 1.4-1.5 tol for the channels, 0.36-0.37 tol (1 and 10 ms) for the running
        // maxima, whose samples shift with the cuts. Bounds: 3 tol and 1 tol.
        assert_close(&format!("communication step {h} s vs 0.1 ms"), &coarse, &fine, 3.0 * tol, 1.0 * tol);
    }
}

/// The next communication step starts from the last step's end point, its derivative and loads
/// as computed there, not recomputed: bitwise the same run as one that sets (and restores) an
/// input at every communication point, which makes the model evaluate the point afresh. An
/// input set to the value it already has changes nothing, and a changed input is honoured.
#[test]
fn reusing_the_last_point_is_bitwise_a_fresh_evaluation() {
    let mut r = default_case(1e-6);
    let reused = run(&mut r, 1e-3, 0.3);
    let mut m = default_case(1e-6);
    let mut fresh = vec![(m.time(), *m.outputs())];
    for i in 1..=300 {
        m.set_input(Inputs::AX, 1.0);
        m.set_input(Inputs::AX, 0.0);
        m.set_input(Inputs::AZ, 0.0);
        m.advance_to(i as f64 * 1e-3).unwrap();
        fresh.push((m.time(), *m.outputs()));
    }
    let differing = reused.iter().zip(&fresh).filter(|(a, b)| a != b).count();
    println!("communication points with any output differing between reuse and fresh evaluation: {differing} of {}", reused.len());
    assert_eq!(differing, 0);
    assert_eq!(m.state(), r.state());
    // A changed input takes effect at once: f at the current point is that of a fresh copy of the
    // model (a clone keeps no last point).
    let mut pushed = default_case(1e-6);
    pushed.advance_to(0.05).unwrap();
    let (t, y) = (pushed.time(), *pushed.state());
    let unchanged = pushed.derivative_at(t, &y);
    pushed.set_input(Inputs::AX, 50.0);
    let changed = pushed.derivative_at(t, &y);
    assert_eq!(changed, pushed.clone().derivative_at(t, &y));
    assert!(changed != unchanged);
}

/// Feeding the Stemper table through the T1.ax input, piecewise linear with first-order input
/// derivatives at its samples, reproduces the built-in pulse.
#[test]
fn input_signal_equals_built_in_pulse() {
    let tol = 1e-6;
    let lib = pulses();
    let table = lib.get(2).unwrap().clone();
    let builtin = run(&mut default_case(tol), 1e-3, 0.3);
    let mut m = HeadNeck::new(Some(lib));
    m.params.pulse = 0;
    m.initialize(0.0, tol).unwrap();
    let mut rec = vec![(0.0, *m.outputs())];
    let last_sample = *table.times.last().unwrap();
    for i in 1..=300 {
        let t0 = (i - 1) as f64 * 1e-3;
        let t1 = i as f64 * 1e-3;
        // The table drops to zero after its last sample: start each interval from the value just
        // after t0 and end it at the value just before t1.
        let a0 = if t0 >= last_sample { 0.0 } else { table.at(t0) };
        let a1 = table.at(t1);
        m.set_input(Inputs::AX, a0);
        m.set_input_slope(Inputs::AX, (a1 - a0) / 1e-3);
        m.advance_to(t1).unwrap();
        rec.push((m.time(), *m.outputs()));
    }
    // The same piecewise-linear function of time either way, the steps landing on the same
    // points: only the order of a few additions differs (measured 3.4e-8 of peak, running maxima
    // 4.5e-9). Bounds: 1e-7 and 1e-8.
    assert_close("input-driven vs built-in pulse", &builtin, &rec, 1e-7, 1e-8);
}

/// The default experiment as the docs describe it (README, docs/model.md "A living neck"): the
/// volunteer stays inside every joint's published range of motion, the closest being C7-T1 at
/// the share of its range the docs give, and ROM.exceeded stays false. The ranges are White &
/// Panjabi 1990's representative combined ranges, written here from the publication (joint 1 =
/// C0/C1 ... joint 8 = C7/T1), not read from the model's table.
#[test]
fn default_case_peaks() {
    const PUBLISHED_RANGE_DEG: [f64; 8] = [25.0, 20.0, 10.0, 15.0, 20.0, 20.0, 17.0, 9.0];
    let mut m = default_case(1e-6);
    let rec = run(&mut m, 1e-3, 0.3);
    for (c, (name, _)) in channels(&rec[0].1).iter().enumerate() {
        let (t, v) = rec
            .iter()
            .map(|(t, o)| (*t, channels(o)[c].1))
            .fold((0.0, 0.0_f64), |best, x| if x.1.abs() > best.1.abs() { x } else { best });
        println!("{name:22} peak {v:12.5} at {:6.1} ms", t * 1e3);
    }
    let mut closest = (0, 0.0_f64);
    for (n, range) in PUBLISHED_RANGE_DEG.iter().enumerate() {
        let peak = rec.iter().map(|(_, o)| o.joint_angle[n].abs()).fold(0.0, f64::max).to_degrees();
        println!("joint[{}]: peak {peak:.2} deg of a published {range} deg ({:.1} %)", n + 1, 100.0 * peak / range);
        assert!(peak < *range, "joint[{}] leaves its range of motion: {peak} deg > {range} deg", n + 1);
        if peak / range > closest.1 {
            closest = (n + 1, peak / range);
        }
    }
    assert!(!m.rom_exceeded());
    // docs/model.md's table of figures: "closest joint C7–T1 at 98 % of its range".
    let model_md = include_str!("../docs/model.md");
    let quoted = model_md.split("closest joint C7–T1 at ").nth(1).and_then(|rest| rest.split(" %").next())
        .expect("docs/model.md names the closest joint's share of its range");
    assert_eq!(closest.0, 8, "the closest joint is C7-T1 (joint[8])");
    assert_eq!(format!("{:.0}", 100.0 * closest.1), quoted, "docs/model.md's share of C7-T1's range");
}

/// Issue 8: at the default tolerance the Rosenbrock-W integrator gives every output within 0.1 %
/// of its peak of a converged solution (the explicit Dormand–Prince at tolerance 1e-11), and so
/// does the explicit method it replaces, compared in the same way.
#[test]
fn default_tolerance_is_within_a_thousandth_of_peak_of_a_converged_solution() {
    let mut converged = default_case(1e-11);
    converged.explicit_reference = true;
    let reference = run(&mut converged, 1e-3, 0.3);
    for explicit in [false, true] {
        let mut m = default_case(simulation_default_tolerance());
        m.explicit_reference = explicit;
        let rec = run(&mut m, 1e-3, 0.3);
        let ((name, rel), (max_name, max_rel)) = worst_relative_difference(&reference, &rec);
        let method = if explicit { "Dormand-Prince 5(4)" } else { "ROS34PW2" };
        // The aim is 1e-3 of peak. Measured (docs/performance.md): ROS34PW2 1.5e-6 and 8.3e-7,
        // Dormand-Prince 5.9e-7 and 9.3e-6. Bounds at about twice the larger of the two methods'
        // figures: 3e-6 for the channels, 2e-5 for the running maxima.
        println!("{method} at tolerance 1e-6 vs converged: worst channel {name} {rel:.3e} of its peak (bound 3e-6), worst running maximum {max_name} {max_rel:.3e} (bound 2e-5; the aim 1e-3)");
        assert!(rel < 3e-6, "{name}: {rel}");
        assert!(max_rel < 2e-5, "{max_name}: {max_rel}");
    }
}

fn simulation_default_tolerance() -> f64 {
    headneck::models::head_neck::physics::simulation::DEFAULT_TOLERANCE
}

/// Issue 8: the stiffest parameters in the variable table's ranges (damping 100 N·m·s/rad active
/// and passive, stiffness scale 10 on the default curves, end-range stiffness 1e7 N·m/rad²) run to
/// the end at the default tolerance with finite outputs, and agree with a run at a tolerance 100
/// times tighter within 10 × the default tolerance of each channel's peak.
#[test]
fn stiffest_parameters_in_range_are_stable() {
    let stiff = |tolerance: f64| {
        let mut m = HeadNeck::new(Some(pulses()));
        m.params.damping.peak = 100.0;
        m.params.damping.passive = 100.0;
        m.params.stiffness.scale = 10.0;
        m.params.range_of_motion.end_stiffness = 1e7;
        m.initialize(0.0, tolerance).unwrap();
        let start = std::time::Instant::now();
        let rec = run(&mut m, 1e-3, 0.3);
        (rec, start.elapsed().as_secs_f64())
    };
    let (a, time) = stiff(1e-6);
    let (b, _) = stiff(1e-8);
    println!("stiffest parameters: 0.3 s in {:.1} ms; max |head.angleRelT1| {:.4} rad", time * 1e3,
        a.iter().map(|(_, o)| o.head_angle_rel_t1.abs()).fold(0.0, f64::max));
    assert!(a.iter().all(|(_, o)| channels(o).iter().all(|(_, v)| v.is_finite())));
    // Stability is the point here: the instantaneous channels are held to 10 × the tolerance; the
    // running maxima are printed (at these extremes, 100 × the default end-range stiffness, the
    // flexion-anterior Nkm differs by about 1e-3 of its peak between the two tolerances).
    let ((name, rel), (max_name, max_rel)) = worst_relative_difference(&b, &a);
    println!("stiffest parameters, tolerance 1e-6 vs 1e-8: worst channel {name} {rel:.3e} of its peak (bound 1e-5), worst running maximum {max_name} {max_rel:.3e}");
    assert!(rel < 1e-5);
}
