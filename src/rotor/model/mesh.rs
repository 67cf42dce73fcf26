//! The shaft mesh: segments from `shaft.elements` (lengths) or `shaft.stations` (z positions)
//! and the node positions that `z = …` keys resolve against.

use std::ops::Range;

use super::super::error::ModelError;
use super::schema::{Ctx, RawElement, RawShaft, RawStation, S};
use super::validate::{positive, subdivision};
use super::{ShaftSegment, NODE_Z_TOLERANCE};

/// The shaft segments of `shaft.elements` or `shaft.stations` (exactly one is given).
pub(super) fn segments(
    ctx: &mut Ctx,
    shaft: &S<RawShaft>,
    names: &[String],
) -> Result<Vec<ShaftSegment>, ModelError> {
    let shaft_span = shaft.span();
    let shaft = shaft.get_ref();
    match (&shaft.elements, &shaft.stations) {
        (Some(_), Some(st)) => {
            let span = st.first().map_or(shaft_span.clone(), |s| s.span());
            Err(ctx.err(
                "shaft.stations",
                span,
                "give either `shaft.elements` or `shaft.stations`, not both",
            ))
        }
        (None, None) => Err(ctx.err(
            "shaft",
            shaft_span,
            "missing field `elements` (or `stations`)",
        )),
        (Some(els), None) => from_elements(ctx, els, shaft_span, names),
        (None, Some(st)) => from_stations(ctx, st, shaft_span, names),
    }
}

fn from_elements(
    ctx: &mut Ctx,
    els: &[S<RawElement>],
    shaft_span: Range<usize>,
    names: &[String],
) -> Result<Vec<ShaftSegment>, ModelError> {
    let mut segments = Vec::new();
    if els.is_empty() {
        return Err(ctx.err(
            "shaft.elements",
            shaft_span,
            "the shaft needs at least one element",
        ));
    }
    for (i, el) in els.iter().enumerate() {
        let key = |k: &str| format!("shaft.elements[{i}].{k}");
        let el = el.get_ref();
        ctx.record(&key("length"), &el.length);
        ctx.record(&key("od"), &el.od);
        ctx.record(&key("material"), &el.material);
        if let Some(id) = &el.id {
            ctx.record(&key("id"), id);
        } else {
            ctx.record_as(&key("id"), &key("od"), &el.od);
        }
        if let Some(n) = &el.n {
            ctx.record(&key("n"), n);
        }
        segments.push(ShaftSegment {
            length: *el.length.get_ref(),
            od: *el.od.get_ref(),
            id: el.id.as_ref().map_or(0.0, |v| *v.get_ref()),
            material: resolve_material(ctx, names, &key("material"), &el.material)?,
            n: subdivision_of(ctx, &key("n"), &el.n)?,
        });
    }
    Ok(segments)
}

fn from_stations(
    ctx: &mut Ctx,
    st: &[S<RawStation>],
    shaft_span: Range<usize>,
    names: &[String],
) -> Result<Vec<ShaftSegment>, ModelError> {
    let mut segments = Vec::new();
    if st.len() < 2 {
        return Err(ctx.err(
            "shaft.stations",
            shaft_span,
            "the shaft needs at least two stations",
        ));
    }
    let z0 = &st[0].get_ref().z;
    if z0.get_ref().abs() > NODE_Z_TOLERANCE {
        return Err(ctx.err(
            "shaft.stations[0].z",
            z0.span(),
            "the shaft starts at z = 0 (its left end)",
        ));
    }
    for (i, stn) in st.iter().enumerate() {
        let key = |k: &str| format!("shaft.stations[{i}].{k}");
        let s = stn.get_ref();
        if i + 1 == st.len() {
            let extra = [
                ("od", s.od.as_ref().map(|v| v.span())),
                ("id", s.id.as_ref().map(|v| v.span())),
                ("material", s.material.as_ref().map(|v| v.span())),
                ("n", s.n.as_ref().map(|v| v.span())),
            ];
            if let Some((k, Some(span))) = extra.into_iter().find(|(_, sp)| sp.is_some()) {
                return Err(ctx.err(
                    key(k),
                    span,
                    "the last station ends the shaft: it takes only `z`",
                ));
            }
            break;
        }
        let next = st[i + 1].get_ref();
        let length = next.z.get_ref() - s.z.get_ref();
        let seg = format!("shaft.elements[{i}]");
        if length.is_nan() || length <= 0.0 {
            return Err(ctx.err(
                format!("shaft.stations[{}].z", i + 1),
                next.z.span(),
                format!(
                    "stations must be strictly increasing in z ({} after {})",
                    next.z.get_ref(),
                    s.z.get_ref()
                ),
            ));
        }
        let od = s.od.as_ref().ok_or_else(|| {
            ctx.err(
                format!("shaft.stations[{i}]"),
                stn.span(),
                "missing field `od`",
            )
        })?;
        let mat = s.material.as_ref().ok_or_else(|| {
            ctx.err(
                format!("shaft.stations[{i}]"),
                stn.span(),
                "missing field `material`",
            )
        })?;
        ctx.record_as(&format!("{seg}.length"), &key("z"), &s.z);
        ctx.record_as(&format!("{seg}.od"), &key("od"), od);
        match &s.id {
            Some(id) => ctx.record_as(&format!("{seg}.id"), &key("id"), id),
            None => ctx.record_as(&format!("{seg}.id"), &key("od"), od),
        }
        if let Some(n) = &s.n {
            ctx.record_as(&format!("{seg}.n"), &key("n"), n);
        }
        segments.push(ShaftSegment {
            length,
            od: *od.get_ref(),
            id: s.id.as_ref().map_or(0.0, |v| *v.get_ref()),
            material: resolve_material(ctx, names, &key("material"), mat)?,
            n: subdivision_of(ctx, &key("n"), &s.n)?,
        });
    }
    Ok(segments)
}

/// The node z positions of `segments` (m). A non-positive segment length (validated later
/// with the other rules) would only disturb the z look-up, so it is reported here first.
pub(super) fn node_z(ctx: &Ctx, segments: &[ShaftSegment]) -> Result<Vec<f64>, ModelError> {
    for (i, s) in segments.iter().enumerate() {
        positive(&format!("shaft.elements[{i}].length"), s.length).map_err(|e| ctx.locate(e))?;
    }
    // The element limit before meshing (the full check runs again in `validate`).
    crate::rotor::limits::check_elements(segments)?;
    let mut z = Vec::with_capacity(1 + segments.iter().map(|s| s.n).sum::<usize>());
    let mut z0 = 0.0;
    z.push(0.0);
    for s in segments {
        for k in 1..=s.n {
            z.push(z0 + s.length * k as f64 / s.n as f64);
        }
        z0 += s.length;
    }
    Ok(z)
}

/// The index of material `m` among `names`.
pub(super) fn resolve_material(
    ctx: &Ctx,
    names: &[String],
    key: &str,
    m: &S<String>,
) -> Result<usize, ModelError> {
    names.iter().position(|n| n == m.get_ref()).ok_or_else(|| {
        ctx.err(
            key,
            m.span(),
            format!(
                "unknown material \"{}\" (defined: {})",
                m.get_ref(),
                names.join(", ")
            ),
        )
    })
}

/// `n = …` of a shaft entry (default 1).
fn subdivision_of(ctx: &Ctx, key: &str, n: &Option<S<i64>>) -> Result<usize, ModelError> {
    match n {
        None => Ok(1),
        Some(v) => ctx.at(subdivision(key, *v.get_ref()), v.span()),
    }
}
