//! Textures: decoding, mip chains, sampling with the reference's GL semantics, and the
//! texture store shared by compiled materials.

pub mod decode;
pub mod hextile;
pub mod node;
pub mod sample;
pub mod store;

pub use decode::Limits;
pub use node::NodeTextures;
pub use sample::{Address, Filter, Sampler, Texels, Texture};
pub use store::{
    image_frame, Binding, EndAction, Frames, PathError, Stats, StoreOptions, TextureStore,
};

/// The kernel of the `blur` node: (texture-coordinate offset, weight) per sample, weights
/// summing to 1. `size <= 0` (or NaN) is one sample at offset 0 (no blur). Otherwise a
/// W x W grid with W = 3 for `size <= 1/3`, 5 for `size <= 2/3` and 7 above, the sample
/// centers of W equal cells spanning `size` in u and in v (offset `(k - (W - 1) / 2) *
/// size / W`). `box` weights are `1 / W^2`; `gaussian` weights are the separable
/// Gaussian `exp(-x^2 / (2 sigma^2))` in sample units with `sigma = W / 6` (the grid
/// spans +-3 sigma), normalized. Sizes past 1e6 are clamped there.
pub fn blur_kernel(size: f32, gaussian: bool) -> Vec<([f32; 2], f32)> {
    if size.is_nan() || size <= 0.0 {
        return vec![([0.0, 0.0], 1.0)];
    }
    let size = size.min(1e6);
    let w: usize = if size <= 1.0 / 3.0 {
        3
    } else if size <= 2.0 / 3.0 {
        5
    } else {
        7
    };
    let half = (w as f64 - 1.0) / 2.0;
    let sigma = w as f64 / 6.0;
    let g: Vec<f64> = (0..w)
        .map(|k| {
            if gaussian {
                let x = k as f64 - half;
                (-x * x / (2.0 * sigma * sigma)).exp()
            } else {
                1.0
            }
        })
        .collect();
    let total: f64 = g.iter().sum();
    let mut out = Vec::with_capacity(w * w);
    for j in 0..w {
        for i in 0..w {
            let o = |k: usize| ((k as f64 - half) * size as f64 / w as f64) as f32;
            out.push(([o(i), o(j)], (g[i] * g[j] / (total * total)) as f32));
        }
    }
    out
}
