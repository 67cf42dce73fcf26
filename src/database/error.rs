//! Typed errors of the coefficient database: decoding, building, lookup, statistics and
//! shard merging. Every corruption class of a database file has its own variant.

use thiserror::Error;

/// One of the two grid axes of the database.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Axis {
    /// The end load F, N.
    Load,
    /// The rotational speed Ω, rpm.
    Speed,
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Axis::Load => "load",
            Axis::Speed => "speed",
        })
    }
}

/// Errors of the coefficient database.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum DbError {
    // ---- file-level corruption (checked before anything else is parsed) ----
    /// The buffer ends before the length the file declares (or before its fixed preamble).
    #[error("database truncated: {needed} bytes needed, {available} available")]
    Truncated {
        /// Bytes the file needs (the declared total length, or the preamble length).
        needed: u64,
        /// Bytes present.
        available: u64,
    },
    /// The first eight bytes are not the database magic.
    #[error("not a rotorlab coefficient database (bad magic {found:02x?})")]
    BadMagic {
        /// The bytes found where the magic belongs (as many as were present, up to 8).
        found: Vec<u8>,
    },
    /// A format version this decoder does not read.
    #[error("unsupported database format version {found} (this build reads version {supported})")]
    UnsupportedVersion {
        /// Version in the file.
        found: u32,
        /// Version this build reads and writes.
        supported: u32,
    },
    /// The buffer is longer than the total length the file declares.
    #[error("{extra} trailing bytes after the declared end of the database")]
    TrailingBytes {
        /// Bytes beyond the declared total length.
        extra: u64,
    },
    /// The CRC32 at the end of the file does not match its content.
    #[error("database checksum mismatch: stored {stored:#010x}, computed {computed:#010x}")]
    ChecksumMismatch {
        /// CRC32 stored in the last four bytes.
        stored: u32,
        /// CRC32 computed over everything before it.
        computed: u32,
    },

    // ---- structural errors (checksum correct, content inconsistent) ----
    /// A header section does not fit in the file or is inconsistent with its declared sizes.
    #[error("malformed database header at byte {offset}: {what}")]
    Malformed {
        /// Byte offset of the offending item.
        offset: u64,
        /// What is wrong.
        what: String,
    },
    /// A count in the header is zero or inconsistent with the others.
    #[error("bad counts in database: {what}")]
    BadCounts {
        /// What is wrong.
        what: String,
    },
    /// The field table is unusable: a required field is missing, duplicated, of the wrong
    /// type, unit or scope, or points outside the payload.
    #[error("bad field table entry `{field}`: {reason}")]
    BadFieldTable {
        /// The field's name.
        field: String,
        /// What is wrong.
        reason: String,
    },

    // ---- content errors ----
    /// An axis is empty.
    #[error("the {axis} axis is empty")]
    EmptyAxis {
        /// Which axis.
        axis: Axis,
    },
    /// An axis value is NaN or infinite.
    #[error("the {axis} axis has a non-finite value at index {index}")]
    NonFiniteAxis {
        /// Which axis.
        axis: Axis,
        /// Index of the value.
        index: usize,
    },
    /// An axis is not strictly increasing.
    #[error(
        "the {axis} axis is not strictly increasing at index {index}: {previous} then {value}"
    )]
    NonMonotonicAxis {
        /// Which axis.
        axis: Axis,
        /// Index of the first value not greater than its predecessor.
        index: usize,
        /// The predecessor.
        previous: f64,
        /// The value.
        value: f64,
    },
    /// A converged entry holds a NaN or infinite value.
    #[error(
        "non-finite `{field}` in converged cell (load {i_load}, speed {i_speed}){}",
        match bearing { Some(b) => format!(", bearing {b}"), None => String::new() }
    )]
    NonFinite {
        /// The field's name as in the field table (e.g. `k_xy`, `residual`).
        field: String,
        /// Load index of the cell.
        i_load: usize,
        /// Speed index of the cell.
        i_speed: usize,
        /// Bearing index, `None` for a per-state field.
        bearing: Option<usize>,
    },
    /// The weighting coefficient λ of M_r (eq. 6) is not finite and positive.
    #[error(
        "λ for M_r = {} must lie in (0, {}]",
        crate::limits::show(*.0),
        crate::limits::show(crate::limits::MAX_LAMBDA)
    )]
    BadLambda(f64),
    /// A bearing name is empty, too long (> 255 bytes) or repeated, or there are no bearings.
    #[error("bad bearing names: {what}")]
    BadBearingNames {
        /// What is wrong.
        what: String,
    },
    /// The description is longer than the format allows (2^24 bytes).
    #[error("description too long: {len} bytes")]
    DescriptionTooLong {
        /// Its length.
        len: usize,
    },

    /// A converged entry holds a physically impossible value (ε ∉ [0, 1), h_min ≤ 0, …).
    #[error(
        "impossible `{field}` = {} in converged cell (load {i_load}, speed {i_speed}), bearing {bearing}: must be {allowed}",
        crate::limits::show(*.value)
    )]
    Unphysical {
        /// The field's name as in the field table (e.g. `eps`, `h_min`).
        field: String,
        /// The value stored.
        value: f64,
        /// What it must be, in words.
        allowed: &'static str,
        /// Load index of the cell.
        i_load: usize,
        /// Speed index of the cell.
        i_speed: usize,
        /// Bearing index.
        bearing: usize,
    },
    /// A header count beyond the limits of docs/limits.md (checked before allocating).
    #[error("database too large: {0}")]
    TooLarge(crate::limits::LimitError),
    /// The database was built for another rig than the model it is used with.
    #[error(
        "the database was built for another rig (its fingerprint {database:016x}, the model's {model:016x}); \
         build one for this model with `rotorlab build-db --model …`, or pass --ignore-fingerprint if you know they match"
    )]
    WrongRig {
        /// Fingerprint stored in the database.
        database: u64,
        /// Fingerprint of the model.
        model: u64,
    },
    /// The model's journal names are not the database's bearing names.
    #[error("the database's bearings ({database}) are not the model's journals ({model})")]
    BearingNamesDiffer {
        /// The database's names, comma-separated.
        database: String,
        /// The model's journal names, comma-separated.
        model: String,
    },

    // ---- building ----
    /// A cell index outside the grid.
    #[error("cell (load {i_load}, speed {i_speed}) outside the {n_loads}×{n_speeds} grid")]
    CellOutOfRange {
        /// Load index.
        i_load: usize,
        /// Speed index.
        i_speed: usize,
        /// Grid size along load.
        n_loads: usize,
        /// Grid size along speed.
        n_speeds: usize,
    },
    /// A cell that the database's shard does not own.
    #[error("cell (load {i_load}, speed {i_speed}) is not owned by shard {shard}")]
    NotOwned {
        /// Load index.
        i_load: usize,
        /// Speed index.
        i_speed: usize,
        /// The shard, as `index/count`.
        shard: String,
    },
    /// A state record with the wrong number of bearings.
    #[error("state record has {found} bearings, the database has {expected}")]
    BearingCountMismatch {
        /// Bearings in the database.
        expected: usize,
        /// Bearings in the record.
        found: usize,
    },

    // ---- lookup ----
    /// A lookup coordinate is NaN or infinite.
    #[error("non-finite lookup coordinate on the {axis} axis: {value}")]
    NonFiniteQuery {
        /// Which axis.
        axis: Axis,
        /// The value.
        value: f64,
    },
    /// A lookup outside the grid (only [`crate::database::LookupTable::lookup`]; the clamped
    /// lookup clamps instead).
    #[error("{axis} {value} outside the database range [{min}, {max}]")]
    OutOfRange {
        /// Which axis.
        axis: Axis,
        /// The value.
        value: f64,
        /// Smallest grid value.
        min: f64,
        /// Largest grid value.
        max: f64,
    },
    /// A bearing without a single converged entry: nothing to fill from.
    #[error(
        "bearing {bearing} (`{name}`) has no converged entry; the lookup table cannot be filled"
    )]
    NoConvergedEntries {
        /// Bearing index.
        bearing: usize,
        /// Bearing name.
        name: String,
    },
    /// A lookup table was requested for a shard; merge the shards first.
    #[error("database is shard {shard}; merge all shards before building a lookup table")]
    IncompleteDatabase {
        /// The shard, as `index/count`.
        shard: String,
    },

    // ---- statistics ----
    /// λ_RMS is undefined: no converged (state, bearing) pair, or Σ q_r² = 0.
    #[error("λ_RMS undefined: {what}")]
    DegenerateLambda {
        /// Why.
        what: String,
    },

    // ---- shards ----
    /// A shard specification that is not `i/n` with 0 ≤ i < n, or n larger than the speed axis.
    #[error("bad shard `{spec}`: {what}")]
    BadShard {
        /// The specification as given.
        spec: String,
        /// What is wrong.
        what: String,
    },
    /// Shards to merge disagree in something that must be identical.
    #[error("shards disagree in their {what}: shard {first} vs shard {other}")]
    ShardMismatch {
        /// What differs (fingerprint, axes, bearing names, λ, shard count).
        what: String,
        /// Index of the first shard.
        first: usize,
        /// Index of the disagreeing shard.
        other: usize,
    },
    /// The same shard index given twice.
    #[error("shard {index}/{count} given twice")]
    DuplicateShard {
        /// Shard index.
        index: usize,
        /// Shard count.
        count: usize,
    },
    /// A shard index missing from the set to merge.
    #[error("shard {index}/{count} missing")]
    MissingShard {
        /// Shard index.
        index: usize,
        /// Shard count.
        count: usize,
    },
    /// `merge` called with no shard.
    #[error("no shards to merge")]
    NoShards,
}
