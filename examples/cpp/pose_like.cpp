// pose_like SOURCE REFERENCE OUT [MODEL]: writes SOURCE posed like REFERENCE, and says how the
// transfer read the meshes. What a program using skinpose's C++ API looks like.
#include <cstdio>

#include <skinpose/skinpose.h>

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: %s SOURCE REFERENCE OUT [MODEL]\n", argv[0]);
    return 2;
  }
  try {
    const skinpose::Mesh source = skinpose::read_mesh(argv[1]);
    const skinpose::Mesh reference = skinpose::read_mesh(argv[2]);
    const auto model = skinpose::open_forward_networks(argc == 5 ? argv[4] : SHIPPED_MODEL);
    const skinpose::PoseTransferOptions options;
    const skinpose::PoseTransferResult result = skinpose::transfer_pose(*model, source, reference, options);
    skinpose::write_mesh(argv[3], result.posed);
    std::printf("skinpose %.*s: %d vertices posed with %d joints; %s\n", static_cast<int>(skinpose::kVersion.size()), skinpose::kVersion.data(),
                result.posed.vertex_count(), result.source_rig.joint_count(), skinpose::describe_reading(result, options.fit).c_str());
  } catch (const skinpose::Error& error) {
    std::fprintf(stderr, "pose_like: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
