//! Integer hashing (Bob Jenkins' lookup3 finalisers, as in OSL `inthash` and
//! MaterialX `mx_noise.glsl`) and the float/lattice conversions shared by all
//! noise functions.
//!
//! All integer arithmetic wraps modulo 2^32. Keys are `i32` whose bits are
//! reinterpreted as `u32` (GLSL `uint(int)`).

use crate::real::Real;

/// Rotates `x` left by `k` bits (`0 < k < 32`).
#[inline(always)]
pub fn rotl32(x: u32, k: u32) -> u32 {
    x.rotate_left(k)
}

/// lookup3 `mix(a, b, c)`: six rounds of subtract / xor-rotate / add.
#[inline(always)]
pub fn bjmix(a: &mut u32, b: &mut u32, c: &mut u32) {
    *a = a.wrapping_sub(*c);
    *a ^= rotl32(*c, 4);
    *c = c.wrapping_add(*b);
    *b = b.wrapping_sub(*a);
    *b ^= rotl32(*a, 6);
    *a = a.wrapping_add(*c);
    *c = c.wrapping_sub(*b);
    *c ^= rotl32(*b, 8);
    *b = b.wrapping_add(*a);
    *a = a.wrapping_sub(*c);
    *a ^= rotl32(*c, 16);
    *c = c.wrapping_add(*b);
    *b = b.wrapping_sub(*a);
    *b ^= rotl32(*a, 19);
    *a = a.wrapping_add(*c);
    *c = c.wrapping_sub(*b);
    *c ^= rotl32(*b, 4);
    *b = b.wrapping_add(*a);
}

/// lookup3 `final(a, b, c)`; returns the final `c`.
#[inline(always)]
pub fn bjfinal(mut a: u32, mut b: u32, mut c: u32) -> u32 {
    c ^= b;
    c = c.wrapping_sub(rotl32(b, 14));
    a ^= c;
    a = a.wrapping_sub(rotl32(c, 11));
    b ^= a;
    b = b.wrapping_sub(rotl32(a, 25));
    c ^= b;
    c = c.wrapping_sub(rotl32(b, 16));
    a ^= c;
    a = a.wrapping_sub(rotl32(c, 4));
    b ^= a;
    b = b.wrapping_sub(rotl32(a, 14));
    c ^= b;
    c = c.wrapping_sub(rotl32(b, 24));
    c
}

/// The lookup3 initial value for `n` 32-bit keys: `0xdeadbeef + (n << 2) + 13`.
#[inline(always)]
pub const fn hash_seed(n: u32) -> u32 {
    0xdead_beef_u32.wrapping_add(n << 2).wrapping_add(13)
}

/// One-key hash (`mx_hash_int(int)`): `bjfinal(seed + x, seed, seed)`.
#[inline]
pub fn hash1(x: i32) -> u32 {
    let s = hash_seed(1);
    bjfinal(s.wrapping_add(x as u32), s, s)
}

/// Two-key hash (`mx_hash_int(int, int)`).
#[inline]
pub fn hash2(x: i32, y: i32) -> u32 {
    let s = hash_seed(2);
    bjfinal(s.wrapping_add(x as u32), s.wrapping_add(y as u32), s)
}

/// Three-key hash (`mx_hash_int(int, int, int)`).
#[inline]
pub fn hash3(x: i32, y: i32, z: i32) -> u32 {
    let s = hash_seed(3);
    bjfinal(
        s.wrapping_add(x as u32),
        s.wrapping_add(y as u32),
        s.wrapping_add(z as u32),
    )
}

/// The state after absorbing three keys and one `bjmix`, with the seed for
/// `n` keys (shared by the 4- and 5-key hashes and the vec3 cell noises).
#[inline(always)]
fn mixed3(n: u32, x: i32, y: i32, z: i32) -> (u32, u32, u32) {
    let s = hash_seed(n);
    let mut a = s.wrapping_add(x as u32);
    let mut b = s.wrapping_add(y as u32);
    let mut c = s.wrapping_add(z as u32);
    bjmix(&mut a, &mut b, &mut c);
    (a, b, c)
}

/// Four-key hash (`mx_hash_int(int, int, int, int)`).
#[inline]
pub fn hash4(x: i32, y: i32, z: i32, w: i32) -> u32 {
    let (a, b, c) = mixed3(4, x, y, z);
    bjfinal(a.wrapping_add(w as u32), b, c)
}

/// Five-key hash (`mx_hash_int(int, int, int, int, int)`).
#[inline]
pub fn hash5(x: i32, y: i32, z: i32, w: i32, v: i32) -> u32 {
    let (a, b, c) = mixed3(5, x, y, z);
    bjfinal(a.wrapping_add(w as u32), b.wrapping_add(v as u32), c)
}

/// Splits one hash into three 8-bit fields (OSL `sliceup`).
#[inline(always)]
fn slice3(h: u32) -> [u32; 3] {
    [h & 0xFF, (h >> 8) & 0xFF, (h >> 16) & 0xFF]
}

/// `mx_hash_vec3(int, int)`: the 8-bit slices of [`hash2`].
#[inline]
pub fn hash_vec3_2(x: i32, y: i32) -> [u32; 3] {
    slice3(hash2(x, y))
}

/// `mx_hash_vec3(int, int, int)`: the 8-bit slices of [`hash3`].
#[inline]
pub fn hash_vec3_3(x: i32, y: i32, z: i32) -> [u32; 3] {
    slice3(hash3(x, y, z))
}

/// `mx_bits_to_01`: `float(h) / float(0xffffffff)` in precision `T`.
///
/// In `f32` the divisor rounds to 2^32, so this is `f32(h) * 2^-32` (exactly
/// the reference), and it returns exactly `1.0` for `h >= 2^32 - 128`. In `f64`
/// both conversions are exact, so the result is `h / 4294967295`, which is
/// `1.0` only for `h = 0xffffffff`.
#[inline(always)]
pub fn bits_to_01<T: Real>(h: u32) -> T {
    T::from_u32(h) / T::from_u32(0xffff_ffff)
}

/// `mx_floor`: `int(floor(x))` with a saturating conversion.
///
/// NaN gives 0; values below `i32::MIN` (including `-inf`) give `i32::MIN` and
/// values above `i32::MAX` (including `+inf`) give `i32::MAX`. (GLSL leaves
/// these cases undefined.)
#[inline(always)]
pub fn floor_i32<T: Real>(x: T) -> i32 {
    x.floor().to_i32_sat()
}

/// `mx_floorfrac`: returns `(floor(x) as i32, x - float(floor(x)))`.
///
/// When `floor(x)` is representable as `i32` this is exactly the reference
/// (`x - float(i)`, in `[0, 1]`; it can be exactly `1.0` for tiny negative `x`
/// in `f32`). Otherwise (NaN, infinities and `|x| >= 2^31`, where GLSL is
/// undefined) the integer part saturates as in [`floor_i32`] and the
/// fraction is defined to be `0`. In `f32` every such value is an integer, so a
/// fraction of 0 is also the true fractional part; in `f64` it is a choice.
/// Consequently every noise built on this is finite for every input, and
/// constant along an axis once that coordinate leaves the `i32` range.
#[inline(always)]
pub fn floorfrac<T: Real>(x: T) -> (i32, T) {
    let f = x.floor();
    if f >= T::lit(-2_147_483_648.0) && f < T::lit(2_147_483_648.0) {
        let i = f.to_i32_sat();
        (i, x - T::from_i32(i))
    } else {
        (f.to_i32_sat(), T::ZERO)
    }
}
