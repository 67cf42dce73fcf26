//! The paper's published headline numbers (§2.2, §2.4, §3), quoted for the side-by-side
//! tables of the report. These are the paper's values for its own (unpublished) rig; they
//! are reference text, never used in a computation or a test assertion.

/// M_r(J4) increase over F = 0 → 25 N, range over speeds, % (§3.1, Fig. 8).
pub const M_R_J4_INCREASE_PCT: (f64, f64) = (266.5, 402.2);
/// M_r(J4)/M_r(J1) at 25 N, range over speeds (§3.1).
pub const M_R_RATIO_J4_J1_25N: (f64, f64) = (4.19, 6.02);
/// M_r(J4)/M_r(J3) at 25 N, range over speeds (§3.1).
pub const M_R_RATIO_J4_J3_25N: (f64, f64) = (1.76, 2.33);
/// Percentage change of the non-dimensional stiffness trace T_r(K) of J4 at 3000 rpm (§3.1).
pub const TR_K_J4_PCT: f64 = 4298.0;
/// Percentage change of the damping trace T_r(C) of J4 at 3000 rpm (§3.1).
pub const TR_C_J4_PCT: f64 = 293.6;
/// Percentage change of T_r(K) of J3 at 3000 rpm (§3.1).
pub const TR_K_J3_PCT: f64 = -62.4;
/// Percentage change of T_r(C) of J3 at 3000 rpm (§3.1).
pub const TR_C_J3_PCT: f64 = -36.8;
/// M_r of J4 near which K_xy reverses sign (§3.1).
pub const KXY_SIGN_REVERSAL_M_R: f64 = 0.96;
/// Speed of the paper's Fig. 12 (its first synchronous critical speed), rpm.
pub const FIG12_SPEED_RPM: f64 = 2884.0;
/// T_r(K4) at the lowest and highest load of Fig. 12, N/m.
pub const FIG12_TR_K4: (f64, f64) = (2.66e6, 1.25e8);
/// T_r(K4) growth factor of Fig. 12.
pub const FIG12_TR_K4_FACTOR: f64 = 47.0;
/// Percentage changes of T_r(K1), T_r(K2), T_r(K3) in Fig. 12.
pub const FIG12_TR_K_PCT: [f64; 3] = [-16.1, 15.9, -63.8];
/// T_r(K4)/T_r(K2) at the lowest load and at the highest load; T_r(K4)/T_r(K3) at the
/// highest load (Fig. 12b).
pub const FIG12_RATIOS: (f64, f64, f64) = (0.137, 5.56, 17.82);
/// FW synchronous critical speed, low → high deformation, rpm (§3.2).
pub const FW_RPM: (f64, f64) = (2883.6771, 2883.6665);
/// BW synchronous critical speed, low → high deformation, rpm (§3.2).
pub const BW_RPM: (f64, f64) = (2894.9847, 2894.9960);
/// Relative changes of the FW, BW, H1, H2 critical speeds, % (§3.2).
pub const CRITICAL_CHANGE_PCT: [f64; 4] = [-0.00037, 0.00039, 0.01402, 0.14772];
/// Minimum adjacent-state cMAC of FW and BW (§3.2).
pub const MIN_ADJACENT_CMAC: (f64, f64) = (0.999966, 0.999979);
/// Maximum inter-branch cMAC (§3.2).
pub const MAX_INTER_BRANCH_CMAC: f64 = 0.0885;
/// Additional high-order synchronous intersection in the high-deformation state, rpm.
pub const EXTRA_INTERSECTION_RPM: f64 = 5843.2;
/// H2 participation in the low-deformation state: bearing-stiffness and bearing-location
/// displacement participation, %, and their ratios to FW (§3.2, Fig. 15).
pub const H2_PARTICIPATION_PCT: (f64, f64) = (1.449, 0.0568);
/// H2/FW participation ratios (stiffness, displacement).
pub const H2_OVER_FW_PARTICIPATION: (f64, f64) = (23.6, 22.1);
/// λ_RMS with its 95 % cluster-bootstrap CI (§2.2).
pub const LAMBDA_RMS: (f64, f64, f64) = (2.3545, 2.3486, 2.3603);
/// Converged fraction of the paper's database: 200 304 of 211 001 states (§2.6).
pub const CONVERGED: (usize, usize) = (200_304, 211_001);
/// Largest recovered centreline inclination over the converged database, degrees (§2.6).
pub const MAX_INCLINATION_DEG: f64 = 0.08869;
