//! Shards of a database build: a shard owns whole speed columns, round-robin, so that a large
//! grid can run as an array job (`--shard i/n`) and be put together with
//! [`merge`](super::merge).
//!
//! Shard `i/n` (0 ≤ i < n ≤ number of speeds) owns every cell (F_a, Ω_j) with
//! `j mod n == i`, i.e. all loads at speeds j = i, i + n, i + 2n, … . Whole load columns stay
//! together so that the builder can warm-start by continuation along the load axis inside a
//! shard; round-robin over speeds balances the cost (low speeds, thin films, are the slow
//! states) between shards.

use super::error::DbError;

/// One shard `index/count` of a database build (0-based index). `0/1` is the whole grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub struct Shard {
    /// 0-based shard index, `index < count`.
    pub index: usize,
    /// Number of shards, ≥ 1.
    pub count: usize,
}

impl Shard {
    /// The whole grid, `0/1`.
    pub const FULL: Shard = Shard { index: 0, count: 1 };

    /// Shard `index/count`; fails unless `count ≥ 1` and `index < count`.
    pub fn new(index: usize, count: usize) -> Result<Shard, DbError> {
        if count == 0 || index >= count {
            return Err(DbError::BadShard {
                spec: format!("{index}/{count}"),
                what: "need 0 ≤ index < count".into(),
            });
        }
        Ok(Shard { index, count })
    }

    /// All `count` shards `0/count … (count−1)/count`.
    pub fn all(count: usize) -> impl Iterator<Item = Shard> {
        (0..count).map(move |index| Shard { index, count })
    }

    /// Whether this is the whole grid (`count == 1`).
    pub fn is_full(&self) -> bool {
        self.count == 1
    }

    /// Whether the shard owns speed column `i_speed`.
    pub fn owns_speed(&self, i_speed: usize) -> bool {
        i_speed % self.count == self.index
    }

    /// Whether the shard owns cell (`i_load`, `i_speed`) (all loads of owned speed columns).
    pub fn owns(&self, _i_load: usize, i_speed: usize) -> bool {
        self.owns_speed(i_speed)
    }

    /// The owned speed columns of an `n_speeds` axis, ascending.
    pub fn speed_columns(&self, n_speeds: usize) -> impl Iterator<Item = usize> {
        (self.index..n_speeds).step_by(self.count)
    }

    /// Number of owned speed columns of an `n_speeds` axis.
    pub fn n_columns(&self, n_speeds: usize) -> usize {
        if self.index >= n_speeds {
            0
        } else {
            (n_speeds - self.index).div_ceil(self.count)
        }
    }

    /// The owned cells `(i_load, i_speed)` in the order a builder should solve them: speed
    /// columns ascending, loads ascending within a column (continuation along the load axis).
    pub fn cells(&self, n_loads: usize, n_speeds: usize) -> Vec<(usize, usize)> {
        self.speed_columns(n_speeds)
            .flat_map(|j| (0..n_loads).map(move |i| (i, j)))
            .collect()
    }

    /// Position of an owned speed column among the owned columns (`None` if not owned).
    pub(crate) fn column_position(&self, i_speed: usize) -> Option<usize> {
        self.owns_speed(i_speed).then(|| i_speed / self.count)
    }

    /// Checks that every shard of this count owns at least one speed column.
    pub(crate) fn check_grid(&self, n_speeds: usize) -> Result<(), DbError> {
        if self.count > n_speeds {
            return Err(DbError::BadShard {
                spec: self.to_string(),
                what: format!("more shards than the {n_speeds} speed columns"),
            });
        }
        Ok(())
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl std::str::FromStr for Shard {
    type Err = DbError;

    /// Parses `i/n` (0-based `i`), e.g. `3/16`.
    fn from_str(s: &str) -> Result<Shard, DbError> {
        let bad = |what: &str| DbError::BadShard {
            spec: s.to_string(),
            what: what.to_string(),
        };
        let (i, n) = s.split_once('/').ok_or_else(|| bad("expected `i/n`"))?;
        let index: usize = i.trim().parse().map_err(|_| bad("index is not a number"))?;
        let count: usize = n.trim().parse().map_err(|_| bad("count is not a number"))?;
        Shard::new(index, count).map_err(|_| bad("need 0 ≤ i < n"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_speed_columns() {
        let n_speeds = 11;
        for count in 1..=n_speeds {
            let mut seen = vec![0usize; n_speeds];
            for shard in Shard::all(count) {
                let cols: Vec<usize> = shard.speed_columns(n_speeds).collect();
                assert_eq!(cols.len(), shard.n_columns(n_speeds));
                for (p, &j) in cols.iter().enumerate() {
                    assert_eq!(shard.column_position(j), Some(p));
                    seen[j] += 1;
                }
            }
            assert!(seen.iter().all(|&s| s == 1), "count {count}: {seen:?}");
        }
    }

    #[test]
    fn cells_are_load_columns_in_order() {
        let s = Shard::new(1, 3).unwrap();
        assert_eq!(s.cells(2, 7), vec![(0, 1), (1, 1), (0, 4), (1, 4)]);
    }

    #[test]
    fn parses_and_prints_i_over_n() {
        let s: Shard = "3/16".parse().unwrap();
        assert_eq!(
            s,
            Shard {
                index: 3,
                count: 16
            }
        );
        assert_eq!(s.to_string(), "3/16");
        for bad in ["3", "16/16", "a/2", "1/0", "-1/4", ""] {
            assert!(
                matches!(bad.parse::<Shard>(), Err(DbError::BadShard { .. })),
                "{bad}"
            );
        }
    }
}
