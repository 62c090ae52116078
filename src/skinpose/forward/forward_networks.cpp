#include "skinpose/forward/forward_networks.h"

#include <numeric>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "skinpose/rig/bone_alignment.h"
#include "skinpose/forward/blas_gemm.h"
#include "skinpose/forward/skinning_layers.h"

namespace skinpose {

namespace {

/// Builds layers from a model file's parameters, checking every shape against the config.
class ParameterReader {
 public:
  ParameterReader(const ModelFile& model, std::string file) : model_(model), file_(std::move(file)) {}

  FeatureMatrix matrix(const std::string& name, Eigen::Index rows, Eigen::Index cols) const {
    const WeightArray& array = checked(name, {rows, cols});
    return Eigen::Map<const FeatureMatrix>(array.values.data(), rows, cols);
  }
  Eigen::RowVectorXf vector(const std::string& name, Eigen::Index size) const {
    const WeightArray& array = checked(name, {size});
    return Eigen::Map<const Eigen::RowVectorXf>(array.values.data(), size);
  }
  DenseLayer dense(const std::string& prefix, int in, int out, bool bias = true) const {
    DenseLayer layer;
    layer.weight = matrix(prefix + ".weight", out, in);
    if (bias) layer.bias = vector(prefix + ".bias", out);
    return layer;
  }
  EdgeConvLayer edge_conv(const std::string& prefix, int in, int out) const {
    return {dense(prefix + ".center", in, out), dense(prefix + ".neighbor", in, out, /*bias=*/false)};
  }
  std::vector<GKEdgeConvLayer> encoder(const std::string& prefix, const std::vector<int>& widths, int k) const {
    std::vector<GKEdgeConvLayer> layers;
    int in = 3;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      const std::string at = fmt::format("{}.{}", prefix, i);
      layers.push_back({edge_conv(at + ".dynamic", in, widths[i]), edge_conv(at + ".ring", in, widths[i]), dense(at + ".mix", 2 * widths[i], widths[i]), k});
      in = widths[i];
    }
    return layers;
  }
  std::vector<SkeletonEdgeConvLayer> skeleton(const std::string& prefix, int in, const std::vector<int>& widths, const std::vector<int>& parents) const {
    std::vector<SkeletonEdgeConvLayer> layers;
    const NeighbourLists neighbours = skeleton_neighbour_lists(parents);
    for (std::size_t i = 0; i < widths.size(); ++i) {
      layers.push_back({edge_conv(fmt::format("{}.{}.conv", prefix, i), in, widths[i]), neighbours});
      in = widths[i];
    }
    return layers;
  }

 /// How many parameters were read so far.
  std::size_t used() const { return used_; }

 private:
  const WeightArray& checked(const std::string& name, const std::vector<std::int64_t>& shape) const {
    ++used_;
    const WeightArray& array = model_.parameter(name, file_);
    if (array.shape != shape) {
      throw InvalidInputError(fmt::format("{}: weights do not match the config ({} is {} in the file, {} in the config)", file_, name,
                                          fmt::join(array.shape, "x"), fmt::join(shape, "x")));
    }
    return array;
  }

  const ModelFile& model_;
  std::string file_;
  mutable std::size_t used_ = 0;
};

int total(const std::vector<int>& widths) { return std::accumulate(widths.begin(), widths.end(), 0); }

FeatureMatrix joints_side_by_side(const FeatureMatrix& a, const FeatureMatrix& b, const JointPositions& c, const JointPositions& d) {
  FeatureMatrix out(a.rows(), a.cols() + b.cols() + 6);
  out << a, b, c, d;
  return out;
}

/// The source posed by LBS with the bone-aligning transforms (nn/skeleton_prior.h).
///   vertices [V,3], weights [V,J] dense → [V,3]
FeatureMatrix skeleton_lbs(const FeatureMatrix& vertices, const FeatureMatrix& weights, const JointPositions& source_joints,
                           const JointPositions& reference_joints, const std::vector<int>& parents) {
  const Transforms transforms = bone_aligning_transforms(source_joints, reference_joints, parents);
  FeatureMatrix out = FeatureMatrix::Zero(vertices.rows(), 3);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    Eigen::Matrix4f blended = Eigen::Matrix4f::Zero();  // v' = (Σ_j w_j A_j) v
    for (Eigen::Index j = 0; j < weights.cols(); ++j) {
      if (weights(v, j) != 0.0f) blended += weights(v, j) * transforms[static_cast<std::size_t>(j)];
    }
    out.row(v) = (blended.topLeftCorner<3, 3>() * vertices.row(v).transpose() + blended.topRightCorner<3, 1>()).transpose();
  }
  return out;
}

}  // namespace

ForwardNetworks::ForwardNetworks(const ModelFile& model, const std::string& file) : config_(model.config) {
  set_blas_threads(1);  // as LibTorch runs it here: BLAS threads change the rounding (dense_layer.h)
  const ParameterReader read(model, file);
  const NetworkConfig& c = config_;
  const int joints = c.joint_count();
  const int local = total(c.rig_widths);
  weight_encoder_ = read.encoder("rigging.weight_encoder", c.rig_widths, c.knn);
  joint_encoder_ = read.encoder("rigging.joint_encoder", c.rig_widths, c.knn);
  shape_feature_ = read.dense("rigging.shape_feature", local, c.rig_global_width);
  head1_ = read.dense("rigging.head1", local + c.rig_global_width, c.rig_head_width);
  head2_ = read.dense("rigging.head2", c.rig_head_width, c.rig_head_width);
  head3_ = read.dense("rigging.head3", c.rig_head_width, joints);
  joint_skeleton_ = read.skeleton("rigging.joint_skeleton", local + 3, c.joint_skeleton_widths, c.skeleton.joint_parents());
  joint_offset_ = read.dense("rigging.joint_offset", c.joint_skeleton_widths.back(), 3);
  const int features = total(c.transfer_widths);
  encoder_ = read.encoder("transfer.encoder", c.transfer_widths, c.knn);
  skeleton_ = read.skeleton("transfer.skeleton", 2 * features + 6, c.transfer_skeleton_widths, c.skeleton.joint_parents());
  const int positions = c.transfer_prior == "skeleton_lbs" ? 6 : 3;
  decoder1_ = read.dense("transfer.decoder1", c.latent_transform_width() + positions, c.decoder_width);
  decoder2_ = read.dense("transfer.decoder2", c.decoder_width, c.decoder_width / 2);
  decoder3_ = read.dense("transfer.decoder3", c.decoder_width / 2, 3);
  if (model.parameters.size() != read.used()) {
    throw InvalidInputError(fmt::format("{}: {} parameters, the config has {}", file, model.parameters.size(), read.used()));
  }
}

NetworkRig ForwardNetworks::rig_one(const NetworkInput& mesh) const {
  NetworkRig out;
  const FeatureMatrix local = encode_vertices(weight_encoder_, mesh.vertices, mesh.rings, mesh.knn);  // [V,Σw]
  FeatureMatrix global = shape_feature_.apply(local);
  leaky_in_place(global);
  FeatureMatrix both(local.rows(), local.cols() + global.cols());
  both << local, global.colwise().maxCoeff().replicate(local.rows(), 1);
  FeatureMatrix hidden = head1_.apply(both);
  leaky_in_place(hidden);
  hidden = head2_.apply(hidden);
  leaky_in_place(hidden);
  const FeatureMatrix confidences = head3_.apply(hidden);  // eq. (4)
  out.weights = config_.ablation.plain_softmax ? row_softmax(confidences) : sparse_softmax(confidences, config_.sparse_top_k);

  const FeatureMatrix features = encode_vertices(joint_encoder_, mesh.vertices, mesh.rings, mesh.knn);
  const FeatureMatrix centroids = skinning_pool(out.weights, mesh.vertices);  // [J,3]
  FeatureMatrix x = side_by_side(skinning_pool(out.weights, features), centroids);  // eq. (10)
  for (const SkeletonEdgeConvLayer& layer : joint_skeleton_) x = layer.apply(x);  // eq. (11)
  out.joints = centroids + joint_offset_.apply(x);
  return out;
}

Vertices ForwardNetworks::transfer_one(const NetworkInput& source, const NetworkRig& source_rig, const NetworkInput& reference,
                                       const NetworkRig& reference_rig) const {
  // N(W): the ablation replaces both weight matrices by all-ones matrices of the same shape.
  const bool ones = config_.ablation.all_ones_weights;
  const FeatureMatrix source_weights = ones ? FeatureMatrix::Ones(source_rig.weights.rows(), source_rig.weights.cols()) : source_rig.weights;
  const FeatureMatrix reference_weights = ones ? FeatureMatrix::Ones(reference_rig.weights.rows(), reference_rig.weights.cols()) : reference_rig.weights;
  const FeatureMatrix source_features = encode_vertices(encoder_, source.vertices, source.rings, source.knn);           // eq. (8)
  const FeatureMatrix reference_features = encode_vertices(encoder_, reference.vertices, reference.rings, reference.knn);  // eq. (9)
  FeatureMatrix x = joints_side_by_side(skinning_pool(source_weights, source_features), skinning_pool(reference_weights, reference_features),
                                        source_rig.joints, reference_rig.joints);  // eq. (12)
  for (const SkeletonEdgeConvLayer& layer : skeleton_) x = layer.apply(x);  // T [J,h_t]
  const FeatureMatrix per_vertex = skinning_unpool(source_weights, x);        // eq. (13)
  const bool prior_lbs = config_.transfer_prior == "skeleton_lbs";
  // The prior uses the real weights even under N(W): it is the baseline being corrected.
  const FeatureMatrix prior = prior_lbs ? skeleton_lbs(source.vertices, source_rig.weights, source_rig.joints, reference_rig.joints, config_.skeleton.joint_parents())
                                        : source.vertices;
  FeatureMatrix decoder_input(per_vertex.rows(), per_vertex.cols() + (prior_lbs ? 6 : 3));
  if (prior_lbs) decoder_input << per_vertex, source.vertices, prior;
  else decoder_input << per_vertex, source.vertices;
  FeatureMatrix hidden = decoder1_.apply(decoder_input);
  leaky_in_place(hidden);
  hidden = decoder2_.apply(hidden);
  leaky_in_place(hidden);
  return prior + decoder3_.apply(hidden);  // eq. (14), as a displacement
}

std::vector<NetworkRig> ForwardNetworks::rig(const std::vector<const NetworkInput*>& meshes) {
  std::vector<NetworkRig> rigs;
  for (const NetworkInput* mesh : meshes) rigs.push_back(rig_one(*mesh));
  return rigs;
}

std::vector<Vertices> ForwardNetworks::transfer(const NetworkInput& source, const NetworkRig& source_rig, const std::vector<const NetworkInput*>& references,
                                                const std::vector<NetworkRig>& reference_rigs) {
  std::vector<Vertices> posed;
  for (std::size_t i = 0; i < references.size(); ++i) posed.push_back(transfer_one(source, source_rig, *references[i], reference_rigs[i]));
  return posed;
}

std::unique_ptr<ForwardNetworks> open_forward_networks(const std::filesystem::path& path) {
  return std::make_unique<ForwardNetworks>(read_model_file(path), path.string());
}

}  // namespace skinpose
