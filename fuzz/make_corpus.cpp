// Writes the fuzz targets' seed corpora: one small valid input per format, made by our own
// writers (or, for formats we only read, written out here), so that nothing third-party is
// copied. Usage: fuzz_make_corpus DIR (one folder per target inside it).
#include <fstream>
#include <iostream>

#include "makehuman_rig_seeds.h"
#include "zero_ad_seeds.h"
#include "skinpose/forward/model_file.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/io/zero_ad_io.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/util/npz.h"

namespace {

using namespace skinpose;

/// Two joints, a root and its child, weighting `vertices` vertices.
Rig two_joint_rig(int vertices) {
  Rig rig;
  rig.joint_names = {"root", "tip"};
  rig.joint_parents = {-1, 0};
  rig.joints.resize(2, 3);
  rig.joints << 0, 0, 0, 0, 1, 0;
  rig.vertex_joints = JointIndices::Zero(vertices, 2);
  rig.vertex_joints.col(1).setOnes();
  rig.vertex_weights = JointWeights::Constant(vertices, 2, 0.5f);
  rig.vertex_weights(0, 0) = 0.25f;
  rig.vertex_weights(0, 1) = 0.75f;
  return rig;
}

/// A closed tetrahedron, with a two-joint skin so that GLB seeds carry one.
Mesh tetrahedron(bool skinned) {
  Mesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.triangles.resize(4, 3);
  mesh.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  if (skinned) mesh.skin = rig_skin(two_joint_rig(4));
  return mesh;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_corpus DIR\n";
    return 2;
  }
  const std::filesystem::path root = argv[1];
  for (const char* target : {"obj", "ply", "off", "glb", "gltf", "assimp", "npz", "bvh", "morph_target", "mhskel", "mhw", "model_file", "rig_json", "pair_manifest", "pmd", "psa"}) {
    std::filesystem::create_directories(root / target);
  }
  write_mesh(root / "obj" / "tetrahedron.obj", tetrahedron(false));
  write_text(root / "obj" / "quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n");
  write_mesh(root / "ply" / "binary.ply", tetrahedron(false));
  write_text(root / "ply" / "ascii.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  write_mesh(root / "off" / "tetrahedron.off", tetrahedron(false));
  write_mesh(root / "glb" / "skinned.glb", tetrahedron(true));
  write_mesh(root / "gltf" / "skinned.gltf", tetrahedron(true));
  write_text(root / "assimp" / "triangle.dae",
             "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
             "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array>"
             "<technique_common><accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
             "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/>"
             "</vertices><triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p></triangles></mesh></geometry>"
             "</library_geometries><library_visual_scenes><visual_scene id=\"s\"><node><instance_geometry url=\"#g\"/></node></visual_scene>"
             "</library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n");
  write_npz(root / "npz" / "arrays.npz", {{"v_template", {{2, 3}, {0, 0, 0, 1, 1, 1}}}, {"f", {{1, 3}, {0, 1, 1}}}});
  write_text(root / "bvh" / "two_joints.bvh",
             "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
             " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\n"
             "MOTION\nFrames: 2\nFrame Time: 0.033333\n0 0 0 0 0 0 0 0 0\n1 2 3 10 20 30 5 5 5\n");
  write_text(root / "morph_target" / "small.target", "# a comment\n0 0.1 0.2 0.3\n5 -0.5 0 0.25\n63 1 1 1\n");
  write_text(root / "mhskel" / "two_bones.mhskel", skinpose::fuzz::kRigSeedSkeleton);
  write_text(root / "mhw" / "two_bones.mhw", skinpose::fuzz::kRigSeedWeights);
  ModelFile model;
  model.config = NetworkConfig::standard();
  model.parameters.push_back({"rigging.head3.bias", {{24}, std::vector<float>(24, 0.5f)}});
  write_model_file(root / "model_file" / "one_parameter.pt", model);
  write_rig(root / "rig_json" / "rig.json", two_joint_rig(3));
  write_text(root / "pair_manifest" / "manifest.json",
             R"({"format":"skinpose-pairs","version":1,"protocol":"generated","items":[{"source":"00000_source.obj","reference":"00000_reference.obj","target":"00000_target.obj",)"
             R"("source_rig":"00000_source.rig.json","reference_rig":"00000_reference.rig.json"}]})");
  write_text(root / "pmd" / "triangle.pmd", skinpose::fuzz::seed_pmd());
  write_text(root / "psa" / "seed_clip.psa", skinpose::fuzz::seed_psa());
  // The seeds must read: a seed the reader rejects would leave the targets fuzzing its errors.
  write_text(root / "psa" / "seed.pmd", skinpose::fuzz::seed_pmd());
  (void)sample_pmd_animation(root / "psa" / "seed.pmd", 10.0);
  std::filesystem::remove(root / "psa" / "seed.pmd");
  return 0;
}
