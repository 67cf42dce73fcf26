//! The recorded time history of a transient: journal-centre orbits in their clearances,
//! their minimum films, and the disk orbits, one sample per fixed time step.

use nalgebra::DVector;
use serde::Serialize;

use super::model::TransientModel;

/// One journal's time history.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JournalTrace {
    /// Name (J1 …).
    pub name: String,
    /// Radial clearance C, m (the orbit's bounding circle).
    pub clearance_m: f64,
    /// Journal-centre x from the bearing centre, m.
    pub x_m: Vec<f64>,
    /// Journal-centre y (down) from the bearing centre, m.
    pub y_m: Vec<f64>,
    /// Minimum film h_min/C over the bearing (tilted edges included).
    pub h_min: Vec<f64>,
}

/// One disk's (or node's) time history.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeTrace {
    /// Name (D1 …).
    pub name: String,
    /// Node index.
    pub node: usize,
    /// Absolute x, m (static deflection included).
    pub x_m: Vec<f64>,
    /// Absolute y (down), m.
    pub y_m: Vec<f64>,
}

/// The recorded samples of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    /// Spin speed, rpm.
    pub speed_rpm: f64,
    /// Sample times, s.
    pub time_s: Vec<f64>,
    /// Per journal.
    pub journals: Vec<JournalTrace>,
    /// Per disk.
    pub disks: Vec<NodeTrace>,
}

impl Trace {
    /// An empty trace with the outputs of `model`.
    pub fn new(model: &TransientModel, speed_rpm: f64) -> Self {
        Self {
            speed_rpm,
            time_s: Vec::new(),
            journals: model
                .journals
                .iter()
                .map(|j| JournalTrace {
                    name: j.name.clone(),
                    clearance_m: j.bearing.clearance_m,
                    x_m: Vec::new(),
                    y_m: Vec::new(),
                    h_min: Vec::new(),
                })
                .collect(),
            disks: model
                .disks
                .iter()
                .map(|d| NodeTrace {
                    name: d.name.clone(),
                    node: d.node,
                    x_m: Vec::new(),
                    y_m: Vec::new(),
                })
                .collect(),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    pub(crate) fn push(
        &mut self,
        model: &TransientModel,
        t: f64,
        r: &DVector<f64>,
        v: &DVector<f64>,
    ) {
        self.time_s.push(t);
        for (out, j) in self.journals.iter_mut().zip(&model.journals) {
            let s = j.state(r, v);
            out.x_m.push(s.xi * j.bearing.clearance_m);
            out.y_m.push(s.eta * j.bearing.clearance_m);
            out.h_min.push(s.min_film(&j.bearing).h_min);
        }
        for (out, d) in self.disks.iter_mut().zip(&model.disks) {
            let xy = &d.rows * r;
            out.x_m.push(d.static_xy[0] + xy[0]);
            out.y_m.push(d.static_xy[1] + xy[1]);
        }
    }

    /// The samples from index `start` on (a copy), e.g. the last revolutions.
    pub fn tail(&self, start: usize) -> Self {
        let s = start.min(self.len());
        Self {
            speed_rpm: self.speed_rpm,
            time_s: self.time_s[s..].to_vec(),
            journals: self
                .journals
                .iter()
                .map(|j| JournalTrace {
                    name: j.name.clone(),
                    clearance_m: j.clearance_m,
                    x_m: j.x_m[s..].to_vec(),
                    y_m: j.y_m[s..].to_vec(),
                    h_min: j.h_min[s..].to_vec(),
                })
                .collect(),
            disks: self
                .disks
                .iter()
                .map(|d| NodeTrace {
                    name: d.name.clone(),
                    node: d.node,
                    x_m: d.x_m[s..].to_vec(),
                    y_m: d.y_m[s..].to_vec(),
                })
                .collect(),
        }
    }

    /// Appends the samples of `other` (same layout), e.g. a later chunk of the same run.
    pub fn extend(&mut self, other: &Trace) {
        self.time_s.extend_from_slice(&other.time_s);
        for (a, b) in self.journals.iter_mut().zip(&other.journals) {
            a.x_m.extend_from_slice(&b.x_m);
            a.y_m.extend_from_slice(&b.y_m);
            a.h_min.extend_from_slice(&b.h_min);
        }
        for (a, b) in self.disks.iter_mut().zip(&other.disks) {
            a.x_m.extend_from_slice(&b.x_m);
            a.y_m.extend_from_slice(&b.y_m);
        }
    }
}
