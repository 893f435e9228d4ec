#include "hlsm/lowlevel/interaction_mask.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hlsm/mapping/depth_confidence.h"

// What the original release does (valtsblukis/hlsm, read for this file, not copied):
// - lgp/env/alfred/alfred_subgoal.py, AlfredSubgoal.to_action: the voxel part is divided
//   by its maximum over the image (+1e-10), the semantic match (argument vector . soft
//   segmentation) likewise, their product thresholded at > 0.3 (MASK_THRESHOLD).
// - lgp/models/alfred/projection/voxel_mask_to_image_mask.py, VoxelMaskToImageMask: with a
//   depth distribution, every pixel is back-projected at every bin depth of the depth
//   domain, the argument mask gathered at each point, summed over the bins and clamped to
//   [0, 1]. The predicted depth itself is not used ("recall at expense of precision").
// - lgp/ops/depth_estimate.py, DepthEstimate.domain_image: bin b has depth b * 0.1 m, no
//   half-bin offset (so 0.0 .. 4.9 m).
// - lgp/models/alfred/projection/image_to_pointcloud.py: points need depth > min_depth,
//   0.5 m here (strictly: 0.5 m itself is dropped, so bins 6..49 remain).
// - .../pointcloud_voxelgrid_intersection.py: the gathered value is the mask value itself
//   (not thresholded). Two quirks are not reproduced: points out of the grid, and points
//   under the minimum depth (zeroed to the world origin), read a real voxel there; here
//   they contribute nothing.
// Not followed: the original back-projects integer pixel coordinates (kornia's
// depth_to_3d, principal point at W/2), half a pixel off from the pixel centres
// ((u + 0.5 - cx) / f) that VoxelMap::project uses here; masks follow the map they came
// from. And with ground-truth depth (no distribution) the original gathers at that one
// depth only; here the bins are always used, whatever the percept's depth.

namespace hlsm {

namespace {

// The zero border around the mask's bounding box, in voxels. A ray is sampled at most one
// bin (0.1 m of depth) outside the box; per metre of depth a ray moves at most
// |(x_c, y_c, 1)| / 0.25 = 5.2 voxels along any axis at a 60 degree field of view, so it
// strays 0.52 voxels at most. Two voxels leave room for fields of view up to ~150 degrees.
constexpr int kBorder = 2;

// The first depth bin deeper than the minimum depth: b * 0.1 > 0.5, where 0.5 m itself
// is dropped as in the original's float arithmetic (5 * 0.1f is not above 0.5 there;
// in double it is, by 7e-9, hence the tolerance).
int first_bin() {
  int b = 0;
  while (static_cast<double>(b) * kDepthBinSize <= kInteractionMinDepth + 1e-6) {
    ++b;
  }
  return b;
}

// The ray parameter interval [t0, t1] (depth, metres) over which e + t * dir lies in the
// axis-aligned box [lo, hi); false if it misses or the interval is empty.
bool clip_ray(const double e[3], const double dir[3], const double lo[3], const double hi[3],
              double* t0, double* t1) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) {
      if (e[a] < lo[a] || e[a] >= hi[a]) {
        return false;
      }
      continue;
    }
    double ta = (lo[a] - e[a]) / dir[a];
    double tb = (hi[a] - e[a]) / dir[a];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    *t0 = std::max(*t0, ta);
    *t1 = std::min(*t1, tb);
    if (*t0 > *t1) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::uint8_t> interaction_mask(const std::vector<float>& argument_mask,
                                           const Percept& percept, int argument_class,
                                           const CameraPose& camera, const CameraIntrinsics& k) {
  const int w = percept.width;
  const int h = percept.height;
  const int n = w * h;
  if (argument_mask.size() != static_cast<std::size_t>(kNumVoxels)) {
    throw std::invalid_argument("interaction_mask: the argument mask must have 61x61x10 voxels");
  }
  if (percept.offsets.size() != static_cast<std::size_t>(n) + 1) {
    throw std::invalid_argument("interaction_mask: the percept's segmentation is not w x h");
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n), 0);
  if (argument_class < 0 || argument_class >= kNumClasses) {
    return out;
  }

  // Only the bounding box of the mask's non-zero voxels can contribute: rays are clipped
  // to it, and an all-zero mask ends here.
  int box_lo[3] = {kMapX, kMapY, kMapZ};
  int box_hi[3] = {-1, -1, -1};
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      const float* column = &argument_mask[VoxelMap::index(x, y, 0)];
      for (int z = 0; z < kMapZ; ++z) {
        if (column[z] > 0.0f) {
          box_lo[0] = std::min(box_lo[0], x);
          box_lo[1] = std::min(box_lo[1], y);
          box_lo[2] = std::min(box_lo[2], z);
          box_hi[0] = std::max(box_hi[0], x);
          box_hi[1] = std::max(box_hi[1], y);
          box_hi[2] = std::max(box_hi[2], z);
        }
      }
    }
  }
  if (box_hi[0] < 0) {
    return out;
  }

  // Semantic match: the argument class's probability per pixel. Without it anywhere, the
  // product is zero everywhere.
  std::vector<float> semantic(static_cast<std::size_t>(n), 0.0f);
  float semantic_max = 0.0f;
  for (int i = 0; i < n; ++i) {
    float s = 0.0f;
    for (int e = percept.offsets[i]; e < percept.offsets[i + 1]; ++e) {
      if (percept.classes[e] == argument_class) {
        s += percept.probabilities[e];
      }
    }
    semantic[i] = s;
    semantic_max = std::max(semantic_max, s);
  }
  if (semantic_max <= 0.0f) {
    return out;
  }

  // Voxel part. Points are e + d * ray(u, v) in voxel units from the grid origin, with
  // ray(u, v) = R (x_c, y_c, 1): the linear part of CameraPose::to_map at camera depth d.
  // The box's voxels are copied into a local block with a zero border of kBorder voxels: a
  // ray clipped to the box, with a bin of slack either side, strays less than that outside
  // it, so the inner loop needs neither bounds tests nor floor() (coordinates in the block
  // are positive, where truncation is floor). Rays step incrementally, bin by bin.
  const int sx = box_hi[0] - box_lo[0] + 1 + 2 * kBorder;
  const int sy = box_hi[1] - box_lo[1] + 1 + 2 * kBorder;
  const int sz = box_hi[2] - box_lo[2] + 1 + 2 * kBorder;
  std::vector<float> block(static_cast<std::size_t>(sx) * sy * sz, 0.0f);
  for (int x = box_lo[0]; x <= box_hi[0]; ++x) {
    for (int y = box_lo[1]; y <= box_hi[1]; ++y) {
      const float* column = &argument_mask[VoxelMap::index(x, y, box_lo[2])];
      float* local = &block[((static_cast<std::size_t>(x - box_lo[0] + kBorder) * sy +
                              (y - box_lo[1] + kBorder)) *
                             sz) +
                            kBorder];
      std::copy(column, column + (box_hi[2] - box_lo[2] + 1), local);
    }
  }

  const Mat3 r = camera.rotation();
  const Vec3 eye_v = (camera.position - Vec3(kMapOriginX, kMapOriginY, kMapOriginZ)) / kVoxelSize;
  const double eye[3] = {eye_v.x(), eye_v.y(), eye_v.z()};
  // The eye in block coordinates.
  const double eye_b[3] = {eye[0] - box_lo[0] + kBorder, eye[1] - box_lo[1] + kBorder,
                           eye[2] - box_lo[2] + kBorder};
  const Vec3 step_u = r.col(0) / (k.focal * kVoxelSize);
  const double lo[3] = {static_cast<double>(box_lo[0]), static_cast<double>(box_lo[1]),
                        static_cast<double>(box_lo[2])};
  const double hi[3] = {box_hi[0] + 1.0, box_hi[1] + 1.0, box_hi[2] + 1.0};
  const int b_first = first_bin();
  const int b_last = kDepthBins - 1;
  const double bin = static_cast<double>(kDepthBinSize);

  // The voxel part of one pixel: the clamped sum of the mask at its bin depths.
  auto voxel_part = [&](int u, int v) {
    const Vec3 ray = (r.col(1) * ((v + 0.5 - k.cy) / k.focal) + r.col(2)) / kVoxelSize +
                     step_u * (u + 0.5 - k.cx);
    const double dir[3] = {ray.x(), ray.y(), ray.z()};
    double t0 = b_first * bin;
    double t1 = b_last * bin;
    if (!clip_ray(eye, dir, lo, hi, &t0, &t1)) {
      return 0.0f;
    }
    // Bins whose depth falls in [t0, t1], one bin of slack either side for rounding (the
    // border absorbs samples just outside the box).
    const int b0 = std::max(b_first, static_cast<int>(std::ceil(t0 / bin)) - 1);
    const int b1 = std::min(b_last, static_cast<int>(std::floor(t1 / bin)) + 1);
    // Step along the ray bin by bin; two partial sums, so consecutive bins do not wait on
    // each other; stop once the sum reaches the clamp.
    const double d0 = b0 * bin;
    double px = eye_b[0] + d0 * dir[0];
    double py = eye_b[1] + d0 * dir[1];
    double pz = eye_b[2] + d0 * dir[2];
    const double step[3] = {bin * dir[0], bin * dir[1], bin * dir[2]};
    auto next = [&]() {
      const float value =
          block[(static_cast<int>(px) * sy + static_cast<int>(py)) * sz + static_cast<int>(pz)];
      px += step[0];
      py += step[1];
      pz += step[2];
      return value;
    };
    float even = 0.0f;
    float odd = 0.0f;
    int b = b0;
    for (; b < b1 && even + odd < 1.0f; b += 2) {
      even += next();
      odd += next();
    }
    if (b == b1 && even + odd < 1.0f) {
      even += next();
    }
    return std::min(even + odd, 1.0f);
  };

  // Pixels of the class first: only they can enter the mask. The rest matter only through
  // the normalising maximum, and not at all once it reaches the clamp (1), as it usually
  // does (the high level's masks peak at 1).
  std::vector<float> voxel(static_cast<std::size_t>(n), 0.0f);
  float voxel_max = 0.0f;
  for (int pass = 0; pass < 2 && voxel_max < 1.0f; ++pass) {
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const int i = v * w + u;
        if ((semantic[i] > 0.0f) == (pass == 0)) {
          voxel[i] = voxel_part(u, v);
          voxel_max = std::max(voxel_max, voxel[i]);
        }
      }
    }
  }
  if (voxel_max <= 0.0f) {
    return out;
  }

  // Both parts normalised by their maximum over the image, as the original (+1e-10).
  const float voxel_scale = 1.0f / (voxel_max + 1e-10f);
  const float semantic_scale = 1.0f / (semantic_max + 1e-10f);
  for (int i = 0; i < n; ++i) {
    const float m = voxel[i] * voxel_scale * semantic[i] * semantic_scale;
    out[i] = m > kInteractionMaskThreshold ? 1 : 0;
  }
  return out;
}

}  // namespace hlsm
