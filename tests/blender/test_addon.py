"""The Blender add-on in Debian's Blender, headless:
  blender --background --factory-startup --python tests/blender/test_addon.py -- REPO CLI WORK [PICTURE.png]
Enables the add-on from the repository, rigs a bundled body (examples/bodies/: bones, groups, deformation),
poses it like another body ("Pose like active", equal to the Python module's transfer) and
like an animation ("Pose like animation"). Then imports the GLBs of `skinpose rig` and
`skinpose transfer` with Blender's own glTF importer, as a user would, for that body
and for BCN_Epileptic.X (assimp-testmodels), and checks their armatures deform sensibly.
Needs no MakeHuman data. Exit 0: passed, 1: failed.
"""
import math
import os
import subprocess
import sys
import traceback

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses it; Debian's numpy removed it
import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402
import numpy as np  # noqa: E402

repo, cli, work = sys.argv[sys.argv.index("--") + 1:][:3]
picture = (sys.argv[sys.argv.index("--") + 1:] + [None])[3]
examples = os.path.join(repo, "examples", "bodies")

sys.path.insert(0, os.path.join(repo, "blender"))
sys.path.insert(0, os.path.join(repo, "build", "python"))
import skinpose  # noqa: E402
import skinpose_addon  # noqa: E402


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def body(name, mesh):
    """A Blender object of a Y-up file mesh, turned upright in Blender's Z-up world."""
    data = bpy.data.meshes.new(name)
    data.from_pydata(mesh.vertices.tolist(), [], mesh.faces.tolist())
    obj = bpy.data.objects.new(name, data)
    obj.rotation_euler = (math.pi / 2, 0, 0)  # file +Y up -> world +Z, file +Z front -> world -Y
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.update()
    return obj


def select(active, *others):
    bpy.ops.object.select_all(action="DESELECT")
    for obj in (active, *others):
        obj.select_set(True)
    bpy.context.view_layer.objects.active = active


def evaluated_local(obj):
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    vertices = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", vertices)
    evaluated.to_mesh_clear()
    return vertices.reshape(-1, 3)


def main():
    os.makedirs(work, exist_ok=True)
    # A bundled body and another bundled body in a pose (4002 vertices each), as OBJ files for the CLI.
    for example, role in (("body_1", "source"), ("pose_1", "reference")):
        subprocess.run([cli, "convert", os.path.join(examples, f"{example}.ply"), os.path.join(work, f"00000_{role}.obj")], check=True, capture_output=True)
    source_file, reference_file = (skinpose.load_mesh(os.path.join(work, f"00000_{r}.obj")) for r in ("source", "reference"))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    skinpose_addon.register()
    source, reference = body("source", source_file), body("reference", reference_file)

    # Rig selected mesh: 24 named bones, 24 groups, a modifier, and bones that move the right vertices.
    select(source)
    check(bpy.ops.skinpose.rig_selected() == {"FINISHED"}, "rig_selected failed")
    rig_object = bpy.data.objects["source rig"]
    names = [b.name for b in rig_object.data.bones]
    check(len(names) == 24 and "left_knee" in names and "head" in names, f"bones: {names}")
    check(sorted(g.name for g in source.vertex_groups) == sorted(names), "one vertex group per bone")
    check(any(m.type == "ARMATURE" and m.object == rig_object for m in source.modifiers), "Armature modifier")
    rest = evaluated_local(source)
    check(np.abs(rest - source_file.vertices).max() < 1e-4, "the rig at rest leaves the mesh as it is")
    knee = rig_object.pose.bones["left_knee"]
    knee.rotation_mode = "XYZ"
    knee.rotation_euler = (math.radians(60), 0, 0)
    bpy.context.view_layer.update()
    moved = np.linalg.norm(evaluated_local(source) - rest, axis=1)
    groups = {g.name: g.index for g in source.vertex_groups}
    def dominant(name):
        best = np.zeros(len(source.data.vertices), dtype=bool)
        for v in source.data.vertices:
            weights = {g.group: g.weight for g in v.groups}
            best[v.index] = bool(weights) and max(weights, key=weights.get) == groups[name]
        return best
    ankle, head = dominant("left_ankle"), dominant("head")
    check(ankle.sum() > 5 and head.sum() > 5, "ankle and head vertices exist")
    check(np.median(moved[ankle]) > 0.1, f"ankle vertices moved {np.median(moved[ankle]):.3f} m when the knee turned 60 degrees")
    check(moved[head].max() < 1e-5, f"head vertices moved {moved[head].max():.6f} m")
    knee.rotation_euler = (0, 0, 0)
    bpy.context.view_layer.update()
    print(f"rig: 24 bones, knee turn moves ankle vertices {np.median(moved[ankle]) * 100:.1f} cm, head {moved[head].max():.1e} m")

    # Pose like active: a shape key equal to the module's transfer of the same meshes.
    select(reference, source)
    check(bpy.ops.skinpose.pose_like_active() == {"FINISHED"}, "pose_like_active failed")
    key = source.data.shape_keys.key_blocks["skinpose: reference"]
    posed = np.empty(len(key.data) * 3, dtype=np.float32)
    key.data.foreach_get("co", posed)
    posed = posed.reshape(-1, 3)
    # The add-on hands the module the meshes as the scene holds them (world space, Z up), so the
    # module's transfer of those same arrays is what it must equal. (Against the file's own
    # coordinates it differs by millimetres: Blender's world matrix moves them by ~1e-7 m, and the
    # pipeline answers such noise with a few mm on average.)
    world_source, world_reference = skinpose_addon._world_arrays(source), skinpose_addon._world_arrays(reference)
    # The source is rigged now (above): the add-on hands the module its armature, whose bones
    # name a person's limbs, and the module rigs the source by it.
    skeleton = skinpose_addon._skeleton(source, False, len(world_source[0]))
    check(skeleton is not None and len(skeleton["names"]) == 24 and skeleton["weights"].shape == (len(world_source[0]), 24), "the source's armature as a skeleton")
    check(skinpose_addon._skeleton(reference, True, len(world_reference[0])) is None, "the reference has no armature")
    module = skinpose.Model()
    expected = skinpose_addon._to_local(source, module.transfer(*world_source, *world_reference, up="z", source_skeleton=skeleton))
    check(module.last_reading.startswith("reading: source rigged by its own skeleton"), f"the module's reading: {module.last_reading}")
    gap = np.linalg.norm(posed - expected, axis=1)
    check(gap.max() < 1e-4, f"add-on vs module: mean {gap.mean():.6f} m, max {gap.max():.6f} m")
    # Another body has no ground truth: how near the reference's surface the result comes instead
    # (the module's transfer of these two, measured: 22 mm against the unchanged source's 247 mm).
    centred = lambda v: v - 0.5 * (v.max(axis=0) + v.min(axis=0))
    surface_gap = lambda v: np.sqrt(((centred(v)[:, None, :] - centred(reference_file.vertices)[None, :, :]) ** 2).sum(axis=2).min(axis=1)).mean()
    identity, error = surface_gap(source_file.vertices), surface_gap(posed)
    check(error < 0.3 * identity, f"pose: {error:.4f} m from the reference's surface vs unchanged {identity:.4f} m")
    print(f"pose like active: {error * 1000:.1f} mm from the reference's surface (unchanged {identity * 1000:.1f} mm); add-on vs module mean {gap.mean() * 1000:.1f} mm")
    bpy.context.scene.skinpose.output = "NEW_OBJECT"
    check(bpy.ops.skinpose.pose_like_active() == {"FINISHED"}, "pose_like_active (new object) failed")
    check("source posed like reference" in bpy.data.objects, "a posed copy")

    # Pose like animation: the rigged source, its knee keyed over 3 frames, drives another
    # bundled body standing in a library pose.
    driven_file = skinpose.load_mesh(os.path.join(examples, "body_2.ply"))
    driven = body("driven", driven_file)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 3
    for frame, degrees in ((1, 0), (2, 45), (3, 90)):
        knee.rotation_euler = (math.radians(degrees), 0, 0)
        knee.keyframe_insert("rotation_euler", frame=frame)
    select(source, driven)
    check(bpy.ops.skinpose.pose_like_animation() == {"FINISHED"}, "pose_like_animation failed")
    keys = [k.name for k in driven.data.shape_keys.key_blocks]
    check(all(f"skinpose frame {f}" in keys for f in (1, 2, 3)), f"shape keys: {keys}")
    check(driven.data.shape_keys.animation_data is not None, "the shape keys are animated")
    shapes = []
    for frame in (1, 3):
        scene.frame_set(frame)
        shapes.append(evaluated_local(driven))
    # Up to a shift of the whole (a result is placed by its bounding box, which the bent leg
    # moves): the median vertex's move.
    moved = shapes[1] - shapes[0]
    change = np.linalg.norm(moved - np.median(moved, axis=0), axis=1)
    check(np.percentile(change, 95) > 0.1 and np.median(change) < 0.05, f"frame 1 -> 3 change: median {np.median(change):.3f}, p95 {np.percentile(change, 95):.3f}")
    print(f"pose like animation: 3 keyed shapes; frame 1 -> 3 moves the leg (p95 {np.percentile(change, 95) * 100:.1f} cm), median {np.median(change) * 100:.2f} cm")

    # The same as an armature action: the driven body rigged, its 24 bones keyed at every frame,
    # playing what the shape keys show within plain skinning's error.
    driven.shape_key_clear()
    scene.skinpose.output = "ARMATURE_ACTION"
    select(source, driven)
    check(bpy.ops.skinpose.pose_like_animation() == {"FINISHED"}, "pose_like_animation (armature action) failed")
    animated = next(o for o in bpy.data.objects if o.type == "ARMATURE" and o.name.startswith("driven rig"))
    action = animated.animation_data.action
    check(action is not None, "the driven body's armature has no action")
    keyed_bones = {curve.data_path.split('"')[1] for curve in action.fcurves if curve.data_path.endswith("rotation_quaternion")}
    check(len(keyed_bones) == 24, f"{len(keyed_bones)} bones keyed")
    keyed_frames = sorted({round(point.co[0]) for curve in action.fcurves for point in curve.keyframe_points})
    check(keyed_frames == [1, 2, 3], f"keys at frames {keyed_frames}")
    # It plays the animation the module makes of the same frames within the error the module
    # states for plain skinning (mm per metre of height), and near the shape keys' poses.
    references = []
    for frame in (1, 2, 3):
        scene.frame_set(frame)
        references.append(skinpose_addon._world_arrays(source, bpy.context.evaluated_depsgraph_get()))
    world_driven = skinpose_addon._world_arrays(driven)
    stated = skinpose.Model().animate_sequence(*world_driven, references, fps=scene.render.fps / scene.render.fps_base, up="z")
    height = np.ptp(world_driven[0][:, 2])
    gaps, to_shapes = [], []
    for index, (frame, shape) in enumerate(zip((1, 3), shapes)):
        scene.frame_set(frame)
        played = evaluated_local(driven)
        gaps.append(np.linalg.norm(played - skinpose_addon._to_local(driven, stated.frames[2 * index]), axis=1))
        to_shapes.append(np.linalg.norm(played - shape, axis=1))
    gap, to_shape = np.concatenate(gaps), np.concatenate(to_shapes)
    bound = stated.max_error_mm_per_m * height / 1000 + 1e-4
    check(gap.max() <= bound, f"armature action vs the animation's frames: max {gap.max():.4f} m, stated {bound:.4f} m")
    check(np.median(to_shape) < 0.005, f"armature action vs shape keys: median {np.median(to_shape):.4f} m")
    print(f"pose like animation, armature action: 24 bones keyed at frames 1-3; within {gap.max() * 1000:.1f} mm of the animation's frames "
          f"(stated: {bound * 1000:.1f} mm); against the shape keys median {np.median(to_shape) * 1000:.1f} mm, p95 {np.percentile(to_shape, 95) * 1000:.1f} mm")
    scene.skinpose.output = "SHAPE_KEY"

    # Errors are reports, not crashes.
    select(source)
    check(bpy.ops.skinpose.pose_like_active.poll(), "poll")
    try:
        bpy.ops.skinpose.pose_like_active()
        raise AssertionError("pose_like_active with one mesh did not fail")
    except RuntimeError as error:  # background mode raises an operator's ERROR report
        check("select the meshes to pose" in str(error), str(error))

    if picture:
        render(scene, source, reference, picture)

    for name, mesh_file in [("bundled", os.path.join(work, "00000_source.obj")), ("BCN", "/usr/share/assimp/models/X/BCN_Epileptic.X")]:
        if not os.path.exists(mesh_file):
            print(f"{name}: {mesh_file} not installed (apt-get install assimp-testmodels): its GLB check skipped")
            continue
        rig_glb, posed_glb = os.path.join(work, f"{name}_rig.glb"), os.path.join(work, f"{name}_posed.glb")
        subprocess.run([cli, "rig", mesh_file, "-o", rig_glb], check=True, capture_output=True)
        subprocess.run([cli, "transfer", "--source", mesh_file, "--reference", os.path.join(work, "00000_reference.obj"), "--reference-up", "y",
                        "-o", posed_glb], check=True, capture_output=True)
        for glb in (rig_glb, posed_glb):
            check_imported_rig(glb)
    check_posed_objects(cli, work)


def check_posed_objects(cli, work):
    """A body and a hat as two objects of one OBJ come back from `transfer` as two Blender objects
    under one armature, each with its own vertices, and the hat follows the head."""
    body_mesh = skinpose.load_mesh(os.path.join(work, "00000_source.obj"))
    top = body_mesh.vertices[np.argmax(body_mesh.vertices[:, 1])]
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (0, 1) for z in (-1, 1)], dtype=np.float32) * 0.06 + top
    box = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4), (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    scene_obj, posed_glb = os.path.join(work, "body_and_hat.obj"), os.path.join(work, "body_and_hat_posed.glb")
    with open(scene_obj, "w") as out:
        for name, vertices, faces, base in (("body", body_mesh.vertices, body_mesh.faces, 0), ("hat", corners, box, len(body_mesh.vertices))):
            out.write(f"o {name}\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in vertices))
            out.write("".join(f"f {a + base + 1} {b + base + 1} {c + base + 1}\n" for a, b, c in faces))
    subprocess.run([cli, "transfer", "--source", scene_obj, "--reference", os.path.join(work, "00000_reference.obj"), "--up", "y",
                    "-o", posed_glb], check=True, capture_output=True)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=posed_glb)
    armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
    meshes = {o.name: o for o in bpy.data.objects if o.type == "MESH"}
    check(len(armatures) == 1 and sorted(meshes) == ["body", "hat"], f"{posed_glb}: {len(armatures)} armatures, meshes {sorted(meshes)}")
    check(len(meshes["body"].data.vertices) == len(body_mesh.vertices) and len(meshes["hat"].data.vertices) == 8, f"{posed_glb}: vertex counts")
    for obj in meshes.values():
        check(any(m.type == "ARMATURE" and m.object == armatures[0] for m in obj.modifiers), f"{posed_glb}: {obj.name} has no Armature modifier")
    rest = evaluated_local(meshes["hat"])
    head = armatures[0].pose.bones["head"]
    head.rotation_mode = "XYZ"
    head.rotation_euler = (math.radians(30), 0, 0)
    bpy.context.view_layer.update()
    moved = np.linalg.norm(evaluated_local(meshes["hat"]) - rest, axis=1)
    check(moved.min() > 0.005, f"{posed_glb}: turning the head moves the hat's corners only {moved.min() * 100:.2f} cm")
    print(f"{os.path.basename(posed_glb)}: objects body ({len(body_mesh.vertices)} vertices) and hat (8) under one armature; "
          f"a 30 degree head turn moves the hat {np.median(moved) * 100:.1f} cm")


def check_imported_rig(path):
    """A GLB as Blender's glTF importer reads it: an armature of 24 named bones, and each of the
    file's objects a mesh with vertex groups of those bones and an Armature modifier; a knee
    turn moves the foot, and no foot bone drives more than a plausible share of the body."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    check(len(armatures) == 1 and len(meshes) >= 1, f"{path}: {len(armatures)} armatures, {len(meshes)} meshes")
    armature = armatures[0]
    names = [b.name for b in armature.data.bones]
    check(len(names) == 24 and "left_ankle" in names and "left_knee" in names, f"{path}: bones {names}")
    groups = set(g.name for mesh in meshes for g in mesh.vertex_groups)
    check(groups <= set(names) and len(groups) >= 20, f"{path}: vertex groups")
    for mesh in meshes:
        check(any(m.type == "ARMATURE" and m.object == armature for m in mesh.modifiers), f"{path}: {mesh.name} has no Armature modifier")
    everything = lambda: np.concatenate([evaluated_local(mesh) for mesh in meshes])
    rest = everything()
    height = float(np.ptp(rest, axis=0).max())
    shares = {}
    for bone in ("left_ankle", "left_knee"):
        pose_bone = armature.pose.bones[bone]
        pose_bone.rotation_mode = "XYZ"
        pose_bone.rotation_euler = (math.radians(45), 0, 0)
        bpy.context.view_layer.update()
        moved = np.linalg.norm(everything() - rest, axis=1) > 1e-4 * height
        pose_bone.rotation_euler = (0, 0, 0)
        bpy.context.view_layer.update()
        shares[bone] = float(moved.mean())
    check(0 < shares["left_ankle"] < 0.15, f"{path}: turning the left ankle moves {shares['left_ankle'] * 100:.1f} % of the vertices")
    check(shares["left_ankle"] < shares["left_knee"] < 0.35, f"{path}: turning the left knee moves {shares['left_knee'] * 100:.1f} % of the vertices")
    print(f"{os.path.basename(path)}: 24 bones, {len(groups)} groups, {len(meshes)} objects; the left ankle moves {shares['left_ankle'] * 100:.1f} % "
          f"of {len(rest)} vertices, the left knee {shares['left_knee'] * 100:.1f} %")


def render(scene, source, reference, path):
    """Blender's own Workbench render: the rigged body, its knee bent by the rig, and the other body posed like it."""
    scene.frame_set(3)
    for obj in bpy.data.objects:
        obj.hide_render = obj.type == "MESH" and obj not in (source, reference)
    source.location.x -= 0.5
    reference.location.x += 0.5
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    # A three-quarter view from the front right, so that a knee bending forward shows.
    camera.location = (4.2, -5.2, 0.6)
    camera.rotation_euler = (Vector((0, 0, 0)) - camera.location).to_track_quat("-Z", "Y").to_euler()
    camera.data.lens = 80
    scene.camera = camera
    scene.world = bpy.data.worlds.new("world")
    scene.world.color = (0.9, 0.9, 0.9)
    scene.display.shading.light = "STUDIO"
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.color_type = "OBJECT"
    source.color = (0.55, 0.7, 0.9, 1)
    reference.color = (0.9, 0.7, 0.55, 1)
    scene.render.resolution_x, scene.render.resolution_y = 640, 480
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


try:
    main()
except Exception:
    traceback.print_exc()
    sys.exit(1)
sys.exit(0)
