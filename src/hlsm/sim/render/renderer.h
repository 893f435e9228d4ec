#pragma once
// Headless rendering of the simulator's world through EGL and OpenGL (Mesa's llvmpipe on a
// CPU machine, a GPU's driver elsewhere): RGB, metric depth and instance ids at 300x300,
// 60 degree field of view, from the agent's camera. Deterministic: the same world state
// gives the same pixels.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hlsm/core/rle_mask.h"
#include "hlsm/env/observation.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

// Instance ids of the room's structure, beside the objects' (object index + 1).
inline constexpr std::int32_t kNoInstance = 0;
inline constexpr std::int32_t kWallInstance = -1;
inline constexpr std::int32_t kFloorInstance = -2;
inline constexpr std::int32_t kCeilingInstance = -3;

struct RenderedFrame {
  int width = 0;
  int height = 0;
  Image rgb;                           // width x height x 3, row 0 at the top
  std::vector<float> depth;            // metres along the camera axis; 0 where nothing
  std::vector<std::int32_t> instance;  // object index + 1, or a structure id

  // The pixels of instance `id`.
  BinaryMask instance_mask(std::int32_t id) const;
};

class Renderer {
 public:
  // Creates an EGL context without a display; throws hlsm::Error saying what to install
  // if EGL or a suitable OpenGL context cannot be had.
  static std::unique_ptr<Renderer> create(int width = kFrameWidth, int height = kFrameHeight);
  virtual ~Renderer() = default;

  // Sets the room's fixed geometry (walls, floor, ceiling) from the scene asset.
  virtual void set_scene(const SceneAsset& asset) = 0;
  // Renders the world from the agent's camera. The scene's static objects are tessellated
  // and uploaded once, on the first frame after set_scene; each frame re-tessellates only
  // the objects that move or whose look changed (opened, toggled, sliced, held), and leaves
  // out those entirely outside the view. The frames are those of a whole-scene upload.
  virtual RenderedFrame render(const World& world) = 0;
  // With `whole`, every frame tessellates and uploads the whole scene and draws it in one
  // call (the reference the incremental frames are tested against); off by default.
  virtual void set_whole_scene_upload(bool whole) = 0;
  // The OpenGL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)").
  virtual std::string device() const = 0;
};

// ALFRED's mask -> object rule on an instance buffer: rank instances by IoU with the mask,
// drop the held object and objects with no interaction property, take the first. Returns
// the object index, or -1 ("Bad interact mask") when no interactable instance overlaps.
int select_object_by_mask(const World& world, const RenderedFrame& frame, const BinaryMask& mask);

// AI2-THOR's visibility on the instance buffer: per object, whether some pixel of it lies
// within 1.5 m of the agent horizontally (pixels back-projected with their depth).
std::vector<char> visible_in_frame(const World& world, const RenderedFrame& frame);

}  // namespace hlsm
