#pragma once
// The expert's camera and ALFRED's recorded bboxes, for the calibrations against them
// (shape_calibration.h, slice_calibration.h): where a point projects, the ray through a
// pixel, and how well a box or a drawn shape's outline projects onto a bbox.

#include <array>
#include <optional>
#include <vector>

#include "hlsm/core/geometry.h"
#include "hlsm/core/rle_mask.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

// The camera's focal length in pixels.
double focal();

// The pixel (column, row) a point given in camera coordinates (right, up, forward)
// projects to; nullopt behind (or just in front of) the camera.
std::optional<std::array<double, 2>> pixel_of(const Vec3& c);

// The centre, in pixels, of ALFRED's bbox [minCol, minRow + 1, maxCol, maxRow + 1].
std::array<double, 2> bbox_centre(const AlfredBbox& b);

// A ray from the camera, its forward component 1 (a point at depth d along it is
// eye + d * ray).
struct CentreRay {
  Vec3 eye;
  Vec3 ray;
};
// Through pixel (u, v).
CentreRay ray_through(const AgentState& agent, double u, double v);
// Through a bbox's centre; nullopt for a bbox at the image's border, which may be cut off.
std::optional<CentreRay> centre_ray(const AgentState& agent, const AlfredBbox& b);

// Where the ray through the bbox's centre meets the horizontal plane at height `y`;
// nullopt at the image's border or where the ray does not come down to it.
std::optional<Vec3> on_plane_from_bbox(double y, const AgentState& agent, const AlfredBbox& b);

// Bbox IoU of a box projected into an agent's camera with an ALFRED bbox; -1 when a corner
// is behind the camera (the projection is then not a box).
double projected_bbox_iou(const OrientedBox& box, const AgentState& agent,
                          const AlfredBbox& recorded);
// The same for the bbox of points' projections (a drawn shape's outline_points); -1 when
// one is behind the camera.
double projected_points_iou(const std::vector<Vec3>& points, const AgentState& agent,
                            const AlfredBbox& recorded);

// Whether a recorded bbox, away from the image's border, is a line at least
// kMinHiddenAspect times as wide as tall: the top of an object whose rest an edge in front
// of it hides (a slice behind a fridge shelf's edge shows as a line a few pixels high; seen
// whole from above, a slice's box projects at least about half as tall as wide).
inline constexpr double kMinHiddenAspect = 4.0;
bool hidden_below(const AlfredBbox& recorded);
// Bbox IoU of a box with a recorded bbox whose bottom is an edge that hides what lies below
// it: the box's projection clipped at that row; -1 when a corner is behind the camera or the
// projection does not reach down to that row (nothing would hide its bottom).
double projected_bbox_iou_hidden_below(const OrientedBox& box, const AgentState& agent,
                                       const AlfredBbox& recorded);

}  // namespace hlsm
