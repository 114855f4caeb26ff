# Imports a .glb or .gltf into Blender, headless, and prints what a user
# gets: each armature and its bones, each mesh with its armature modifier
# and vertex groups, and each action with its frame range; exits 1 unless
# there is an armature, a mesh skinned to it and an action.
#
#   blender -b --python-exit-code 1 --python scripts/blender_check_gltf.py -- out/default/default.glb
#
# Debian 12's Blender 3.4 (apt-get install blender python3-numpy) has a glTF
# importer that still uses numpy.bool, which numpy 1.24 removed; it is put
# back here before importing.
import sys

import bpy
import numpy

if "bool" not in vars(numpy):
    numpy.bool = bool

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)

armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
skinned = []
for o in bpy.data.objects:
    if o.type == "ARMATURE":
        print(f"armature {o.name}: {len(o.data.bones)} bones")
    elif o.type == "MESH":
        targets = [m.object.name for m in o.modifiers if m.type == "ARMATURE" and m.object]
        print(f"mesh {o.name}: {len(o.data.vertices)} vertices, {len(o.vertex_groups)} vertex groups, "
              f"armature modifier on {targets or 'nothing'}")
        if targets:
            skinned.append(o)
for a in bpy.data.actions:
    print(f"action {a.name}: frames {a.frame_range[0]:.0f}..{a.frame_range[1]:.0f}, {len(a.fcurves)} curves")

# Where the armature's root bone and hands are at the action's last frame
# (Blender's world: z up), to compare with the run.
scene = bpy.context.scene
if armatures and bpy.data.actions:
    scene.frame_set(int(bpy.data.actions[0].frame_range[1]))
    arm = armatures[0]
    for bone in arm.pose.bones:
        if bone.parent is None or "hand" in bone.name.lower():
            head = arm.matrix_world @ bone.head
            print(f"  last frame: {bone.name} at ({head.x:.3f} {head.y:.3f} {head.z:.3f})")

ok = bool(armatures) and bool(skinned) and bool(bpy.data.actions)
print("ok: an armature, a skinned mesh and an action" if ok else "NOT OK: something is missing")
sys.exit(0 if ok else 1)
