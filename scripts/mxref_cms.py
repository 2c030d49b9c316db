"""Runs the reference oracle (../shared/oracle/mxref.py, unmodified) with MaterialX's own
DefaultColorManagementSystem attached to every GLSL generator it creates.

Usage: <oracle python> scripts/mxref_cms.py <path to mxref.py> <mxref.py arguments...>
(under xvfb-run, like the oracle itself).

The oracle's GLSL generator as shipped has no colour management system, so it never inserts a
colour transform (a value input or an image file input with a colorspace bakes unchanged).
This wrapper sets a DefaultColorManagementSystem, loaded with the same libraries (including
cmlib), on every generator the oracle creates, which is what MaterialXView and the render tests
do; then it runs the oracle script as __main__ with the remaining arguments.

Used by scripts/make_cm_golden.py and tests/mxjit/oracle_textures.rs.
"""

import os, runpy, sys
import MaterialX as mx
import MaterialX.PyMaterialXGenShader as gs
import MaterialX.PyMaterialXGenGlsl as gg
_create = gg.GlslShaderGenerator.create
_lib = mx.createDocument()
mx.loadLibraries(mx.getDefaultDataLibraryFolders(),
                 mx.FileSearchPath(os.path.dirname(mx.__file__)), _lib)
class _WithCms:
    @staticmethod
    def create():
        g = _create()
        cms = gs.DefaultColorManagementSystem.create(g.getTarget())
        cms.loadLibrary(_lib)
        g.setColorManagementSystem(cms)
        return g
gg.GlslShaderGenerator = _WithCms
oracle = sys.argv[1]
sys.argv = [oracle] + sys.argv[2:]
runpy.run_path(oracle, run_name="__main__")
