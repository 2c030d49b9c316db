//! The `doc` strings of the stdlib, kept apart from the interface tables so that those stay
//! compact. Applied after the nodedefs are built.

use crate::library::nodedef::NodeDef;

/// One entry per line: `<targets>[.<port>]  <text>`. Targets are node categories or nodedef
/// names (`ND_...`, to document one variant only), separated by `|`; without a port the
/// text documents the nodedef itself. The texts are the reference's, verbatim.
const DOCS: &str = "
surface_unlit                   Construct a surface shader from emission and transmission values.
surface_unlit.emission          Surface emission amount.
surface_unlit.emission_color    Surface emission color.
surface_unlit.transmission      Surface transmission amount.
surface_unlit.transmission_color  Surface transmission color.
surface_unlit.opacity           Surface cutout opacity.

unifiednoise2d|flake2d|checkerboard.texcoord  The input 2d space. Default is the first texture coordinates.
unifiednoise3d|flake3d.position               The input 3d space. Default is position in object-space.
unifiednoise2d.freq         Adjusts the noise frequency, with higher values producing smaller noise shapes. Default is (1,1).
unifiednoise3d.freq         Adjusts the noise frequency, with higher values producing smaller noise shapes. Default is (1,1,1).
unifiednoise2d.offset       Shift the noise in 2d space. Default is (0,0).
unifiednoise3d.offset       Shift the noise in 3d space. Default is (0,0,0).
unifiednoise2d|unifiednoise3d.jitter       Adjust uniformity of Worley noise; for other noise types jitters the results.
unifiednoise2d|unifiednoise3d.outmin       The lowest values fit to the noise. Default is 0.0.
unifiednoise2d|unifiednoise3d.outmax       The highest values fit to the noise. Default is 1.0.
unifiednoise2d|unifiednoise3d.clampoutput  Clamp the output to the min and max output values.
unifiednoise2d|unifiednoise3d.octaves      The number of octaves of Fractal noise to be generated. Default is 3.
unifiednoise2d|unifiednoise3d.lacunarity   The exponential scale between successive octaves of Fractal noise. Default is 2.0.
unifiednoise2d|unifiednoise3d.diminish     The rate at which noise amplitude is diminished for each octave of Fractal noise. Default is 0.5.
unifiednoise2d|unifiednoise3d.type         Menu to select the type of noise: Perlin, Cell, Worley, or Fractal. Default is Perlin.
unifiednoise2d|unifiednoise3d.style        Sets the style of cell used when Noise Type is set to Worley.

flake2d|flake3d.size             Size of individual flakes.
flake2d|flake3d.roughness        Roughness of the flake normal distribution.
flake2d|flake3d.coverage         Density of flake coverage (0 = no flakes, 1 = full coverage).
flake2d|flake3d|bump.normal      Surface normal; defaults to the current world-space normal.
flake2d|flake3d|bump.tangent     Surface tangent vector, defaults to the current world-space tangent vector.
flake2d|flake3d|bump.bitangent   Surface bitangent vector, defaults to the current world-space bitangent vector.
flake2d|flake3d.id               Stable pseudo-random integer label for the selected flake, not guaranteed to be unique (0 for no flake).
flake2d|flake3d.rand             Random value per flake for additional variation (0 for no flake).
flake2d|flake3d.presence         Depth-based presence value per flake for additional variation (0 for no flake).
flake2d|flake3d.flakenormal      The computed flake normal (base normal if no flake present).

ND_randomfloat_float.in     Initial randomization seed.
ND_randomfloat_float.min    The minimum output value.
ND_randomfloat_float.max    The maximum output value.
ND_randomfloat_float.seed   Additional seed.

checkerboard.color1     The first color used in the checkerboard pattern.
checkerboard.color2     The second color used in the checkerboard pattern.
checkerboard.uvtiling   The tiling of the checkerboard pattern along each axis, with higher values producing smaller squares. Default is (8, 8).
checkerboard.uvoffset   The offset of the checkerboard pattern along each axis. Default is (0, 0).

bump.height   Amount to offset the surface normal.
bump.scale    Scalar to adjust the height amount.
bump.out      Offset surface normal; connect this to a shader's 'normal' input.

reflect                  Compute the reflection vector
refract                  Compute the refraction vector
reflect|refract.in       Incident vector
reflect|refract.normal   Surface normal
refract.ior              Index of refraction

colorcorrect.in             The input color to be adjusted.
colorcorrect.hue            Rotates the color hue, with values wrapping at 0-1 boundaries.
colorcorrect.saturation     Adjusts the input color saturation level.
colorcorrect.gamma          Applies a gamma correction to the color.
colorcorrect.lift           Raise the dark color values, leaving the white values unchanged.
colorcorrect.gain           Multiplier increases lighter color values, leaving black values unchanged.
colorcorrect.contrast       Linearly increase or decrease the color contrast.
colorcorrect.contrastpivot  Pivot value around which contrast applies. This value will not change as contrast is adjusted.
colorcorrect.exposure       Multiplier which increases or decreases color brightness by 2^value.

ND_convert_color3_surfaceshader    Convert color3 to shader
ND_convert_color4_surfaceshader    Convert color4  to shader
ND_convert_float_surfaceshader     Convert float to shader
ND_convert_vector2_surfaceshader|ND_convert_vector3_surfaceshader  Convert vector2 to shader
ND_convert_vector4_surfaceshader   Convert vector4 to shader
ND_convert_integer_surfaceshader   Convert integer to shader
ND_convert_boolean_surfaceshader   Convert boolean to shader
";

/// Adds the `doc` metadata of [`DOCS`] to the nodedefs. Panics on an entry that documents
/// nothing (a misspelt target or port), so the table cannot silently rot.
pub(super) fn apply(defs: &mut [NodeDef]) {
    for line in DOCS.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let (key, text) = line
            .split_once(char::is_whitespace)
            .unwrap_or_else(|| panic!("doc entry without text: {line}"));
        let text = text.trim_start();
        let (targets, port) = key.split_once('.').unwrap_or((key, ""));
        let mut applied = 0;
        for target in targets.split('|') {
            for nd in defs
                .iter_mut()
                .filter(|nd| nd.node == target || nd.name == target)
            {
                let meta = if port.is_empty() {
                    &mut nd.meta
                } else {
                    let p = nd.inputs.iter_mut().chain(nd.outputs.iter_mut());
                    let p = p.into_iter().find(|p| p.name == port);
                    &mut p
                        .unwrap_or_else(|| panic!("{}: no port {port}", nd.name))
                        .meta
                };
                meta.push(("doc".to_string(), text.to_string()));
                applied += 1;
            }
        }
        assert!(applied > 0, "doc entry documents nothing: {line}");
    }
}
