//! Speed of the physics: the default case (Stemper 2.58 m/s, 0–0.3 s, tolerance 1e-6) timed
//! repeatedly; prints the median wall time per simulation and the internal step count.
//! Run: `cargo run --release --example bench`.

use std::path::Path;
use std::time::Instant;

use headneck::model::pulses::PulseLibrary;
use headneck::model::HeadNeck;

fn main() {
    let pulses = PulseLibrary::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/stemper2004")).unwrap();
    let mut times = Vec::new();
    for _ in 0..31 {
        let mut m = HeadNeck::new(Some(pulses.clone()));
        let start = Instant::now();
        m.initialize(0.0, 1e-6).unwrap();
        for i in 1..=300 {
            m.advance_to(i as f64 * 1e-3).unwrap();
        }
        times.push(start.elapsed().as_secs_f64());
        std::hint::black_box(m.outputs());
    }
    times.sort_by(f64::total_cmp);
    println!(
        "default case, 0.3 s simulated with 1 ms communication steps: median {:.2} ms, min {:.2} ms, max {:.2} ms over {} runs ({:.0}x faster than real time)",
        times[times.len() / 2] * 1e3,
        times[0] * 1e3,
        times[times.len() - 1] * 1e3,
        times.len(),
        0.3 / times[times.len() / 2]
    );
}
