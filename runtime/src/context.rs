//! The host's description of one shading point.

use core::mem::offset_of;

/// How many texture-coordinate sets a [`ShadingContext`] carries.
pub const MAX_TEXCOORDS: usize = 4;
/// How many geometric-color sets a [`ShadingContext`] carries.
pub const MAX_GEOMCOLORS: usize = 2;

/// The identity 4x4 matrix, row-major.
pub const IDENTITY44: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// A named geometric property's value (`geompropvalue`), typed by its lane count.
#[derive(Clone, Debug, PartialEq)]
pub enum GeomPropValue {
    /// A float-based value (float 1 lane, vector2 2, color3/vector3 3, color4/vector4 4).
    Floats(Vec<f32>),
    /// An integer.
    Integer(i32),
    /// A boolean.
    Boolean(bool),
    /// A string or filename.
    String(String),
}

/// One named geometric property.
#[derive(Clone, Debug, PartialEq)]
pub struct GeomProp {
    /// Its name (the `geomprop` input of `geompropvalue`).
    pub name: String,
    /// Its value.
    pub value: GeomPropValue,
}

/// Everything a material may read at one shading point.
///
/// Defaults ([`ShadingContext::default`]) follow the MaterialX specification where it has
/// one: frame 1.0, time 0.0, identity transforms; positions, texture coordinates and
/// geometric colors 0; normal (0, 0, 1), tangent (1, 0, 0), bitangent (0, 1, 0); no named
/// properties (a `geompropvalue` then gives its `default` input); no footprint (texture
/// lookups use level 0 and `splitlr`/`splittb` use a hard step).
///
/// The fixed-size part is `#[repr(C)]` so that generated code can read fields at fixed
/// offsets; `geomprops` comes last.
#[derive(Clone, Debug, PartialEq)]
#[repr(C)]
pub struct ShadingContext {
    /// Position in object space.
    pub position_object: [f32; 3],
    /// Position in world space.
    pub position_world: [f32; 3],
    /// Shading normal in object space.
    pub normal_object: [f32; 3],
    /// Shading normal in world space.
    pub normal_world: [f32; 3],
    /// Tangent in object space (of texture-coordinate set 0).
    pub tangent_object: [f32; 3],
    /// Tangent in world space.
    pub tangent_world: [f32; 3],
    /// Bitangent in object space.
    pub bitangent_object: [f32; 3],
    /// Bitangent in world space.
    pub bitangent_world: [f32; 3],
    /// Texture coordinates by set index (u, v, w); a vector2 `texcoord` reads (u, v).
    pub texcoord: [[f32; 3]; MAX_TEXCOORDS],
    /// Geometric colors by set index (RGBA).
    pub geomcolor: [[f32; 4]; MAX_GEOMCOLORS],
    /// The frame number.
    pub frame: f32,
    /// The time in seconds.
    pub time: f32,
    /// Object-to-world matrix, row-major, row vectors (`p' = p * M`).
    pub object_to_world: [f32; 16],
    /// World-to-object matrix, row-major.
    pub world_to_object: [f32; 16],
    /// Texture-coordinate derivatives of set 0 along the screen x and y axes (a path
    /// tracer's ray differentials): (du/dx, dv/dx, du/dy, dv/dy). All zero: no footprint.
    pub footprint: [f32; 4],
    /// Position derivatives along the screen x and y axes: dP/dx and dP/dy in object space,
    /// then in world space. All zero: no footprint (coordinates derived from position,
    /// such as triplanar projection's, then sample level 0).
    pub position_derivs: [[f32; 3]; 4],
    /// Named geometric properties.
    pub geomprops: Vec<GeomProp>,
}

/// The words of a [`ShadingContext`]'s fixed part (everything but `geomprops`).
const CONTEXT_WORDS: usize = offset_of!(ShadingContext, geomprops) / 4;
const _: () = assert!(
    CONTEXT_WORDS <= 128,
    "ContextReads keeps a bit per word in a u128"
);

/// Which parts of a [`ShadingContext`] a compiled material reads: a bit per f32 word of the
/// fixed part, and whether it looks up named properties (`geomprops`). A host that fills
/// contexts for one material (a bake, a batch of hits) need only set these; a field outside
/// them never changes a result.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ContextReads {
    words: u128,
    /// The material reads named properties (`geompropvalue`).
    pub geomprops: bool,
}

impl ContextReads {
    /// Every field.
    pub const ALL: ContextReads = ContextReads {
        words: if CONTEXT_WORDS == 128 {
            u128::MAX
        } else {
            (1u128 << CONTEXT_WORDS) - 1
        },
        geomprops: true,
    };

    /// Adds the f32 word at byte offset `offset` of the fixed part.
    pub fn insert(&mut self, offset: usize) {
        assert!(
            offset / 4 < CONTEXT_WORDS,
            "offset {offset} is past the context's fields"
        );
        self.words |= 1u128 << (offset / 4);
    }

    /// Both sets' parts.
    pub fn union(self, other: ContextReads) -> ContextReads {
        ContextReads {
            words: self.words | other.words,
            geomprops: self.geomprops || other.geomprops,
        }
    }

    /// Whether the word at byte offset `offset` is in this set.
    pub fn reads(&self, offset: usize) -> bool {
        offset / 4 < CONTEXT_WORDS && self.words >> (offset / 4) & 1 == 1
    }

    /// How many words of the fixed part are in this set.
    pub fn words(&self) -> u32 {
        self.words.count_ones()
    }
}

impl Default for ShadingContext {
    fn default() -> Self {
        ShadingContext {
            position_object: [0.0; 3],
            position_world: [0.0; 3],
            normal_object: [0.0, 0.0, 1.0],
            normal_world: [0.0, 0.0, 1.0],
            tangent_object: [1.0, 0.0, 0.0],
            tangent_world: [1.0, 0.0, 0.0],
            bitangent_object: [0.0, 1.0, 0.0],
            bitangent_world: [0.0, 1.0, 0.0],
            texcoord: [[0.0; 3]; MAX_TEXCOORDS],
            geomcolor: [[0.0; 4]; MAX_GEOMCOLORS],
            frame: 1.0,
            time: 0.0,
            object_to_world: IDENTITY44,
            world_to_object: IDENTITY44,
            footprint: [0.0; 4],
            position_derivs: [[0.0; 3]; 4],
            geomprops: Vec::new(),
        }
    }
}

impl ShadingContext {
    /// Every float field, in declaration order (positions, normals, tangents, bitangents,
    /// texture coordinates, geometric colors, frame, time, footprint), then the two
    /// transforms when `transforms`; not `position_derivs`. For filling a context with test
    /// or fuzz values.
    pub fn floats_mut(&mut self, transforms: bool) -> impl Iterator<Item = &mut f32> {
        let ShadingContext {
            position_object,
            position_world,
            normal_object,
            normal_world,
            tangent_object,
            tangent_world,
            bitangent_object,
            bitangent_world,
            texcoord,
            geomcolor,
            frame,
            time,
            object_to_world,
            world_to_object,
            footprint,
            ..
        } = self;
        let vectors = [
            position_object,
            position_world,
            normal_object,
            normal_world,
            tangent_object,
            tangent_world,
            bitangent_object,
            bitangent_world,
        ];
        let (o2w, w2o): (&mut [f32], &mut [f32]) = if transforms {
            (object_to_world, world_to_object)
        } else {
            (&mut [], &mut [])
        };
        vectors
            .into_iter()
            .flatten()
            .chain(texcoord.iter_mut().flatten())
            .chain(geomcolor.iter_mut().flatten())
            .chain([frame, time])
            .chain(footprint.iter_mut())
            .chain(o2w.iter_mut())
            .chain(w2o.iter_mut())
    }

    /// The context whose every numeric field (positions, frames, texture coordinates,
    /// colors, frame, time, transforms, derivatives) is `x`, with no named properties: the
    /// extreme shading points of differential and stability tests.
    pub fn filled(x: f32) -> ShadingContext {
        ShadingContext {
            position_object: [x; 3],
            position_world: [x; 3],
            normal_object: [x; 3],
            normal_world: [x; 3],
            tangent_object: [x; 3],
            tangent_world: [x; 3],
            bitangent_object: [x; 3],
            bitangent_world: [x; 3],
            texcoord: [[x; 3]; MAX_TEXCOORDS],
            geomcolor: [[x; 4]; MAX_GEOMCOLORS],
            frame: x,
            time: x,
            object_to_world: [x; 16],
            world_to_object: [x; 16],
            footprint: [x; 4],
            position_derivs: [[x; 3]; 4],
            geomprops: vec![],
        }
    }

    /// The context of the bake convention (../shared/oracle/README.md): texture coordinates
    /// (u, v) in every set, position (2u - 1, 2v - 1, 0) in object and world space, the
    /// default frame of normal, tangent and bitangent, identity transforms.
    pub fn bake(u: f32, v: f32) -> ShadingContext {
        let p = [2.0 * u - 1.0, 2.0 * v - 1.0, 0.0];
        ShadingContext {
            position_object: p,
            position_world: p,
            texcoord: [[u, v, 0.0]; MAX_TEXCOORDS],
            ..ShadingContext::default()
        }
    }

    /// The context of pixel (`col`, `row`) of a `width` x `height` bake: uv at the pixel
    /// center, (u, v) = ((col + 0.5) / width, 1 - (row + 0.5) / height) (row 0 is the top),
    /// as [`ShadingContext::bake`], with a footprint of one pixel (du/dx = 1/width,
    /// dv/dy = -1/height, and the matching position derivatives dP/dx = (2/width, 0, 0),
    /// dP/dy = (0, -2/height, 0)).
    pub fn bake_pixel(col: usize, row: usize, width: usize, height: usize) -> ShadingContext {
        let mut ctx = ShadingContext::default();
        ctx.set_bake_pixel(col, row, width, height, false);
        ctx
    }

    /// [`ShadingContext::bake_pixel`] with the footprint pointing at the pixel's partner in
    /// its 2 x 2 quad (column `col ^ 1`, row `row ^ 1`): finite differences across it are
    /// then the coarse derivatives a GPU computes for the quad (`dFdx`, `dFdy`), up to a
    /// sign that every footprint use cancels (the derivative and the coordinate step flip
    /// together). For comparing with GPU bakes, such as the reference's.
    pub fn bake_pixel_quad(col: usize, row: usize, width: usize, height: usize) -> ShadingContext {
        let mut ctx = ShadingContext::default();
        ctx.set_bake_pixel(col, row, width, height, true);
        ctx
    }

    /// Sets the fields that [`ShadingContext::bake_pixel`] (or, with `quad`,
    /// [`ShadingContext::bake_pixel_quad`]) gives pixel (`col`, `row`): texture coordinates,
    /// positions, footprint and position derivatives; every other field is left as it is.
    /// On a context that one of them made, it gives exactly that function's context for the
    /// new pixel, without building one (a bake updates a run of contexts in place).
    pub fn set_bake_pixel(
        &mut self,
        col: usize,
        row: usize,
        width: usize,
        height: usize,
        quad: bool,
    ) {
        Self::set_bake_run(
            core::slice::from_mut(self),
            col,
            row,
            width,
            height,
            quad,
            &ContextReads::ALL,
        );
    }

    /// [`ShadingContext::set_bake_pixel`] of a run of pixels of one row, for only the fields
    /// in `reads` (a compiled material's `context_reads`): `ctxs[k]` is pixel (`col + k`,
    /// `row`), and those fields get exactly the values `set_bake_pixel` gives them, the
    /// others are left as they are. What depends on the row alone is computed once: what a
    /// bake pays per pixel.
    pub fn set_bake_run(
        ctxs: &mut [ShadingContext],
        col: usize,
        row: usize,
        width: usize,
        height: usize,
        quad: bool,
        reads: &ContextReads,
    ) {
        // Runs of at most 64 pixels, whose u coordinates are computed first in a loop of
        // divisions alone (which the compiler vectorizes).
        const RUN: usize = 64;
        for (i, run) in ctxs.chunks_mut(RUN).enumerate() {
            let c0 = col + i * RUN;
            let w = width.max(1) as f32;
            let mut us = [0f32; RUN];
            if let Ok(c) = i32::try_from(c0 + RUN) {
                // i32 to f32 converts four at a time (the same values as from usize).
                let c0 = c - RUN as i32;
                for (k, u) in us.iter_mut().enumerate() {
                    *u = ((c0 + k as i32) as f32 + 0.5) / w;
                }
            } else {
                for (k, u) in us.iter_mut().enumerate() {
                    *u = ((c0 + k) as f32 + 0.5) / w;
                }
            }
            Self::set_bake_run_of(run, c0, &us, row, width, height, quad, reads);
        }
    }

    /// [`ShadingContext::set_bake_run`] of at most 64 pixels whose u coordinates are `us`.
    #[allow(clippy::too_many_arguments)]
    fn set_bake_run_of(
        ctxs: &mut [ShadingContext],
        col: usize,
        us: &[f32; 64],
        row: usize,
        width: usize,
        height: usize,
        quad: bool,
        reads: &ContextReads,
    ) {
        let (w, h) = (width.max(1) as f32, height.max(1) as f32);
        let v = 1.0 - (row as f32 + 0.5) / h;
        let u = |k: usize| us[k];
        // Field by field, each a loop over the run without branches.
        let pos_object = reads.reads_field(Field::PositionObject);
        let pos_world = reads.reads_field(Field::PositionWorld);
        if pos_object || pos_world {
            for (k, c) in ctxs.iter_mut().enumerate() {
                let p = [2.0 * u(k) - 1.0, 2.0 * v - 1.0, 0.0];
                if pos_object {
                    c.position_object = p;
                }
                if pos_world {
                    c.position_world = p;
                }
            }
        }
        for i in 0..MAX_TEXCOORDS {
            if reads.reads_field(Field::Texcoord(i)) {
                for (k, c) in ctxs.iter_mut().enumerate() {
                    c.texcoord[i] = [u(k), v, 0.0];
                }
            }
        }
        // The quad's partner is the pixel to the left (above) for odd columns (rows).
        let sign = |odd: bool| if quad && odd { -1.0 } else { 1.0 };
        let sy = sign(row % 2 == 1);
        if reads.reads_field(Field::Footprint) {
            for (k, c) in ctxs.iter_mut().enumerate() {
                let sx = sign((col + k) % 2 == 1);
                c.footprint = [1.0 / w * sx, 0.0 * sx, 0.0 * sy, -1.0 / h * sy];
            }
        }
        if reads.reads_field(Field::PositionDerivs) {
            let dy = [0.0, -2.0 / h, 0.0].map(|x| x * sy);
            for (k, c) in ctxs.iter_mut().enumerate() {
                let sx = sign((col + k) % 2 == 1);
                let dx = [2.0 / w, 0.0, 0.0].map(|x| x * sx);
                c.position_derivs = [dx, dy, dx, dy];
            }
        }
    }

    /// [`ShadingContext::set_bake_run`] for another row of the same pixels: on contexts
    /// that `set_bake_run(ctxs, col, r, width, height, quad, reads)` set, this gives
    /// exactly what `set_bake_run(ctxs, col, row, width, height, quad, reads)` would, by
    /// writing only the fields that depend on the row (`v`, the positions' `y`, the
    /// footprint's and the position derivatives' steps in `y`): a bake that keeps a
    /// context per column writes a word or two per pixel and row instead of every field.
    pub fn set_bake_row(
        ctxs: &mut [ShadingContext],
        row: usize,
        height: usize,
        quad: bool,
        reads: &ContextReads,
    ) {
        let h = height.max(1) as f32;
        let v = 1.0 - (row as f32 + 0.5) / h;
        let py = 2.0 * v - 1.0;
        let pos_object = reads.reads_field(Field::PositionObject);
        let pos_world = reads.reads_field(Field::PositionWorld);
        if pos_object || pos_world {
            for c in ctxs.iter_mut() {
                if pos_object {
                    c.position_object[1] = py;
                }
                if pos_world {
                    c.position_world[1] = py;
                }
            }
        }
        for i in 0..MAX_TEXCOORDS {
            if reads.reads_field(Field::Texcoord(i)) {
                for c in ctxs.iter_mut() {
                    c.texcoord[i][1] = v;
                }
            }
        }
        // As in `set_bake_run_of`: the quad's partner is the pixel above for odd rows.
        let sy = if quad && row % 2 == 1 { -1.0 } else { 1.0 };
        if reads.reads_field(Field::Footprint) {
            for c in ctxs.iter_mut() {
                c.footprint[2] = 0.0 * sy;
                c.footprint[3] = -1.0 / h * sy;
            }
        }
        if reads.reads_field(Field::PositionDerivs) {
            let dy = [0.0, -2.0 / h, 0.0].map(|x| x * sy);
            for c in ctxs.iter_mut() {
                c.position_derivs[1] = dy;
                c.position_derivs[3] = dy;
            }
        }
    }

    /// Sets every word of the fixed part that `reads` leaves out to `x`, and removes the
    /// named properties when `reads` has none: a context on which the material that reads
    /// `reads` gives the same results as on `self` (what tests check).
    pub fn set_unread(&mut self, reads: &ContextReads, x: f32) {
        for (k, w) in self.words_mut().iter_mut().enumerate() {
            if !reads.reads(4 * k) {
                *w = x;
            }
        }
        if !reads.geomprops {
            self.geomprops.clear();
        }
    }

    /// Component `component` of `field`, or `None` where there is none (a set index past
    /// the arrays, a component past the field's words).
    pub fn get(&self, field: Field, component: usize) -> Option<f32> {
        let at = field.offset()?;
        (component < field.words()).then(|| self.words()[at / 4 + component])
    }

    /// The fixed part as its f32 words, in memory order (word `k` is at byte `4k`).
    fn words(&self) -> &[f32; CONTEXT_WORDS] {
        // SAFETY: as in `words_mut`, of a shared borrow.
        unsafe { &*(self as *const ShadingContext as *const [f32; CONTEXT_WORDS]) }
    }

    /// The fixed part as its f32 words, in memory order (word `k` is at byte `4k`).
    fn words_mut(&mut self) -> &mut [f32; CONTEXT_WORDS] {
        // The last fixed field, `position_derivs`, ends where `geomprops` starts.
        const _: () = assert!(
            offset_of!(ShadingContext, position_derivs) + core::mem::size_of::<[[f32; 3]; 4]>()
                == 4 * CONTEXT_WORDS
        );
        // SAFETY: the fixed part of this #[repr(C)] struct is CONTEXT_WORDS f32 words from
        // its start: every field before `geomprops` is an f32 or an array of them (align 4,
        // so no padding between them), the first is at offset 0, and the last ends at word
        // CONTEXT_WORDS (checked above). The borrow of `self` covers them.
        unsafe { &mut *(self as *mut ShadingContext as *mut [f32; CONTEXT_WORDS]) }
    }

    /// The named property `name`, if the host set it.
    pub fn geomprop(&self, name: &str) -> Option<&GeomPropValue> {
        self.geomprops
            .iter()
            .find(|p| p.name == name)
            .map(|p| &p.value)
    }

    /// What `geompropvalue` reads of property `name`, when the host set it with the
    /// wanted kind: `kind` 0 is `lanes` floats (1 to 4; their bits), 1 an integer (its
    /// bits), 2 a boolean (0 or 1). String properties are never read (a shading context
    /// does not outlive the call that reads it): the node's default applies.
    pub fn geomprop_words(&self, name: &str, kind: i32, lanes: usize) -> Option<[u32; 4]> {
        let mut w = [0u32; 4];
        match (kind, self.geomprop(name)?) {
            (0, GeomPropValue::Floats(l)) if l.len() == lanes && lanes <= 4 => {
                for (o, x) in w.iter_mut().zip(l) {
                    *o = x.to_bits();
                }
            }
            (1, GeomPropValue::Integer(i)) => w[0] = *i as u32,
            (2, GeomPropValue::Boolean(b)) => w[0] = *b as u32,
            _ => return None,
        }
        Some(w)
    }
}

/// A field of a [`ShadingContext`]'s fixed part, for addressing it by name: where it is and
/// how many f32 words it has (a host that keeps its shading points as arrays, see
/// [`SoaPoints`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Field {
    /// `position_object` (3 words).
    PositionObject,
    /// `position_world` (3).
    PositionWorld,
    /// `normal_object` (3).
    NormalObject,
    /// `normal_world` (3).
    NormalWorld,
    /// `tangent_object` (3).
    TangentObject,
    /// `tangent_world` (3).
    TangentWorld,
    /// `bitangent_object` (3).
    BitangentObject,
    /// `bitangent_world` (3).
    BitangentWorld,
    /// `texcoord[i]`, i < [`MAX_TEXCOORDS`] (3).
    Texcoord(usize),
    /// `geomcolor[i]`, i < [`MAX_GEOMCOLORS`] (4).
    GeomColor(usize),
    /// `frame` (1).
    Frame,
    /// `time` (1).
    Time,
    /// `object_to_world` (16, row-major).
    ObjectToWorld,
    /// `world_to_object` (16).
    WorldToObject,
    /// `footprint` (4).
    Footprint,
    /// `position_derivs` (12: dP/dx, dP/dy in object space, then in world space).
    PositionDerivs,
}

impl Field {
    /// Every field, in memory order.
    pub fn all() -> impl Iterator<Item = Field> {
        use Field::*;
        let fixed = [
            PositionObject,
            PositionWorld,
            NormalObject,
            NormalWorld,
            TangentObject,
            TangentWorld,
            BitangentObject,
            BitangentWorld,
        ];
        fixed
            .into_iter()
            .chain((0..MAX_TEXCOORDS).map(Texcoord))
            .chain((0..MAX_GEOMCOLORS).map(GeomColor))
            .chain([
                Frame,
                Time,
                ObjectToWorld,
                WorldToObject,
                Footprint,
                PositionDerivs,
            ])
    }

    /// Its byte offset in a [`ShadingContext`], or `None` for a set index past the arrays.
    pub fn offset(self) -> Option<usize> {
        use Field::*;
        Some(match self {
            PositionObject => offset_of!(ShadingContext, position_object),
            PositionWorld => offset_of!(ShadingContext, position_world),
            NormalObject => offset_of!(ShadingContext, normal_object),
            NormalWorld => offset_of!(ShadingContext, normal_world),
            TangentObject => offset_of!(ShadingContext, tangent_object),
            TangentWorld => offset_of!(ShadingContext, tangent_world),
            BitangentObject => offset_of!(ShadingContext, bitangent_object),
            BitangentWorld => offset_of!(ShadingContext, bitangent_world),
            Texcoord(i) if i < MAX_TEXCOORDS => offset_of!(ShadingContext, texcoord) + 12 * i,
            GeomColor(i) if i < MAX_GEOMCOLORS => offset_of!(ShadingContext, geomcolor) + 16 * i,
            Texcoord(_) | GeomColor(_) => return None,
            Frame => offset_of!(ShadingContext, frame),
            Time => offset_of!(ShadingContext, time),
            ObjectToWorld => offset_of!(ShadingContext, object_to_world),
            WorldToObject => offset_of!(ShadingContext, world_to_object),
            Footprint => offset_of!(ShadingContext, footprint),
            PositionDerivs => offset_of!(ShadingContext, position_derivs),
        })
    }

    /// Its number of f32 words.
    pub fn words(self) -> usize {
        use Field::*;
        match self {
            Frame | Time => 1,
            GeomColor(_) | Footprint => 4,
            ObjectToWorld | WorldToObject => 16,
            PositionDerivs => 12,
            _ => 3,
        }
    }
}

impl ContextReads {
    /// Whether any word of `field` is in this set.
    pub fn reads_field(&self, field: Field) -> bool {
        field
            .offset()
            .is_some_and(|at| (0..field.words()).any(|c| self.reads(at + 4 * c)))
    }

    /// The fields and components (word index within the field) in this set, in memory
    /// order: the arrays a host must give a [`SoaPoints`] for the material that reads it.
    pub fn fields(&self) -> impl Iterator<Item = (Field, usize)> + '_ {
        Field::all().flat_map(move |f| {
            let at = f.offset().unwrap_or(usize::MAX);
            (0..f.words()).filter_map(move |c| self.reads(at + 4 * c).then_some((f, c)))
        })
    }
}

/// Shading points kept as a structure of arrays: for some words of the context's fixed part
/// (a [`Field`]'s component), an array of one value per point; every other word, and the
/// named properties, are those of the `base` context, shared by all points. What a host that
/// keeps its hits as arrays hands a compiled material's `eval_soa`; it need only give the
/// words the material reads (its `context_reads`, [`ContextReads::fields`]).
#[derive(Clone, Debug)]
pub struct SoaPoints<'a> {
    len: usize,
    /// The context of every word not given as an array.
    pub base: ShadingContext,
    /// (word index, values) of the words given as arrays, in the order given.
    arrays: Vec<(usize, &'a [f32])>,
}

impl<'a> SoaPoints<'a> {
    /// `len` points whose every word is `base`'s until set.
    pub fn new(len: usize, base: ShadingContext) -> SoaPoints<'a> {
        SoaPoints {
            len,
            base,
            arrays: vec![],
        }
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Component `component` of `field` takes `values[i]` at point `i` (replacing an
    /// earlier array for it).
    ///
    /// # Panics
    /// If `values` does not have one value per point, or the field or component does not
    /// exist (a set index past the arrays, a component past the field's words).
    pub fn set(&mut self, field: Field, component: usize, values: &'a [f32]) -> &mut Self {
        assert_eq!(values.len(), self.len, "{field:?}: one value per point");
        let at = field
            .offset()
            .expect("no such texture-coordinate or color set");
        assert!(
            component < field.words(),
            "{field:?} has {} words",
            field.words()
        );
        let word = at / 4 + component;
        self.arrays.retain(|(w, _)| *w != word);
        self.arrays.push((word, values));
        self
    }

    /// Writes point `i`'s words that are in `reads` and given as arrays into `ctx`; the
    /// others are left as they are. On a clone of `base` that only this function has
    /// changed since, that gives point `i`'s context in every word of `reads`.
    pub fn write_point(&self, i: usize, reads: &ContextReads, ctx: &mut ShadingContext) {
        let words = ctx.words_mut();
        for &(w, values) in &self.arrays {
            if reads.reads(4 * w) {
                words[w] = values[i];
            }
        }
    }

    /// These points with only the arrays of words in `reads` (the others then read as
    /// `base`'s, which does not change what a material that reads only `reads` gives):
    /// [`SoaPoints::write_point`] then need not test each word.
    pub fn only(&self, reads: &ContextReads) -> SoaPoints<'a> {
        SoaPoints {
            len: self.len,
            base: self.base.clone(),
            arrays: self
                .arrays
                .iter()
                .filter(|(w, _)| reads.reads(4 * w))
                .copied()
                .collect(),
        }
    }

    /// Point `i`'s whole context (allocates; [`SoaPoints::write_point`] does not).
    pub fn point(&self, i: usize) -> ShadingContext {
        let mut c = self.base.clone();
        self.write_point(i, &ContextReads::ALL, &mut c);
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bake_row_gives_the_bake_run_of_that_row() {
        // Every combination of the fields read, both derivative modes, even and odd rows.
        let fields = [
            Field::PositionObject,
            Field::PositionWorld,
            Field::Texcoord(0),
            Field::Texcoord(1),
            Field::Footprint,
            Field::PositionDerivs,
        ];
        for mask in 0..(1u32 << fields.len()) {
            let mut reads = ContextReads::default();
            for (k, f) in fields.iter().enumerate() {
                if mask & (1 << k) != 0 {
                    let at = f.offset().unwrap();
                    for w in 0..f.words() {
                        reads.insert(at + 4 * w);
                    }
                }
            }
            for quad in [false, true] {
                for (col, width, height, r0, r1) in [
                    (5usize, 70usize, 9usize, 0usize, 3usize),
                    (64, 200, 1000, 7, 8),
                    (0, 3, 1, 0, 0),
                ] {
                    let mut a = vec![ShadingContext::bake_pixel(1, 1, 2, 2); 70];
                    let mut b = a.clone();
                    ShadingContext::set_bake_run(&mut a, col, r0, width, height, quad, &reads);
                    ShadingContext::set_bake_row(&mut a, r1, height, quad, &reads);
                    ShadingContext::set_bake_run(&mut b, col, r1, width, height, quad, &reads);
                    for (x, y) in a.iter().zip(&b) {
                        assert_eq!(
                            x.words().map(f32::to_bits),
                            y.words().map(f32::to_bits),
                            "reads {mask:b}, quad {quad}, rows {r0} -> {r1}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn a_bake_run_gives_each_pixel_its_coordinates() {
        // Runs longer than one chunk of 64, starting mid-row, and columns beyond i32.
        for (col, width, height) in [
            (13usize, 1024usize, 512usize),
            (0, 7, 3),
            (1, 3000, 2),
            (3_000_000_000, 4_000_000_000, 5),
        ] {
            let row = height / 2;
            let mut ctxs = vec![ShadingContext::default(); 150];
            ShadingContext::set_bake_run(
                &mut ctxs,
                col,
                row,
                width,
                height,
                false,
                &ContextReads::ALL,
            );
            let v = 1.0 - (row as f32 + 0.5) / height as f32;
            for (k, c) in ctxs.iter().enumerate() {
                let u = ((col + k) as f32 + 0.5) / width as f32;
                assert_eq!(
                    c.texcoord[0].map(f32::to_bits),
                    [u, v, 0.0].map(f32::to_bits)
                );
                let p = [2.0 * u - 1.0, 2.0 * v - 1.0, 0.0];
                assert_eq!(c.position_object.map(f32::to_bits), p.map(f32::to_bits));
            }
        }
    }
}
