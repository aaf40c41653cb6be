#pragma once
// Exact Euclidean distance transform of a grid, in linear time (Felzenszwalb and Huttenlocher,
// "Distance Transforms of Sampled Functions", Theory of Computing 8, 2012: the lower envelope
// of parabolas, one pass over columns, one over rows).
//
// Ours rather than OpenCV's cv::distanceTransform (DIST_MASK_PRECISE is the same algorithm):
// obstacle inflation and wall clearance were the only OpenCV calls a robot process made, and
// linking OpenCV for them mapped about 4 MB of libraries (OpenCV, BLAS/LAPACK, TBB, X11) into
// each of 200 robot processes (issue 2: rss_mb_median <= 20 per robot).
#include <cstdint>
#include <vector>

namespace centibots {

/// For a `width` x `height` row-major grid, the Euclidean distance in cells from each cell
/// centre to the nearest cell whose `is_source` is non-zero (0 on sources). With no source at
/// all, every distance is +infinity. `is_source` must hold width * height values.
std::vector<float> euclidean_distance_transform(int width, int height, const std::vector<std::uint8_t>& is_source);

}  // namespace centibots
