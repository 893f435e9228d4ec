// The expert's camera against ALFRED's bboxes: a box's projection covers the pixels it
// should, a box behind the camera has none, and a drawn cylinder is judged by its outline.

#include "hlsm/sim/assets/bbox_geometry.h"

#include <gtest/gtest.h>

#include "hlsm/sim/render/mesh.h"

namespace hlsm {
namespace {

// A 0.2 m cube 1 m ahead of a level camera: it spans 0.1 / 1 * f = 26 px either side.
struct Ahead {
  AgentState agent;
  OrientedBox box;
  Ahead() {
    agent.horizon = 0;
    box = OrientedBox::axis_aligned(agent.camera_position() + Vec3(0.0, 0.0, 1.1),
                                    Vec3(0.1, 0.1, 0.1));
  }
};

TEST(ProjectedBboxIou, MatchesTheBoxItsProjectionCovers) {
  const Ahead a;
  // The near face, 1.0 m away, covers 150 +- 25.98 px; ALFRED's bbox has rows + 1.
  const AlfredBbox exact{124, 125, 175, 176};
  EXPECT_GT(projected_bbox_iou(a.box, a.agent, exact), 0.95);
  const AlfredBbox beside{0, 125, 40, 176};
  EXPECT_DOUBLE_EQ(projected_bbox_iou(a.box, a.agent, beside), 0.0);
  // Half of it: the left half of the box's columns.
  const AlfredBbox left{124, 125, 149, 176};
  EXPECT_NEAR(projected_bbox_iou(a.box, a.agent, left), 0.5, 0.03);
}

TEST(ProjectedBboxIou, RefusesABoxBehindTheCamera) {
  Ahead a;
  a.box.center.z() = a.agent.z - 1.0;
  EXPECT_LT(projected_bbox_iou(a.box, a.agent, AlfredBbox{0, 1, 299, 300}), 0.0);
}

// A cylinder standing in the cube: its sides, seen at its middle's depth, project narrower
// than the cube's near face; only its rims' nearest points reach as high and low.
TEST(ProjectedPointsIou, JudgesACylinderByItsOutlineNotItsBox) {
  const Ahead a;
  const AlfredBbox cylinder{126, 125, 173, 176};
  EXPECT_GT(projected_points_iou(outline_points(a.box, Shape::kCylinder), a.agent, cylinder), 0.97);
  EXPECT_LT(projected_bbox_iou(a.box, a.agent, cylinder), 0.95);
}

TEST(HiddenBelow, TakesThinLinesAwayFromTheBorder) {
  EXPECT_TRUE(hidden_below(AlfredBbox{134, 60, 180, 63}));    // 47 by 4 pixels
  EXPECT_FALSE(hidden_below(AlfredBbox{148, 95, 164, 107}));  // a slice seen whole
  EXPECT_FALSE(hidden_below(AlfredBbox{0, 60, 80, 62}));      // cut by the image's border
}

// The cube's top four rows as the recorded bbox: only clipped at that bbox's bottom does
// the projection match it.
TEST(ProjectedBboxIouHiddenBelow, ClipsTheProjectionAtTheBboxBottom) {
  const Ahead a;
  const AlfredBbox top{124, 125, 175, 128};
  EXPECT_GT(projected_bbox_iou_hidden_below(a.box, a.agent, top), 0.95);
  EXPECT_LT(projected_bbox_iou(a.box, a.agent, top), 0.1);
  // A line below the projection: nothing of the box reaches down to be hidden.
  EXPECT_LT(projected_bbox_iou_hidden_below(a.box, a.agent, AlfredBbox{124, 190, 175, 193}), 0.0);
}

}  // namespace
}  // namespace hlsm
