//! Putting the shards of one build together into the full database.

use super::error::DbError;
use super::table::Database;

/// Merges the `n` shards `0/n … (n−1)/n` of one build into the full database.
///
/// All shards must agree exactly (bit for bit) in rig fingerprint, λ, bearing names, both
/// axes and shard count, and each index must appear once. The merged description is that of
/// shard 0. A single full database (`0/1`) merges to a copy of itself.
pub fn merge(shards: &[Database]) -> Result<Database, DbError> {
    let first = shards.first().ok_or(DbError::NoShards)?;
    let count = first.shard().count;
    let mut by_index: Vec<Option<&Database>> = vec![None; count];
    for (k, db) in shards.iter().enumerate() {
        let mismatch = |what: &str| DbError::ShardMismatch {
            what: what.to_string(),
            first: first.shard().index,
            other: db.shard().index,
        };
        if db.shard().count != count {
            return Err(mismatch("shard count"));
        }
        if db.meta().fingerprint != first.meta().fingerprint {
            return Err(mismatch("rig fingerprint"));
        }
        if db.meta().lambda.to_bits() != first.meta().lambda.to_bits() {
            return Err(mismatch("λ for M_r"));
        }
        if db.meta().bearing_names != first.meta().bearing_names {
            return Err(mismatch("bearing names"));
        }
        if !same_bits(db.loads(), first.loads()) {
            return Err(mismatch("load axis"));
        }
        if !same_bits(db.speeds(), first.speeds()) {
            return Err(mismatch("speed axis"));
        }
        let slot = &mut by_index[db.shard().index];
        if slot.is_some() {
            return Err(DbError::DuplicateShard {
                index: db.shard().index,
                count,
            });
        }
        *slot = Some(&shards[k]);
    }
    if let Some(index) = by_index.iter().position(Option::is_none) {
        return Err(DbError::MissingShard { index, count });
    }
    let mut meta = first.meta().clone();
    if let Some(Some(zero)) = by_index.first() {
        meta.description = zero.meta().description.clone();
    }
    let mut out = Database::new(meta, first.loads().to_vec(), first.speeds().to_vec())?;
    for db in by_index.into_iter().flatten() {
        for (i, j, state) in db.cells() {
            out.set_state(i, j, state.clone())?;
        }
    }
    Ok(out)
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}
