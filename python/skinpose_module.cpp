// `import skinpose`: the library for Python (numpy arrays in and out), mirroring the CLI.
// Errors are the CLI's one-line messages: IoError → OSError, the others → ValueError. The
// GIL is released while the networks run; one model serves one call at a time.
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <filesystem>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/infer/sequence_transfer.h"
#include "skinpose/infer/skin_animation.h"
#include "skinpose/io/gltf_io.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/forward/forward_networks.h"
#include "skinpose/util/thread_count.h"
#include "skinpose/util/error.h"
#include "skinpose/util/install_layout.h"
#include "skinpose/version.h"
#include "skinpose/util/file_extension.h"

namespace py = pybind11;
using namespace skinpose;

namespace {

// C-contiguous arrays of the library's own types: no copy when the caller's already are.
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;

/// An [N,3] numpy array (float32 or float64; int for faces) as a Mesh's matrix.
template <typename Matrix, typename Array>
Matrix rows_of_three(const Array& array, const char* what) {
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw InvalidInputError(fmt::format("{}: expected an array of shape [N,3], got {} dimensions{}", what, array.ndim(),
                                        array.ndim() == 2 ? fmt::format(" of shape [{},{}]", array.shape(0), array.shape(1)) : ""));
  }
  Matrix matrix(array.shape(0), 3);
  std::copy(array.data(), array.data() + array.size(), matrix.data());
  return matrix;
}

Mesh mesh_of(const FloatArray& vertices, const IndexArray& faces, const char* name) {
  Mesh mesh;
  mesh.vertices = rows_of_three<Vertices>(vertices, fmt::format("{} vertices", name).c_str());
  mesh.triangles = rows_of_three<Triangles>(faces, fmt::format("{} faces", name).c_str());
  validate_mesh(mesh, name);
  return mesh;
}

/// A rigged character's skeleton from Python: {"names": [B], "parents": [B] (-1 for a root),
/// "heads": [B,3] each bone's origin where the mesh's vertices show it, "weights": [V,B]
/// dense}, as Rig's joint_names, parents, joints and weights read (Blender's armature and
/// vertex groups give the same). Its four largest weights a vertex are kept.
Skin skin_of(const py::handle& skeleton, int vertex_count, const char* name) {
  if (!py::isinstance<py::dict>(skeleton)) throw InvalidInputError(fmt::format("{}: expected a dict of names, parents, heads and weights", name));
  const py::dict fields = py::reinterpret_borrow<py::dict>(skeleton);
  for (const char* key : {"names", "parents", "heads", "weights"}) {
    if (!fields.contains(key)) throw InvalidInputError(fmt::format("{}: no '{}'", name, key));
  }
  Skin skin;
  skin.joint_names = fields["names"].cast<std::vector<std::string>>();
  skin.joint_parents = fields["parents"].cast<std::vector<int>>();
  const auto bones = static_cast<int>(skin.joint_names.size());
  const Vertices heads = rows_of_three<Vertices>(fields["heads"].cast<FloatArray>(), fmt::format("{} heads", name).c_str());
  const auto weights = fields["weights"].cast<FloatArray>();
  if (static_cast<int>(skin.joint_parents.size()) != bones || heads.rows() != bones) {
    throw InvalidInputError(fmt::format("{}: {} names, {} parents and {} heads", name, bones, skin.joint_parents.size(), heads.rows()));
  }
  if (weights.ndim() != 2 || weights.shape(0) != vertex_count || weights.shape(1) != bones) {
    throw InvalidInputError(fmt::format("{}: weights must be [{},{}] (vertices, bones)", name, vertex_count, bones));
  }
  for (const int parent : skin.joint_parents) {
    if (parent < -1 || parent >= bones) throw InvalidInputError(fmt::format("{}: a parent {} of {} bones", name, parent, bones));
  }
  for (int b = 0; b < bones; ++b) {
    Eigen::Matrix4f inverse_bind = Eigen::Matrix4f::Identity();
    inverse_bind.block<3, 1>(0, 3) = -heads.row(b).transpose();
    skin.inverse_bind_matrices.push_back(inverse_bind);
  }
  constexpr int kSlots = 4;
  skin.vertex_joints = JointIndices::Zero(vertex_count, kSlots);
  skin.vertex_weights = JointWeights::Zero(vertex_count, kSlots);
  const auto dense = weights.unchecked<2>();
  for (int v = 0; v < vertex_count; ++v) {
    std::vector<std::pair<float, int>> row;
    for (int b = 0; b < bones; ++b) {
      const float w = dense(v, b);
      if (!std::isfinite(w) || w < 0) throw InvalidInputError(fmt::format("{}: weight {} of vertex {} is not a finite number >= 0", name, w, v));
      if (w > 0) row.emplace_back(w, b);
    }
    const auto kept = std::min<std::size_t>(row.size(), kSlots);
    std::partial_sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(kept), row.end(), std::greater<>());
    float total = 0;
    for (std::size_t k = 0; k < kept; ++k) total += row[k].first;
    for (std::size_t k = 0; k < kept; ++k) {
      skin.vertex_joints(v, static_cast<Eigen::Index>(k)) = row[k].second, skin.vertex_weights(v, static_cast<Eigen::Index>(k)) = row[k].first / total;
    }
  }
  return skin;
}

/// A numpy array that owns a copy of an Eigen row-major matrix.
template <typename Matrix>
py::array_t<typename Matrix::Scalar> to_numpy(const Matrix& matrix) {
  py::array_t<typename Matrix::Scalar> array({static_cast<py::ssize_t>(matrix.rows()), static_cast<py::ssize_t>(matrix.cols())});
  std::copy(matrix.data(), matrix.data() + matrix.size(), array.mutable_data());
  return array;
}

/// The frame of one mesh from keyword arguments; axes not given are detected (orientation.h),
/// as on the command line.
FrameOptions frame_of(const std::optional<std::string>& up, const std::optional<std::string>& front, std::optional<float> meters_per_unit) {
  FrameOptions frame;
  frame.detect_axes = !up;
  if (up) frame.up = parse_axis(*up);
  if (front) frame.front = parse_axis(*front);
  if (meters_per_unit) {
    if (!(*meters_per_unit > 0)) throw InvalidInputError(fmt::format("meters_per_unit: expected > 0, got {}", *meters_per_unit));
    frame.meters_per_unit = *meters_per_unit;
  }
  return frame;
}

/// The folder this module's shared object was loaded from (an installed module finds its
/// prefix's share/skinpose from there).
std::filesystem::path module_folder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&module_folder), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code error;
  return std::filesystem::canonical(info.dli_fname, error).parent_path();
}

std::string default_model_path() { return shipped_model_path(module_folder(), SKINPOSE_DEFAULT_MODEL); }

/// A predicted rig as Python sees it: dense weights, rows summing to 1.
struct PyRig {
  Rig rig;
  py::array_t<float> joints() const { return to_numpy(rig.joints); }
  py::array_t<float> weights() const {
    py::array_t<float> dense({static_cast<py::ssize_t>(rig.vertex_count()), static_cast<py::ssize_t>(rig.joint_count())});
    float* out = dense.mutable_data();
    std::fill(out, out + dense.size(), 0.0f);
    for (int v = 0; v < rig.vertex_count(); ++v) {
      for (int k = 0; k < rig.vertex_weights.cols(); ++k) out[v * rig.joint_count() + rig.vertex_joints(v, k)] += rig.vertex_weights(v, k);
    }
    return dense;
  }
};

struct TransferKeywords {
  std::optional<std::string> up, front, reference_up, reference_front;
  std::optional<float> meters_per_unit, reference_meters_per_unit;
  PoseTransferOptions settings;  ///< less its frames and names (transfer_keyword)
};

/// A keyword of the transfer settings onto `settings` (the command line's flags, by
/// their Python names); false for a name that is not one.
bool transfer_keyword(PoseTransferOptions& settings, const std::string& name, const py::handle& value) {
  if (name == "fit") settings.fit.iterations = value.cast<bool>() ? kDefaultFitIterations : 0;
  else if (name == "fit_iterations") settings.fit.iterations = value.cast<int>();
  else if (name == "weight_diffusion") settings.weight_diffusion = value.cast<float>();
  else if (name == "residual_smoothing") settings.residual_smoothing = value.cast<int>();
  else if (name == "repair_tears") settings.repair_tears = value.cast<bool>();
  else if (name == "file_skeletons") settings.file_skeletons = value.cast<bool>();
  else if (name == "fit_turns") settings.fit.also_turned = value.cast<bool>();
  else if (name == "fit_reading_margin") settings.fit.reading_margin = value.cast<float>();
  else if (name == "fit_settled") settings.fit.settled_distance = value.cast<float>();
  else if (name == "fit_reading_accept") settings.fit.reading_accept = value.cast<float>();
  else return false;
  return true;
}

class PyModel {
 public:
  explicit PyModel(const std::optional<std::string>& path) : path_(path.value_or(default_model_path())) {
    networks_ = open_forward_networks(path_);
  }

  PyRig rig(const FloatArray& vertices, const IndexArray& faces, const std::optional<std::string>& up, const std::optional<std::string>& front,
            std::optional<float> meters_per_unit, float weight_diffusion) {
    const Mesh mesh = mesh_of(vertices, faces, "mesh");
    const FrameOptions frame = frame_of(up, front, meters_per_unit);
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> lock(mutex_);
    return {predict_rig(*networks_, mesh, "mesh", frame, weight_diffusion)};
  }

  /// A reference's axes are its own keywords, else the source's, else detected, where a
  /// reference only its shape could orient takes the source's axes (as `skinpose transfer`).
  PoseTransferOptions transfer_options(const TransferKeywords& keywords, const Mesh& source) const {
    PoseTransferOptions options = keywords.settings;
    options.source_frame = with_body_plan(frame_of(keywords.up, keywords.front, keywords.meters_per_unit), networks_->config());
    const bool own_axes = keywords.reference_up || keywords.reference_front;
    options.reference_frame = own_axes ? frame_of(keywords.reference_up, keywords.reference_front, keywords.reference_meters_per_unit)
                                       : frame_of(keywords.up, keywords.front, keywords.reference_meters_per_unit);
    if (options.reference_frame.detect_axes) options.reference_frame.axes_when_shape_only = resolve_orientation(source, options.source_frame);
    if (!keywords.reference_meters_per_unit) options.reference_frame.meters_per_unit = options.source_frame.meters_per_unit;
    return options;
  }

  /// The posed source; remembers the seconds transfer_pose itself took (no conversions, no GIL).
  Mesh transfer_mesh(const Mesh& source, const Mesh& reference, const PoseTransferOptions& options) {
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto started = std::chrono::steady_clock::now();
    PoseTransferResult result = transfer_pose(*networks_, source, reference, options);
    last_transfer_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    last_reading_ = describe_reading(result, options.fit);
    return std::move(result.posed);
  }
  double last_transfer_seconds() const { return last_transfer_seconds_; }
  const std::string& last_reading() const { return last_reading_; }

  SequenceResult transfer_sequence(const Mesh& source, const std::vector<Mesh>& frames, const SequenceOptions& options) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < frames.size(); ++i) names.push_back(fmt::format("frame {}", i));
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> lock(mutex_);
    return skinpose::transfer_sequence(*networks_, source, frames, names, options);
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<ForwardNetworks> networks_;
  std::mutex mutex_;
  double last_transfer_seconds_ = 0;
  std::string last_reading_;
};

/// The model of the module-level functions, loaded on first use.
PyModel& default_model() {
  static std::unique_ptr<PyModel> model;
  if (!model) model = std::make_unique<PyModel>(std::nullopt);
  return *model;
}

TransferKeywords keywords_of(const py::kwargs& kwargs) {
  TransferKeywords keywords;
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    if (value.is_none()) continue;
    if (name == "up") keywords.up = value.cast<std::string>();
    else if (name == "front") keywords.front = value.cast<std::string>();
    else if (name == "meters_per_unit") keywords.meters_per_unit = value.cast<float>();
    else if (name == "reference_up") keywords.reference_up = value.cast<std::string>();
    else if (name == "reference_front") keywords.reference_front = value.cast<std::string>();
    else if (name == "reference_meters_per_unit") keywords.reference_meters_per_unit = value.cast<float>();
    else if (!transfer_keyword(keywords.settings, name, value)) throw InvalidInputError(fmt::format("transfer: unknown option '{}'", name));
  }
  if (keywords.settings.fit.iterations < 0) throw InvalidInputError("fit_iterations: expected >= 0");
  return keywords;
}

py::array_t<float> transfer_arrays(PyModel& model, const FloatArray& source_vertices, const IndexArray& source_faces, const FloatArray& reference_vertices,
                            const IndexArray& reference_faces, const py::kwargs& kwargs) {
  Mesh source = mesh_of(source_vertices, source_faces, "source");
  Mesh reference = mesh_of(reference_vertices, reference_faces, "reference");
  // The meshes' own skeletons, where given, rig them (infer/skeleton_rig.h); the rest are settings.
  py::kwargs settings;
  for (const auto& [key, value] : kwargs) {
    const std::string name = key.cast<std::string>();
    if (name == "source_skeleton") source.skin = skin_of(value, source.vertex_count(), "source_skeleton");
    else if (name == "reference_skeleton") reference.skin = skin_of(value, reference.vertex_count(), "reference_skeleton");
    else settings[key] = value;
  }
  return to_numpy(model.transfer_mesh(source, reference, model.transfer_options(keywords_of(settings), source)).vertices);
}

/// Frames: a list of (vertices, faces) pairs, or of vertex arrays that share the source's faces.
std::vector<Mesh> reference_frames(const py::list& frames, const IndexArray& source_faces) {
  std::vector<Mesh> references;
  for (const py::handle frame : frames) {
    const std::string name = fmt::format("frame {}", references.size());
    if (py::isinstance<py::tuple>(frame) || py::isinstance<py::list>(frame)) {
      const py::sequence pair = py::reinterpret_borrow<py::sequence>(frame);
      if (pair.size() != 2) throw InvalidInputError(fmt::format("{}: expected (vertices, faces)", name));
      references.push_back(mesh_of(pair[0].cast<FloatArray>(), pair[1].cast<IndexArray>(), name.c_str()));
    } else {
      references.push_back(mesh_of(frame.cast<FloatArray>(), source_faces, name.c_str()));
    }
  }
  if (references.empty()) throw InvalidInputError("transfer_sequence: no frames");
  return references;
}

SequenceResult sequence_of(PyModel& model, const Mesh& source, const py::list& frames, const IndexArray& source_faces, double smoothing,
                           bool keep_joints_joined, const py::kwargs& kwargs) {
  const std::vector<Mesh> references = reference_frames(frames, source_faces);
  SequenceOptions options;
  options.transfer = model.transfer_options(keywords_of(kwargs), source);
  options.smoothing_frames = smoothing;
  options.keep_joints_joined = keep_joints_joined;
  options.show_progress = false;
  return model.transfer_sequence(source, references, options);
}

/// [T,V,3] of T meshes of V vertices.
py::array_t<float> stacked_vertices(const std::vector<Mesh>& meshes, int vertex_count) {
  py::array_t<float> out({static_cast<py::ssize_t>(meshes.size()), static_cast<py::ssize_t>(vertex_count), py::ssize_t{3}});
  for (std::size_t t = 0; t < meshes.size(); ++t) {
    std::copy(meshes[t].vertices.data(), meshes[t].vertices.data() + meshes[t].vertices.size(), out.mutable_data() + t * meshes[t].vertices.size());
  }
  return out;
}

py::array_t<float> transfer_sequence_arrays(PyModel& model, const FloatArray& source_vertices, const IndexArray& source_faces, const py::list& frames,
                                            double smoothing, const py::kwargs& kwargs) {
  const Mesh source = mesh_of(source_vertices, source_faces, "source");
  return stacked_vertices(sequence_of(model, source, frames, source_faces, smoothing, false, kwargs).frames, source.vertex_count());
}

/// A transferred motion as an animated rig (infer/skin_animation.h), as Python sees it.
struct PyAnimation {
  AnimatedRig animated;
  std::vector<Mesh> frames;
  PyRig rig;

  py::array_t<float> rotations() const {
    const SkinAnimation& a = animated.animation;
    py::array_t<float> out({static_cast<py::ssize_t>(a.rotations.size()), static_cast<py::ssize_t>(rig.rig.joint_count()), py::ssize_t{4}});
    float* data = out.mutable_data();
    for (const auto& frame : a.rotations) {
      for (const Eigen::Quaternionf& q : frame) *data++ = q.x(), *data++ = q.y(), *data++ = q.z(), *data++ = q.w();
    }
    return out;
  }
  py::array_t<float> root_translations() const {
    const SkinAnimation& a = animated.animation;
    py::array_t<float> out({static_cast<py::ssize_t>(a.root_translations.size()), py::ssize_t{3}});
    float* data = out.mutable_data();
    for (const auto& frame : a.root_translations) *data++ = frame[0].x(), *data++ = frame[0].y(), *data++ = frame[0].z();
    return out;
  }
};

PyAnimation animate_sequence_arrays(PyModel& model, const FloatArray& source_vertices, const IndexArray& source_faces, const py::list& frames,
                                    double smoothing, double fps, bool exact, const py::kwargs& kwargs) {
  if (!(fps > 0)) throw InvalidInputError(fmt::format("fps: expected > 0, got {}", fps));
  const Mesh source = mesh_of(source_vertices, source_faces, "source");
  SequenceResult result = sequence_of(model, source, frames, source_faces, smoothing, /*keep_joints_joined=*/true, kwargs);
  std::vector<double> times;
  for (std::size_t t = 0; t < result.frames.size(); ++t) times.push_back(static_cast<double>(t) / fps);
  AnimatedRig animated = animated_rig(source, result.source_rig, result.transforms, result.frames, times, exact);
  return PyAnimation{std::move(animated), std::move(result.frames), PyRig{result.source_rig}};
}

}  // namespace

PYBIND11_MODULE(skinpose, m) {
  m.doc() = "skinpose: pose transfer between character meshes, and automatic rigging (the model skeleton's joints, sparse skinning weights)";
  m.attr("__version__") = std::string(kVersion);
  m.def("shipped_model_path", &default_model_path,
        "The model file Model() loads when given none: $SKINPOSE_MODEL, else the installed share's, else the source tree's.");

  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def("set_threads", &set_requested_thread_count, py::arg("count"), "Compute threads (default: every core).");
  m.def("threads", &requested_thread_count);

  py::class_<Mesh>(m, "Mesh", "A triangle mesh: .vertices [V,3] float32, .faces [F,3] int32, in the file's vertex order.")
      .def(py::init([](const FloatArray& vertices, const IndexArray& faces) { return mesh_of(vertices, faces, "mesh"); }), py::arg("vertices"),
           py::arg("faces"))
      .def_property_readonly("vertices", [](const Mesh& mesh) { return to_numpy(mesh.vertices); })
      .def_property_readonly("faces", [](const Mesh& mesh) { return to_numpy(mesh.triangles); })
      .def("__repr__", [](const Mesh& mesh) { return fmt::format("<skinpose.Mesh {} vertices, {} faces>", mesh.vertex_count(), mesh.triangle_count()); });

  py::class_<PyRig>(m, "Rig", "A predicted rig: the model skeleton's J joints (24 for the shipped human model) and skinning weights at every vertex.")
      .def_property_readonly("joints", &PyRig::joints, "[J,3] float32 rest joint positions, in the mesh's coordinates")
      .def_property_readonly("weights", &PyRig::weights, "[V,J] float32 dense weights, rows sum to 1 (at most 4 non-zero)")
      .def_property_readonly("parents", [](const PyRig& r) { return r.rig.joint_parents; }, "[J] parent joint, -1 for the root")
      .def_property_readonly("joint_names", [](const PyRig& r) { return r.rig.joint_names; })
      .def("save", [](const PyRig& r, const std::string& path) { write_rig(path, r.rig); }, py::arg("path"), "Writes skinpose rig JSON.")
      .def("__repr__", [](const PyRig& r) { return fmt::format("<skinpose.Rig {} joints, {} vertices>", r.rig.joint_count(), r.rig.vertex_count()); });

  m.def("load_mesh", [](const std::string& path) { return read_mesh(path); }, py::arg("path"), "Reads .obj .ply .off .gltf .glb and, through assimp, .fbx .dae …");
  m.def(
      "save_mesh",
      [](const std::string& path, const FloatArray& vertices, const IndexArray& faces, const PyRig* rig) {
        Mesh mesh = mesh_of(vertices, faces, "mesh");
        if (rig != nullptr) {
          const std::string extension = lowercase_extension(path);
          if (extension != ".glb" && extension != ".gltf") throw InvalidInputError(fmt::format("{}: a rig is written into .glb or .gltf only", path));
          if (rig->rig.vertex_count() != mesh.vertex_count()) {
            throw InvalidInputError(fmt::format("{}: the rig has {} vertices, the mesh {}", path, rig->rig.vertex_count(), mesh.vertex_count()));
          }
          mesh.skin = rig_skin(rig->rig);
        }
        write_mesh(path, mesh);
      },
      py::arg("path"), py::arg("vertices"), py::arg("faces"), py::arg("rig") = nullptr,
      "Writes .obj .ply .off .gltf .glb (atomically); with a rig, .glb/.gltf carry it as a skin.");

  py::class_<PyAnimation>(m, "Animation", "A transferred motion as an animated rig (Model.animate_sequence).")
      .def_property_readonly("rig", [](const PyAnimation& a) { return a.rig; }, "the source's rig, bound at rest")
      .def_property_readonly("rotations", &PyAnimation::rotations, "[T,J,4] float32 quaternions (x, y, z, w): each joint's rotation relative to its parent's, world-aligned")
      .def_property_readonly("root_translations", &PyAnimation::root_translations, "[T,3] float32 the root joint's position at each frame")
      .def_property_readonly("times", [](const PyAnimation& a) { return a.animated.animation.times; }, "[T] seconds")
      .def_property_readonly("frames", [](const PyAnimation& a) { return stacked_vertices(a.frames, a.animated.mesh.vertex_count()); },
                             "[T,V,3] float32 the per-frame results (what transfer_sequence returns)")
      .def_property_readonly("max_error_mm_per_m", [](const PyAnimation& a) { return a.animated.max_error_mm_per_m; },
                             "plain skinning of the keys against the per-frame results, the largest distance in mm per metre of height")
      .def_property_readonly("rms_error_mm_per_m", [](const PyAnimation& a) { return a.animated.rms_error_mm_per_m; }, "the same, root mean square")
      .def("save", [](const PyAnimation& a, const std::string& path) { write_animated_gltf(path, a.animated.mesh, a.animated.animation); }, py::arg("path"),
           "Writes the animated .glb/.gltf (atomically).");

  py::class_<PyModel>(m, "Model", "The networks, loaded once: the shipped model by default (or $SKINPOSE_MODEL).")
      .def(py::init<const std::optional<std::string>&>(), py::arg("path") = py::none())
      .def_property_readonly("path", &PyModel::path)
      .def("rig", &PyModel::rig, py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("up") = py::none(), py::arg("front") = py::none(),
           py::arg("meters_per_unit") = py::none(), py::arg("weight_diffusion") = 0.0f,
           "Predicts the model skeleton's joints and skinning weights for a mesh; axes as the CLI's --up/--front (default y up, z front).")
      .def("transfer", &transfer_arrays, py::arg("source_vertices"), py::arg("source_faces"), py::arg("reference_vertices"), py::arg("reference_faces"),
           "The source posed like the reference, [V,3] in the source's vertex order. Options: up, front, meters_per_unit, "
           "reference_up, reference_front, reference_meters_per_unit (default: the source's), fit (bool) or fit_iterations, "
           "weight_diffusion, residual_smoothing, repair_tears (bool: mend where skinning tore the result, default True), "
           "source_skeleton / reference_skeleton (a dict: names [B], parents [B], heads [B,3] where the vertices show the bones, "
           "weights [V,B]; a skeleton that names a person's limbs rigs its mesh instead of the network), file_skeletons (bool, default True).")
      .def("transfer_sequence", &transfer_sequence_arrays, py::arg("source_vertices"), py::arg("source_faces"), py::arg("frames"),
           py::arg("smoothing") = 1.0,
           "The source posed like every frame, [T,V,3]. frames: (vertices, faces) pairs, or vertex arrays sharing the source's faces. "
           "smoothing: σ of the temporal smoothing in frames. Other options as transfer.")
      .def("animate_sequence", &animate_sequence_arrays, py::arg("source_vertices"), py::arg("source_faces"), py::arg("frames"),
           py::arg("smoothing") = 1.0, py::arg("fps") = 30.0, py::arg("exact") = false,
           "transfer_sequence as an animated rig: the source's rig with, per frame, each joint's rotation relative to its parent's "
           "and the root's position (what an armature action keys; Animation.save writes the animated .glb). Other options as transfer.")
      .def_property_readonly("last_reading", &PyModel::last_reading,
                             "How the last transfer() read the meshes: which reading won and how near its fit came, or a note that "
                             "no fit explained the reference (then look at the result before using it); empty with the fit off.")
      .def_property_readonly("_last_transfer_seconds", &PyModel::last_transfer_seconds,
                             "Seconds the C++ transfer of the last transfer() call took, without the conversions (for the overhead test).");

  m.def(
      "rig", [](const FloatArray& v, const IndexArray& f, const std::optional<std::string>& up, const std::optional<std::string>& front,
                std::optional<float> meters_per_unit, float weight_diffusion) { return default_model().rig(v, f, up, front, meters_per_unit, weight_diffusion); },
      py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("up") = py::none(), py::arg("front") = py::none(),
      py::arg("meters_per_unit") = py::none(), py::arg("weight_diffusion") = 0.0f, "Model.rig with the shipped model.");
  m.def(
      "transfer",
      [](const FloatArray& sv, const IndexArray& sf, const FloatArray& rv, const IndexArray& rf, const py::kwargs& kwargs) {
        return transfer_arrays(default_model(), sv, sf, rv, rf, kwargs);
      },
      py::arg("source_vertices"), py::arg("source_faces"), py::arg("reference_vertices"), py::arg("reference_faces"),
      "Model.transfer with the shipped model.");
}
