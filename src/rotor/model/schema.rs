//! The TOML form of a model: serde structures that keep every value's span, and the
//! location of errors (key as written, line and column).

use std::collections::{BTreeMap, HashMap};
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::super::error::ModelError;

pub(super) type S<T> = Spanned<T>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawModel {
    pub(super) name: Option<String>,
    pub(super) description: Option<String>,
    pub(super) gravity: Option<bool>,
    pub(super) materials: BTreeMap<String, S<RawMaterial>>,
    pub(super) shaft: S<RawShaft>,
    #[serde(default)]
    pub(super) disks: Vec<S<RawDisk>>,
    #[serde(default)]
    pub(super) supports: Vec<S<RawSupport>>,
    pub(super) end_load: Option<S<RawEndLoad>>,
    pub(super) damping: Option<S<RawDamping>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMaterial {
    #[serde(rename = "E")]
    pub(super) e: S<f64>,
    #[serde(rename = "G")]
    pub(super) g: Option<S<f64>>,
    pub(super) nu: Option<S<f64>>,
    pub(super) rho: S<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawShaft {
    pub(super) elements: Option<Vec<S<RawElement>>>,
    pub(super) stations: Option<Vec<S<RawStation>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawElement {
    pub(super) length: S<f64>,
    pub(super) od: S<f64>,
    pub(super) id: Option<S<f64>>,
    pub(super) material: S<String>,
    pub(super) n: Option<S<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawStation {
    pub(super) z: S<f64>,
    pub(super) od: Option<S<f64>>,
    pub(super) id: Option<S<f64>>,
    pub(super) material: Option<S<String>>,
    pub(super) n: Option<S<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDisk {
    pub(super) name: Option<String>,
    pub(super) node: Option<S<i64>>,
    pub(super) z: Option<S<f64>>,
    pub(super) mass: Option<S<f64>>,
    pub(super) polar_inertia: Option<S<f64>>,
    pub(super) diametral_inertia: Option<S<f64>>,
    pub(super) od: Option<S<f64>>,
    pub(super) id: Option<S<f64>>,
    pub(super) width: Option<S<f64>>,
    pub(super) material: Option<S<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSupport {
    pub(super) name: Option<String>,
    pub(super) node: Option<S<i64>>,
    pub(super) z: Option<S<f64>>,
    #[serde(rename = "type")]
    pub(super) kind: S<String>,
    pub(super) kxx: Option<S<RawCoef>>,
    pub(super) kxy: Option<S<RawCoef>>,
    pub(super) kyx: Option<S<RawCoef>>,
    pub(super) kyy: Option<S<RawCoef>>,
    pub(super) cxx: Option<S<RawCoef>>,
    pub(super) cxy: Option<S<RawCoef>>,
    pub(super) cyx: Option<S<RawCoef>>,
    pub(super) cyy: Option<S<RawCoef>>,
    pub(super) speeds: Option<S<Vec<f64>>>,
    pub(super) diameter: Option<S<f64>>,
    pub(super) length: Option<S<f64>>,
    pub(super) clearance: Option<S<f64>>,
    pub(super) viscosity: Option<S<f64>>,
    pub(super) cavitation: Option<S<String>>,
    pub(super) grooves: Option<S<Vec<S<Vec<f64>>>>>,
}

/// A linear-support coefficient: one number, or a table (one value per `speeds` entry).
#[derive(Deserialize)]
#[serde(untagged)]
pub(super) enum RawCoef {
    One(f64),
    Table(Vec<f64>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEndLoad {
    pub(super) node: Option<S<i64>>,
    pub(super) z: Option<S<f64>>,
    pub(super) direction_deg: Option<S<f64>>,
    pub(super) magnitude: Option<S<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDamping {
    pub(super) alpha_m: Option<S<f64>>,
    pub(super) beta_k: Option<S<f64>>,
    pub(super) loss_factor: Option<S<f64>>,
    pub(super) reference_hz: Option<S<f64>>,
}

/// Conversion context: the source and, per canonical key, the key as written and its span.
pub(super) struct Ctx<'a> {
    pub(super) src: &'a str,
    pub(super) spans: HashMap<String, (String, Range<usize>)>,
}

impl Ctx<'_> {
    pub(super) fn err(
        &self,
        key: impl Into<String>,
        span: Range<usize>,
        message: impl Into<String>,
    ) -> ModelError {
        let (line, column) = line_col(self.src, span.start);
        let message = message.into();
        let mut key = key.into();
        // A missing field is named in the key too: `disks[0]` + "missing field `mass`" →
        // `disks[0].mass` (the line is that of its table).
        if let Some(rest) = message.strip_prefix("missing field `") {
            if let Some(field) = rest.split('`').next() {
                key = if key.is_empty() {
                    field.to_string()
                } else {
                    format!("{key}.{field}")
                };
            }
        }
        ModelError {
            key,
            line: Some(line),
            column: Some(column),
            message,
        }
    }

    pub(super) fn record<T>(&mut self, key: &str, v: &Spanned<T>) {
        self.spans
            .insert(key.to_string(), (key.to_string(), v.span()));
    }

    pub(super) fn record_as<T>(&mut self, key: &str, shown: &str, v: &Spanned<T>) {
        self.spans
            .insert(key.to_string(), (shown.to_string(), v.span()));
    }

    /// A check's error (a [`ModelError`] without a line) located at `span`.
    pub(super) fn at<T>(
        &self,
        r: Result<T, ModelError>,
        span: Range<usize>,
    ) -> Result<T, ModelError> {
        r.map_err(|e| self.err(e.key, span, e.message))
    }

    /// Adds the line to a validation error, looking the key up, then its parents.
    pub(super) fn locate(&self, mut e: ModelError) -> ModelError {
        let mut k = e.key.clone();
        loop {
            if let Some((shown, span)) = self.spans.get(&k) {
                let (line, column) = line_col(self.src, span.start);
                if k == e.key {
                    e.key = shown.clone();
                }
                e.line = Some(line);
                e.column = Some(column);
                return e;
            }
            match k.rfind(['.', '[']) {
                Some(p) => k.truncate(p),
                None => return e,
            }
        }
    }
}

pub(super) fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// The table path (`supports[2]`, `materials.steel`, `shaft.elements[0]`, or "" for the
/// root) whose header precedes byte `offset` in `src`.
pub(super) fn table_path_at(src: &str, offset: usize) -> String {
    let mut path = String::new();
    let mut counts: HashMap<String, usize> = HashMap::new();
    let mut pos = 0;
    for line in src.split_inclusive('\n') {
        if pos > offset {
            break;
        }
        let t = line.trim();
        if let Some(rest) = t.strip_prefix("[[") {
            if let Some(end) = rest.find("]]") {
                let name = rest[..end].trim().to_string();
                let c = counts.entry(name.clone()).or_insert(0);
                path = format!("{name}[{c}]");
                *c += 1;
            }
        } else if let Some(rest) = t.strip_prefix('[') {
            if let Some(end) = rest.find(']') {
                path = rest[..end].trim().to_string();
            }
        }
        pos += line.len();
    }
    path
}

pub(super) fn serde_error(src: &str, e: &toml::de::Error) -> ModelError {
    let msg = e.message().trim().to_string();
    let span = e.span().unwrap_or(0..0);
    let (line, column) = line_col(src, span.start);
    let table = table_path_at(src, span.start);
    // Name the key: for unknown/missing fields it is in the message; otherwise the key
    // written at the start of the span's line.
    let field = backticked(&msg)
        .filter(|_| msg.contains("field"))
        .or_else(|| {
            let line_text = src[..span.start.min(src.len())]
                .rsplit('\n')
                .next()
                .unwrap_or("")
                .to_string()
                + src[span.start.min(src.len())..]
                    .split('\n')
                    .next()
                    .unwrap_or("");
            line_text
                .split_once('=')
                .map(|(k, _)| k.trim().trim_matches('"').to_string())
                .filter(|k| !k.is_empty() && !k.starts_with('['))
        });
    let key = match (table.is_empty(), field) {
        (true, Some(f)) => f,
        (false, Some(f)) => format!("{table}.{f}"),
        (_, None) => table,
    };
    ModelError {
        key,
        line: Some(line),
        column: Some(column),
        message: msg,
    }
}

fn backticked(msg: &str) -> Option<String> {
    let a = msg.find('`')?;
    let b = msg[a + 1..].find('`')?;
    Some(msg[a + 1..a + 1 + b].to_string())
}
