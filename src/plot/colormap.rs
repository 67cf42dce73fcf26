//! The perceptual colour map (viridis) and rasterising a gridded field into an RGBA buffer.
//!
//! Drawing a heat map pixel by pixel through plotters is far too slow, so the field is
//! rasterised here, in Rust, into a plain RGBA buffer: the page hands it to the canvas with
//! `putImageData`, the SVG export embeds it as a PNG `<image>`.

use super::error::PlotError;
use serde::{Deserialize, Serialize};

/// Colour of grid points whose value is not finite (light grey).
pub const NAN_RGB: [u8; 3] = [200, 200, 200];

/// The viridis colour map (matplotlib's default; perceptually uniform, colour-blind safe,
/// monotonic in lightness) at `t` ∈ [0, 1], clamped; `t` = 0 is dark purple #440154 and
/// `t` = 1 yellow #fde725. NaN gives [`NAN_RGB`].
pub fn viridis(t: f64) -> [u8; 3] {
    if t.is_nan() {
        return NAN_RGB;
    }
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    [c.r, c.g, c.b]
}

/// 256 samples of viridis, index 0 ↔ t = 0, 255 ↔ t = 1.
pub(crate) fn viridis_lut() -> [[u8; 3]; 256] {
    let mut lut = [[0u8; 3]; 256];
    for (i, e) in lut.iter_mut().enumerate() {
        *e = viridis(i as f64 / 255.0);
    }
    lut
}

/// An 8-bit RGBA raster, rows top to bottom, 4 bytes per pixel (alpha 255 everywhere):
/// exactly the layout of the canvas `ImageData`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RgbaImage {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// `width × height × 4` bytes.
    pub data: Vec<u8>,
}

impl RgbaImage {
    /// The colour of pixel (x, y) as RGBA.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = ((y * self.width + x) * 4) as usize;
        Some([
            self.data[i],
            self.data[i + 1],
            self.data[i + 2],
            self.data[i + 3],
        ])
    }

    /// PNG encoding (RGB, alpha dropped as it is always opaque).
    pub fn to_png(&self) -> Result<Vec<u8>, PlotError> {
        let mut rgb = Vec::with_capacity((self.width * self.height * 3) as usize);
        for px in self.data.chunks_exact(4) {
            rgb.extend_from_slice(&px[..3]);
        }
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, self.width, self.height);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut w = enc
                .write_header()
                .map_err(|e| PlotError::Encode(e.to_string()))?;
            w.write_image_data(&rgb)
                .map_err(|e| PlotError::Encode(e.to_string()))?;
        }
        Ok(out)
    }
}

/// For each of `n` pixels spanning `view` (first pixel at `view.0`, last at `view.1`), the
/// index of the grid interval of `nodes` (increasing) it falls in and the fraction within.
/// Outside the grid the edge value is used.
fn pixel_cells(nodes: &[f64], view: (f64, f64), n: u32) -> Vec<(usize, f64)> {
    let last = nodes.len() - 1;
    (0..n)
        .map(|i| {
            let f = if n > 1 {
                i as f64 / (n - 1) as f64
            } else {
                0.5
            };
            let v = view.0 + f * (view.1 - view.0);
            if last == 0 {
                return (0, 0.0);
            }
            if v <= nodes[0] {
                return (0, 0.0);
            }
            if v >= nodes[last] {
                return (last - 1, 1.0);
            }
            let k = nodes.partition_point(|&x| x <= v).clamp(1, last) - 1;
            let span = nodes[k + 1] - nodes[k];
            (
                k,
                if span > 0.0 {
                    (v - nodes[k]) / span
                } else {
                    0.0
                },
            )
        })
        .collect()
}

/// Rasterises a field given at grid nodes into `width × height` pixels by bilinear
/// interpolation and the viridis map over `range` (value at t = 0, value at t = 1).
///
/// * `x_nodes` (length nx) and `y_nodes` (length ny): strictly increasing node coordinates;
/// * `values`: row-major, `values[iy * nx + ix]`;
/// * `x_view`: data x of the leftmost and rightmost pixel columns;
/// * `y_view`: data y of the **top** and **bottom** pixel rows.
///
/// Cells with a non-finite corner are painted [`NAN_RGB`].
#[allow(clippy::too_many_arguments)]
pub fn rasterize_grid(
    x_nodes: &[f64],
    y_nodes: &[f64],
    values: &[f64],
    x_view: (f64, f64),
    y_view: (f64, f64),
    width: u32,
    height: u32,
    range: (f64, f64),
) -> Result<RgbaImage, PlotError> {
    let (nx, ny) = (x_nodes.len(), y_nodes.len());
    if nx == 0 || ny == 0 {
        return Err(PlotError::NoData("empty grid".to_string()));
    }
    if values.len() != nx * ny {
        return Err(PlotError::Shape {
            what: "grid values".to_string(),
            got: values.len(),
            expected: nx * ny,
        });
    }
    if width == 0 || height == 0 || (width as u64) * (height as u64) > 64_000_000 {
        return Err(PlotError::InvalidData(format!(
            "raster size {width}×{height} px"
        )));
    }
    for (name, nodes) in [("x", x_nodes), ("y", y_nodes)] {
        if nodes.iter().any(|v| !v.is_finite()) || nodes.windows(2).any(|w| w[1] <= w[0]) {
            return Err(PlotError::InvalidData(format!(
                "grid {name} nodes must be finite and strictly increasing"
            )));
        }
    }
    let (lo, hi) = range;
    if !(lo.is_finite() && hi.is_finite() && hi != lo) {
        return Err(PlotError::InvalidData(format!("colour range [{lo}, {hi}]")));
    }
    let lut4: Vec<[u8; 4]> = viridis_lut()
        .iter()
        .map(|c| [c[0], c[1], c[2], 255])
        .collect();
    let nan4 = [NAN_RGB[0], NAN_RGB[1], NAN_RGB[2], 255];
    let scale = 255.0 / (hi - lo);
    let cols = pixel_cells(x_nodes, x_view, width);
    let rows = pixel_cells(y_nodes, y_view, height);
    let mut data = vec![0u8; (width * height * 4) as usize];
    // Per column: the two neighbouring nodes and the weight (a single node repeats).
    let cols: Vec<(usize, usize, f64)> = cols
        .into_iter()
        .map(|(ix, fx)| (ix, if nx > 1 { ix + 1 } else { ix }, fx))
        .collect();
    let mut row = vec![0.0f64; nx];
    for (j, &(iy, fy)) in rows.iter().enumerate() {
        // Interpolate in y once per pixel row at every node column, then in x per pixel:
        // the same bilinear value, with one lerp per pixel.
        let iy1 = if ny > 1 { iy + 1 } else { iy };
        let r0 = &values[iy * nx..iy * nx + nx];
        let r1 = &values[iy1 * nx..iy1 * nx + nx];
        for ((r, a), b) in row.iter_mut().zip(r0).zip(r1) {
            *r = a + fy * (b - a);
        }
        let line = &mut data[j * width as usize * 4..(j + 1) * width as usize * 4];
        for (px, &(ix, ix1, fx)) in line.chunks_exact_mut(4).zip(cols.iter()) {
            let (a, b) = (row[ix], row[ix1]);
            let v = a + fx * (b - a);
            let rgba = if v.is_finite() {
                // +0.5 then truncation rounds; `as` saturates, the clamp keeps 0…255.
                let k = ((v - lo) * scale + 0.5).clamp(0.0, 255.0) as usize;
                &lut4[k]
            } else {
                &nan4
            };
            px.copy_from_slice(rgba);
        }
    }
    Ok(RgbaImage {
        width,
        height,
        data,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_endpoints_are_matplotlibs() {
        assert_eq!(viridis(0.0), [0x44, 0x01, 0x54]);
        assert_eq!(viridis(1.0), [0xfd, 0xe7, 0x25]);
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(f64::NAN), NAN_RGB);
    }

    #[test]
    fn bilinear_midpoint_of_a_ramp_is_the_middle_colour() {
        // 2×2 grid, value = x: left column 0, right column 1.
        let img = rasterize_grid(
            &[0.0, 1.0],
            &[0.0, 1.0],
            &[0.0, 1.0, 0.0, 1.0],
            (0.0, 1.0),
            (1.0, 0.0),
            3,
            2,
            (0.0, 1.0),
        )
        .unwrap();
        let lut = viridis_lut();
        assert_eq!(&img.pixel(0, 0).unwrap()[..3], &lut[0]);
        assert_eq!(&img.pixel(1, 1).unwrap()[..3], &lut[128]);
        assert_eq!(&img.pixel(2, 0).unwrap()[..3], &lut[255]);
    }
}
