//! Branch labels (docs/theory.md, "Branch labels"): among the branches that cross 1X, ordered
//! by their first critical speed, the first forward-dominant one (forward fraction ≥ ½ at its
//! crossing) is FW, the first backward-dominant one BW, and the remaining crossing branches
//! are H1, H2, … in order of their first critical speed; branches without a crossing are
//! M1, M2, … in order of rank.

/// The labels of branches given, per branch in order of rank, the speed (rpm) and forward
/// fraction of its first critical speed (`None`: the branch does not cross 1X).
pub fn branch_labels(first_critical: &[Option<(f64, f64)>]) -> Vec<String> {
    let mut crossing: Vec<(usize, f64, f64)> = first_critical
        .iter()
        .enumerate()
        .filter_map(|(b, c)| c.map(|(speed, ff)| (b, speed, ff)))
        .collect();
    crossing.sort_by(|a, b| a.1.total_cmp(&b.1));
    let fw = crossing.iter().find(|c| c.2 >= 0.5).map(|c| c.0);
    let bw = crossing.iter().find(|c| c.2 < 0.5).map(|c| c.0);
    let mut labels = vec![String::new(); first_critical.len()];
    let mut h = 0;
    for &(b, _, _) in &crossing {
        labels[b] = if Some(b) == fw {
            "FW".to_string()
        } else if Some(b) == bw {
            "BW".to_string()
        } else {
            h += 1;
            format!("H{h}")
        };
    }
    let mut m = 0;
    for (b, c) in first_critical.iter().enumerate() {
        if c.is_none() {
            m += 1;
            labels[b] = format!("M{m}");
        }
    }
    labels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_forward_and_backward_crossings_are_fw_and_bw_then_h_by_speed() {
        let l = branch_labels(&[
            Some((5000.0, 0.9)),
            Some((2895.0, 0.1)),
            None,
            Some((2884.0, 0.8)),
            Some((4000.0, 0.2)),
            None,
        ]);
        assert_eq!(l, ["H2", "BW", "M1", "FW", "H1", "M2"]);
    }

    #[test]
    fn without_crossings_every_branch_is_m_by_rank() {
        assert_eq!(branch_labels(&[None, None]), ["M1", "M2"]);
        assert!(branch_labels(&[]).is_empty());
    }

    #[test]
    fn forward_fraction_one_half_counts_as_forward() {
        assert_eq!(
            branch_labels(&[Some((3000.0, 0.5)), Some((3100.0, 0.5))]),
            ["FW", "H1"]
        );
    }
}
