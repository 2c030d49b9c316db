//! CPU texture baking with the reference oracle's convention (../shared/oracle/README.md):
//! an N x M image per output, pixel (col, row) shaded at
//! `ShadingContext::bake_pixel(col, row, N, M)` (row 0 at the top, a footprint of one
//! pixel), the output mapped to RGBA as the oracle does: float, boolean and integer
//! `(x, x, x, 1)`, vector2 `(x, y, 0, 1)`, vector3/color3 `(x, y, z, 1)`, vector4/color4
//! `(x, y, z, w)`. Matrices, strings and shaders are not bakeable (their status says so).
//!
//! Work in progress for issue 6 (the `mxjit bake` command): the library part.

use std::sync::Arc;

use mxjit_runtime::ShadingContext;

use crate::codegen::{CompiledMaterial, OptLevel};
use crate::document::Document;
use crate::interp::Interp;
use crate::ir::{BuildOptions, Request};
use crate::library::Library;
use crate::texture::TextureStore;
use crate::types::Type;

/// Which evaluator bakes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    /// The Cranelift JIT (`OptLevel::Speed`).
    Jit,
    /// The f32 interpreter.
    Interp,
    /// The f64 interpreter.
    Interp64,
}

/// One baked output.
#[derive(Clone, Debug)]
pub struct Baked {
    /// The output's element path.
    pub name: String,
    /// Its type.
    pub ty: Type,
    /// `ok`, or why it was not baked.
    pub status: String,
    /// RGBA pixels, rows top to bottom (empty unless `status` is `ok`).
    pub pixels: Vec<[f32; 4]>,
}

/// The RGBA of an output's lanes, as the oracle maps types.
fn rgba(ty: &Type, words: &[f32]) -> Option<[f32; 4]> {
    let w = |i: usize| words.get(i).copied().unwrap_or(0.0);
    Some(match ty {
        Type::Integer => {
            let x = w(0).to_bits() as i32 as f32;
            [x, x, x, 1.0]
        }
        Type::Boolean | Type::Float => [w(0), w(0), w(0), 1.0],
        Type::Vector2 => [w(0), w(1), 0.0, 1.0],
        Type::Vector3 | Type::Color3 => [w(0), w(1), w(2), 1.0],
        Type::Vector4 | Type::Color4 => [w(0), w(1), w(2), w(3)],
        _ => return None,
    })
}

/// Bakes each path of `doc` at `width` x `height` with `engine` on `threads` threads (at
/// least 1), reading textures through `store`.
#[allow(clippy::too_many_arguments)]
pub fn bake(
    doc: &Arc<Document>,
    lib: &Library,
    paths: &[String],
    width: usize,
    height: usize,
    engine: Engine,
    threads: usize,
    store: &Arc<TextureStore>,
) -> Vec<Baked> {
    paths
        .iter()
        .map(|p| bake_one(doc, lib, p, width, height, engine, threads.max(1), store))
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn bake_one(
    doc: &Arc<Document>,
    lib: &Library,
    path: &str,
    width: usize,
    height: usize,
    engine: Engine,
    threads: usize,
    store: &Arc<TextureStore>,
) -> Baked {
    let fail = |ty: Type, status: String| Baked {
        name: path.to_string(),
        ty,
        status,
        pixels: vec![],
    };
    let g = match crate::ir::build(
        lib,
        doc,
        &Request::Paths(vec![path.to_string()]),
        &BuildOptions::default(),
    ) {
        Ok(g) => g,
        Err(e) => return fail(Type::Float, format!("error: {e}")),
    };
    let ty = g.outputs[0].ty.clone();
    if rgba(&ty, &[0.0; 4]).is_none() {
        return fail(ty.clone(), format!("not bakeable: {ty} output"));
    }
    let bound = match crate::texture::bind(&g, store) {
        Ok(b) => b,
        Err(e) => return fail(ty, format!("error: {e}")),
    };
    let mut pixels = vec![[0.0f32; 4]; width * height];
    let rows_per = height.div_ceil(threads).max(1);
    let result: Result<(), String> = match engine {
        Engine::Jit => {
            let cm = match CompiledMaterial::compile_bound(&g, OptLevel::Speed, &bound) {
                Ok(c) => c,
                Err(e) => return fail(ty, format!("error: {e}")),
            };
            std::thread::scope(|s| {
                for (k, chunk) in pixels.chunks_mut(rows_per * width).enumerate() {
                    let (cm, ty) = (&cm, &ty);
                    s.spawn(move || {
                        let mut buf = vec![0.0f32; cm.lanes()];
                        for (i, px) in chunk.iter_mut().enumerate() {
                            let (col, row) = (i % width, k * rows_per + i / width);
                            cm.eval_into(
                                &ShadingContext::bake_pixel(col, row, width, height),
                                &mut buf,
                            );
                            *px = rgba(ty, &buf).unwrap_or([0.0; 4]);
                        }
                    });
                }
            });
            Ok(())
        }
        Engine::Interp | Engine::Interp64 => {
            let f64_mode = engine == Engine::Interp64;
            std::thread::scope(|s| {
                let mut handles = vec![];
                for (k, chunk) in pixels.chunks_mut(rows_per * width).enumerate() {
                    let (g, store) = (&g, store);
                    handles.push(s.spawn(move || -> Result<(), String> {
                        let eval =
                            |col: usize,
                             row: usize,
                             it32: &mut Option<Interp<'_, f32>>,
                             it64: &mut Option<Interp<'_, f64>>| {
                                let ctx = ShadingContext::bake_pixel(col, row, width, height);
                                let v = match (it32, it64) {
                                    (Some(it), _) => it.eval(&ctx)[0].bake_rgba(),
                                    (_, Some(it)) => it.eval(&ctx)[0].bake_rgba(),
                                    _ => None,
                                };
                                v.map(|p| p.map(|x| x as f32)).unwrap_or([0.0; 4])
                            };
                        let (mut it32, mut it64) = if f64_mode {
                            (
                                None,
                                Some(
                                    Interp::<f64>::with_store(g, store)
                                        .map_err(|e| e.to_string())?,
                                ),
                            )
                        } else {
                            (
                                Some(
                                    Interp::<f32>::with_store(g, store)
                                        .map_err(|e| e.to_string())?,
                                ),
                                None,
                            )
                        };
                        for (i, px) in chunk.iter_mut().enumerate() {
                            *px = eval(i % width, k * rows_per + i / width, &mut it32, &mut it64);
                        }
                        Ok(())
                    }));
                }
                handles
                    .into_iter()
                    .map(|h| {
                        h.join()
                            .unwrap_or_else(|_| Err("a bake thread panicked".into()))
                    })
                    .collect::<Result<Vec<()>, String>>()
                    .map(|_| ())
            })
        }
    };
    match result {
        Ok(()) => Baked {
            name: path.to_string(),
            ty,
            status: "ok".into(),
            pixels,
        },
        Err(e) => fail(ty, format!("error: {e}")),
    }
}

/// The file name the oracle gives an output's bake: the path with `/` replaced by `__`.
pub fn file_stem(output: &str) -> String {
    output.replace('/', "__")
}
