//! Load sweep of the coupled equilibrium on a rig (default: the shipped default rig):
//! `cargo run --release --example eq_scan -- [MODEL.toml] [SPEED_RPM]`.
use rotorlab::equilibrium::{PointOptions, Rig};
use rotorlab::rotor::RotorModel;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = match args.get(1) {
        Some(p) if p != "-" => {
            RotorModel::from_toml_str(&std::fs::read_to_string(p).unwrap()).unwrap()
        }
        _ => RotorModel::default_rig(),
    };
    let speed: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(3000.0);
    let rig = Rig::new(model, None).unwrap();
    let mut films = rig.films(speed).unwrap();
    let opts = PointOptions::default();
    let mut warm = None;
    for step in 0..=6 {
        let f = 5.0 * step as f64;
        let t = std::time::Instant::now();
        match rig.solve(&mut films, f, speed, warm.as_ref(), &opts) {
            Ok(s) => {
                print!(
                    "F={f:5.1} it={:3} r={:.1e} t={:6.1}ms |",
                    s.iterations,
                    s.residual_rel,
                    t.elapsed().as_secs_f64() * 1e3
                );
                for b in &s.bearings {
                    print!(
                        " {} e={:.3} g={:.4}° Mr={:.3} W={:6.2} trK={:.2e} |",
                        b.name,
                        b.eccentricity,
                        b.inclination_rad.to_degrees(),
                        b.m_r,
                        b.force_n[0].hypot(b.force_n[1]),
                        b.k[0][0] + b.k[1][1]
                    );
                }
                println!(
                    " bal={:.1e}",
                    s.balance.iter().fold(0.0f64, |a, v| a.max(v.abs()))
                );
                warm = Some(s);
            }
            Err(e) => println!("F={f}: {e}"),
        }
    }
}
