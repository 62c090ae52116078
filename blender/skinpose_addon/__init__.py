"""skinpose inside Blender: rig a mesh, pose a mesh like another, or like every frame of an
animation. Uses the `skinpose` Python module: an installed one (the skinpose Debian package,
or `cmake --install`, under /usr or /usr/local), the folder set in the panel, or, run from the
repository, the one scripts/setup.sh builds into build/python. Debian's Blender 3.4 runs the
system Python 3.11 and numpy, so the same module imports here. Install the add-on from
Preferences > Add-ons > Install with share/skinpose/blender/skinpose_addon.zip.

Meshes go to skinpose in world coordinates (Blender's world is Z up, characters face -Y),
so object rotations and scales of imported files do not matter; results come back in each
object's own coordinates.
"""

import os
import sys

import bpy
import numpy as np
from mathutils import Matrix, Quaternion

bl_info = {
    "name": "skinpose",
    "author": "skinpose",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > skinpose",
    "description": "Automatic rigging (the model skeleton's joints) and pose transfer between character meshes",
    "category": "Animation",
}

_models = {}  # model path -> skinpose.Model, loaded once per Blender session


def _skinpose(settings):
    """The skinpose module: from the settings' folder, else an installed one, else the repository's build/python."""
    folders = [bpy.path.abspath(settings.module_folder)] if settings.module_folder else []
    for folder in folders:
        if os.path.isdir(folder) and folder not in sys.path:
            sys.path.insert(0, folder)
    repository_build = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "python"))
    if os.path.isdir(repository_build) and repository_build not in sys.path:
        sys.path.append(repository_build)  # after the installed module
    try:
        import skinpose
    except ImportError as error:
        raise RuntimeError(f"cannot import the skinpose module ({error}); install the skinpose package, build it with "
                           f"scripts/setup.sh, or set its folder in the skinpose panel") from error
    return skinpose


def _model(settings):
    skinpose = _skinpose(settings)
    path = bpy.path.abspath(settings.model_path) if settings.model_path else None
    if path not in _models:
        _models[path] = skinpose.Model(path)
    return _models[path]


def _frame(settings):
    return {"up": "z"} if settings.up_axis == "Z" else {"up": "y"}


def _world_arrays(obj, depsgraph=None):
    """World-space vertices [V,3] and triangles [F,3] of a mesh object: its rest mesh, or,
    with a depsgraph, the mesh as the scene shows it now (modifiers, shape keys, armature)."""
    evaluated = obj.evaluated_get(depsgraph) if depsgraph is not None else None
    mesh = evaluated.to_mesh() if evaluated is not None else obj.data
    try:
        vertices = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
        mesh.vertices.foreach_get("co", vertices)
        mesh.calc_loop_triangles()
        triangles = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int32)
        mesh.loop_triangles.foreach_get("vertices", triangles)
    finally:
        if evaluated is not None:
            evaluated.to_mesh_clear()
    vertices = vertices.reshape(-1, 3)
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    world = vertices @ matrix[:3, :3].T + matrix[:3, 3]
    return world.astype(np.float32), triangles.reshape(-1, 3)


def _skeleton(obj, posed, vertex_count):
    """The mesh's own skeleton as the module takes it (names, parents, bone heads in world
    space, dense weights [V,B] from its vertex groups), from its Armature modifier; None
    without one, or where the mesh the scene shows has other vertices than its data.
    `posed`: the bones where the scene poses them (a reference), else at rest (a source)."""
    modifier = next((m for m in obj.modifiers if m.type == "ARMATURE" and m.object is not None), None)
    if modifier is None or len(obj.data.vertices) != vertex_count:
        return None
    armature = modifier.object
    bones = list(armature.data.bones)
    index = {bone.name: i for i, bone in enumerate(bones)}
    heads = np.array([armature.pose.bones[b.name].head if posed else b.head_local for b in bones], dtype=np.float64).reshape(-1, 3)
    matrix = np.array(armature.matrix_world, dtype=np.float64)
    weights = np.zeros((vertex_count, len(bones)), dtype=np.float32)
    bone_of_group = {group.index: index.get(group.name) for group in obj.vertex_groups}
    for vertex in obj.data.vertices:
        for group in vertex.groups:
            bone = bone_of_group.get(group.group)
            if bone is not None:
                weights[vertex.index, bone] += group.weight
    if not weights.any():
        return None
    return {"names": [b.name for b in bones], "parents": [index[b.parent.name] if b.parent else -1 for b in bones],
            "heads": (heads @ matrix[:3, :3].T + matrix[:3, 3]).astype(np.float32), "weights": weights}


def _skeletons(source, source_vertices, reference, reference_vertices):
    """The keyword arguments that hand the module the meshes' own skeletons, where they have one."""
    out = {}
    for key, obj, vertices, posed in (("source_skeleton", source, source_vertices, False), ("reference_skeleton", reference, reference_vertices, True)):
        skeleton = _skeleton(obj, posed, len(vertices))
        if skeleton is not None:
            out[key] = skeleton
    return out


def _to_local(obj, world):
    inverse = np.linalg.inv(np.array(obj.matrix_world, dtype=np.float64))
    return (world @ inverse[:3, :3].T + inverse[:3, 3]).astype(np.float32)


def _mesh_objects(context, exclude=None):
    return [o for o in context.selected_objects if o.type == "MESH" and o != exclude]


def _reference_and_sources(context, what):
    """The active mesh (the pose) and the other selected meshes."""
    reference = context.active_object
    sources = _mesh_objects(context, exclude=reference)
    if reference is None or reference.type != "MESH" or not sources:
        raise RuntimeError(f"select the meshes to {what}, then the mesh whose pose they take (active)")
    return reference, sources


class _SkinposeOperator(bpy.types.Operator):
    """Runs `run`; every failure becomes a Blender report and the operator is cancelled."""
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        try:
            self.run(context, context.scene.skinpose)
        except Exception as error:  # nothing raises into Blender
            self.report({"ERROR"}, f"skinpose: {error}")
            return {"CANCELLED"}
        return {"FINISHED"}


def _write_shape_key(obj, name, local):
    if obj.data.shape_keys is None:
        obj.shape_key_add(name="Basis", from_mix=False)
    key = obj.shape_key_add(name=name, from_mix=False)
    key.data.foreach_set("co", local.ravel())
    return key


class SkinposeSettings(bpy.types.PropertyGroup):
    model_path: bpy.props.StringProperty(name="Model", subtype="FILE_PATH",
                                         description="skinpose model file (empty: the shipped model)")
    module_folder: bpy.props.StringProperty(name="Module folder", subtype="DIR_PATH",
                                            description="folder holding the built skinpose module (empty: an installed module, else the repository's build/python)")
    fit: bpy.props.BoolProperty(name="Pose fitting", default=True,
                                description="test-time pose fitting after the networks, used where it explains the reference")
    up_axis: bpy.props.EnumProperty(name="Up axis", default="Z",
                                    items=[("Z", "Z (Blender)", "characters stand along +Z and face -Y"),
                                           ("Y", "Y", "characters stand along +Y and face +Z")])
    output: bpy.props.EnumProperty(name="Result", default="SHAPE_KEY",
                                   items=[("SHAPE_KEY", "Shape key", "add the pose as a shape key of the mesh (an animation: one per frame)"),
                                          ("NEW_OBJECT", "New object", "add a posed copy; the original stays as it is"),
                                          ("ARMATURE_ACTION", "Armature action",
                                           "an animation: rig the mesh and key its armature's bones at every frame (a pose: as a shape key)")])


class SKINPOSE_OT_rig_selected(_SkinposeOperator):
    """Add an armature with one bone per joint of the model's skeleton, one vertex group per bone and an Armature modifier"""
    bl_idname = "skinpose.rig_selected"
    bl_label = "Rig selected mesh"

    def run(self, context, settings):
        objects = _mesh_objects(context)
        if not objects:
            raise RuntimeError("select a mesh to rig")
        model = _model(settings)
        for obj in objects:
            vertices, triangles = _world_arrays(obj)
            self._build(context, obj, model.rig(vertices, triangles, **_frame(settings)))

    @staticmethod
    def _build(context, obj, rig):
        armature = bpy.data.armatures.new(f"{obj.name} skinpose rig")
        rig_object = bpy.data.objects.new(f"{obj.name} rig", armature)
        context.scene.collection.objects.link(rig_object)
        children = {j: [c for c, p in enumerate(rig.parents) if p == j] for j in range(len(rig.parents))}
        previous_active = context.view_layer.objects.active
        context.view_layer.objects.active = rig_object
        bpy.ops.object.mode_set(mode="EDIT")
        bones = []
        for j, name in enumerate(rig.joint_names):
            bone = armature.edit_bones.new(name)
            head = rig.joints[j]
            if children[j]:
                # Toward the child on the chain (the spine for the pelvis): the first child, as the skeleton lists them.
                chain = [c for c in children[j] if "spine" in rig.joint_names[c] or "neck" in rig.joint_names[c]]
                tail = rig.joints[(chain or children[j])[0]]
            else:
                parent = rig.joints[rig.parents[j]]
                tail = head + 0.5 * (head - parent)
            if np.linalg.norm(tail - head) < 1e-3:
                tail = head + np.array([0, 0, 0.05], dtype=np.float32)
            bone.head, bone.tail = head.tolist(), tail.tolist()
            bones.append(bone)
        for j, parent in enumerate(rig.parents):
            if parent >= 0:
                bones[j].parent = bones[parent]
        bpy.ops.object.mode_set(mode="OBJECT")
        context.view_layer.objects.active = previous_active
        weights = rig.weights
        obj.vertex_groups.clear()
        for j, name in enumerate(rig.joint_names):
            group = obj.vertex_groups.new(name=name)
            for v in np.nonzero(weights[:, j])[0]:
                group.add([int(v)], float(weights[v, j]), "REPLACE")
        modifier = obj.modifiers.new("skinpose", "ARMATURE")
        modifier.object = rig_object
        # Vertices were given in world space; the modifier maps the mesh into the armature's.
        return rig_object


class SKINPOSE_OT_pose_like_active(_SkinposeOperator):
    """The selected meshes take the pose of the active mesh (as a shape key or a new object)"""
    bl_idname = "skinpose.pose_like_active"
    bl_label = "Pose like active"

    def run(self, context, settings):
        reference, sources = _reference_and_sources(context, "pose")
        model = _model(settings)
        reference_vertices, reference_triangles = _world_arrays(reference, context.evaluated_depsgraph_get())
        for source in sources:
            vertices, triangles = _world_arrays(source)
            # A mesh rigged with an armature whose bones name a person's limbs is rigged by it.
            skeletons = _skeletons(source, vertices, reference, reference_vertices)
            posed = model.transfer(vertices, triangles, reference_vertices, reference_triangles, fit=settings.fit, **_frame(settings), **skeletons)
            local = _to_local(source, posed)
            if settings.output == "SHAPE_KEY":
                _write_shape_key(source, f"skinpose: {reference.name}", local).value = 1.0
            else:
                mesh = source.data.copy()
                mesh.vertices.foreach_set("co", local.ravel())
                copy = bpy.data.objects.new(f"{source.name} posed like {reference.name}", mesh)
                copy.matrix_world = source.matrix_world
                for collection in source.users_collection:
                    collection.objects.link(copy)


class SKINPOSE_OT_pose_like_animation(_SkinposeOperator):
    """For every frame of the scene, the selected meshes take the active mesh's pose: a shape-key animation, or an armature action"""
    bl_idname = "skinpose.pose_like_animation"
    bl_label = "Pose like animation"

    def run(self, context, settings):
        reference, sources = _reference_and_sources(context, "animate")
        scene = context.scene
        frames = list(range(scene.frame_start, scene.frame_end + 1))
        current = scene.frame_current
        model = _model(settings)
        references = []
        try:
            for frame in frames:
                scene.frame_set(frame)
                references.append(_world_arrays(reference, context.evaluated_depsgraph_get()))
        finally:
            scene.frame_set(current)
        for source in sources:
            vertices, triangles = _world_arrays(source)
            if settings.output == "ARMATURE_ACTION":
                animation = model.animate_sequence(vertices, triangles, references, fps=scene.render.fps / scene.render.fps_base,
                                                   fit=settings.fit, **_frame(settings))
                self._key_armature(context, source, animation, frames)
                self.report({"INFO"}, f"skinpose: {source.name} keyed at {len(frames)} frames; plain skinning is "
                                      f"{animation.max_error_mm_per_m:.1f} mm per metre of height from the per-frame result at most")
                continue
            posed = model.transfer_sequence(vertices, triangles, references, fit=settings.fit, **_frame(settings))
            for frame, world in zip(frames, posed):
                key = _write_shape_key(source, f"skinpose frame {frame}", _to_local(source, world))
                # On at its frame, off at the neighbours: one key shows at a time.
                for at, value in ((frame - 1, 0.0), (frame, 1.0), (frame + 1, 0.0)):
                    key.value = value
                    key.keyframe_insert("value", frame=at)


    @staticmethod
    def _key_armature(context, source, animation, frames):
        """Rigs `source` with the animation's rig and keys each pose bone at every frame.
        The keys are world-aligned local rotations R (the rig's joint frames are the world's
        axes at rest); a bone whose rest orientation is B turns by Bᵀ R B in its own frame."""
        rig_object = SKINPOSE_OT_rig_selected._build(context, source, animation.rig)
        rig_object.animation_data_create().action = bpy.data.actions.new(f"{source.name} skinpose")
        bones = rig_object.pose.bones
        rest = [np.array(bone.bone.matrix_local.to_3x3()) for bone in bones]
        names = animation.rig.joint_names
        root_rest = animation.rig.joints[0]
        for t, frame in enumerate(frames):
            for j, name in enumerate(names):
                bone = bones[name]
                bone.rotation_mode = "QUATERNION"
                x, y, z, w = animation.rotations[t, j]
                world_local = Quaternion((w, x, y, z)).to_matrix()
                b = rest[bones.find(name)]
                bone.rotation_quaternion = Matrix((b.T @ np.array(world_local) @ b).tolist()).to_quaternion()
                bone.keyframe_insert("rotation_quaternion", frame=frame)
            root = bones[names[0]]
            root.location = (rest[bones.find(names[0])].T @ (animation.root_translations[t] - root_rest)).tolist()
            root.keyframe_insert("location", frame=frame)


class SKINPOSE_PT_panel(bpy.types.Panel):
    bl_label = "skinpose"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "skinpose"

    def draw(self, context):
        settings = context.scene.skinpose
        layout = self.layout
        layout.operator(SKINPOSE_OT_rig_selected.bl_idname)
        layout.operator(SKINPOSE_OT_pose_like_active.bl_idname)
        layout.operator(SKINPOSE_OT_pose_like_animation.bl_idname)
        layout.separator()
        layout.prop(settings, "output")
        layout.prop(settings, "fit")
        layout.prop(settings, "up_axis")
        layout.prop(settings, "model_path")
        layout.prop(settings, "module_folder")


_classes = (SkinposeSettings, SKINPOSE_OT_rig_selected, SKINPOSE_OT_pose_like_active, SKINPOSE_OT_pose_like_animation, SKINPOSE_PT_panel)


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.skinpose = bpy.props.PointerProperty(type=SkinposeSettings)


def unregister():
    del bpy.types.Scene.skinpose
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
