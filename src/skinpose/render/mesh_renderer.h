#pragma once
/// \file mesh_renderer.h
/// A small software rasteriser for looking at results: meshes drawn side by side in a grid,
/// orthographic, smooth Lambert shading, optional per-vertex colours (e.g. by dominant
/// joint). Every panel shares one scale, so sizes compare across panels.

#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"
#include "skinpose/render/image.h"

namespace skinpose {

using VertexColors = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;  ///< [V,3] in [0,1]

struct RenderPanel {
  const Mesh* mesh = nullptr;
  VertexColors colors;  ///< empty: a neutral clay colour
};

struct RenderOptions {
  int panel_width = 240;
  int panel_height = 360;
  int columns = 0;            ///< 0: all panels in one row
  float yaw_degrees = 25.0f;  ///< turn about +Y, so depth reads; 0 looks straight at the front (+Z)
};

/// Meshes are in Y-up coordinates; each is centred in its panel. Point clouds (no
/// triangles) are drawn as dots.
Image render_panels(const std::vector<RenderPanel>& panels, const RenderOptions& options = {});

/// A distinct colour per joint index (golden-angle hues).
Eigen::Vector3f joint_color(int joint);

}  // namespace skinpose
