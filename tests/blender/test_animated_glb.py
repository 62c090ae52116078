"""An animated GLB of `skinpose transfer --reference-sequence … -o OUT.glb` in Blender's own
glTF importer, as an animator opens it:
  blender --background --factory-startup --python tests/blender/test_animated_glb.py -- GLB FRAMES_DIR STATED_MAX STATED_RMS
One armature of 24 bones and one action keyed at every frame; the skinned mesh, evaluated at
each key, lies within the stated plain-skinning error (mm per metre of height) of the
per-frame meshes in FRAMES_DIR (PLY, in name order): its RMS within 0.2 of the stated RMS,
its largest within 5 % of the stated largest (Blender's skinning is not ours to the last
float at the vertex furthest off). Exit 0: passed, 1: failed.
"""
import os
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses it; Debian's numpy removed it
import bpy  # noqa: E402
import numpy as np  # noqa: E402

glb, frames_dir, stated, stated_rms = sys.argv[sys.argv.index("--") + 1:][:4]
stated, stated_rms = float(stated), float(stated_rms)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def read_ply_vertices(path):
    """Vertices of a binary little-endian PLY of skinpose's (float x, y, z first)."""
    with open(path, "rb") as f:
        header = b""
        while not header.endswith(b"end_header\n"):
            header += f.readline()
        lines = header.decode().splitlines()
        count = next(int(line.split()[2]) for line in lines if line.startswith("element vertex"))
        properties = []
        for line in lines[lines.index(next(l for l in lines if l.startswith("element vertex"))) + 1:]:
            if not line.startswith("property"):
                break
            properties.append(line.split()[1])
        sizes = {"float": 4, "double": 8, "uchar": 1, "int": 4}
        stride = sum(sizes[p] for p in properties)
        data = np.frombuffer(f.read(count * stride), dtype=np.uint8).reshape(count, stride)
        return data[:, :12].copy().view("<f4").reshape(count, 3)


bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
check(len(armatures) == 1 and len(meshes) == 1, f"{len(armatures)} armatures and {len(meshes)} meshes imported")
armature, mesh = armatures[0], meshes[0]
check(len(armature.data.bones) == 24, f"{len(armature.data.bones)} bones")
check(armature.animation_data is not None and armature.animation_data.action is not None, "the armature has no action")
action = armature.animation_data.action
frames = sorted(os.listdir(frames_dir))
keys = sorted({round(point.co[0], 3) for curve in action.fcurves for point in curve.keyframe_points})
check(len(keys) == len(frames), f"the action keys {len(keys)} frames, the sequence has {len(frames)}")

truths = [read_ply_vertices(os.path.join(frames_dir, name)) for name in frames]
rest = truths[0]
height = float((rest.max(axis=0) - rest.min(axis=0)).max())
worst, squares, count = 0.0, 0.0, 0
for key, truth in zip(keys, truths):
    whole = int(np.floor(key + 1e-6))
    bpy.context.scene.frame_set(whole, subframe=max(0.0, key - whole))
    evaluated = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    data = evaluated.to_mesh()
    world = np.array([(mesh.matrix_world @ v.co)[:] for v in data.vertices], dtype=np.float64)
    evaluated.to_mesh_clear()
    # Blender's Z-up world back to glTF's Y up: (x, y, z) <- (x, z, -y).
    as_gltf = np.stack([world[:, 0], world[:, 2], -world[:, 1]], axis=1)
    check(as_gltf.shape == truth.shape, f"{as_gltf.shape[0]} vertices in Blender, {truth.shape[0]} in the frame")
    distances = np.linalg.norm(as_gltf - truth, axis=1)
    gap = 1000.0 * float(distances.max()) / height
    squares, count = squares + float((distances ** 2).sum()), count + len(distances)
    print(f"key {key}: {gap:.3f} mm per metre of height at most, {1000.0 * float(np.sqrt((distances ** 2).mean())) / height:.3f} RMS")
    worst = max(worst, gap)
rms = 1000.0 * (squares / count) ** 0.5 / height
check(rms <= stated_rms + 0.2, f"Blender plays {rms:.3f} mm per metre of height RMS from the frames; the file states {stated_rms:.3f}")
check(worst <= 1.05 * stated + 0.1, f"Blender plays {worst:.3f} mm per metre of height from the frames at most; the file states {stated:.3f}")
print(f"Blender imported {len(armature.data.bones)} bones and one action of {len(keys)} keys; "
      f"its playback is {worst:.3f} mm per metre of height from the per-frame meshes at most, {rms:.3f} RMS (stated: {stated:.3f}, {stated_rms:.3f})")
