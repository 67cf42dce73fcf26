//! Helpers shared by the integration tests (native and wasm): a test file uses them with
//! `mod common;`.

use rotorlab::database::{BearingRecord, Database, DatabaseMeta, StateRecord};

/// A synthetic coefficient database for the journals `names` on the grid `loads` × `speeds`:
/// stiff-ish, cross-coupled springs k = 3e5 (1 + Ω/40 000) N/m (K_xx = k, K_xy = 0.1 k,
/// K_yx = −0.1 k, K_yy = 1.1 k) with C_xx = 300, C_yy = 320 N s/m, whose stiffness grows with
/// the load at the fourth journal only (× (1 + F/10 N), the paper's loaded-end
/// strengthening); every state converged.
pub fn spring_database(names: Vec<String>, loads: &[f64], speeds: &[f64]) -> Database {
    let mut db = Database::new(DatabaseMeta::new(0, names), loads.to_vec(), speeds.to_vec())
        .expect("database grid");
    for (i, &f) in loads.iter().enumerate() {
        for (j, &s) in speeds.iter().enumerate() {
            let bearings = (0..4)
                .map(|b| {
                    let k = 3e5 * (1.0 + s / 40000.0) * if b == 3 { 1.0 + f / 10.0 } else { 1.0 };
                    let mut v = [0.0; 16];
                    v[..8].copy_from_slice(&[
                        k,
                        0.1 * k,
                        -0.1 * k,
                        1.1 * k,
                        300.0,
                        0.0,
                        0.0,
                        320.0,
                    ]);
                    BearingRecord::from_values(v, true)
                })
                .collect();
            db.set_state(
                i,
                j,
                StateRecord {
                    converged: true,
                    iterations: 1,
                    residual: 0.0,
                    bearings,
                },
            )
            .expect("state");
        }
    }
    db
}
