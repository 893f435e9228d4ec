// The renderer on a hand-built scene: a box at a known pose lands on the expected pixels
// and depth, instance ids are exact at its borders, frames are bit-identical, and ALFRED's
// mask rule picks objects from the instance buffer. Frames drawn from the static buffer
// and only what changed equal those of a whole-scene upload, there and along expert
// replays.

#include "hlsm/sim/render/renderer.h"

#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/alfred/trajectory_reader.h"
#include "hlsm/core/error.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/world/episode_setup.h"

#include "test_support.h"

namespace hlsm {
namespace {

// A room of 9x9 navigable cells around the origin, with one cube 2 m ahead of the agent.
SceneAsset test_scene() {
  SceneAsset asset;
  asset.floor_plan = "FloorPlan1";
  asset.scene_num = 1;
  asset.floor_y = 0.0;
  asset.ceiling_y = 2.6;
  for (int x = -4; x <= 4; ++x) {
    for (int z = -4; z <= 4; ++z) {
      asset.navigable.push_back({x, z});
    }
  }
  const double e = 4.5 * 0.25;
  asset.walls = {{-e, -e, e, -e}, {e, -e, e, e}, {e, e, -e, e}, {-e, e, -e, -e}};
  StaticObject cube;
  cube.object_id = "Safe|+00.00|+01.58|+02.00";
  cube.object_type = "Safe";
  cube.box = OrientedBox::axis_aligned(Vec3(0.0, 1.576, 0.9), Vec3(0.1, 0.1, 0.1));
  cube.flags.receptacle = true;
  cube.flags.openable = true;
  asset.objects.push_back(cube);
  return asset;
}

// A receptacle of `type` in the box at `centre` with `half` extents.
StaticObject box_object(const std::string& id, const std::string& type, const Vec3& centre,
                        const Vec3& half) {
  StaticObject o;
  o.object_id = id;
  o.object_type = type;
  o.flags.receptacle = true;
  o.box = OrientedBox::axis_aligned(centre, half);
  return o;
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      renderer_ = Renderer::create();
    } catch (const Error& e) {
      GTEST_SKIP() << "no EGL/OpenGL here: " << e.what();
    }
    asset_ = test_scene();
    renderer_->set_scene(asset_);
    world_ = World(asset_);
    AgentState agent;
    agent.x = 0.0;
    agent.y = 0.901;
    agent.z = 0.0;
    agent.rotation = 0;
    agent.horizon = 0;
    world_.set_agent(agent);
  }

  // `asset` rendered from the fixture's agent looking `horizon` degrees down.
  RenderedFrame render_from_start(const SceneAsset& asset, int horizon) {
    renderer_->set_scene(asset);
    World world(asset);
    AgentState agent = world_.agent();
    agent.horizon = horizon;
    world.set_agent(agent);
    return renderer_->render(world);
  }

  std::unique_ptr<Renderer> renderer_;
  SceneAsset asset_;
  World world_;
};

TEST_F(RendererTest, FrameHasTheRightShape) {
  const RenderedFrame f = renderer_->render(world_);
  EXPECT_EQ(f.width, 300);
  EXPECT_EQ(f.height, 300);
  EXPECT_EQ(f.rgb.data.size(), 300u * 300u * 3u);
  EXPECT_EQ(f.depth.size(), 300u * 300u);
  EXPECT_EQ(f.instance.size(), 300u * 300u);
  EXPECT_FALSE(renderer_->device().empty());
}

TEST_F(RendererTest, BoxLandsOnTheExpectedPixelsAndDepth) {
  // The cube's front face is 0.8 m ahead at camera height, 0.2 m wide: with f = 259.8 px
  // it spans 150 +- 0.1 / 0.8 * 259.8 = 150 +- 32.5 pixels in both directions.
  const RenderedFrame f = renderer_->render(world_);
  const auto at = [&](int row, int col) { return f.instance[row * 300 + col]; };
  EXPECT_EQ(at(150, 150), 1);
  EXPECT_NEAR(f.depth[150 * 300 + 150], 0.8, 1e-3);
  const BinaryMask mask = f.instance_mask(1);
  const AlfredBbox bbox = alfred_bbox(mask);
  EXPECT_NEAR(bbox[0], 118, 1);      // min column
  EXPECT_NEAR(bbox[2], 181, 1);      // max column
  EXPECT_NEAR(bbox[1] - 1, 118, 1);  // min row (ALFRED's bbox adds one)
  EXPECT_NEAR(bbox[3] - 1, 181, 1);
  EXPECT_NEAR(mask.count(), 65 * 65, 2 * 65 * 2);
  // Looking level, the walls 1.125 m away fill the rest of the view.
  EXPECT_EQ(at(150, 5), kWallInstance);
  EXPECT_EQ(at(295, 150), kWallInstance);
}

TEST_F(RendererTest, FloorBelowAndCeilingAbove) {
  AgentState agent = world_.agent();
  agent.horizon = 60;  // the centre ray meets the floor 0.91 m ahead, 1.82 m away
  world_.set_agent(agent);
  RenderedFrame f = renderer_->render(world_);
  EXPECT_EQ(f.instance[150 * 300 + 150], kFloorInstance);
  // (Half a pixel off the axis: within 5 mm.)
  EXPECT_NEAR(f.depth[150 * 300 + 150], 1.576 / std::sin(60.0 * M_PI / 180.0), 5e-3);
  agent.horizon = -30;  // the top row looks 60 degrees up, to the ceiling 0.59 m ahead
  world_.set_agent(agent);
  f = renderer_->render(world_);
  EXPECT_EQ(f.instance[0 * 300 + 150], kCeilingInstance);
}

TEST_F(RendererTest, InstanceIdsAreExactAtBorders) {
  const RenderedFrame f = renderer_->render(world_);
  // Across the cube's left edge on the centre row: every pixel is the cube or the wall
  // behind it, and the switch happens exactly once.
  int switches = 0;
  for (int col = 100; col < 140; ++col) {
    const std::int32_t a = f.instance[150 * 300 + col];
    const std::int32_t b = f.instance[150 * 300 + col + 1];
    EXPECT_TRUE(a == 1 || a == kWallInstance) << col;
    switches += a != b ? 1 : 0;
  }
  EXPECT_EQ(switches, 1);
  // Depth follows the instance: the cube at 0.8 m, the wall at 1.125 m or beyond.
  for (int col = 100; col < 200; ++col) {
    const std::size_t i = 150 * 300 + col;
    if (f.instance[i] == 1) {
      EXPECT_NEAR(f.depth[i], 0.8, 1e-3);
    } else {
      EXPECT_GE(f.depth[i], 1.12);
    }
  }
}

TEST_F(RendererTest, RenderingIsBitIdentical) {
  const RenderedFrame a = renderer_->render(world_);
  const RenderedFrame b = renderer_->render(world_);
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_EQ(a.instance, b.instance);
  EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)));
  auto other = Renderer::create();
  other->set_scene(asset_);
  const RenderedFrame c = other->render(world_);
  EXPECT_EQ(a.rgb.data, c.rgb.data);
  EXPECT_EQ(a.instance, c.instance);
}

TEST_F(RendererTest, TurningAwayHidesTheBox) {
  AgentState agent = world_.agent();
  agent.rotation = 180;
  world_.set_agent(agent);
  const RenderedFrame f = renderer_->render(world_);
  EXPECT_EQ(f.instance_mask(1).count(), 0);
}

TEST_F(RendererTest, HeldObjectsAreNotDrawn) {
  SimObject apple;
  apple.id = "Apple|+00.00|+01.58|+00.70";
  apple.type = "Apple";
  apple.flags.pickupable = true;
  apple.box = OrientedBox::axis_aligned(Vec3(0.0, 1.576, 0.7), Vec3(0.04, 0.04, 0.04));
  const int index = world_.add_object(apple);
  RenderedFrame f = renderer_->render(world_);
  EXPECT_GT(f.instance_mask(index + 1).count(), 100);
  ASSERT_TRUE(world_.step(Action::with_object(ActionType::kPickupObject, apple.id)).success);
  f = renderer_->render(world_);
  EXPECT_EQ(f.instance_mask(index + 1).count(), 0);
}

TEST_F(RendererTest, MaskSelectsByIoUAndSkipsTheHeldObject) {
  const RenderedFrame f = renderer_->render(world_);
  BinaryMask mask = f.instance_mask(1);
  EXPECT_EQ(select_object_by_mask(world_, f, mask), 0);
  // One overlapping pixel is enough.
  BinaryMask one;
  one.pixels.assign(300 * 300, 0);
  one.pixels[150 * 300 + 150] = 1;
  EXPECT_EQ(select_object_by_mask(world_, f, one), 0);
  // Only structure under the mask: no interactable object, "Bad interact mask".
  BinaryMask corner;
  corner.pixels.assign(300 * 300, 0);
  corner.pixels[150 * 300 + 2] = 1;
  EXPECT_EQ(select_object_by_mask(world_, f, corner), -1);
}

TEST_F(RendererTest, OpenContainersShowTheirInside) {
  // Opening the safe (its front faces the agent) removes its front face: the pixels at
  // the centre then show its back face, farther away.
  world_.mutable_object(0).front = Vec3(0.0, 0.0, -1.0);
  const float closed = renderer_->render(world_).depth[150 * 300 + 150];
  world_.mutable_object(0).is_open = true;
  const RenderedFrame open = renderer_->render(world_);
  EXPECT_EQ(open.instance[150 * 300 + 150], 1);
  EXPECT_NEAR(closed, 0.8, 1e-3);
  EXPECT_NEAR(open.depth[150 * 300 + 150], 1.0, 1e-3);
}

// A second scene: a sink with its basin and faucet 0.7 m ahead, and an apple.
TEST_F(RendererTest, ShapesFollowWhatTheMasksShow) {
  SceneAsset asset = test_scene();
  asset.objects.clear();
  const auto add = [&](const std::string& id, const std::string& type, const Vec3& centre,
                       const Vec3& half) {
    asset.objects.push_back(box_object(id, type, centre, half));
  };
  add("Sink|+00.00|+01.00|+00.70", "Sink", Vec3(0.0, 1.0, 0.7), Vec3(0.3, 0.1, 0.15));
  add("Sink|+00.00|+01.00|+00.70|SinkBasin", "SinkBasin", Vec3(0.0, 1.0, 0.7),
      Vec3(0.3, 0.1, 0.15));
  add("Faucet|+00.00|+01.20|+00.95", "Faucet", Vec3(0.0, 1.2, 0.95), Vec3(0.1, 0.1, 0.1));
  add("Apple|+00.40|+01.60|+01.00", "Apple", Vec3(0.4, 1.576, 1.0), Vec3(0.05, 0.05, 0.05));
  const RenderedFrame f = render_from_start(asset, 30);
  const auto pixels = [&](int index) { return f.instance_mask(index + 1).count(); };
  // The sink itself is not drawn: its basin is what ALFRED's masks name.
  EXPECT_EQ(pixels(0), 0);
  EXPECT_GT(pixels(1), 1000);
  // The faucet is drawn as its spout's part of the box, away from the basin: fewer pixels
  // than its whole box's front would take.
  EXPECT_LT(pixels(2), 0.6 * std::pow(0.2 / 0.85 * 259.81, 2));
  EXPECT_GT(pixels(2), 0);
  // The apple is an ellipsoid: pi / 4 of the square its box projects to, or near it.
  const RenderedFrame level = render_from_start(asset, 0);
  const int apple_pixels = level.instance_mask(4).count();
  const double side = 2.0 * 0.05 / 0.95 * 259.81;  // the box's near face, 0.95 m ahead
  EXPECT_NEAR(apple_pixels / (side * side), M_PI / 4.0, 0.12);
}

// A tomato slice is a disc: standing face on, it takes pi / 4 of the square its box's
// face projects to.
TEST_F(RendererTest, ATomatoSliceIsADisc) {
  SceneAsset asset = test_scene();
  asset.objects = {box_object("Tomato|+00.00|+01.58|+01.00|TomatoSliced_1", "TomatoSliced",
                              Vec3(0.0, 1.576, 1.0), Vec3(0.05, 0.05, 0.005))};
  const int pixels = render_from_start(asset, 0).instance_mask(1).count();
  const double side = 2.0 * 0.05 / 0.995 * 259.81;  // the face, 0.995 m ahead
  EXPECT_NEAR(pixels / (side * side), M_PI / 4.0, 0.05);
}

// A bathtub's faucet is drawn as a pipe, a sink's as its spout's block: the same faucet box
// takes fewer pixels over a bathtub (FloorPlan402's cloth shows beside its spout).
TEST_F(RendererTest, ABathtubsFaucetIsAPipe) {
  std::map<std::string, int> faucet_pixels;
  for (const char* basin : {"SinkBasin", "BathtubBasin"}) {
    SceneAsset asset = test_scene();
    asset.objects = {box_object(std::string("Basin|+00.00|+00.50|+00.60|") + basin, basin,
                                Vec3(0.0, 0.5, 0.6), Vec3(0.4, 0.05, 0.3)),
                     box_object("Faucet|+00.00|+01.00|+00.95", "Faucet", Vec3(0.0, 1.0, 0.95),
                                Vec3(0.15, 0.1, 0.15))};
    faucet_pixels[basin] = render_from_start(asset, 30).instance_mask(2).count();
  }
  EXPECT_GT(faucet_pixels["SinkBasin"], 500);
  EXPECT_GT(faucet_pixels["BathtubBasin"], 0);
  EXPECT_LT(faucet_pixels["BathtubBasin"], 0.25 * faucet_pixels["SinkBasin"]);
}

// An L-shaped counter's box reaches over the floor beside it; a garbage can or a table
// standing there shows through the counter's slab, cut around it, as in ALFRED's frames.
TEST_F(RendererTest, ACounterIsCutAroundWhatStandsUnderItsBox) {
  for (const char* type : {"GarbageCan", "SideTable"}) {
    SceneAsset asset = test_scene();
    asset.objects = {box_object("CounterTop|+00.00|+00.90|+00.80", "CounterTop",
                                Vec3(0.0, 0.45, 0.8), Vec3(0.6, 0.45, 0.6)),
                     box_object(std::string(type) + "|+00.00|+00.00|+00.50", type,
                                Vec3(0.0, 0.4, 0.5), Vec3(0.2, 0.4, 0.2))};
    asset.navigable = {{0, 0}};  // the counter's slab is not cut for the floor in front
    const RenderedFrame f = render_from_start(asset, 60);
    // Its top through the hole (without the cut, only the sliver the slab leaves: 1,968
    // pixels of the garbage can).
    EXPECT_GT(f.instance_mask(2).count(), 5000) << type;
    EXPECT_GT(f.instance_mask(1).count(), 1000) << type;
  }
}

// A counter's top ends at the fronts of the cabinets and drawers it stands on (less its
// overhang), not at the edge of the agent's cell: the drawer under it shows.
TEST_F(RendererTest, ACounterTopEndsAtTheFrontsBelowIt) {
  SceneAsset asset = test_scene();
  asset.objects = {box_object("CounterTop|+00.00|+00.90|+00.70", "CounterTop", Vec3(0.0, 0.45, 0.7),
                              Vec3(0.6, 0.45, 0.45)),
                   box_object("Drawer|+00.00|+00.80|+00.53", "Drawer", Vec3(0.0, 0.8, 0.53),
                              Vec3(0.3, 0.04, 0.2))};
  asset.navigable = {{0, 0}};
  const RenderedFrame f = render_from_start(asset, 45);
  EXPECT_GT(f.instance_mask(2).count(), 100);
  // Without bases under it, the slab reaches to the cell's edge.
  asset.objects.pop_back();
  const RenderedFrame alone = render_from_start(asset, 45);
  EXPECT_GT(alone.instance_mask(1).count(), f.instance_mask(1).count());
}

// An L-shaped counter's box reaches out over the floor in front of a fridge (FloorPlan2's,
// 0.26 m, hid the fridge's lower shelves): the floor is free up to the fridge's front, though
// the cells just before it are not navigable, so no counter top is drawn there.
TEST_F(RendererTest, NoCounterTopIsDrawnBeforeAFridge) {
  const auto counter_pixels_ahead = [&](double fridge_front) {
    SceneAsset asset = test_scene();
    asset.objects = {box_object("CounterTop|+00.00|+00.90|+00.70", "CounterTop",
                                Vec3(0.0, 0.45, 0.7), Vec3(0.6, 0.45, 0.45)),
                     box_object("Fridge|+00.00|+00.00|+00.80", "Fridge",
                                Vec3(0.0, 0.9, fridge_front + 0.4), Vec3(0.3, 0.9, 0.4))};
    asset.navigable = {{0, 0}};
    const RenderedFrame f = render_from_start(asset, 45);
    int pixels = 0;
    for (int row = 0; row < 300; ++row) {
      pixels += f.instance[row * 300 + 150] == 1 ? 1 : 0;
    }
    return pixels;
  };
  // The middle column looks down over the floor to the fridge's front.
  EXPECT_EQ(counter_pixels_ahead(0.4), 0);
  // A fridge further out leaves the counter's strip before it.
  EXPECT_GT(counter_pixels_ahead(0.5), 10);
}

// An open cabinet under a sink has no top: the basin hangs into it, and what lies inside,
// beside the basin, shows from above (FloorPlan4's plate); a closed one keeps its top.
TEST_F(RendererTest, AnOpenCabinetUnderASinkHasNoTop) {
  const auto apple_pixels = [&](bool open) {
    SceneAsset asset = test_scene();
    asset.objects = {box_object("Sink|+00.00|+00.90|+00.80|SinkBasin", "SinkBasin",
                                Vec3(0.0, 0.9, 0.8), Vec3(0.2, 0.01, 0.15)),
                     box_object("Cabinet|+00.00|+00.40|+00.80", "Cabinet", Vec3(0.0, 0.4, 0.8),
                                Vec3(0.3, 0.4, 0.3)),
                     box_object("Apple|+00.00|+00.15|+01.05", "Apple", Vec3(0.0, 0.15, 1.05),
                                Vec3(0.05, 0.05, 0.05))};
    asset.objects[1].front = Vec3(0.0, 0.0, -1.0);
    asset.objects[1].is_open = open;
    return render_from_start(asset, 60).instance_mask(3).count();
  };
  // The ray to the apple comes down past the basin's near edge, through where the top was.
  EXPECT_GT(apple_pixels(true), 50);
  EXPECT_EQ(apple_pixels(false), 0);
}

// A television's box takes in its stand's foot, a desktop computer's its keyboard: what
// lies in front of the screen is inside the box, and shows, as the screen is drawn as a
// panel through it.
TEST_F(RendererTest, ScreensAreDrawnAsPanels) {
  for (const char* type : {"Television", "Desktop"}) {
    SceneAsset asset = test_scene();
    asset.objects = {box_object(std::string(type) + "|+00.00|+01.00|+00.90", type,
                                Vec3(0.0, 1.0, 0.9), Vec3(0.5, 0.35, 0.2)),
                     box_object("CreditCard|+00.00|+00.70|+00.78", "CreditCard",
                                Vec3(0.0, 0.7, 0.78), Vec3(0.05, 0.03, 0.03))};
    const RenderedFrame f = render_from_start(asset, 30);
    EXPECT_GT(f.instance_mask(1).count(), 5000) << type;
    EXPECT_GT(f.instance_mask(2).count(), 50) << type;
  }
}

// A house plant's box takes in its leaves, which ALFRED's frames see through: what stands
// among them (FloorPlan216's statue) shows; the pot and stem are drawn.
TEST_F(RendererTest, AHousePlantIsDrawnAsItsPotAndStem) {
  SceneAsset asset = test_scene();
  asset.objects = {box_object("HousePlant|+00.00|+00.50|+00.90", "HousePlant", Vec3(0.0, 1.0, 0.9),
                              Vec3(0.3, 0.5, 0.3)),
                   box_object("Statue|+00.15|+01.20|+00.75", "Statue", Vec3(0.15, 1.2, 0.75),
                              Vec3(0.05, 0.15, 0.05))};
  const RenderedFrame f = render_from_start(asset, 30);
  EXPECT_GT(f.instance_mask(1).count(), 1000);
  EXPECT_GT(f.instance_mask(2).count(), 500);
}

// A lamp's box takes in its shade, stem and base: what lies beside its foot, under the shade
// (FloorPlan311's pencil), shows.
TEST_F(RendererTest, ALampIsDrawnAsItsBaseStemAndShade) {
  for (const char* type : {"DeskLamp", "FloorLamp"}) {
    SceneAsset asset = test_scene();
    asset.objects = {box_object(std::string(type) + "|+00.00|+00.50|+00.90", type,
                                Vec3(0.0, 1.0, 0.9), Vec3(0.3, 0.5, 0.3)),
                     box_object("Pencil|+00.20|+00.55|+00.65", "Pencil", Vec3(0.2, 0.55, 0.65),
                                Vec3(0.05, 0.03, 0.03))};
    const RenderedFrame f = render_from_start(asset, 30);
    EXPECT_GT(f.instance_mask(1).count(), 1000) << type;
    EXPECT_GT(f.instance_mask(2).count(), 50) << type;
  }
}

// A desk's box takes in its hutch: its working surface, a level below the box's top, is
// drawn as a slab of its own.
TEST_F(RendererTest, ASurfacesLowerLevelsAreDrawn) {
  SceneAsset asset = test_scene();
  asset.objects = {
      box_object("Desk|+00.00|+00.00|+00.90", "Desk", Vec3(0.0, 0.9, 0.9), Vec3(0.6, 0.9, 0.3))};
  asset.navigable = {{0, 0}};
  const int top_only = render_from_start(asset, 45).instance_mask(1).count();
  asset.objects[0].surface_levels = {0.8};
  const RenderedFrame f = render_from_start(asset, 45);
  EXPECT_GT(f.instance_mask(1).count(), top_only + 5000);
}

// Whether two frames are byte for byte the same; says where they first differ.
::testing::AssertionResult same_frames(const RenderedFrame& a, const RenderedFrame& b) {
  if (a.rgb.data != b.rgb.data) {
    return ::testing::AssertionFailure() << "RGB differs";
  }
  for (std::size_t i = 0; i < a.instance.size(); ++i) {
    if (a.instance[i] != b.instance[i]) {
      return ::testing::AssertionFailure() << "instance differs at pixel " << i << ": "
                                           << a.instance[i] << " against " << b.instance[i];
    }
  }
  if (a.depth.size() != b.depth.size() ||
      std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) != 0) {
    return ::testing::AssertionFailure() << "depth differs";
  }
  return ::testing::AssertionSuccess();
}

// The hand-built scene, incrementally and uploaded whole, as its static objects open, move
// and toggle, what a counter is cut around moves, and an apple is picked up; from every
// side, so that objects at the view's edges are left out or kept.
TEST_F(RendererTest, IncrementalFramesEqualWholeSceneUploads) {
  SceneAsset asset = test_scene();
  asset.objects.push_back(box_object("CounterTop|+00.00|+00.90|-00.70", "CounterTop",
                                     Vec3(0.0, 0.45, -0.7), Vec3(0.6, 0.45, 0.3)));
  asset.objects.push_back(box_object("SideTable|+00.80|+00.00|+00.00", "SideTable",
                                     Vec3(0.8, 0.35, 0.0), Vec3(0.2, 0.35, 0.2)));
  asset.navigable = {{0, 0}};  // the slabs are not cut for the floor around
  World world(asset);
  world.set_agent(world_.agent());
  SimObject apple;
  apple.id = "Apple|+00.80|+00.75|+00.00";
  apple.type = "Apple";
  apple.flags.pickupable = true;
  apple.box = OrientedBox::axis_aligned(Vec3(0.8, 0.75, 0.0), Vec3(0.04, 0.04, 0.04));
  const int index = world.add_object(apple);
  world.set_parent(index, 2);
  auto whole = Renderer::create();
  whole->set_whole_scene_upload(true);
  renderer_->set_scene(asset);
  whole->set_scene(asset);
  const auto expect_same_from_every_side = [&](const std::string& what) {
    AgentState agent = world.agent();
    for (int rotation = 0; rotation < 360; rotation += 45) {
      for (int horizon : {-30, 0, 30, 60}) {
        agent.rotation = rotation;
        agent.horizon = horizon;
        world.set_agent(agent);
        ASSERT_TRUE(same_frames(renderer_->render(world), whole->render(world)))
            << what << ", rotation " << rotation << ", horizon " << horizon;
      }
    }
  };
  expect_same_from_every_side("as uploaded");
  world.mutable_object(0).front = Vec3(0.0, 0.0, -1.0);
  world.mutable_object(0).is_open = true;
  expect_same_from_every_side("the safe open");
  world.mutable_object(0).box.center.x() += 0.3;
  expect_same_from_every_side("the safe moved");
  world.mutable_object(0).is_toggled = true;
  expect_same_from_every_side("the safe toggled");
  world.mutable_object(2).box.center = Vec3(0.3, 0.35, -0.5);  // under the counter's box
  expect_same_from_every_side("the side table moved");
  AgentState facing_the_apple = world.agent();
  facing_the_apple.rotation = 90;
  facing_the_apple.horizon = 30;
  world.set_agent(facing_the_apple);
  ASSERT_TRUE(world.step(Action::with_object(ActionType::kPickupObject, apple.id)).success);
  expect_same_from_every_side("the apple held");
}

// Expert replays on the real data, rendered at every step incrementally and uploaded whole:
// a microwave opened, closed and toggled, an apple sliced, picked up and put (FloorPlan14);
// a drawer slid out and back (FloorPlan409); a fridge opened and a faucet toggled
// (FloorPlan25). Skips without the shared data.
TEST(RendererReplay, IncrementalFramesEqualWholeSceneUploadsAlongExpertReplays) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  std::unique_ptr<Renderer> incremental;
  std::unique_ptr<Renderer> whole;
  try {
    incremental = Renderer::create();
    whole = Renderer::create();
  } catch (const Error& e) {
    GTEST_SKIP() << "no EGL/OpenGL here: " << e.what();
  }
  whole->set_whole_scene_upload(true);
  const std::vector<std::string> tasks = {
      "pick_heat_then_place_in_recep-AppleSliced-None-CounterTop-14/trial_T20190907_232225_725376",
      "pick_and_place_simple-SoapBar-None-Drawer-409/trial_T20190909_100455_031300",
      "pick_clean_then_place_in_recep-Tomato-None-CounterTop-25/trial_T20190909_012550_586494"};
  const AlfredData data = AlfredData::open(shared / "alfred");
  std::vector<Trajectory> trajectories;
  std::vector<std::string> floor_plans;
  for (const std::string& task : tasks) {
    trajectories.push_back(load_trajectory(data.trajectory_path("valid_seen", task)));
    floor_plans.push_back(trajectories.back().scene.floor_plan);
  }
  const testing::TempDir cache;
  build_scene_assets(shared, cache.path(), "renderer-test", floor_plans);
  const SceneLibrary library = SceneLibrary::from_directory(cache.path(), "renderer-test");
  std::map<ActionType, int> done;  // successful interactions by type
  for (const Trajectory& t : trajectories) {
    const SceneAsset& asset = library.scene(t.scene.floor_plan);
    incremental->set_scene(asset);
    whole->set_scene(asset);
    World world = make_episode_world(asset, t);
    for (std::size_t i = 0; i <= t.low_actions.size(); ++i) {
      ASSERT_TRUE(same_frames(incremental->render(world), whole->render(world)))
          << t.scene.floor_plan << ", after " << i << " expert steps";
      if (i < t.low_actions.size()) {
        const Action action = expert_action(t.low_actions[i]);
        done[action.type] += world.step(action).success ? 1 : 0;
      }
    }
  }
  for (ActionType type :
       {ActionType::kOpenObject, ActionType::kCloseObject, ActionType::kPickupObject,
        ActionType::kPutObject, ActionType::kSliceObject, ActionType::kToggleObjectOn,
        ActionType::kToggleObjectOff}) {
    EXPECT_GT(done[type], 0) << action_name(type);
  }
}

}  // namespace
}  // namespace hlsm
