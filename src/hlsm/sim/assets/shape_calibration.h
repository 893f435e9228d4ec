#pragma once
// Calibration of the movable objects' shapes against ALFRED's recorded bboxes.
//
// Movable shapes come from AI2-THOR 5.0's metadata, poses from ALFRED's 2.1.0 scenes. Some
// 5.0 meshes are modelled turned a quarter about their vertical relative to the 2.1 ones
// (a knife along x instead of z), so a 2.1 pose turns them the wrong way. Every interaction
// with a movable object that has not been touched yet shows it where its recorded pose put
// it: projecting its box (for the moves, the shape the renderer draws in it) into the
// expert's camera and comparing with the recorded bbox tells, per object type, the quarter
// turn that makes the shapes match, and where and how large the 5.0 box sits against the
// 2.1 pose's pivot.

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hlsm/alfred/trajectory.h"
#include "hlsm/sim/assets/calibration_support.h"
#include "hlsm/sim/scene/scene_asset.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

struct ShapeFit {
  int samples = 0;
  std::array<double, 4> mean_iou{};  // by quarter turns 0, 1, 2, 3 (90° each, as yaw)
  int quarter_turns = 0;             // the chosen turn
  double reach = 1.0;                // factor on the horizontal pivot-to-centre offset
  double lift = 0.0;                 // metres added to the turned box's centre height
  double girth = 1.0;                // factor on its two smaller half extents
  double stature = 1.0;              // factor on its height, its bottom where it was
  double mean_iou_moved = 0.0;       // with the chosen turn, reach, lift, girth and stature

  bool moved() const { return reach != 1.0 || lift != 0.0 || girth != 1.0 || stature != 1.0; }
};

struct BboxFit {
  int samples = 0;
  double mean_iou = 0.0;
};

// How far each basin type's walls stand: a sink's or bathtub's basin box reaches up to its
// rim, where the real basin's sides slope and show more of the bottom. Fitted on the
// recorded bboxes of every interaction with a basin: the share of its box's height taken
// off its top (in kRimStep steps up to kMaxRimSteps) that best matches them, kept where it
// gains kMinLiftGain mean bbox IoU over kMinCalibrationSamples samples.
inline constexpr double kRimStep = 0.05;
inline constexpr int kMaxRimSteps = 19;
struct BasinRim {
  int samples = 0;
  double mean_iou_before = 0.0;
  double mean_iou = 0.0;
  double lowered = 0.0;  // share of the box's height taken off its top
};
struct ShapeCalibration {
  std::map<std::string, ShapeFit> by_type;
  // How well the calibrated shapes match: bbox IoU of untouched movables by type, and of
  // objects the expert put somewhere, at its next interaction with them, by receptacle type.
  std::map<std::string, BboxFit> untouched;
  std::map<std::string, BboxFit> placed;
  int drop_points = 0;            // receptacles given a drop point
  int typed_drop_points = 0;      // drop points for an object type
  int surface_drops = 0;          // drop points on surfaces, for a pose and an object type
  std::string slice_rows;         // slice_fits_json of the slice row fit
  std::string scene_turns;        // calibrate_scene_turns' report
  std::string scene_slice_turns;  // calibrate_scene_slice_turns' report
  std::string floating_types;     // calibrate_floating_types' report
  std::map<std::string, BasinRim> basin_rims;  // by basin type

  // Quarter turns, and moves, per type: only those that change something.
  std::map<std::string, int> turns() const;
  std::map<std::string, std::array<double, 4>> moves() const;  // {reach, lift, girth, stature}
  std::string to_json() const;
};

// A type needs kMinCalibrationSamples samples, and its best turn must beat no turn by
// kMinIouGain of mean bbox IoU (calibration_support.h), to be turned.
// Reaches are searched among kReaches, lifts in kLiftStep steps up to kMaxLiftSteps either
// way; a move must gain kMinLiftGain.
inline constexpr std::array<double, 7> kReaches{-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0};
inline constexpr std::array<double, 4> kGirths{0.4, 0.6, 0.8, 1.0};
inline constexpr std::array<double, 5> kStatures{0.6, 0.7, 0.8, 0.9, 1.0};
inline constexpr double kLiftStep = 0.01;
inline constexpr int kMaxLiftSteps = 12;
inline constexpr double kMinLiftGain = 0.02;

// Turns every movable reference of the given types about its pivot's vertical.
void turn_movables(SceneAsset* asset, const std::map<std::string, int>& quarter_turns);
// Scales the horizontal pivot-to-centre offset of every movable reference of the given
// types by `reach`, raises its box by `lift`, slims it by `girth` and scales its height by
// `stature`, its bottom staying where it was ({reach, lift, girth, stature} per type).
void move_movables(SceneAsset* asset, const std::map<std::string, std::array<double, 4>>& moves);

std::map<std::string, BasinRim> calibrate_basin_rims(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories);
// `box` with `share` of its height taken off its top.
OrientedBox lowered_top(const OrientedBox& box, double share);

// Per floor plan, the movable types whose model the scene's 2.1.0 objects turn further than
// the type's turn: a scene may use another model of a type than 5.0's metadata (butter
// knives of ten scenes lie half round from the others', their box on the other side of the
// pivot). With kMinCalibrationSamples untouched samples, the quarter turn (1, 2 or 3) of
// the reference about its pivot that gains kMinIouGain mean bbox IoU, for turn_movables.
// `report` gets the fits as JSON.
std::map<std::string, std::map<std::string, int>> calibrate_scene_turns(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories, std::string* report);

// Half extents with the two smaller ones scaled by `girth`.
Vec3 slimmed(const Vec3& half_extents, double girth);
// `box` `stature` times as high, its bottom where it was (along the axis nearest the vertical).
OrientedBox statured(const OrientedBox& box, double stature);

// Measures `calibration.untouched` and `.placed` on the given scenes.
void measure_bbox_fidelity(const std::map<std::string, const SceneAsset*>& assets,
                           const std::vector<const Trajectory*>& trajectories,
                           ShapeCalibration* calibration);

// Drop points (StaticObject::drop_point, drop_points_by_type) per floor plan and
// receptacle id: where what the expert put in a container or basin shows at its next
// interaction with it (round objects located from their bbox's centre and apparent size;
// in basins any object, where the bbox centre's ray meets its height). The median of all
// samples where there are kMinDropSamples, and of an object type's where it has
// kMinTypeDropSamples (AI2-THOR drops objects of different shapes at different points of
// the same receptacle, the same type at the same point). Drawers (which move) get none.
inline constexpr int kMinDropSamples = 5;
inline constexpr int kMinTypeDropSamples = 2;
// On surfaces, drop points per agent pose and object type (SurfaceDrop) where the pose and
// type have kMinTypeDropSamples: the ray through the bbox's centre meets the height the
// object was put at.
struct DropPoints {
  std::optional<Vec3> any;
  std::map<std::string, Vec3> by_type;
  std::vector<SurfaceDrop> on_surface;
};
std::map<std::string, std::map<std::string, DropPoints>> calibrate_drop_points(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories);

// The movable types whose posed boxes float over the surfaces they start on: over every
// trajectory's reset, the height of each box's bottom above the top of the static surface
// under it; a type floats where its lower quartile, over kMinCalibrationSamples or more, is
// above kFloatingQuartile (its 2.1 pivot stands above where its model rests: knives 2.4 cm
// at the median, ladles, spatulas). `report` gets the floating types' figures as JSON.
inline constexpr double kFloatingQuartile = 0.01;
std::set<std::string> calibrate_floating_types(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories, std::string* report);
// Marks every movable reference of the given types as settling (MovableReference::settles).
void settle_movables(SceneAsset* asset, const std::set<std::string>& types);

// Fits the quarter turns, then the lifts of the turned shapes, from every trajectory with a
// plan. `assets` by floor plan.
ShapeCalibration calibrate_movable_shapes(const std::map<std::string, const SceneAsset*>& assets,
                                          const std::vector<const Trajectory*>& trajectories);

}  // namespace hlsm
