#pragma once
// Calibration of where sliced objects' slices lie against ALFRED's recorded bboxes: the row
// each sliceable type's slices lie in, and the scenes whose model is cut along another axis.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hlsm/alfred/trajectory.h"
#include "hlsm/core/geometry.h"
#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {

// Slice rows (MovableReference::slice_row) per sliceable type, from where ALFRED's
// recorded bboxes show each slice the expert picks before anything moved it: the ray
// through the bbox's centre meets the whole's centre height there. The row runs through
// the medians of slice numbers with kMinSliceSamples; it is kept where it makes the slice
// whose centre projects nearest the recorded bbox's centre the recorded one kMinIouGain
// more often than the default cut.
inline constexpr int kMinSliceSamples = 5;
struct SliceOffset {
  int samples = 0;
  Vec3 offset = Vec3::Zero();  // median, in the whole box's frame / its half extents
  Vec3 spread = Vec3::Zero();  // median absolute deviation
};
struct SliceFit {
  int samples = 0;  // fresh slice pickups
  std::map<int, SliceOffset> offsets;
  std::optional<SliceRow> row;
  double agreement_before = 0.0;  // nearest slice is the recorded one, default cut
  double agreement = 0.0;         // the same with the fitted row
  // Per floor plan, whether the nearest slice is the recorded one with the fitted row.
  std::map<std::string, std::vector<int>> hits_by_plan;
};
// Gives every movable reference of a fitted type its fit's row (none where it has none).
void lay_slice_rows(SceneAsset* asset, const std::map<std::string, SliceFit>& fits);
std::map<std::string, SliceFit> calibrate_slice_rows(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories);
std::string slice_fits_json(const std::map<std::string, SliceFit>& fits);

// `row` (in fractions of `half_extents`) turned `quarter_turns` quarters about the vertical.
SliceRow turned_row(const SliceRow& row, const Vec3& half_extents, int quarter_turns);
// Turns the slice rows of the listed types by their quarter turns.
void turn_slice_rows(SceneAsset* asset, const std::map<std::string, int>& quarter_turns);
// Per floor plan, the sliceable types whose slices lie in a row turned from the type's: the
// type's row fits the slices of most scenes, yet a scene's model may be cut along another
// axis. With kMinCalibrationSamples fresh slice pickups, the quarter turn (1, 2 or 3) of
// the row that makes the nearest slice the recorded one kMinIouGain more often and for
// kMinSliceTurnGain more pickups, for turn_slice_rows.
// `assets` carry the rows of `fits`; `report` gets the fits as JSON.
inline constexpr int kMinSliceTurnGain = 2;
std::map<std::string, std::map<std::string, int>> calibrate_scene_slice_turns(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories, const std::map<std::string, SliceFit>& fits,
    std::string* report);

}  // namespace hlsm
