# Imports a glTF written by `zebc compile --format gltf` (or glb) with
# Blender's own glTF importer and prints its bone count, its actions and
# their frame ranges: the check of issue 16 that the test suite runs where
# Blender is installed (tests/cli/blender_gltf_test.cpp; Blender is not a
# dependency of the project).
#
#   blender -b --factory-startup --python tools/blender/check_gltf.py -- out/immeuble.gltf
#
# prints `BONES 47` then one `ACTION <name> FRAMES <first> <last>` line per
# animation, e.g. `ACTION immeuble FRAMES 0 15` for [IMMEUBLE] (16 frames,
# 0.6 s at 25 fps; Blender's scene rate is 24 fps by default, so the importer
# is told the animation's own rate).
import sys

import bpy
import numpy

# Debian's Blender 3.4 glTF importer still uses numpy.bool, which Debian's
# numpy 1.24 no longer has: give the alias back.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.context.scene.render.fps = 25
path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.import_scene.gltf(filepath=path)
armature = next(o for o in bpy.data.objects if o.type == 'ARMATURE')
print("BONES", len(armature.data.bones))
for action in sorted(bpy.data.actions, key=lambda a: a.name):
    first, last = action.frame_range
    print("ACTION", action.name, "FRAMES", round(first), round(last))
