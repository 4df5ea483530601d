# Imports a BVH written by `zebc compile --format bvh` with Blender's own
# importer and prints its bone and frame counts: the manual check of issue 7
# (Blender is not a dependency of the project).
#
#   blender -b --factory-startup --python tools/blender/check_bvh.py -- out/immeuble.bvh
#
# prints `BONES 47 FRAMES 16` for [IMMEUBLE] (47 bones, 0.6 s at 25 fps).
import builtins
import sys

import bpy

# Debian's Blender 3.4 runs on Python 3.11, where the importer's
# open(path, 'rU') mode no longer exists: drop the 'U'.
_open = builtins.open
builtins.open = lambda f, mode='r', *a, **k: _open(f, mode.replace('U', ''), *a, **k)

bpy.ops.wm.read_factory_settings(use_empty=True)
path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.import_anim.bvh(filepath=path)
armature = next(o for o in bpy.data.objects if o.type == 'ARMATURE')
first, last = armature.animation_data.action.frame_range
print("BONES", len(armature.data.bones), "FRAMES", int(last - first + 1))
