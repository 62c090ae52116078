"""The add-on's zip through Blender's own add-on installer, as a user installs it:
  BLENDER_USER_SCRIPTS=DIR blender --background --factory-startup --python tests/blender/test_addon_zip.py -- ZIP MODULE_FOLDER BODY
Installs ZIP with Preferences' "Install…" operator, enables it, checks that its version is
the module's, and rigs BODY (a bundled example) with it, the module taken from MODULE_FOLDER
(an installed prefix's dist-packages). Exit 0: passed, 1: failed.
"""
import os
import sys

import bpy

addon_zip, module_folder, body_file = sys.argv[sys.argv.index("--") + 1:][:3]


def check(condition, message):
    if not condition:
        raise AssertionError(message)


bpy.ops.wm.read_factory_settings(use_empty=True)
check(bpy.ops.preferences.addon_install(filepath=addon_zip) == {"FINISHED"}, f"Blender did not install {addon_zip}")
check(bpy.ops.preferences.addon_enable(module="skinpose_addon") == {"FINISHED"}, "Blender did not enable skinpose_addon")
import addon_utils  # noqa: E402
import skinpose_addon  # noqa: E402

installed = os.path.dirname(os.path.abspath(skinpose_addon.__file__))
check(installed.startswith(os.environ["BLENDER_USER_SCRIPTS"]), f"the add-on was imported from {installed}, not from the installed zip")
check(addon_utils.check("skinpose_addon")[1], "the add-on is not enabled")

bpy.context.scene.skinpose.module_folder = module_folder
module = skinpose_addon._skinpose(bpy.context.scene.skinpose)
check(os.path.dirname(module.__file__) == module_folder, f"the module came from {module.__file__}, not {module_folder}")
version = ".".join(str(part) for part in skinpose_addon.bl_info["version"])
check(version == module.__version__, f"the add-on is version {version}, the module {module.__version__}")

mesh = module.load_mesh(body_file)
data = bpy.data.meshes.new("body")
data.from_pydata(mesh.vertices.tolist(), [], mesh.faces.tolist())
body = bpy.data.objects.new("body", data)
body.rotation_euler = (1.5707963, 0, 0)  # file +Y up -> Blender's +Z
bpy.context.scene.collection.objects.link(body)
bpy.context.view_layer.objects.active = body
body.select_set(True)
check(bpy.ops.skinpose.rig_selected() == {"FINISHED"}, "rig_selected failed")
armature = bpy.data.objects["body rig"]
check(len(armature.data.bones) == 24, f"{len(armature.data.bones)} bones, expected 24")
print(f"add-on {version} installed from its zip rigged {os.path.basename(body_file)}: {len(armature.data.bones)} bones")
