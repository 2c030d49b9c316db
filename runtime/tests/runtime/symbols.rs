//! The symbol table: unique names, non-null addresses, consistent signatures,
//! and calls through the `extern "C"` pointers agree with the safe functions.

use std::collections::HashSet;

use mxjit_runtime::abi::{f32_entries, f64_entries, fixed_entries};
use mxjit_runtime::hash::hash4;
use mxjit_runtime::nodes::*;
use mxjit_runtime::noise::*;
use mxjit_runtime::{lookup, AbiType, SYMBOLS};

#[test]
fn names_unique_and_addresses_non_null() {
    let mut names = HashSet::new();
    for s in SYMBOLS {
        assert!(names.insert(s.name), "duplicate symbol {}", s.name);
        assert!(!s.addr.is_null(), "{} has a null address", s.name);
        assert!(s.name.starts_with("mxr_"), "{}", s.name);
        assert!(s.returns.len() <= 1, "{}", s.name);
    }
    // Every real entry exists in both precisions, with the float types swapped.
    for s in SYMBOLS.iter().filter(|s| s.name.ends_with("_f32")) {
        let stem = s.name.strip_suffix("_f32").unwrap();
        let d = lookup(&format!("{stem}_f64")).expect("f64 twin");
        let swap = |t: &AbiType| if *t == AbiType::F32 { AbiType::F64 } else { *t };
        assert_eq!(
            s.params.iter().map(swap).collect::<Vec<_>>(),
            d.params,
            "{stem}"
        );
        assert_eq!(
            s.returns.iter().map(swap).collect::<Vec<_>>(),
            d.returns,
            "{stem}"
        );
        assert!(!s.params.contains(&AbiType::F64) && !s.returns.contains(&AbiType::F64));
    }
    assert!(SYMBOLS.len() > 100);
}

#[test]
fn signatures() {
    let s = lookup("mxr_perlin3_f32").unwrap();
    assert_eq!(s.params, &[AbiType::F32; 3]);
    assert_eq!(s.returns, &[AbiType::F32]);
    assert_eq!(s.addr, f32_entries::mxr_perlin3 as *const u8);
    let s = lookup("mxr_perlin2_vec3_f64").unwrap();
    assert_eq!(s.params, &[AbiType::F64, AbiType::F64, AbiType::Ptr]);
    assert!(s.returns.is_empty());
    let s = lookup("mxr_fbm3_f32").unwrap();
    assert_eq!(
        s.params,
        &[
            AbiType::F32,
            AbiType::F32,
            AbiType::F32,
            AbiType::I32,
            AbiType::F32,
            AbiType::F32
        ]
    );
    let s = lookup("mxr_hash4").unwrap();
    assert_eq!(s.params, &[AbiType::I32; 4]);
    assert_eq!(s.returns, &[AbiType::I32]);
    let s = lookup("mxr_flake3d_f32").unwrap();
    assert_eq!(s.params.len(), 19);
    assert_eq!(&s.params[15..], &[AbiType::Ptr; 4]);
    assert!(lookup("mxr_no_such_entry").is_none());
}

#[test]
fn calls_through_pointers_match_safe_functions() {
    // Scalar results.
    let s = lookup("mxr_perlin3_f32").unwrap();
    let f: extern "C" fn(f32, f32, f32) -> f32 = unsafe { std::mem::transmute(s.addr) };
    assert_eq!(
        f(0.3, 0.7, 1.1).to_bits(),
        perlin3([0.3f32, 0.7, 1.1]).to_bits()
    );

    let s = lookup("mxr_perlin2_f64").unwrap();
    let f: extern "C" fn(f64, f64) -> f64 = unsafe { std::mem::transmute(s.addr) };
    assert_eq!(f(1.5, -2.25), perlin2([1.5f64, -2.25]));

    let s = lookup("mxr_fractal3d_float_f32").unwrap();
    let f: extern "C" fn(f32, i32, f32, f32, f32, f32, f32) -> f32 =
        unsafe { std::mem::transmute(s.addr) };
    assert_eq!(
        f(4.0, 5, 2.0, 0.5, 0.1, 0.2, 0.3),
        fractal3d_float(4.0, 5, 2.0, 0.5, [0.1f32, 0.2, 0.3])
    );

    let s = lookup("mxr_hash4").unwrap();
    let f: extern "C" fn(i32, i32, i32, i32) -> u32 = unsafe { std::mem::transmute(s.addr) };
    assert_eq!(f(1, 2, 3, 4), 0x0584_dec1);
    assert_eq!(f(-9, 2, 7, 4), hash4(-9, 2, 7, 4));

    // Vector results through an out pointer.
    let s = lookup("mxr_noise2d_vector4_f32").unwrap();
    type N4 = unsafe extern "C" fn(f32, f32, f32, f32, f32, f32, f32, *mut f32);
    let f: N4 = unsafe { std::mem::transmute(s.addr) };
    let mut out = [0.0f32; 4];
    unsafe { f(1.0, 2.0, 3.0, 4.0, 0.5, 0.3, 0.7, out.as_mut_ptr()) };
    assert_eq!(out, noise2d_vector4([1.0, 2.0, 3.0, 4.0], 0.5, [0.3, 0.7]));

    let s = lookup("mxr_worleynoise3d_vector3_f64").unwrap();
    type W3 = unsafe extern "C" fn(f64, f64, f64, f64, i32, *mut f64);
    let f: W3 = unsafe { std::mem::transmute(s.addr) };
    let mut out = [0.0f64; 3];
    unsafe { f(0.3, 0.7, 1.1, 0.9, 0, out.as_mut_ptr()) };
    assert_eq!(out, worleynoise3d_vector3([0.3, 0.7, 1.1], 0.9, 0));

    // Unaligned out pointer.
    let mut buf = [0u8; 17];
    let p = unsafe { buf.as_mut_ptr().add(1) } as *mut f32;
    unsafe { f32_entries::mxr_perlin3_vec3(0.3, 0.7, 1.1, p) };
    let got: Vec<f32> = (0..3)
        .map(|i| f32::from_ne_bytes(buf[1 + 4 * i..5 + 4 * i].try_into().unwrap()))
        .collect();
    assert_eq!(got, perlin3_vec3([0.3f32, 0.7, 1.1]));

    // The flake entry writes all four outputs.
    let (mut id, mut rand, mut presence, mut n) = (-1i32, -1.0f32, -1.0f32, [0.0f32; 3]);
    let mut found = false;
    for i in 0..200 {
        let x = i as f32 * 0.0137;
        unsafe {
            f32_entries::mxr_flake2d(
                0.01,
                0.2,
                1.0,
                x,
                0.31,
                0.0,
                0.0,
                1.0,
                1.0,
                0.0,
                0.0,
                0.0,
                1.0,
                0.0,
                &mut id,
                &mut rand,
                &mut presence,
                n.as_mut_ptr(),
            )
        };
        let want = mxjit_runtime::flake::flake2d(
            0.01f32,
            0.2,
            1.0,
            [x, 0.31],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
        );
        assert_eq!(
            (id, rand, presence, n),
            (want.id, want.rand, want.presence, want.flakenormal)
        );
        found |= want.presence > 0.0;
    }
    assert!(found, "coverage 1 should give some flakes");

    // Safe entries can be called directly too.
    assert_eq!(
        f64_entries::mxr_unifiednoise3d(
            0.3, 0.7, 1.1, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1, 3, 2.0, 0.5, 2, 0
        ),
        unifiednoise3d(
            [0.3f64, 0.7, 1.1],
            &UnifiedNoiseParams {
                noise_type: 2,
                ..Default::default()
            }
        )
    );
    assert_eq!(fixed_entries::mxr_hash2(0, 0), 0xdc3d_74f9);
}
