"""Import an FBX or glTF file into Blender (headless) and dump the custom properties Blender
made of what the file carries (FBX user properties, glTF extras), as JSON.

Run:
  blender -b --factory-startup --python tests/support/blender_properties.py -- IN_FILE OUT.json

OUT.json holds {"objects": {object name: {property: value}}, "actions": {action name: {...}}},
values as Blender holds them (strings, numbers, lists). Blender's own bookkeeping properties
(names starting with "_") are left out.
"""
import json, sys

try:  # Debian 12's Blender 3.4 glTF importer uses np.bool, gone from NumPy 1.24
    import numpy as np
    if not hasattr(np, "bool"):
        np.bool = bool
except ImportError:
    pass

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
src, dst = argv[0], argv[1]
bpy.ops.wm.read_factory_settings(use_empty=True)
low = src.lower()
if low.endswith(".fbx"):
    bpy.ops.import_scene.fbx(filepath=src, use_custom_props=True)
elif low.endswith(".glb") or low.endswith(".gltf"):
    bpy.ops.import_scene.gltf(filepath=src)
else:
    raise SystemExit(f"unknown file type: {src}")


def plain(value):
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if hasattr(value, "to_list"):
        return value.to_list()
    return value


def properties(block):
    return {key: plain(block[key]) for key in block.keys() if not key.startswith("_")}


out = {"objects": {o.name: properties(o) for o in bpy.data.objects},
       "actions": {a.name: properties(a) for a in bpy.data.actions}}
with open(dst, "w") as f:
    json.dump(out, f)
print(f"blender_properties: wrote {dst}")
