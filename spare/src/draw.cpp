#include "centibots/spare/draw.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace centibots::spare {
namespace {

const cv::Scalar kCorridor(200, 90, 20);   // BGR: blue
const cv::Scalar kRoom(60, 170, 40);       // green
const cv::Scalar kVertex(40, 40, 40);
const cv::Scalar kAddedColour(0, 160, 255);  // amber
const cv::Scalar kPlacement(30, 30, 220);    // red
const cv::Scalar kBackbone(0, 140, 255);     // orange
const cv::Scalar kArticulation(160, 40, 160);  // purple

class Canvas {
 public:
  Canvas(const OccupancyGrid& g, int scale) : g_(g), s_(scale) {
    img_ = cv::Mat(g.height() * s_, g.width() * s_, CV_8UC3);
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        const std::int8_t v = g.at({x, y});
        const cv::Vec3b c = v < 0 ? cv::Vec3b(205, 205, 205) : (v >= 50 ? cv::Vec3b(0, 0, 0) : cv::Vec3b(255, 255, 255));
        img_(cv::Rect(x * s_, (g.height() - 1 - y) * s_, s_, s_)).setTo(c);
      }
    }
  }
  cv::Point px(CellIndex c) const { return {c.x * s_ + s_ / 2, (g_.height() - 1 - c.y) * s_ + s_ / 2}; }
  cv::Point px(const Eigen::Vector2d& p) const { return px(g_.cell_at(p)); }
  void cell(CellIndex c, const cv::Scalar& col) {
    if (g_.in_bounds(c)) img_(cv::Rect(c.x * s_, (g_.height() - 1 - c.y) * s_, s_, s_)).setTo(col);
  }
  int r(int base) const { return std::max(2, base * std::max(1, s_) / 2 + ring_); }
  void set_ring(int px_per_m) { ring_ = px_per_m; }
  cv::Mat& img() { return img_; }

 private:
  const OccupancyGrid& g_;
  int s_;
  int ring_ = 0;
  cv::Mat3b img_;
};

void draw_edges(Canvas& cv, const TopoGraph& tg, bool by_type, int thickness) {
  cv::RNG rng(12345);
  for (const TgEdge& e : tg.edges()) {
    cv::Scalar col = e.type == AreaType::kCorridor ? kCorridor : kRoom;
    if (!by_type) col = cv::Scalar(rng.uniform(30, 230), rng.uniform(30, 230), rng.uniform(30, 230));
    cv::Point last = cv.px(tg.vertex(e.a).position_m);
    for (const CellIndex& c : e.cells) {
      const cv::Point p = cv.px(c);
      cv::line(cv.img(), last, p, col, thickness, cv::LINE_AA);
      last = p;
    }
    cv::line(cv.img(), last, cv.px(tg.vertex(e.b).position_m), col, thickness, cv::LINE_AA);
  }
}

}  // namespace

std::optional<std::string> draw_png(const OccupancyGrid& grid, const DrawRequest& q, const std::string& path) {
  if (grid.cell_count() == 0) return path + ": empty map";
  if (q.figure != Figure::kSkeleton && q.graph == nullptr) return path + ": no graph to draw";
  if (q.figure == Figure::kSkeleton && q.skeleton == nullptr) return path + ": no skeleton to draw";
  int scale = q.scale;
  if (scale <= 0) scale = std::clamp(1600 / std::max(grid.width(), grid.height()), 1, 8);
  Canvas cv(grid, scale);
  const int px_per_m = static_cast<int>(scale / grid.resolution_m());
  const int vr = std::max(3, px_per_m / 6);
  const int lw = std::max(1, px_per_m / 12);
  switch (q.figure) {
    case Figure::kSkeleton:
      for (const std::uint32_t i : q.skeleton->cells) cv.cell(grid.cell_of_index(i), kCorridor);
      break;
    case Figure::kGraph:
    case Figure::kAdded:
      draw_edges(cv, *q.graph, true, lw);
      for (const TgVertex& v : q.graph->vertices()) {
        const bool added = v.kind == VertexKind::kAdded;
        if (added && q.figure == Figure::kGraph) continue;
        cv::circle(cv.img(), cv.px(v.position_m), vr, added ? kAddedColour : kVertex, cv::FILLED, cv::LINE_AA);
      }
      break;
    case Figure::kComponents:
      draw_edges(cv, *q.graph, false, std::max(2, lw * 2));
      break;
    case Figure::kPlacements: {
      draw_edges(cv, *q.graph, true, lw);
      for (std::size_t i = 0; i + 1 < q.backbone.size(); ++i) {
        cv::line(cv.img(), cv.px(q.graph->vertex(q.backbone[i]).position_m),
                 cv.px(q.graph->vertex(q.backbone[i + 1]).position_m), kBackbone, lw * 3, cv::LINE_AA);
      }
      if (q.facts != nullptr && q.facts->size() == q.graph->vertex_count()) {
        for (int v = 0; v < q.graph->vertex_count(); ++v) {
          if (q.facts->is_articulation(v)) {
            cv::circle(cv.img(), cv.px(q.graph->vertex(v).position_m), vr, kArticulation, 1, cv::LINE_AA);
          }
        }
      }
      for (const int v : q.placements) {
        cv::circle(cv.img(), cv.px(q.graph->vertex(v).position_m), vr + 1, kPlacement, cv::FILLED, cv::LINE_AA);
      }
      break;
    }
  }
  const auto square = [&](const Eigen::Vector2d& p, const cv::Scalar& col) {
    const cv::Point c = cv.px(p);
    cv::rectangle(cv.img(), c - cv::Point(vr * 2, vr * 2), c + cv::Point(vr * 2, vr * 2), col, cv::FILLED);
  };
  if (q.ooi_m) square(*q.ooi_m, cv::Scalar(180, 80, 255));
  if (q.command_center_m) square(*q.command_center_m, cv::Scalar(0, 0, 0));
  bool ok = false;
  try {
    ok = cv::imwrite(path, cv.img());
  } catch (const cv::Exception& e) {
    return path + ": " + e.what();
  }
  if (!ok) return path + ": cannot write PNG";
  return std::nullopt;
}

}  // namespace centibots::spare
