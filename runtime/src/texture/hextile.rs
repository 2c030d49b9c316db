//! Hex tiling: `lib/mx_hextile.glsl` (Mikkelsen, "Practical Real-Time Hex-Tiling", JCGT 2022)
//! and the bodies of the `hextiledimage` (`mx_hextiledimage.glsl`) and `hextilednormalmap`
//! (`mx_hextilednormalmap.glsl`, with `lib/mx_geometry.glsl`) nodes, as pure functions that
//! read the texture through a caller's closure.
//!
//! # Conventions of the port
//!
//! * **Matrices.** GLSL's `mat2(a, b, c, d)` and `mat3(...)` constructors fill *columns*:
//!   `mat2(a, b, c, d)` has columns `(a, b)` and `(c, d)`. `mx_matrix_mul(m, v)` is `m * v`,
//!   `col0 * v.x + col1 * v.y (+ col2 * v.z)`, summed from the first column up;
//!   `mx_matrix_mul(v, m)` is `v * m`, lane `j` = `dot(v, col_j)`. So the tile rotation
//!   `(coord - ctr) * mat2(cos, -sin, sin, cos)` is `(x*cos - y*sin, x*sin + y*cos)` (a
//!   counter-clockwise rotation of the offset), and `mx_axis_rotation_matrix(a, r) * T`,
//!   whose constructor lists the rows of Rodrigues' matrix as columns, is the rotation of `T`
//!   by `-r` about `a` (the node passes `-rotation`, so tangents turn by `+rotation`).
//!   Where a constant matrix has a 0 or 1 entry (`to_skewed`, `inv_skewed`) the product is
//!   written without the `0 * x` term and with `1 * x` as `x`, as Mesa's algebraic pass folds
//!   it; for finite inputs this is bit-identical to the full product.
//! * **Operation order** (f32, no FMA), as the project established against llvmpipe: `dot`
//!   sums from the last lane down (`(z*z' + y*y') + x*x'`); `mix(x, y, t)` is `x + t*(y - x)`,
//!   except where all lanes share both `x` and `t` (`mix(vec3(1), ..., vec3(scale))`,
//!   `mix(vec3(1), cw, vec3(falloff_contrast))`), where it is Mesa's strict
//!   `x*(1 - t) + y*t`; `normalize(v) = v * (1 / sqrt(dot(v, v)))`; divisions are IEEE;
//!   `fract(x) = x - floor(x)`; `step(e, x) = x < e ? 0 : 1`; `pow(x, 7.0)` is
//!   [`Real::powf`]; `radians(d) = d * (π/180)`; `min`/`max`/`clamp` are
//!   [`glsl_min`](crate::real::glsl_min)/[`glsl_max`]/[`glsl_clamp`].
//! * **Integers.** `ivec2(floor(x))` and `int(s)` use [`Real::to_i32_sat`] (NaN gives 0,
//!   out-of-range values saturate); the tile-id sums `base_id + 1` wrap like GLSL `int`.
//! * **Texture coordinate and v flip.** The node bodies apply `mx_transform_uv_vflip`
//!   (`fileTextureVerticalFlip`, which the reference renderer sets): the coordinate that is
//!   hex-tiled is `coord = (tex_coord.x * tiling.x, 1 - tex_coord.y * tiling.y)`, and its
//!   screen derivatives are `(ddx.x * tiling.x, -(ddx.y * tiling.y))`. The flip cannot be left
//!   to `sample`: the hex grid, the tile hashes and the random rotations live in the flipped
//!   space, so flipping afterwards would give a different (mirrored and re-hashed) pattern.
//!   `sample(c, dx, dy)` receives exactly what GLSL's `textureGrad` receives: `c` in GL
//!   texture space of an image uploaded top row first, i.e. `c.y = 0` is the top edge of the
//!   image file and `c.y = 1` its bottom edge, `c.x = 0` the left edge; `dx`/`dy` are the
//!   screen derivatives of `c`. `sample` applies the address modes (wrap), filtering, the
//!   default colour for a missing file and the channel fill (missing alpha reads 1).
//!   [`hextile_coord`] itself takes the already transformed coordinate.
//! * **Degenerate inputs.** Nothing here panics. GLSL's IEEE results are kept: a scale of 0
//!   in a tile (`scale_range` containing 0 with `scale = 1`) divides by 0, so `sample` gets
//!   infinite or NaN coordinates and derivatives (it must accept any bits); when the
//!   luminance weights sum to 0 (a black texture with `falloff_contrast = 1`, or luminances
//!   that cancel) the blend weights are `0/0 = NaN` and so is the colour, as in GLSL. Only
//!   `normalize` of the zero vector follows the project's rule (zero, where GLSL gives NaN).
//! * **Precision.** The tile hash is defined by its f32 rounding: its last products reach
//!   ~1e3 for small tile ids and much more for large ones, so an f64 hash gives other values
//!   (off by ~1e-3 near the origin, unrelated far from it), and which tile a point near a
//!   tile edge falls in depends on f32 rounding too. So the tile choice, the barycentric
//!   weights and the hashes are computed in f32 in every instantiation (`Tiles`); the f64
//!   instantiation computes the rest (rotations, scales, offsets, coordinates) in f64.
//!
//! Checked against the reference oracle (MaterialX 1.39.5 on llvmpipe, 256 x 256 bakes of a
//! smooth 64 x 64 texture, every input of both nodes varied, color3 and color4): away from
//! tile seams the results agree to the texture-filtering model error (< 1e-2 for colours,
//! < 2.5e-2 for normals). In 2 x 2 pixel quads that straddle a tile seam llvmpipe returns
//! strongly blurred samples (a coarse mip level, as if its level of detail came from the
//! quad's coordinate differences and not from the explicit gradients), so bakes differ
//! there whatever the sampler does with the gradients given here.

use crate::real::{glsl_clamp, glsl_max, Real};

/// The three hex tiles that cover a point (`HextileData` in `mx_hextile.glsl`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HextileData<T> {
    /// The texture coordinate of the point in each tile (rotated, scaled and offset).
    pub coords: [[T; 2]; 3],
    /// The barycentric weight of each tile (they sum to 1 up to rounding).
    pub weights: [T; 3],
    /// Each tile's rotation in radians.
    pub rotations: [T; 3],
    /// The screen-x derivative of each tile's coordinate.
    pub ddx: [[T; 2]; 3],
    /// The screen-y derivative of each tile's coordinate.
    pub ddy: [[T; 2]; 3],
}

/// GLSL `fract(x) = x - floor(x)`.
#[inline(always)]
fn fract<T: Real>(x: T) -> T {
    x - x.floor()
}

/// GLSL `mix(x, y, t)` as llvmpipe lowers it when the lanes do not share both `x` and `t`.
#[inline(always)]
fn mix<T: Real>(x: T, y: T, t: T) -> T {
    x + t * (y - x)
}

/// GLSL `mix(x, y, t)` in Mesa's strict lowering, used where all lanes share `x` and `t`.
#[inline(always)]
fn mix_strict<T: Real>(x: T, y: T, t: T) -> T {
    x * (T::ONE - t) + y * t
}

/// GLSL `dot` of two vec3, summed from the last lane down.
#[inline(always)]
fn dot3<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[2] * b[2] + a[1] * b[1] + a[0] * b[0]
}

/// GLSL `normalize(v) = v * (1 / sqrt(dot(v, v)))`; the zero vector gives 0.
#[inline(always)]
fn normalize3<T: Real>(v: [T; 3]) -> [T; 3] {
    let d = dot3(v, v);
    if d == T::ZERO {
        return [T::ZERO; 3];
    }
    let s = T::ONE / d.sqrt();
    v.map(|x| x * s)
}

/// `v * m` for a GLSL `mat2` given by its columns: lane `j` is `dot(v, m[j])`.
#[inline(always)]
fn vec_mul_mat2<T: Real>(v: [T; 2], m: [[T; 2]; 2]) -> [T; 2] {
    [
        v[1] * m[0][1] + v[0] * m[0][0],
        v[1] * m[1][1] + v[0] * m[1][0],
    ]
}

/// `m * v` for a GLSL `mat3` given by its columns: `(m[0]*v.x + m[1]*v.y) + m[2]*v.z`.
#[inline(always)]
fn mat3_mul_vec<T: Real>(m: [[T; 3]; 3], v: [T; 3]) -> [T; 3] {
    [0, 1, 2].map(|i| m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2])
}

/// `mx_hextile_hash` (Dave Hoskins' "hash without sine", shadertoy 4djSRW): two values in
/// `[0, 1)` from a point.
///
/// `p3 = fract(p.xyx * (0.1031, 0.1030, 0.0973)); p3 += dot(p3, p3.yzx + 33.33);
/// return fract((p3.xx + p3.yz) * p3.zy)`.
pub fn hextile_hash<T: Real>(p: [T; 2]) -> [T; 2] {
    let p3 = [
        fract(p[0] * T::lit(0.1031)),
        fract(p[1] * T::lit(0.1030)),
        fract(p[0] * T::lit(0.0973)),
    ];
    let k = T::lit(33.33);
    let d = dot3(p3, [p3[1] + k, p3[2] + k, p3[0] + k]);
    let p3 = p3.map(|x| x + d);
    [
        fract((p3[0] + p3[1]) * p3[2]),
        fract((p3[0] + p3[2]) * p3[1]),
    ]
}

/// `mx_schlick_gain` (Schlick's gain, Graphics Gems IV): with `rr = clamp(r, 0.001, 0.999)`
/// and `a = (1/rr - 2) * (1 - 2x)`, `x < 0.5 ? x / (a + 1) : (a - x) / (a - 1)`.
/// `r = 0.5` is the identity; NaN `r` clamps to 0.001.
pub fn schlick_gain<T: Real>(x: T, r: T) -> T {
    let rr = glsl_clamp(r, T::lit(0.001), T::lit(0.999));
    let a = (T::ONE / rr - T::TWO) * (T::ONE - T::TWO * x);
    if x < T::HALF {
        x / (a + T::ONE)
    } else {
        (a - x) / (a - T::ONE)
    }
}

/// `mx_hextile_compute_blend_weights`: `w = luminance_weights * pow(tile_weights, 7)`,
/// normalized by `w.x + w.y + w.z`; when `falloff != 0.5` (NaN included) each weight then
/// goes through [`schlick_gain`]`(w, falloff)` and the three are normalized again.
///
/// Weights summing to 0 give NaN (`0/0`), as in GLSL.
pub fn compute_blend_weights<T: Real>(
    luminance_weights: [T; 3],
    tile_weights: [T; 3],
    falloff: T,
) -> [T; 3] {
    let seven = T::lit(7.0);
    let w = [0, 1, 2].map(|i| luminance_weights[i] * tile_weights[i].powf(seven));
    let sum = w[0] + w[1] + w[2];
    let mut w = w.map(|x| x / sum);
    if falloff != T::HALF {
        w = w.map(|x| schlick_gain(x, falloff));
        let sum = w[0] + w[1] + w[2];
        w = w.map(|x| x / sum);
    }
    w
}

/// `mx_hextile_coord`: the three hex tiles around `coord`, each with its random rotation
/// (`rotation_range` in degrees, randomness `rotation` in [0, 1]), scale and offset.
///
/// `ddx`/`ddy` are the screen derivatives of `coord` (GLSL's dFdx/dFdy(coord)), passed in by
/// the caller. `coord` is the coordinate after `mx_transform_uv` (see the module notes); the
/// returned coordinates are those passed to `textureGrad`.
#[allow(clippy::too_many_arguments)]
pub fn hextile_coord<T: Real>(
    coord: [T; 2],
    ddx: [T; 2],
    ddy: [T; 2],
    rotation: T,
    rotation_range: [T; 2],
    scale: T,
    scale_range: [T; 2],
    offset: T,
    offset_range: [T; 2],
) -> HextileData<T> {
    let sqrt3_2 = T::lit(3.0).sqrt() * T::TWO;

    // The tile choice, the barycentric weights and the tile hashes are defined by their f32
    // rounding (the reference's): in f64 the choice flips near tile edges and the hash,
    // whose last products reach ~1e3, gives other values. They are computed in f32
    // whatever T is (for T = f32 this is the same arithmetic).
    let tiles = Tiles::of(coord.map(|x| x.to_f64() as f32));
    let [w1, w2, w3] = tiles.weights.map(|w| T::lit(w as f64));
    let ids = tiles.ids;
    let fids = ids.map(|id| id.map(T::from_i32));

    // tile centres: mat2(1, 0, 0.5, 1/1.15470054) * (vec2(id) / sqrt3_2)
    let inv_yy = T::ONE / T::lit(1.15470054);
    let ctrs = fids.map(|id| {
        let q = id.map(|x| x / sqrt3_2);
        [q[0] + T::HALF * q[1], inv_yy * q[1]]
    });

    // one hash per tile, reused for rotation, scale and offset
    let rands = tiles.rands.map(|r| r.map(|x| T::lit(x as f64)));

    // randomized rotation
    let deg = T::lit(core::f64::consts::PI / 180.0);
    let rr = rotation_range.map(|x| x * deg);
    let rotations = rands.map(|r| mix(rr[0], rr[1], r[0] * rotation));
    let rms = rotations.map(|r| {
        let (sn, cs) = (r.sin(), r.cos());
        [[cs, -sn], [sn, cs]]
    });

    // randomized scale
    let scales =
        rands.map(|r| mix_strict(T::ONE, mix(scale_range[0], scale_range[1], r[1]), scale));

    // randomized offset
    let offsets = rands.map(|r| r.map(|ri| mix(offset_range[0], offset_range[1], ri * offset)));

    let mut coords = [[T::ZERO; 2]; 3];
    let mut tddx = [[T::ZERO; 2]; 3];
    let mut tddy = [[T::ZERO; 2]; 3];
    for i in 0..3 {
        let d = [coord[0] - ctrs[i][0], coord[1] - ctrs[i][1]];
        let r = vec_mul_mat2(d, rms[i]);
        coords[i] = [0, 1].map(|k| r[k] / scales[i] + ctrs[i][k] + offsets[i][k]);
        tddx[i] = vec_mul_mat2(ddx, rms[i]).map(|x| x / scales[i]);
        tddy[i] = vec_mul_mat2(ddy, rms[i]).map(|x| x / scales[i]);
    }

    HextileData {
        coords,
        weights: [w1, w2, w3],
        rotations,
        ddx: tddx,
        ddy: tddy,
    }
}

/// The f32-defined part of `mx_hextile_coord`: the three tiles' ids, barycentric weights
/// and hashes.
struct Tiles {
    ids: [[i32; 2]; 3],
    weights: [f32; 3],
    rands: [[f32; 2]; 3],
}

impl Tiles {
    fn of(coord: [f32; 2]) -> Tiles {
        let sqrt3_2 = 3.0f32.sqrt() * 2.0;

        // scale coord to maintain the original fit
        let st = coord.map(|x| x * sqrt3_2);

        // skew into the simplex triangle grid: mat2(1, 0, -tan(30), 2*tan(30)) * st
        // (the constants as `Real::lit` rounds them: from f64, as the generic code did)
        let st_skewed = [
            st[0] + (-0.57735027f64 as f32) * st[1],
            (1.15470054f64 as f32) * st[1],
        ];

        // barycentric weights
        let fx = fract(st_skewed[0]);
        let fy = fract(st_skewed[1]);
        let fz = 1.0 - fx - fy;
        let s = if -fz < 0.0 { 0.0f32 } else { 1.0 };
        let s2 = 2.0 * s - 1.0;
        let weights = [-fz * s2, s - fy * s2, s - fx * s2];

        // vertex ids (GLSL int arithmetic wraps)
        let base = st_skewed.map(|x| x.floor().to_i32_sat());
        let si = s.to_i32_sat();
        let ti = 1i32.wrapping_sub(si);
        let ids = [
            [base[0].wrapping_add(si), base[1].wrapping_add(si)],
            [base[0].wrapping_add(si), base[1].wrapping_add(ti)],
            [base[0].wrapping_add(ti), base[1].wrapping_add(si)],
        ];

        // one hash per tile, reused for rotation, scale and offset
        let rands = ids.map(|id| hextile_hash(id.map(|i| i as f32 + 0.12345f64 as f32)));
        Tiles {
            ids,
            weights,
            rands,
        }
    }
}

/// The tiling inputs both hex-tiled nodes share (nodedef names in parentheses): `tiling`,
/// the randomness of `rotation` (with `rotationrange` in degrees), `scale` (`scalerange`)
/// and `offset` (`offsetrange`), and the blend `falloff`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HexTiling<T> {
    /// `tiling`.
    pub tiling: [T; 2],
    /// `rotation`.
    pub rotation: T,
    /// `rotationrange`.
    pub rotation_range: [T; 2],
    /// `scale`.
    pub scale: T,
    /// `scalerange`.
    pub scale_range: [T; 2],
    /// `offset`.
    pub offset: T,
    /// `offsetrange`.
    pub offset_range: [T; 2],
    /// `falloff`.
    pub falloff: T,
}

impl<T: Real> HexTiling<T> {
    /// The tiles around texture coordinate `tex_coord` (with its screen derivatives), after
    /// `mx_transform_uv_vflip(tex_coord, tiling, 0)`.
    /// A non-finite coordinate or derivative reads as 0 (as `image` reads NaN).
    pub fn tiles(&self, tex_coord: [T; 2], tex_ddx: [T; 2], tex_ddy: [T; 2]) -> HextileData<T> {
        let finite = |v: [T; 2]| v.map(|x| if x.is_finite() { x } else { T::ZERO });
        let (coord, ddx, ddy) = transform_uv_vflip(
            finite(tex_coord),
            finite(tex_ddx),
            finite(tex_ddy),
            self.tiling,
        );
        hextile_coord(
            coord,
            ddx,
            ddy,
            self.rotation,
            self.rotation_range,
            self.scale,
            self.scale_range,
            self.offset,
            self.offset_range,
        )
    }
}

/// `mx_transform_uv_vflip(tex_coord, tiling, 0)` and the matching derivatives.
#[inline(always)]
fn transform_uv_vflip<T: Real>(
    tex_coord: [T; 2],
    tex_ddx: [T; 2],
    tex_ddy: [T; 2],
    tiling: [T; 2],
) -> ([T; 2], [T; 2], [T; 2]) {
    let coord = [tex_coord[0] * tiling[0], T::ONE - tex_coord[1] * tiling[1]];
    let d = |v: [T; 2]| [v[0] * tiling[0], -(v[1] * tiling[1])];
    (coord, d(tex_ddx), d(tex_ddy))
}

/// The body of `hextiledimage` (`mx_hextiledimage_color4`): three `textureGrad` samples of
/// the tiles around the point, blended by luminance-weighted tile weights (rgb) and by the
/// tile weights alone (alpha).
///
/// `sample(coord, ddx, ddy) -> rgba` is the caller's textureGrad (it applies the node's
/// file, address and filter settings); it receives GL texture coordinates with `y = 0` at
/// the image's top row (see the module notes). `tex_coord`, `tex_ddx`, `tex_ddy` are the
/// node's `texcoord` input and its screen derivatives (the body multiplies them by
/// `tiling` and flips v, as `mx_transform_uv_vflip` does to the coordinate).
///
/// The color3 variant (`mx_hextiledimage_color3`) is the `rgb` of this result: its blend
/// is the same expression on the same samples' rgb.
pub fn hextiledimage<T: Real>(
    sample: &mut dyn FnMut([T; 2], [T; 2], [T; 2]) -> [T; 4],
    tex_coord: [T; 2],
    tex_ddx: [T; 2],
    tex_ddy: [T; 2],
    hex: &HexTiling<T>,
    falloff_contrast: T,
    lumacoeffs: [T; 3],
) -> [T; 4] {
    let td = hex.tiles(tex_coord, tex_ddx, tex_ddy);
    let falloff = hex.falloff;
    let c1 = sample(td.coords[0], td.ddx[0], td.ddy[0]);
    let c2 = sample(td.coords[1], td.ddx[1], td.ddy[1]);
    let c3 = sample(td.coords[2], td.ddx[2], td.ddy[2]);

    // luminance as weights
    let lum = |c: [T; 4]| dot3([c[0], c[1], c[2]], lumacoeffs);
    let cw = [lum(c1), lum(c2), lum(c3)].map(|l| mix_strict(T::ONE, l, falloff_contrast));

    let w = compute_blend_weights(cw, td.weights, falloff);
    let aw = compute_blend_weights([T::ONE; 3], td.weights, falloff);

    let mut out = [T::ZERO; 4];
    for k in 0..3 {
        out[k] = w[0] * c1[k] + w[1] * c2[k] + w[2] * c3[k];
    }
    out[3] = aw[0] * c1[3] + aw[1] * c2[3] + aw[2] * c3[3];
    out
}

/// `mx_axis_rotation_matrix(a, r)` as its GLSL columns (the constructor's arguments in
/// groups of three).
fn axis_rotation_matrix<T: Real>(a: [T; 3], r: T) -> [[T; 3]; 3] {
    let s = r.sin();
    let c = r.cos();
    let omc = T::ONE - c;
    [
        [
            a[0] * a[0] * omc + c,
            a[0] * a[1] * omc - a[2] * s,
            a[0] * a[2] * omc + a[1] * s,
        ],
        [
            a[1] * a[0] * omc + a[2] * s,
            a[1] * a[1] * omc + c,
            a[1] * a[2] * omc - a[0] * s,
        ],
        [
            a[2] * a[0] * omc - a[1] * s,
            a[2] * a[1] * omc + a[0] * s,
            a[2] * a[2] * omc + c,
        ],
    ]
}

/// `mx_normals_to_gradient`: `(d*N - Np) / max(1e-8, |d|)` with `d = dot(N, Np)`.
fn normals_to_gradient<T: Real>(n: [T; 3], np: [T; 3]) -> [T; 3] {
    let d = dot3(n, np);
    let den = glsl_max(T::lit(1e-8), d.abs());
    [0, 1, 2].map(|i| (d * n[i] - np[i]) / den)
}

/// `mx_gradient_blend_3_normals`: the weights clamped to [0, 1], the three surface gradients
/// blended, `normalize(N - gg)`.
fn gradient_blend_3_normals<T: Real>(n: [T; 3], ns: [[T; 3]; 3], w: [T; 3]) -> [T; 3] {
    let w = w.map(|x| glsl_clamp(x, T::ZERO, T::ONE));
    let g = ns.map(|ni| normals_to_gradient(n, ni));
    let gg = [0, 1, 2].map(|i| w[0] * g[0][i] + w[1] * g[1][i] + w[2] * g[2][i]);
    normalize3([0, 1, 2].map(|i| n[i] - gg[i]))
}

/// The body of `hextilednormalmap` (`mx_hextilednormalmap_vector3`): three tangent-space
/// normal-map samples (`flip_g` takes `1 - g`; then `2*v - 1`), each turned into a normal
/// with the tangent frame rotated by its tile's rotation about `n` and `t`, `b` scaled by
/// `strength`, blended by their surface gradients with the tile weights. The result is a
/// unit normal in the space of `n`, `t`, `b` (not an encoded `[0, 1]` value).
///
/// `sample`, `tex_coord`, `tex_ddx`, `tex_ddy` and `tiling` are as for [`hextiledimage`];
/// only the first three channels of a sample are read.
#[allow(clippy::too_many_arguments)]
pub fn hextilednormalmap<T: Real>(
    sample: &mut dyn FnMut([T; 2], [T; 2], [T; 2]) -> [T; 4],
    tex_coord: [T; 2],
    tex_ddx: [T; 2],
    tex_ddy: [T; 2],
    hex: &HexTiling<T>,
    strength: T,
    flip_g: bool,
    n: [T; 3],
    t: [T; 3],
    b: [T; 3],
) -> [T; 3] {
    let td = hex.tiles(tex_coord, tex_ddx, tex_ddy);
    let mut normals = [[T::ZERO; 3]; 3];
    for (i, out) in normals.iter_mut().enumerate() {
        let c = sample(td.coords[i], td.ddx[i], td.ddy[i]);
        let mut nm = [c[0], c[1], c[2]];
        if flip_g {
            nm[1] = T::ONE - nm[1];
        }
        // normal map to shading normal
        let nm = nm.map(|x| T::TWO * x - T::ONE);
        let m = axis_rotation_matrix(n, -td.rotations[i]);
        let ti = mat3_mul_vec(m, t).map(|x| x * strength);
        let bi = mat3_mul_vec(m, b).map(|x| x * strength);
        *out = normalize3([0, 1, 2].map(|k| ti[k] * nm[0] + bi[k] * nm[1] + n[k] * nm[2]));
    }
    let w = compute_blend_weights([T::ONE; 3], td.weights, hex.falloff);
    gradient_blend_3_normals(n, normals, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (xorshift64*), uniform in [0, 1).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
    }

    /// The nodedef defaults of the randomization inputs.
    struct Params<T> {
        rotation: T,
        rotation_range: [T; 2],
        scale: T,
        scale_range: [T; 2],
        offset: T,
        offset_range: [T; 2],
    }

    impl<T: Real> Params<T> {
        fn with(&self, tiling: [T; 2], falloff: T) -> HexTiling<T> {
            HexTiling {
                tiling,
                rotation: self.rotation,
                rotation_range: self.rotation_range,
                scale: self.scale,
                scale_range: self.scale_range,
                offset: self.offset,
                offset_range: self.offset_range,
                falloff,
            }
        }
    }

    fn defaults<T: Real>() -> Params<T> {
        Params {
            rotation: T::ONE,
            rotation_range: [T::ZERO, T::lit(360.0)],
            scale: T::ONE,
            scale_range: [T::HALF, T::TWO],
            offset: T::ONE,
            offset_range: [T::ZERO, T::ONE],
        }
    }

    fn identity<T: Real>() -> Params<T> {
        Params {
            rotation: T::ZERO,
            scale: T::ZERO,
            offset: T::ZERO,
            ..defaults()
        }
    }

    fn coord_of<T: Real>(c: [T; 2], p: &Params<T>) -> HextileData<T> {
        let d = [T::lit(0.01), T::ZERO];
        let e = [T::ZERO, T::lit(0.01)];
        hextile_coord(
            c,
            d,
            e,
            p.rotation,
            p.rotation_range,
            p.scale,
            p.scale_range,
            p.offset,
            p.offset_range,
        )
    }

    const LUMA: [f64; 3] = [0.2722287, 0.6740818, 0.0536895];

    #[allow(clippy::too_many_arguments)]
    fn image<T: Real>(
        sample: &mut dyn FnMut([T; 2], [T; 2], [T; 2]) -> [T; 4],
        uv: [T; 2],
        tiling: [T; 2],
        p: &Params<T>,
        falloff: T,
        contrast: T,
    ) -> [T; 4] {
        hextiledimage(
            sample,
            uv,
            [T::lit(1.0 / 64.0), T::ZERO],
            [T::ZERO, T::lit(-1.0 / 64.0)],
            &p.with(tiling, falloff),
            contrast,
            LUMA.map(T::lit),
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn normal<T: Real>(
        sample: &mut dyn FnMut([T; 2], [T; 2], [T; 2]) -> [T; 4],
        uv: [T; 2],
        p: &Params<T>,
        falloff: T,
        strength: T,
        flip_g: bool,
        n: [T; 3],
        t: [T; 3],
        b: [T; 3],
    ) -> [T; 3] {
        hextilednormalmap(
            sample,
            uv,
            [T::lit(1.0 / 64.0), T::ZERO],
            [T::ZERO, T::lit(-1.0 / 64.0)],
            &p.with([T::ONE; 2], falloff),
            strength,
            flip_g,
            n,
            t,
            b,
        )
    }

    /// Ordinary coordinates, including negative ones and lattice-aligned ones.
    fn ordinary_coords(rng: &mut Rng, n: usize) -> Vec<[f64; 2]> {
        let mut v: Vec<[f64; 2]> = (0..n)
            .map(|_| [rng.range(-20.0, 20.0), rng.range(-20.0, 20.0)])
            .collect();
        v.extend([
            [0.0, 0.0],
            [0.5, 0.5],
            [1.0, 0.0],
            [-3.0, 2.0],
            [0.25, -0.75],
        ]);
        v
    }

    #[test]
    fn tile_weights_sum_to_one() {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        for c in ordinary_coords(&mut rng, 2000) {
            let d64 = coord_of(c, &defaults::<f64>());
            let d32 = coord_of(c.map(|x| x as f32), &defaults::<f32>());
            let s64: f64 = d64.weights.iter().sum();
            let s32: f32 = d32.weights.iter().sum();
            // Both are the f32 weights (`Tiles`), the f64 ones converted exactly.
            assert_eq!(d64.weights, d32.weights.map(|w| w as f64), "{c:?}");
            assert!((s64 - 1.0).abs() < 1e-5, "{c:?}: {:?}", d64.weights);
            assert!((s32 - 1.0).abs() < 1e-5, "{c:?}: {:?}", d32.weights);
            for w in d32.weights {
                assert!(
                    (-1e-6..=1.0 + 1e-6).contains(&w),
                    "{c:?}: {:?}",
                    d32.weights
                );
            }
        }
    }

    #[test]
    fn blend_weights_at_half_falloff_are_normalized_power_seven() {
        let mut rng = Rng(0x0bad_cafe_f00d_0001);
        for _ in 0..1000 {
            let lw = [0, 1, 2].map(|_| rng.range(0.01, 2.0));
            let tw = [0, 1, 2].map(|_| rng.range(0.0, 1.0));
            // written out with repeated multiplication instead of pow
            let p7 = |x: f64| x * x * x * x * x * x * x;
            let w = [0, 1, 2].map(|i| lw[i] * p7(tw[i]));
            let sum = w[0] + w[1] + w[2];
            let want = w.map(|x| x / sum);
            let got = compute_blend_weights(lw, tw, 0.5);
            let got32 = compute_blend_weights(lw.map(|x| x as f32), tw.map(|x| x as f32), 0.5);
            for i in 0..3 {
                assert!((got[i] - want[i]).abs() < 1e-12, "{got:?} {want:?}");
                assert!(
                    (got32[i] as f64 - want[i]).abs() < 2e-5,
                    "{got32:?} {want:?}"
                );
            }
            // another falloff applies the gain and renormalizes
            let g = compute_blend_weights(lw, tw, 0.8);
            assert!((g.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{g:?}");
            let gw = want.map(|x| schlick_gain(x, 0.8));
            let gs = gw[0] + gw[1] + gw[2];
            for i in 0..3 {
                assert!((g[i] - gw[i] / gs).abs() < 1e-12);
            }
        }
        // the luminance weights matter: equal tile weights give the luminance proportions
        let w = compute_blend_weights([1.0, 2.0, 5.0], [0.5; 3], 0.5f64);
        assert!(
            (w[0] - 0.125).abs() < 1e-15 && (w[2] - 0.625).abs() < 1e-15,
            "{w:?}"
        );
    }

    #[test]
    fn blend_weights_summing_to_zero_give_nan_as_glsl() {
        let w = compute_blend_weights([0.0f32; 3], [0.2, 0.3, 0.5], 0.5);
        assert!(w.iter().all(|x| x.is_nan()), "{w:?}");
        // a black texture with full falloff contrast: the rgb weights are 0/0
        let mut black = |_: [f32; 2], _: [f32; 2], _: [f32; 2]| [0.0, 0.0, 0.0, 0.75];
        let c = image(&mut black, [0.3, 0.6], [1.0; 2], &defaults(), 0.5, 1.0);
        assert!(c[..3].iter().all(|x| x.is_nan()), "{c:?}");
        assert!((c[3] - 0.75).abs() < 1e-6, "{c:?}");
        // at the default contrast 0.5 a black texture is black
        let c = image(&mut black, [0.3, 0.6], [1.0; 2], &defaults(), 0.5, 0.5);
        assert_eq!(&c[..3], &[0.0; 3]);
    }

    #[test]
    fn no_randomization_keeps_the_coordinate() {
        let mut rng = Rng(0x5eed_5eed_5eed_0002);
        for c in ordinary_coords(&mut rng, 1000) {
            let d = coord_of(c, &identity::<f64>());
            let c32 = c.map(|x| x as f32);
            let e = coord_of(c32, &identity::<f32>());
            for i in 0..3 {
                for k in 0..2 {
                    assert!((d.coords[i][k] - c[k]).abs() < 1e-13, "{c:?} {d:?}");
                    let err = (e.coords[i][k] - c32[k]).abs();
                    assert!(
                        err <= 8.0 * f32::EPSILON * (1.0 + c32[k].abs()),
                        "{c:?} {e:?}"
                    );
                }
                assert_eq!(e.rotations[i], 0.0);
                // rotation by 0 and scale 1 leave the derivatives exactly
                assert_eq!(e.ddx[i], [0.01, 0.0]);
                assert_eq!(e.ddy[i], [0.0, 0.01]);
            }
        }
    }

    /// A function of the texture coordinate with positive luminance.
    fn field<T: Real>(c: [T; 2]) -> [T; 4] {
        [
            T::TWO + c[0].sin(),
            T::TWO + (T::lit(0.7) * c[1]).cos(),
            T::lit(0.25) * c[0] + T::lit(10.0),
            T::HALF + T::lit(0.1) * c[1].sin(),
        ]
    }

    /// [`field`] as a sampler.
    fn field_s<T: Real>(c: [T; 2], _: [T; 2], _: [T; 2]) -> [T; 4] {
        field(c)
    }

    #[test]
    fn no_randomization_samples_the_flipped_tiled_coordinate() {
        let mut rng = Rng(0x5eed_0000_0000_0003);
        for _ in 0..500 {
            let uv = [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)];
            let tiling = [rng.range(0.5, 4.0), rng.range(0.5, 4.0)];
            // what the body should tile: mx_transform_uv_vflip(uv, tiling, 0)
            let want_coord = [uv[0] * tiling[0], 1.0 - uv[1] * tiling[1]];
            let want = field(want_coord);
            let mut calls = 0;
            let mut s = |c: [f64; 2], dx: [f64; 2], dy: [f64; 2]| {
                calls += 1;
                assert_eq!(dx, [tiling[0] / 64.0, 0.0]);
                assert_eq!(dy, [0.0, tiling[1] / 64.0]);
                field(c)
            };
            for (falloff, contrast) in [(0.5, 0.5), (0.2, 1.0), (0.9, 0.0)] {
                let got = image(&mut s, uv, tiling, &identity(), falloff, contrast);
                for k in 0..4 {
                    assert!((got[k] - want[k]).abs() < 1e-11, "{uv:?} {got:?} {want:?}");
                }
            }
            assert_eq!(calls, 9);

            let uv32 = uv.map(|x| x as f32);
            let t32 = tiling.map(|x| x as f32);
            let got = image(&mut field_s::<f32>, uv32, t32, &identity(), 0.5, 0.5);
            for k in 0..4 {
                assert!(
                    (got[k] as f64 - want[k]).abs() < 2e-5,
                    "{uv:?} {got:?} {want:?}"
                );
            }
        }
    }

    /// mx_hextile_hash written out separately in f64.
    fn hash_f64(px: f64, py: f64) -> (f64, f64) {
        let fr = |x: f64| x - x.floor();
        let (x, y, z) = (fr(px * 0.1031), fr(py * 0.1030), fr(px * 0.0973));
        let d = x * (y + 33.33) + y * (z + 33.33) + z * (x + 33.33);
        let (x, y, z) = (x + d, y + d, z + d);
        (fr((x + y) * z), fr((x + z) * y))
    }

    #[test]
    fn hash_values() {
        // float32 values from an independent numpy float32 evaluation of the GLSL formula
        // (IEEE single, no FMA), at p = float(id) + 0.12345 as mx_hextile_coord hashes.
        let want32: [((i32, i32), (u32, u32)); 5] = [
            ((0, 0), (0x3e39_9a20, 0x3e3a_82c0)),
            ((1, -3), (0x3f0a_1000, 0x3de5_0000)),
            ((100, 57), (0x3e19_0000, 0x3f10_8000)),
            ((-1000, 12345), (0x3cb8_0000, 0x3f39_8000)),
            ((7, 7), (0x3ebb_8000, 0x3ec4_8000)),
        ];
        for ((ix, iy), (hx, hy)) in want32 {
            let p = [ix, iy].map(|i| i as f32 + 0.12345f32);
            let h = hextile_hash(p);
            assert_eq!(h.map(f32::to_bits), [hx, hy], "id ({ix}, {iy}): {h:?}");
        }
        // f64: the formula written out above (sums in another order: a few ulps of d,
        // amplified by the products to < 1e-9 for these small inputs)
        for p in [
            [0.12345, 0.12345],
            [1.12345, -2.87655],
            [7.12345, 7.12345],
            [3.5, -0.25],
        ] {
            let (x, y) = hash_f64(p[0], p[1]);
            let h = hextile_hash(p);
            assert!(
                (h[0] - x).abs() < 1e-9 && (h[1] - y).abs() < 1e-9,
                "{p:?}: {h:?}"
            );
            assert!((0.0..1.0).contains(&h[0]) && (0.0..1.0).contains(&h[1]));
        }
        // by hand: p = (0, 0): p3 = 0, d = 0, the hash is (0, 0)
        assert_eq!(hextile_hash([0.0f32, 0.0]), [0.0, 0.0]);
    }

    #[test]
    fn schlick_gain_values() {
        // a = (1/r - 2)(1 - 2x); x < 0.5: x / (a + 1), else (a - x) / (a - 1), by hand:
        assert_eq!(schlick_gain(0.25f64, 0.5), 0.25); // a = 0
        assert_eq!(schlick_gain(0.25f64, 0.25), 0.125); // a = 1
        assert_eq!(schlick_gain(0.75f64, 0.25), 0.875); // a = -1
        assert_eq!(schlick_gain(0.5f64, 0.1), 0.5); // a = 0, second branch
        assert_eq!(schlick_gain(0.0f64, 0.3), 0.0);
        assert_eq!(schlick_gain(1.0f32, 0.3), 1.0);
        // r clamps to [0.001, 0.999]: r = 0 gives a = 998 * 0.5 = 499, 0.25 / 500
        assert!((schlick_gain(0.25f64, 0.0) - 0.0005).abs() < 1e-15);
        assert_eq!(schlick_gain(0.25f64, -3.0), schlick_gain(0.25, 0.001));
        assert_eq!(schlick_gain(0.25f64, 7.0), schlick_gain(0.25, 0.999));
        assert_eq!(schlick_gain(0.25f64, f64::NAN), schlick_gain(0.25, 0.001));
        // general values against the formula written out in f64
        let mut rng = Rng(0x9a19_0000_0000_0004);
        for _ in 0..200 {
            let (x, r) = (rng.next(), rng.range(0.001, 0.999));
            let a = (1.0 / r - 2.0) * (1.0 - 2.0 * x);
            let want = if x < 0.5 {
                x / (a + 1.0)
            } else {
                (a - x) / (a - 1.0)
            };
            assert!((schlick_gain(x, r) - want).abs() < 1e-15);
            assert!((schlick_gain(x as f32, r as f32) as f64 - want).abs() < 1e-5);
        }
    }

    #[test]
    fn normal_map_flat_and_zero_strength_give_the_normal() {
        let n = [0.0f64, 0.6, 0.8];
        let t = [1.0, 0.0, 0.0];
        let b = [0.0, 0.8, -0.6];
        let mut rng = Rng(0x4e4f_524d_0000_0005);
        for _ in 0..200 {
            let uv = [rng.range(-4.0, 4.0), rng.range(-4.0, 4.0)];
            let mut flat = |_: [f64; 2], _: [f64; 2], _: [f64; 2]| [0.5, 0.5, 1.0, 1.0];
            let r = normal(&mut flat, uv, &defaults(), 0.5, 1.0, false, n, t, b);
            for k in 0..3 {
                assert!((r[k] - n[k]).abs() < 1e-12, "{r:?}");
            }
            let mut bumpy = |c: [f64; 2], _: [f64; 2], _: [f64; 2]| {
                [0.5 + 0.4 * c[0].sin(), 0.5 + 0.4 * c[1].cos(), 0.9, 1.0]
            };
            let r = normal(&mut bumpy, uv, &defaults(), 0.3, 0.0, true, n, t, b);
            for k in 0..3 {
                assert!((r[k] - n[k]).abs() < 1e-12, "{r:?}");
            }
            let r = normal(&mut bumpy, uv, &defaults(), 0.5, 1.0, false, n, t, b);
            let len = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
            assert!((len - 1.0).abs() < 1e-12, "{r:?}");
        }
    }

    #[test]
    fn normal_map_tangent_follows_the_tile_rotation() {
        // every tile rotated by exactly 90 degrees; the sample (0.75, 0.5, 0.75) is the
        // tangent-space normal (0.5, 0, 0.5). With the v flip, the image's +u axis lies
        // along the surface's +B after the rotation, and the tangent frame turns with it:
        // the result is normalize(0.5*B + 0.5*N).
        let n = [0.0f64, 0.0, 1.0];
        let t = [1.0, 0.0, 0.0];
        let b = [0.0, 1.0, 0.0];
        let p = Params {
            rotation_range: [90.0, 90.0],
            ..defaults::<f64>()
        };
        let mut s = |_: [f64; 2], _: [f64; 2], _: [f64; 2]| [0.75, 0.5, 0.75, 1.0];
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for uv in [[0.1, 0.2], [0.7, 0.4], [-2.0, 5.5]] {
            let r = normal(&mut s, uv, &p, 0.5, 1.0, false, n, t, b);
            assert!(r[0].abs() < 1e-12 && (r[1] - h).abs() < 1e-12, "{r:?}");
            assert!((r[2] - h).abs() < 1e-12, "{r:?}");
            // and the texture coordinates turn by +90 degrees about the tile centre:
            // moving +x on the surface moves +y in the texture
            let coord = [uv[0], 1.0 - uv[1]];
            let e = 1e-6;
            let d0 = coord_of(
                coord,
                &Params {
                    scale: 0.0,
                    offset: 0.0,
                    ..p
                },
            );
            let d1 = coord_of(
                [coord[0] + e, coord[1]],
                &Params {
                    scale: 0.0,
                    offset: 0.0,
                    ..p
                },
            );
            for i in 0..3 {
                let dc = [
                    d1.coords[i][0] - d0.coords[i][0],
                    d1.coords[i][1] - d0.coords[i][1],
                ];
                assert!(dc[0].abs() < 1e-12 && (dc[1] - e).abs() < 1e-12, "{dc:?}");
            }
            // flip_g: (0.75, 0.5, 0.75) is unchanged in g, so the result is too
            let r2 = normal(&mut s, uv, &p, 0.5, 1.0, true, n, t, b);
            assert_eq!(r, r2);
        }
        // flip_g on g = 0.75 tilts towards -B' (the rotated bitangent is -T)
        let mut g = |_: [f64; 2], _: [f64; 2], _: [f64; 2]| [0.5, 0.75, 0.75, 1.0];
        let r = normal(&mut g, [0.3, 0.3], &p, 0.5, 1.0, true, n, t, b);
        assert!((r[0] - h).abs() < 1e-12 && r[1].abs() < 1e-12, "{r:?}");
    }

    const EXTREMES: [f64; 13] = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        1e-38,
        1e-45,
        1e30,
        -1e30,
        3.4e38,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];

    fn sweep<T: Real>() -> usize {
        let ex: Vec<T> = EXTREMES.iter().map(|&x| T::lit(x)).collect();
        let mut calls = 0usize;
        // the closure returns the coordinate-dependent value, an extreme, or NaN
        let mut s = |c: [T; 2], dx: [T; 2], dy: [T; 2]| {
            calls += 1;
            [c[0], c[1] * dx[0], dy[1], T::ONE]
        };
        let mut runs = 0usize;
        for &u in &ex {
            for &v in &ex {
                for &x in &[T::ZERO, T::lit(1e30), T::lit(f64::NAN)] {
                    let p = [
                        defaults::<T>(),
                        identity::<T>(),
                        Params {
                            rotation: x,
                            rotation_range: [x, -x],
                            ..defaults()
                        },
                        Params {
                            scale: x,
                            scale_range: [T::ZERO, x],
                            ..defaults()
                        },
                        Params {
                            scale_range: [T::ZERO, T::ZERO],
                            ..defaults()
                        },
                        Params {
                            offset: x,
                            offset_range: [-x, x],
                            ..defaults()
                        },
                        Params {
                            rotation: u,
                            rotation_range: [v, x],
                            scale: v,
                            scale_range: [x, u],
                            offset: u,
                            offset_range: [x, v],
                        },
                    ];
                    for p in &p {
                        let uv = [u, v];
                        let _ = hextile_coord(
                            uv,
                            [x, u],
                            [v, x],
                            p.rotation,
                            p.rotation_range,
                            p.scale,
                            p.scale_range,
                            p.offset,
                            p.offset_range,
                        );
                        let _ = image(&mut s, uv, [x, v], p, u, v);
                        let _ = image(&mut s, uv, [T::ONE; 2], p, x, u);
                        let _ = normal(&mut s, uv, p, v, x, true, [u, v, x], [x, u, v], [v, x, u]);
                        let _ = normal(
                            &mut s,
                            uv,
                            p,
                            x,
                            u,
                            false,
                            [T::ZERO; 3],
                            [T::ZERO; 3],
                            [T::ZERO; 3],
                        );
                        runs += 1;
                    }
                }
                let _ = compute_blend_weights([u, v, u], [v, u, v], u);
                let _ = schlick_gain(u, v);
                let _ = hextile_hash([u, v]);
            }
        }
        assert_eq!(calls, runs * 12);
        runs
    }

    #[test]
    fn no_panic_on_extreme_inputs() {
        assert!(sweep::<f32>() > 3000);
        assert!(sweep::<f64>() > 3000);
        // huge coordinates: the tile ids saturate (and `base + 1` wraps) instead of
        // overflowing; the skewed coordinates are integers there, so the weights stay finite
        for c in [1e30f32, -1e30, 5e37, 2147483520.0, -2147483648.0, 6.2e8] {
            let d = coord_of([c, c], &defaults());
            assert!(d.weights.iter().all(|w| w.is_finite()), "{c}: {d:?}");
        }
        // beyond f32 range after the sqrt(3)*2 scaling: fract(inf) is NaN, and so are the
        // weights that depend on it (GLSL's IEEE result), no panic
        let d = coord_of([3.4e38f32, 0.0], &defaults());
        assert!(d.weights[0].is_nan() && d.weights[2].is_nan(), "{d:?}");
    }

    #[test]
    fn f32_and_f64_agree_on_ordinary_inputs() {
        let mut rng = Rng(0xf32f_64f6_4000_0006);
        let mut worst = [0.0f64; 3];
        for _ in 0..2000 {
            let uv = [rng.range(0.0, 1.0), rng.range(0.0, 1.0)];
            let tiling = [rng.range(0.5, 2.0), rng.range(0.5, 2.0)];
            let uv32 = uv.map(|x| x as f32);
            let t32 = tiling.map(|x| x as f32);
            // without randomization the two precisions differ only by rounding
            let a = image(&mut field_s::<f64>, uv, tiling, &identity(), 0.5, 0.5);
            let b = image(&mut field_s::<f32>, uv32, t32, &identity(), 0.5, 0.5);
            for k in 0..4 {
                worst[0] = worst[0].max((a[k] - b[k] as f64).abs());
            }
            // with the default randomization: the tile choice, weights and hashes are the
            // f32 ones in both (`Tiles`), so the coordinates differ by rounding only
            let c64 = coord_of([uv[0] * tiling[0], 1.0 - uv[1] * tiling[1]], &defaults());
            let c32 = coord_of([uv32[0] * t32[0], 1.0 - uv32[1] * t32[1]], &defaults());
            for i in 0..3 {
                worst[1] = worst[1].max((c64.weights[i] - c32.weights[i] as f64).abs());
                for k in 0..2 {
                    worst[2] = worst[2].max((c64.coords[i][k] - c32.coords[i][k] as f64).abs());
                }
            }
        }
        eprintln!(
            "f32 vs f64: image {:e}, weights {:e}, coords {:e}",
            worst[0], worst[1], worst[2]
        );
        assert!(worst[0] < 2e-5, "{worst:?}");
        assert!(worst[1] < 1e-5, "{worst:?}");
        assert!(worst[2] < 1e-5, "{worst:?}");
    }
}
