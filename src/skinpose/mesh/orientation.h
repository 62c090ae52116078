#pragma once
/// \file orientation.h
/// Which way a character's file stands: its up axis and the axis it faces, told from the
/// file's skeleton when its joint names say head, feet and hands, else from the format's
/// own convention (glTF: +Y up, +Z front), else from the shape of the body. Files use
/// axis-aligned conventions, so the answer is a signed axis each.

#include <optional>
#include <string>
#include <string_view>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// A signed coordinate axis, as in `--up z` or `--up -y`.
enum class Axis { positive_x, negative_x, positive_y, negative_y, positive_z, negative_z };

/// Parses "x", "+x", "-x", … "z" (case-insensitive); throws InvalidInputError naming the
/// accepted spellings otherwise.
Axis parse_axis(std::string_view text);
/// "+x", "-y", …
std::string axis_name(Axis axis);
Eigen::Vector3f axis_vector(Axis axis);

/// The front that goes with an up axis when nothing says otherwise, the one the shortest
/// turn to +Y up takes to +Z: +Z for +Y and ±X up, −Z for −Y, −Y for +Z (Blender's
/// convention), +Y for −Z.
Axis default_front(Axis up);

/// How the bodies a model rigs stand, which decides what their shape says of their front:
/// upright on two feet (toes point forwards), or on four legs (the body's length runs front
/// to back, the head end the higher).
enum class Stance { upright, four_legged };

struct Orientation {
  enum class Source { skeleton, format, shape };
  Axis up = Axis::positive_y;
  Axis front = Axis::positive_z;
  Source source = Source::shape;
  std::string evidence;  ///< what told it, for the one line `info` and `transfer` print
};

/// From the skin's joints in the pose shown: up from the feet to the head (or neck), the character's
/// left from its right hand and foot to its left ones, front = left × up. Empty when the
/// joint names do not say head, feet and a left and right part (tokens of names such as
/// `LeftFoot`, `foot.L`, `Bip01 L Foot`, `mixamorig:LeftHand`, `lFoot`, `L_Ankle`).
std::optional<Orientation> orientation_from_skeleton(const Skin& skin);

/// From the surface alone, for a standing (rest, A- or T-posed) body:
/// - the height axis is the one the area spreads along most (arms are thin, so a T-pose's
///   span does not win);
/// - the feet end is the one whose end slice spreads wider (two feet and their length
///   against the crown of the head);
/// - of the two other axes the narrower is front/back (shoulders are wider than deep), and
///   its sign is the way the toes stick out past the shins, each foot against its own shin
///   (so a stride reads too) and both feet agreeing; where feet say nothing (a long dress, a
///   shin along the floor), the front is default_front's.
/// Most files stand +Y up facing +Z, and a posed body fools every cue (lying, kneeling,
/// hands overhead), so for them the shape turns the front to ±X only for a plainly T- or
/// A-posed build; Y stays up unless it spreads far less than another axis (a file turned on
/// its side), and is never turned over.
Orientation orientation_from_shape(const Mesh& mesh);

/// From the surface alone, for an animal standing on four legs: +Y stays up (the shape never
/// moves it; an animal is often longer than tall, so the spread does not tell), the front is
/// along the longer horizontal axis (its length), towards the end its highest part leans to
/// (a head held above the back: neck, head and ears; the tail hangs). Where the top sits
/// near the middle, that axis's positive end.
Orientation orientation_from_four_legged_shape(const Mesh& mesh);

/// The skeleton's answer, else the format's, else the shape's (for `stance`).
Orientation detect_orientation(const Mesh& mesh, Stance stance = Stance::upright);

}  // namespace skinpose
