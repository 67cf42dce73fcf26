//! The model from its TOML form: names, defaults, `node`/`z` positions, disk masses and
//! inertias from geometry, support kinds. Rules that need the file's structure (which keys
//! go together) are checked here; physical rules in [`RotorModel::validate`].

use std::ops::Range;

use super::super::disk::annulus_inertia_of_mass;
use super::super::error::ModelError;
use super::mesh::{node_z, resolve_material, segments};
use super::schema::{
    Ctx, RawCoef, RawDamping, RawDisk, RawEndLoad, RawMaterial, RawModel, RawSupport, S,
};
use super::validate::{non_negative, positive};
use super::TabulatedSupport;
use super::{
    nearest_node, Cavitation, Disk, EndLoad, Groove, JournalBearing, LinearSupport, Material,
    RotorModel, StructuralDamping, Support, SupportKind, NODE_Z_TOLERANCE,
};

/// The model of a parsed file (validated afterwards by [`RotorModel::validate`]).
pub(super) fn convert(raw: RawModel, ctx: &mut Ctx) -> Result<RotorModel, ModelError> {
    let materials = raw
        .materials
        .iter()
        .map(|(name, m)| material(ctx, name, m))
        .collect::<Result<Vec<_>, _>>()?;
    let names: Vec<String> = materials.iter().map(|m| m.name.clone()).collect();
    let segments = segments(ctx, &raw.shaft, &names)?;
    let node_z = node_z(ctx, &segments)?;
    let disks = raw
        .disks
        .iter()
        .enumerate()
        .map(|(i, d)| disk(ctx, i, d, &materials, &node_z))
        .collect::<Result<Vec<_>, _>>()?;
    let mut supports: Vec<Support> = Vec::new();
    for (i, s) in raw.supports.iter().enumerate() {
        let n_journals = supports
            .iter()
            .filter(|s| matches!(s.kind, SupportKind::Journal(_)))
            .count();
        supports.push(support(ctx, i, s, &node_z, n_journals)?);
    }
    let end_load = end_load(ctx, raw.end_load.as_ref(), &node_z)?;
    let damping = damping(ctx, raw.damping.as_ref())?;
    Ok(RotorModel {
        name: raw.name.unwrap_or_default(),
        description: raw.description.unwrap_or_default(),
        materials,
        segments,
        disks,
        supports,
        end_load,
        gravity: raw.gravity.unwrap_or(true),
        damping,
    })
}

/// `[materials.NAME]`: E, ρ and G (given, or from ν).
fn material(ctx: &mut Ctx, name: &str, m: &S<RawMaterial>) -> Result<Material, ModelError> {
    let key = |k: &str| format!("materials.{name}.{k}");
    let span = m.span();
    let m = m.get_ref();
    ctx.record(&key("E"), &m.e);
    ctx.record(&key("rho"), &m.rho);
    let e = *m.e.get_ref();
    let g = match (&m.g, &m.nu) {
        (Some(g), None) => {
            ctx.record(&key("G"), g);
            ctx.record_as(&key("nu"), &key("G"), g);
            *g.get_ref()
        }
        (None, Some(nu)) => {
            ctx.record(&key("nu"), nu);
            ctx.record_as(&key("G"), &key("nu"), nu);
            let v = *nu.get_ref();
            if !(v > -1.0 && v < 0.5) {
                return Err(ctx.err(
                    key("nu"),
                    nu.span(),
                    format!("Poisson's ratio must lie in (−1, 0.5), got {v}"),
                ));
            }
            e / (2.0 * (1.0 + v))
        }
        (Some(_), Some(nu)) => {
            return Err(ctx.err(key("nu"), nu.span(), "give either `G` or `nu`, not both"))
        }
        (None, None) => {
            return Err(ctx.err(
                format!("materials.{name}"),
                span,
                "missing field `G` or `nu`",
            ))
        }
    };
    Ok(Material {
        name: name.to_string(),
        e,
        g,
        rho: *m.rho.get_ref(),
    })
}

/// `[[disks]]` entry `i`.
fn disk(
    ctx: &mut Ctx,
    i: usize,
    d: &S<RawDisk>,
    materials: &[Material],
    node_z: &[f64],
) -> Result<Disk, ModelError> {
    let prefix = format!("disks[{i}]");
    let key = |k: &str| format!("{prefix}.{k}");
    let span = d.span();
    let d = d.get_ref();
    let node = resolve_node(ctx, &prefix, span.clone(), &d.node, &d.z, node_z, None)?;
    if let Some(n) = &d.node {
        ctx.record(&key("node"), n);
    } else if let Some(z) = &d.z {
        ctx.record_as(&key("node"), &key("z"), z);
    }
    // Mass: explicit, or from geometry and material.
    let geometry_mass = d.width.is_some() && d.material.is_some();
    let mass = disk_mass(ctx, &prefix, span.clone(), d, materials, geometry_mass)?;
    // Inertias: explicit, or from geometry.
    let (ip, idia) = disk_inertias(ctx, &prefix, span, d, mass, geometry_mass)?;
    Ok(Disk {
        name: d.name.clone().unwrap_or_else(|| format!("D{}", i + 1)),
        node,
        mass,
        polar_inertia: ip,
        diametral_inertia: idia,
    })
}

/// A disk's mass: `mass`, or ρ π (od² − id²) width / 4 from `od`, `id`, `width`, `material`.
fn disk_mass(
    ctx: &mut Ctx,
    prefix: &str,
    span: Range<usize>,
    d: &RawDisk,
    materials: &[Material],
    geometry_mass: bool,
) -> Result<f64, ModelError> {
    let key = |k: &str| format!("{prefix}.{k}");
    match (&d.mass, geometry_mass, &d.width) {
        (Some(m), false, _) => {
            if let Some(mat) = &d.material {
                return Err(ctx.err(
                    key("material"),
                    mat.span(),
                    "`material` (with `width`) computes the mass: give it or `mass`, not both",
                ));
            }
            ctx.record(&key("mass"), m);
            Ok(*m.get_ref())
        }
        (Some(m), true, _) => Err(ctx.err(
            key("mass"),
            m.span(),
            "`mass` conflicts with `width` + `material` (which compute the mass)",
        )),
        (None, true, Some(width)) => {
            let mat = d.material.as_ref().expect("geometry_mass: material given");
            let names: Vec<String> = materials.iter().map(|m| m.name.clone()).collect();
            let mi = resolve_material(ctx, &names, &key("material"), mat)?;
            let od = d.od.as_ref().ok_or_else(|| {
                ctx.err(
                    prefix,
                    span.clone(),
                    "missing field `od` (needed with `width` and `material`)",
                )
            })?;
            ctx.at(positive(&key("od"), *od.get_ref()), od.span())?;
            let w = *width.get_ref();
            ctx.at(positive(&key("width"), w), width.span())?;
            let (odv, idv) = annulus(ctx, prefix, d, od)?;
            ctx.record_as(&key("mass"), &key("width"), width);
            Ok(materials[mi].rho * std::f64::consts::PI * (odv * odv - idv * idv) * w / 4.0)
        }
        (None, _, _) => {
            let k = if d.width.is_some() {
                "material"
            } else {
                "mass"
            };
            Err(ctx.err(
                prefix,
                span,
                format!("missing field `{k}` (give `mass`, or `width` + `material` with `od`)"),
            ))
        }
    }
}

/// A disk's `od` (checked positive) and `id` (default 0, in [0, od)).
fn annulus(ctx: &Ctx, prefix: &str, d: &RawDisk, od: &S<f64>) -> Result<(f64, f64), ModelError> {
    let odv = *od.get_ref();
    ctx.at(positive(&format!("{prefix}.od"), odv), od.span())?;
    let idv = d.id.as_ref().map_or(0.0, |v| *v.get_ref());
    if !(idv >= 0.0 && idv < odv) {
        let s = d.id.as_ref().map_or(od.span(), |v| v.span());
        return Err(ctx.err(
            format!("{prefix}.id"),
            s,
            format!("inner diameter must lie in [0, od), got {idv}"),
        ));
    }
    Ok((odv, idv))
}

/// A disk's (I_p, I_d): given, or those of an annulus of the disk's mass from `od`, `id`,
/// `width`.
fn disk_inertias(
    ctx: &mut Ctx,
    prefix: &str,
    span: Range<usize>,
    d: &RawDisk,
    mass: f64,
    geometry_mass: bool,
) -> Result<(f64, f64), ModelError> {
    let key = |k: &str| format!("{prefix}.{k}");
    let missing = |what: &str| ctx.err(prefix, span.clone(), format!("missing field {what}"));
    match (&d.polar_inertia, &d.diametral_inertia) {
        (Some(ip), Some(id)) => {
            if let Some(od) = &d.od {
                if !geometry_mass {
                    return Err(ctx.err(key("od"), od.span(), "`od` computes the inertias: give it or `polar_inertia` + `diametral_inertia`, not both"));
                }
            }
            ctx.record(&key("polar_inertia"), ip);
            ctx.record(&key("diametral_inertia"), id);
            Ok((*ip.get_ref(), *id.get_ref()))
        }
        (Some(_), None) => Err(missing("`diametral_inertia` (given `polar_inertia`)")),
        (None, Some(_)) => Err(missing("`polar_inertia` (given `diametral_inertia`)")),
        (None, None) => {
            let od = d.od.as_ref().ok_or_else(|| {
                missing("`polar_inertia` and `diametral_inertia` (or `od` to compute them)")
            })?;
            let (odv, idv) = annulus(ctx, prefix, d, od)?;
            let w = d.width.as_ref().map_or(0.0, |v| *v.get_ref());
            let s = d.width.as_ref().map_or(od.span(), |v| v.span());
            ctx.at(non_negative(&key("width"), w), s)?;
            ctx.record_as(&key("polar_inertia"), &key("od"), od);
            ctx.record_as(&key("diametral_inertia"), &key("od"), od);
            Ok(annulus_inertia_of_mass(mass, odv, idv, w))
        }
    }
}

/// The eight coefficient keys of a linear support.
fn linear_keys(s: &RawSupport) -> [(&'static str, &Option<S<RawCoef>>); 8] {
    [
        ("kxx", &s.kxx),
        ("kxy", &s.kxy),
        ("kyx", &s.kyx),
        ("kyy", &s.kyy),
        ("cxx", &s.cxx),
        ("cxy", &s.cxy),
        ("cyx", &s.cyx),
        ("cyy", &s.cyy),
    ]
}

/// `[[supports]]` entry `i`; `n_journals` journals precede it (for the default name J…).
fn support(
    ctx: &mut Ctx,
    i: usize,
    s: &S<RawSupport>,
    node_z: &[f64],
    n_journals: usize,
) -> Result<Support, ModelError> {
    let prefix = format!("supports[{i}]");
    let key = |k: &str| format!("{prefix}.{k}");
    let span = s.span();
    let s = s.get_ref();
    let node = resolve_node(ctx, &prefix, span.clone(), &s.node, &s.z, node_z, None)?;
    if let Some(n) = &s.node {
        ctx.record(&key("node"), n);
    } else if let Some(z) = &s.z {
        ctx.record_as(&key("node"), &key("z"), z);
    }
    let kind = match s.kind.get_ref().as_str() {
        "linear" => linear_support(ctx, &prefix, span, s)?,
        "pinned" => pinned_support(ctx, &prefix, s)?,
        "journal" => journal_support(ctx, &prefix, span, s)?,
        other => {
            return Err(ctx.err(
                key("type"),
                s.kind.span(),
                format!(
                    "unknown support type \"{other}\" (expected \"linear\", \"pinned\" or \"journal\")"
                ),
            ));
        }
    };
    let default_name = match kind {
        SupportKind::Journal(_) => format!("J{}", n_journals + 1),
        _ => format!("S{}", i + 1),
    };
    Ok(Support {
        name: s.name.clone().unwrap_or(default_name),
        node,
        kind,
    })
}

fn linear_support(
    ctx: &mut Ctx,
    prefix: &str,
    span: Range<usize>,
    s: &RawSupport,
) -> Result<SupportKind, ModelError> {
    let key = |k: &str| format!("{prefix}.{k}");
    if let Some((k, Some(sp))) = journal_spans(s).iter().find(|(_, sp)| sp.is_some()) {
        return Err(ctx.err(
            key(k),
            sp.clone(),
            format!("`{k}` belongs to `type = \"journal\"`, not to a linear support"),
        ));
    }
    let speeds = &s.speeds;
    let n = speeds.as_ref().map(|s| s.get_ref().len());
    let mut cols: Vec<Vec<f64>> = Vec::with_capacity(8);
    for (k, o) in linear_keys(s) {
        match o {
            None => {
                ctx.spans.insert(key(k), (key(k), span.clone()));
                cols.push(vec![0.0; n.unwrap_or(1)]);
            }
            Some(x) => {
                ctx.record(&key(k), x);
                match (x.get_ref(), n) {
                    (RawCoef::One(v), n) => cols.push(vec![*v; n.unwrap_or(1)]),
                    (RawCoef::Table(_), None) => {
                        return Err(ctx.err(key(k), x.span(), format!("a table of `{k}` values needs `speeds` (rad/s), one value per speed")));
                    }
                    (RawCoef::Table(t), Some(n)) if t.len() != n => {
                        return Err(ctx.err(
                            key(k),
                            x.span(),
                            format!(
                                "{} values for {n} speeds: give one value per speed",
                                t.len()
                            ),
                        ));
                    }
                    (RawCoef::Table(t), Some(_)) => cols.push(t.clone()),
                }
            }
        }
    }
    let at = |j: usize, c: usize| {
        [
            [cols[c][j], cols[c + 1][j]],
            [cols[c + 2][j], cols[c + 3][j]],
        ]
    };
    Ok(match speeds {
        None => SupportKind::Linear(LinearSupport {
            k: at(0, 0),
            c: at(0, 4),
        }),
        Some(sp) => {
            ctx.record(&key("speeds"), sp);
            let n = sp.get_ref().len();
            SupportKind::Tabulated(TabulatedSupport {
                speeds_rad_s: sp.get_ref().clone(),
                k: (0..n).map(|j| at(j, 0)).collect(),
                c: (0..n).map(|j| at(j, 4)).collect(),
            })
        }
    })
}

/// The spans of the journal-only keys of a support entry.
fn journal_spans(s: &RawSupport) -> [(&'static str, Option<Range<usize>>); 6] {
    [
        ("diameter", s.diameter.as_ref().map(|v| v.span())),
        ("length", s.length.as_ref().map(|v| v.span())),
        ("clearance", s.clearance.as_ref().map(|v| v.span())),
        ("viscosity", s.viscosity.as_ref().map(|v| v.span())),
        ("cavitation", s.cavitation.as_ref().map(|v| v.span())),
        ("grooves", s.grooves.as_ref().map(|v| v.span())),
    ]
}

/// A `type = "pinned"` support: rigid, so no coefficient, table or journal key applies.
fn pinned_support(ctx: &Ctx, prefix: &str, s: &RawSupport) -> Result<SupportKind, ModelError> {
    let stray = journal_spans(s)
        .into_iter()
        .chain(
            linear_keys(s)
                .iter()
                .map(|(k, o)| (*k, o.as_ref().map(|v| v.span()))),
        )
        .chain([("speeds", s.speeds.as_ref().map(|v| v.span()))])
        .find(|(_, sp)| sp.is_some());
    if let Some((k, Some(sp))) = stray {
        return Err(ctx.err(
            format!("{prefix}.{k}"),
            sp,
            format!("`{k}` does not apply to a pinned (rigid) support"),
        ));
    }
    Ok(SupportKind::Pinned)
}

fn journal_support(
    ctx: &mut Ctx,
    prefix: &str,
    span: Range<usize>,
    s: &RawSupport,
) -> Result<SupportKind, ModelError> {
    let key = |k: &str| format!("{prefix}.{k}");
    if let Some((k, Some(x))) = linear_keys(s).iter().find(|(_, o)| o.is_some()) {
        return Err(ctx.err(key(k), x.span(), format!("`{k}` belongs to `type = \"linear\"`; a journal's coefficients come from the film solve")));
    }
    if let Some(sp) = &s.speeds {
        return Err(ctx.err(
            key("speeds"),
            sp.span(),
            "`speeds` belongs to a tabulated `type = \"linear\"` support",
        ));
    }
    let req = |k: &str, o: &Option<S<f64>>| -> Result<f64, ModelError> {
        o.as_ref().map(|v| *v.get_ref()).ok_or_else(|| {
            ctx.err(
                prefix,
                span.clone(),
                format!("missing field `{k}` (required for a journal bearing)"),
            )
        })
    };
    let diameter = req("diameter", &s.diameter)?;
    let length = req("length", &s.length)?;
    let clearance = req("clearance", &s.clearance)?;
    let viscosity = req("viscosity", &s.viscosity)?;
    for (k, o) in [
        ("diameter", &s.diameter),
        ("length", &s.length),
        ("clearance", &s.clearance),
        ("viscosity", &s.viscosity),
    ] {
        ctx.record(&key(k), o.as_ref().expect("checked"));
    }
    let cavitation = match &s.cavitation {
        None => Cavitation::default(),
        Some(c) => c
            .get_ref()
            .parse::<Cavitation>()
            .map_err(|e| ctx.err(key("cavitation"), c.span(), e.to_string()))?,
    };
    let mut grooves = Vec::new();
    if let Some(gs) = &s.grooves {
        ctx.record(&key("grooves"), gs);
        for (g, gr) in gs.get_ref().iter().enumerate() {
            let gk = format!("{prefix}.grooves[{g}]");
            ctx.record(&gk, gr);
            let v = gr.get_ref();
            if v.len() != 2 {
                return Err(ctx.err(
                    gk,
                    gr.span(),
                    format!(
                        "a groove is [centre_deg, width_deg], got {} numbers",
                        v.len()
                    ),
                ));
            }
            // Degrees in the file, radians in the model; the centre normalised first (in
            // degrees, so that a whole turn is exact).
            let centre_deg = if v[0].is_finite() {
                v[0].rem_euclid(360.0)
            } else {
                v[0]
            };
            grooves.push(Groove {
                centre_rad: centre_deg.to_radians(),
                width_rad: v[1].to_radians(),
            });
        }
    }
    Ok(SupportKind::Journal(JournalBearing {
        diameter,
        length,
        clearance,
        viscosity,
        cavitation,
        grooves,
    }))
}

/// `[end_load]` (default: the last node, +y, 0 N).
fn end_load(
    ctx: &mut Ctx,
    raw: Option<&S<RawEndLoad>>,
    node_z: &[f64],
) -> Result<EndLoad, ModelError> {
    let last = node_z.len() - 1;
    Ok(match raw {
        None => EndLoad {
            node: last,
            direction_deg: 90.0,
            magnitude: 0.0,
        },
        Some(el) => {
            let span = el.span();
            let el = el.get_ref();
            let node = resolve_node(ctx, "end_load", span, &el.node, &el.z, node_z, Some(last))?;
            if let Some(n) = &el.node {
                ctx.record("end_load.node", n);
            }
            if let Some(v) = &el.direction_deg {
                ctx.record("end_load.direction_deg", v);
            }
            if let Some(v) = &el.magnitude {
                ctx.record("end_load.magnitude", v);
            }
            EndLoad {
                node,
                direction_deg: el.direction_deg.as_ref().map_or(90.0, |v| *v.get_ref()),
                magnitude: el.magnitude.as_ref().map_or(0.0, |v| *v.get_ref()),
            }
        }
    })
}

/// `[damping]`: Rayleigh or loss factor (default none).
fn damping(ctx: &mut Ctx, raw: Option<&S<RawDamping>>) -> Result<StructuralDamping, ModelError> {
    Ok(match raw {
        None => StructuralDamping::None,
        Some(d) => {
            let span = d.span();
            let d = d.get_ref();
            for (k, o) in [
                ("alpha_m", &d.alpha_m),
                ("beta_k", &d.beta_k),
                ("loss_factor", &d.loss_factor),
                ("reference_hz", &d.reference_hz),
            ] {
                if let Some(v) = o {
                    ctx.record(&format!("damping.{k}"), v);
                }
            }
            let rayleigh = d.alpha_m.is_some() || d.beta_k.is_some();
            match (rayleigh, &d.loss_factor) {
                (true, Some(lf)) => {
                    return Err(ctx.err(
                        "damping.loss_factor",
                        lf.span(),
                        "give Rayleigh (`alpha_m`, `beta_k`) or `loss_factor`, not both",
                    ));
                }
                (true, None) => {
                    if let Some(r) = &d.reference_hz {
                        return Err(ctx.err(
                            "damping.reference_hz",
                            r.span(),
                            "`reference_hz` belongs to `loss_factor`",
                        ));
                    }
                    StructuralDamping::Rayleigh {
                        alpha_m: d.alpha_m.as_ref().map_or(0.0, |v| *v.get_ref()),
                        beta_k: d.beta_k.as_ref().map_or(0.0, |v| *v.get_ref()),
                    }
                }
                (false, Some(lf)) => {
                    let r = d.reference_hz.as_ref().ok_or_else(|| {
                        ctx.err(
                            "damping",
                            span.clone(),
                            "missing field `reference_hz` (required with `loss_factor`)",
                        )
                    })?;
                    StructuralDamping::LossFactor {
                        eta: *lf.get_ref(),
                        reference_hz: *r.get_ref(),
                    }
                }
                (false, None) => {
                    if let Some(r) = &d.reference_hz {
                        return Err(ctx.err(
                            "damping.reference_hz",
                            r.span(),
                            "`reference_hz` belongs to `loss_factor`",
                        ));
                    }
                    StructuralDamping::None
                }
            }
        }
    })
}

/// Resolves `node = …` or `z = …` (exactly one, unless a default is allowed).
fn resolve_node(
    ctx: &Ctx,
    prefix: &str,
    table_span: Range<usize>,
    node: &Option<S<i64>>,
    z: &Option<S<f64>>,
    node_z: &[f64],
    default: Option<usize>,
) -> Result<usize, ModelError> {
    let last = node_z.len() - 1;
    match (node, z) {
        (Some(_), Some(zv)) => Err(ctx.err(
            format!("{prefix}.z"),
            zv.span(),
            "give either `node` or `z`, not both",
        )),
        (Some(n), None) => {
            let v = *n.get_ref();
            if v < 0 || v as usize > last {
                Err(ctx.err(
                    format!("{prefix}.node"),
                    n.span(),
                    format!("node {v} does not exist (the shaft has nodes 0..={last})"),
                ))
            } else {
                Ok(v as usize)
            }
        }
        (None, Some(zv)) => {
            let zz = *zv.get_ref();
            match nearest_node(node_z, zz) {
                Some((i, d)) if zz.is_finite() && d <= NODE_Z_TOLERANCE => Ok(i),
                Some((i, _)) => Err(ctx.err(
                    format!("{prefix}.z"),
                    zv.span(),
                    format!(
                        "no shaft node at z = {zz} m (nearest: node {i} at z = {} m); split the shaft so that a node falls there",
                        node_z[i]
                    ),
                )),
                None => unreachable!("a shaft has at least two nodes"),
            }
        }
        (None, None) => {
            default.ok_or_else(|| ctx.err(prefix, table_span, "missing field `node` (or `z`)"))
        }
    }
}
