//! Binary encoding and decoding of a [`Database`] (format version 1, `docs/database-format.md`).
//!
//! Little-endian throughout. Layout: a 76-byte fixed header (magic, version, total length,
//! fingerprint, λ, shard, counts, payload length), the variable header (description, bearing
//! names, both axes, the field table), zero padding to an 8-byte boundary, the payload of
//! per-state and per-bearing arrays located by the field table, and a CRC32 (IEEE, as
//! `crc32fast`) of every preceding byte.
//!
//! The decoder checks, in this order, so that each corruption class has its own error:
//! magic ([`DbError::BadMagic`]), version ([`DbError::UnsupportedVersion`]), declared total
//! length against the buffer ([`DbError::Truncated`], [`DbError::TrailingBytes`]), the CRC
//! ([`DbError::ChecksumMismatch`]); only then the structure ([`DbError::Malformed`],
//! [`DbError::BadCounts`], [`DbError::BadFieldTable`]), the axes
//! ([`DbError::NonMonotonicAxis`] …) and the converged entries ([`DbError::NonFinite`]).
//! It never panics and never allocates more than the buffer's size justifies.

use super::{
    check_finite, validate_axis, Axis, BearingRecord, Database, DatabaseMeta, DbError, Shard,
    StateRecord, BEARING_SCALARS, N_BEARING_SCALARS,
};

/// The eight magic bytes `89 52 4C 44 42 0D 0A 1A` ("\x89RLDB\r\n\x1a", PNG-style: a
/// non-ASCII first byte, and CR LF / ^Z to catch text-mode mangling).
pub const MAGIC: [u8; 8] = *b"\x89RLDB\r\n\x1a";

/// The format version this build writes and reads.
pub const FORMAT_VERSION: u32 = 1;

/// Size of the fixed header.
const FIXED_HEADER: usize = 76;

/// Largest field-table length a reader accepts (version 1 writes 20; later versions may add
/// optional fields, which this reader skips).
const MAX_FIELDS: usize = 1024;

/// Element type of a field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum FieldDtype {
    /// `u8` (code 1): flags, 0 or 1.
    U8,
    /// `u32` little-endian (code 2).
    U32,
    /// IEEE-754 binary64 little-endian (code 3).
    F64,
}

impl FieldDtype {
    /// The code stored in the field table.
    pub fn code(self) -> u8 {
        match self {
            FieldDtype::U8 => 1,
            FieldDtype::U32 => 2,
            FieldDtype::F64 => 3,
        }
    }

    /// Bytes per element.
    pub fn size(self) -> u64 {
        match self {
            FieldDtype::U8 => 1,
            FieldDtype::U32 => 4,
            FieldDtype::F64 => 8,
        }
    }

    fn from_code(code: u8) -> Option<FieldDtype> {
        match code {
            1 => Some(FieldDtype::U8),
            2 => Some(FieldDtype::U32),
            3 => Some(FieldDtype::F64),
            _ => None,
        }
    }
}

/// What a field's elements are indexed by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum FieldScope {
    /// One element per stored state record (code 0), in record order.
    State,
    /// One element per (record, bearing) (code 1): element `r · n_bearings + b`.
    Bearing,
}

impl FieldScope {
    /// The code stored in the field table.
    pub fn code(self) -> u8 {
        match self {
            FieldScope::State => 0,
            FieldScope::Bearing => 1,
        }
    }

    fn from_code(code: u8) -> Option<FieldScope> {
        match code {
            0 => Some(FieldScope::State),
            1 => Some(FieldScope::Bearing),
            _ => None,
        }
    }
}

/// One field-table entry: element `e` of the field lies at payload byte `offset + e · stride`.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct FieldDesc {
    /// Field name (ASCII), e.g. `k_xy`.
    pub name: String,
    /// Unit (ASCII), e.g. `N/m`; `1` for dimensionless.
    pub unit: String,
    /// Element type.
    pub dtype: FieldDtype,
    /// Indexing.
    pub scope: FieldScope,
    /// Byte offset of element 0 from the start of the payload.
    pub offset: u64,
    /// Bytes between consecutive elements (≥ element size).
    pub stride: u32,
}

/// The fields a version-1 reader requires: (name, unit, dtype, scope).
fn required_fields() -> Vec<(&'static str, &'static str, FieldDtype, FieldScope)> {
    let mut v = vec![("residual", "1", FieldDtype::F64, FieldScope::State)];
    for (name, unit) in BEARING_SCALARS {
        v.push((name, unit, FieldDtype::F64, FieldScope::Bearing));
    }
    v.push(("iterations", "1", FieldDtype::U32, FieldScope::State));
    v.push(("state_converged", "1", FieldDtype::U8, FieldScope::State));
    v.push(("converged", "1", FieldDtype::U8, FieldScope::Bearing));
    v
}

// Positions in `required_fields()`.
const F_RESIDUAL: usize = 0;
const F_SCALAR0: usize = 1;
const F_ITERATIONS: usize = 1 + N_BEARING_SCALARS;
const F_STATE_CONVERGED: usize = F_ITERATIONS + 1;
const F_CONVERGED: usize = F_ITERATIONS + 2;

fn align8(n: usize) -> usize {
    n.div_ceil(8) * 8
}

impl Database {
    /// The field table [`Database::to_bytes`] writes: column-major (one contiguous array per
    /// field), f64 arrays first so that every f64 array is 8-byte aligned in the file.
    pub fn field_table(&self) -> Vec<FieldDesc> {
        let n_records = self.n_cells() as u64;
        let n_entries = n_records * self.n_bearings() as u64;
        let mut offset = 0u64;
        required_fields()
            .into_iter()
            .map(|(name, unit, dtype, scope)| {
                let n = match scope {
                    FieldScope::State => n_records,
                    FieldScope::Bearing => n_entries,
                };
                let desc = FieldDesc {
                    name: name.to_string(),
                    unit: unit.to_string(),
                    dtype,
                    scope,
                    offset,
                    stride: dtype.size() as u32,
                };
                offset += n * dtype.size();
                desc
            })
            .collect()
    }

    /// Encodes the database (format version 1). Bit-exact: `from_bytes(to_bytes(db))`
    /// reproduces every stored value, NaN payloads included.
    pub fn to_bytes(&self) -> Vec<u8> {
        let meta = self.meta();
        let fields = self.field_table();
        let states = self.states_slice();
        let nb = self.n_bearings();

        let mut var = Vec::new();
        var.extend_from_slice(meta.description.as_bytes());
        for name in &meta.bearing_names {
            var.push(name.len() as u8);
            var.extend_from_slice(name.as_bytes());
        }
        for x in self.loads().iter().chain(self.speeds()) {
            var.extend_from_slice(&x.to_le_bytes());
        }
        for f in &fields {
            var.push(f.name.len() as u8);
            var.extend_from_slice(f.name.as_bytes());
            var.push(f.unit.len() as u8);
            var.extend_from_slice(f.unit.as_bytes());
            var.push(f.dtype.code());
            var.push(f.scope.code());
            var.extend_from_slice(&f.offset.to_le_bytes());
            var.extend_from_slice(&f.stride.to_le_bytes());
        }
        let payload_start = align8(FIXED_HEADER + var.len());
        let mut payload = Vec::new();
        for s in states {
            payload.extend_from_slice(&s.residual.to_le_bytes());
        }
        for k in 0..N_BEARING_SCALARS {
            for s in states {
                for r in &s.bearings {
                    payload.extend_from_slice(&r.values()[k].to_le_bytes());
                }
            }
        }
        for s in states {
            payload.extend_from_slice(&s.iterations.to_le_bytes());
        }
        payload.extend(states.iter().map(|s| u8::from(s.converged)));
        payload.extend(
            states
                .iter()
                .flat_map(|s| s.bearings.iter().map(|r| u8::from(r.converged))),
        );
        debug_assert_eq!(
            payload.len() as u64,
            fields
                .last()
                .map_or(0, |f| f.offset + (states.len() * nb) as u64)
        );
        let total = payload_start + payload.len() + 4;

        let mut out = Vec::with_capacity(total);
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(total as u64).to_le_bytes());
        out.extend_from_slice(&meta.fingerprint.to_le_bytes());
        out.extend_from_slice(&meta.lambda.to_le_bytes());
        for v in [
            self.shard().index,
            self.shard().count,
            nb,
            self.n_loads(),
            self.n_speeds(),
            states.len(),
            fields.len(),
            meta.description.len(),
        ] {
            out.extend_from_slice(&(v as u32).to_le_bytes());
        }
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        debug_assert_eq!(out.len(), FIXED_HEADER);
        out.extend_from_slice(&var);
        out.resize(payload_start, 0);
        out.extend_from_slice(&payload);
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        debug_assert_eq!(out.len(), total);
        out
    }

    /// Decodes a database from `bytes` (format version 1); see the module docs for the order
    /// of the checks and `docs/database-format.md` for the layout.
    pub fn from_bytes(bytes: &[u8]) -> Result<Database, DbError> {
        let body = check_envelope(bytes)?;
        decode_body(body)
    }
}

/// Magic, version, total length and CRC. Returns everything before the CRC.
fn check_envelope(bytes: &[u8]) -> Result<&[u8], DbError> {
    let available = bytes.len() as u64;
    let head = &bytes[..bytes.len().min(8)];
    if head != &MAGIC[..head.len()] {
        return Err(DbError::BadMagic {
            found: head.to_vec(),
        });
    }
    if bytes.len() < 20 {
        return Err(DbError::Truncated {
            needed: 20,
            available,
        });
    }
    let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
    if version != FORMAT_VERSION {
        return Err(DbError::UnsupportedVersion {
            found: version,
            supported: FORMAT_VERSION,
        });
    }
    let mut t = [0u8; 8];
    t.copy_from_slice(&bytes[12..20]);
    let total = u64::from_le_bytes(t);
    if available < total {
        return Err(DbError::Truncated {
            needed: total,
            available,
        });
    }
    if available > total {
        return Err(DbError::TrailingBytes {
            extra: available - total,
        });
    }
    if total < (FIXED_HEADER + 4) as u64 {
        return Err(DbError::Malformed {
            offset: 12,
            what: format!("total length {total} shorter than the fixed header"),
        });
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    let stored = u32::from_le_bytes([crc[0], crc[1], crc[2], crc[3]]);
    let computed = crc32fast::hash(body);
    if stored != computed {
        return Err(DbError::ChecksumMismatch { stored, computed });
    }
    Ok(body)
}

/// A bounds-checked little-endian cursor; overruns are [`DbError::Malformed`] (the length and
/// CRC are already verified, so an overrun means inconsistent header counts).
struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: u64, what: &str) -> Result<&'a [u8], DbError> {
        let remaining = (self.buf.len() - self.pos) as u64;
        if n > remaining {
            return Err(DbError::Malformed {
                offset: self.pos as u64,
                what: format!("{what}: {n} bytes needed, {remaining} left"),
            });
        }
        let s = &self.buf[self.pos..self.pos + n as usize];
        self.pos += n as usize;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], DbError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N as u64, what)?);
        Ok(a)
    }

    fn u8(&mut self, what: &str) -> Result<u8, DbError> {
        Ok(self.array::<1>(what)?[0])
    }

    fn u32(&mut self, what: &str) -> Result<u32, DbError> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    fn u64(&mut self, what: &str) -> Result<u64, DbError> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }

    fn f64(&mut self, what: &str) -> Result<f64, DbError> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }

    fn str(&mut self, n: u64, what: &str) -> Result<String, DbError> {
        let offset = self.pos as u64;
        let b = self.take(n, what)?;
        String::from_utf8(b.to_vec()).map_err(|_| DbError::Malformed {
            offset,
            what: format!("{what} is not UTF-8"),
        })
    }

    fn f64s(&mut self, n: u32, what: &str) -> Result<Vec<f64>, DbError> {
        let b = self.take(u64::from(n) * 8, what)?;
        Ok(b.chunks_exact(8)
            .map(|c| {
                let mut a = [0u8; 8];
                a.copy_from_slice(c);
                f64::from_le_bytes(a)
            })
            .collect())
    }
}

/// A resolved field: where its elements are in the payload.
#[derive(Clone, Copy)]
struct Located {
    offset: usize,
    stride: usize,
}

fn decode_body(body: &[u8]) -> Result<Database, DbError> {
    let mut r = Reader { buf: body, pos: 20 };
    let fingerprint = r.u64("fingerprint")?;
    let lambda = r.f64("lambda")?;
    let shard_index = r.u32("shard index")? as usize;
    let shard_count = r.u32("shard count")? as usize;
    let n_bearings = r.u32("bearing count")?;
    let n_loads = r.u32("load count")?;
    let n_speeds = r.u32("speed count")?;
    let n_records = r.u32("record count")?;
    let n_fields = r.u32("field count")?;
    let description_len = r.u32("description length")?;
    let payload_len = r.u64("payload length")?;

    let bad_counts = |what: String| Err(DbError::BadCounts { what });
    let shard = Shard::new(shard_index, shard_count)?;
    if n_bearings == 0 {
        return bad_counts("no bearings".into());
    }
    if n_loads == 0 {
        return Err(DbError::EmptyAxis { axis: Axis::Load });
    }
    if n_speeds == 0 {
        return Err(DbError::EmptyAxis { axis: Axis::Speed });
    }
    shard.check_grid(n_speeds as usize)?;
    let expected_records = (n_loads as u64) * shard.n_columns(n_speeds as usize) as u64;
    if u64::from(n_records) != expected_records {
        return bad_counts(format!(
            "{n_records} records, but shard {shard} of {n_loads} loads × {n_speeds} speeds holds {expected_records}"
        ));
    }
    // Limits before anything is allocated (docs/limits.md).
    super::check_dimensions(
        n_loads.into(),
        n_speeds.into(),
        n_records.into(),
        n_bearings.into(),
    )?;
    crate::limits::check_count("field count", n_fields.into(), MAX_FIELDS, "")
        .map_err(DbError::TooLarge)?;

    let description = r.str(u64::from(description_len), "description")?;
    let mut bearing_names = Vec::new();
    for b in 0..n_bearings {
        let len = r.u8("bearing name length")?;
        bearing_names.push(r.str(u64::from(len), &format!("bearing name {b}"))?);
    }
    let loads = r.f64s(n_loads, "load axis")?;
    let speeds = r.f64s(n_speeds, "speed axis")?;
    let meta = DatabaseMeta {
        fingerprint,
        lambda,
        bearing_names,
        description,
    };
    meta.validate()?;
    validate_axis(Axis::Load, &loads)?;
    validate_axis(Axis::Speed, &speeds)?;

    let table = read_field_table(&mut r, n_fields)?;
    let pad_start = r.pos;
    let pad = r.take((align8(pad_start) - pad_start) as u64, "padding")?;
    if pad.iter().any(|&b| b != 0) {
        return Err(DbError::Malformed {
            offset: pad_start as u64,
            what: "non-zero padding before the payload".into(),
        });
    }
    let payload = r.take(payload_len, "payload")?;
    if r.pos != body.len() {
        return Err(DbError::Malformed {
            offset: r.pos as u64,
            what: format!(
                "{} unaccounted bytes between payload and checksum",
                body.len() - r.pos
            ),
        });
    }

    let located = locate_required_fields(&table, n_records, n_bearings, payload.len())?;
    let states = decode_states(payload, &located, n_records as usize, n_bearings as usize)?;
    let db = Database::from_parts(meta, loads, speeds, shard, states);
    for (i, j, state) in db.cells() {
        check_finite(state, i, j)?;
    }
    Ok(db)
}

/// The field table: `n_fields` entries (name, unit, type, scope, offset, stride).
fn read_field_table(r: &mut Reader, n_fields: u32) -> Result<Vec<FieldDesc>, DbError> {
    let mut table = Vec::new();
    let mut field_names = std::collections::HashSet::new();
    for k in 0..n_fields {
        let what = format!("field table entry {k}");
        let len = r.u8(&what)?;
        let name = r.str(u64::from(len), &what)?;
        let len = r.u8(&what)?;
        let unit = r.str(u64::from(len), &what)?;
        let dtype_code = r.u8(&what)?;
        let scope_code = r.u8(&what)?;
        let offset = r.u64(&what)?;
        let stride = r.u32(&what)?;
        let bad = |reason: String| DbError::BadFieldTable {
            field: name.clone(),
            reason,
        };
        let dtype = FieldDtype::from_code(dtype_code)
            .ok_or_else(|| bad(format!("unknown type code {dtype_code}")))?;
        let scope = FieldScope::from_code(scope_code)
            .ok_or_else(|| bad(format!("unknown scope code {scope_code}")))?;
        if !field_names.insert(name.clone()) {
            return Err(bad("listed twice".into()));
        }
        table.push(FieldDesc {
            name,
            unit,
            dtype,
            scope,
            offset,
            stride,
        });
    }
    Ok(table)
}

/// Where each of [`required_fields`] is in a payload of `payload_len` bytes, checked against
/// the table (type, scope, unit, stride, extent).
fn locate_required_fields(
    table: &[FieldDesc],
    n_records: u32,
    n_bearings: u32,
    payload_len: usize,
) -> Result<Vec<Located>, DbError> {
    // Resolve the required fields against the table.
    let n_entries = u64::from(n_records) * u64::from(n_bearings);
    let mut located = Vec::new();
    for (name, unit, dtype, scope) in required_fields() {
        let bad = |reason: String| DbError::BadFieldTable {
            field: name.to_string(),
            reason,
        };
        let f = table
            .iter()
            .find(|f| f.name == name)
            .ok_or_else(|| bad("required field missing".into()))?;
        if f.dtype != dtype {
            return Err(bad(format!("type {:?}, expected {dtype:?}", f.dtype)));
        }
        if f.scope != scope {
            return Err(bad(format!("scope {:?}, expected {scope:?}", f.scope)));
        }
        if f.unit != unit {
            return Err(bad(format!("unit `{}`, expected `{unit}`", f.unit)));
        }
        if u64::from(f.stride) < dtype.size() {
            return Err(bad(format!("stride {} below the element size", f.stride)));
        }
        let n = match scope {
            FieldScope::State => u64::from(n_records),
            FieldScope::Bearing => n_entries,
        };
        let end = (n - 1)
            .checked_mul(u64::from(f.stride))
            .and_then(|x| x.checked_add(f.offset))
            .and_then(|x| x.checked_add(dtype.size()));
        match end {
            Some(end) if end <= payload_len as u64 => {}
            _ => return Err(bad("elements extend beyond the payload".into())),
        }
        located.push(Located {
            offset: f.offset as usize,
            stride: f.stride as usize,
        });
    }
    Ok(located)
}

/// The `n_records` state records of `nb` bearings each from the located fields.
fn decode_states(
    payload: &[u8],
    located: &[Located],
    n_records: usize,
    nb: usize,
) -> Result<Vec<StateRecord>, DbError> {
    let at = |f: usize, e: usize, size: usize| {
        let o = located[f].offset + e * located[f].stride;
        &payload[o..o + size]
    };
    let f64_at = |f: usize, e: usize| {
        let mut a = [0u8; 8];
        a.copy_from_slice(at(f, e, 8));
        f64::from_le_bytes(a)
    };
    let flag_at = |f: usize, e: usize, cell: usize, b: Option<usize>| -> Result<bool, DbError> {
        match at(f, e, 1)[0] {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(DbError::Malformed {
                offset: (located[f].offset + e * located[f].stride) as u64,
                what: format!(
                    "converged flag {v} (not 0 or 1) in record {cell}{}",
                    b.map_or(String::new(), |b| format!(", bearing {b}"))
                ),
            }),
        }
    };

    let mut states = Vec::with_capacity(n_records);
    for s in 0..n_records {
        let mut bearings = Vec::with_capacity(nb);
        for b in 0..nb {
            let e = s * nb + b;
            let values: [f64; N_BEARING_SCALARS] =
                std::array::from_fn(|k| f64_at(F_SCALAR0 + k, e));
            let converged = flag_at(F_CONVERGED, e, s, Some(b))?;
            bearings.push(BearingRecord::from_values(values, converged));
        }
        let mut it = [0u8; 4];
        it.copy_from_slice(at(F_ITERATIONS, s, 4));
        states.push(StateRecord {
            converged: flag_at(F_STATE_CONVERGED, s, s, None)?,
            iterations: u32::from_le_bytes(it),
            residual: f64_at(F_RESIDUAL, s),
            bearings,
        });
    }
    Ok(states)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> Database {
        let meta = DatabaseMeta::new(0xfeed, vec!["J1".into(), "J2".into(), "J3".into()]);
        let mut db = Database::new(meta, vec![0.0, 15.0], vec![1000.0, 4500.0, 8000.0]).unwrap();
        let mut s = StateRecord::unconverged(3);
        s.converged = true;
        s.iterations = 7;
        s.residual = 3e-11;
        for (b, r) in s.bearings.iter_mut().enumerate() {
            *r = BearingRecord::from_values(std::array::from_fn(|k| (k * 10 + b) as f64), b != 1);
        }
        db.set_state(1, 2, s).unwrap();
        db
    }

    #[test]
    fn layout_is_aligned_and_sized_as_documented() {
        let db = small();
        let bytes = db.to_bytes();
        assert_eq!(&bytes[..8], &MAGIC);
        // f64 arrays: 6 residuals + 16 × 18 entries; u32: 6; u8: 6 + 18.
        let payload = 6 * 8 + 16 * 18 * 8 + 6 * 4 + 6 + 18;
        let fields = db.field_table();
        assert_eq!(fields.len(), 20);
        let last = fields.last().unwrap();
        assert_eq!(last.offset + 18, payload as u64);
        let total = u64::from_le_bytes(bytes[12..20].try_into().unwrap());
        assert_eq!(total, bytes.len() as u64);
        let payload_start = bytes.len() - 4 - payload;
        assert_eq!(payload_start % 8, 0);
        assert!(fields
            .iter()
            .filter(|f| f.dtype == FieldDtype::F64)
            .all(|f| f.offset % 8 == 0));
    }

    #[test]
    fn round_trip_small() {
        let db = small();
        let bytes = db.to_bytes();
        let back = Database::from_bytes(&bytes).unwrap();
        assert_eq!(back.to_bytes(), bytes);
        assert_eq!(back.state(1, 2), db.state(1, 2));
    }
}
