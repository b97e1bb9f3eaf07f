#include "calibration/target/grid_target.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"

namespace wb::calib {

namespace {

const char* kGridForm =
    "expected KIND:ROWSxCOLS:PITCH_MM[:MARKER_MM[:DICTIONARY]] with KIND circles, acircles, modified, chessboard or "
    "charuco, e.g. modified:10x10:25.4";

bool toNumber(const std::string& s, double& v) { return parseNumberText(s, v) && std::isfinite(v); }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

cv::Mat toGray(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else
    gray = image;
  if (gray.depth() != CV_8U) {
    cv::Mat g8;
    cv::normalize(gray, g8, 0, 255, cv::NORM_MINMAX, CV_8U);
    gray = g8;
  }
  return gray;
}

// Dark dots on a light board; parameters follow industrial_calibration's
// circle detector for the modified grid (thresholds 20..220 in 10 steps,
// repeatability 3, convexity 0.95, no circularity/inertia filter).
cv::Ptr<cv::SimpleBlobDetector> blobDetector() {
  cv::SimpleBlobDetector::Params p;
  p.minThreshold = 20;
  p.maxThreshold = 220;
  p.thresholdStep = 10;
  p.minRepeatability = 3;
  p.minDistBetweenBlobs = 3;
  p.filterByColor = true;
  p.blobColor = 0;
  p.filterByArea = true;
  p.minArea = 9;
  p.maxArea = 1e6;
  p.filterByCircularity = false;
  p.filterByInertia = false;
  p.filterByConvexity = true;
  p.minConvexity = 0.9f;
  return cv::SimpleBlobDetector::create(p);
}

// Blobs with the isolated ones dropped: printed marks beside the grid (the
// axes, text) otherwise make findCirclesGrid fail. A grid dot has a neighbour
// about one pitch away; a stray blob's nearest neighbour is much farther.
class GridDotDetector : public cv::Feature2D {
 public:
  void detect(cv::InputArray image, std::vector<cv::KeyPoint>& keypoints, cv::InputArray mask) override {
    std::vector<cv::KeyPoint> all;
    blobDetector()->detect(image, all, mask);
    keypoints.clear();
    if (all.size() < 3) {
      keypoints = all;
      return;
    }
    std::vector<double> nn(all.size(), 1e30);
    for (std::size_t i = 0; i < all.size(); ++i)
      for (std::size_t j = 0; j < all.size(); ++j)
        if (i != j) nn[i] = std::min(nn[i], static_cast<double>(cv::norm(all[i].pt - all[j].pt)));
    std::vector<double> sorted = nn;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double typical = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < all.size(); ++i)
      if (nn[i] <= 1.8 * typical) keypoints.push_back(all[i]);
  }
};

cv::Ptr<cv::Feature2D> dotDetector() { return cv::makePtr<GridDotDetector>(); }

int dictionaryId(const std::string& name, const std::string& source) {
  static const std::pair<const char*, int> names[] = {{"DICT_4X4_50", cv::aruco::DICT_4X4_50},
                                                      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
                                                      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
                                                      {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
                                                      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
                                                      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
                                                      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
                                                      {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
                                                      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
                                                      {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
                                                      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
                                                      {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
                                                      {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
                                                      {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
                                                      {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
                                                      {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
                                                      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  std::string up = name;
  std::transform(up.begin(), up.end(), up.begin(), [](unsigned char c) { return std::toupper(c); });
  for (const auto& [n, id] : names)
    if (up == n) return id;
  throwInput(source, "unknown ArUco dictionary '" + name + "' (e.g. DICT_4X4_50, DICT_5X5_100, DICT_6X6_250)");
}

cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const GridSpec& s) {
  auto dict = cv::aruco::getPredefinedDictionary(dictionaryId(s.dictionary, s.text));
  return cv::aruco::CharucoBoard::create(s.cols, s.rows, static_cast<float>(s.pitch_mm),
                                         static_cast<float>(s.marker_mm), dict);
}

// Local dot centre: the centroid of the dark component nearest `guess` in a
// window of half-size `radius` (Otsu threshold inside the window).
std::optional<cv::Point2f> refineDot(const cv::Mat& gray, const cv::Point2f& guess, double radius) {
  const int r = std::max(3, static_cast<int>(std::lround(radius)));
  const cv::Rect win = cv::Rect(static_cast<int>(guess.x) - r, static_cast<int>(guess.y) - r, 2 * r + 1, 2 * r + 1) &
                       cv::Rect(0, 0, gray.cols, gray.rows);
  if (win.width < 5 || win.height < 5) return std::nullopt;
  cv::Mat bin;
  cv::threshold(gray(win), bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8);
  double best = 1e30;
  std::optional<cv::Point2f> out;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < 5) continue;
    const cv::Point2f c(static_cast<float>(centroids.at<double>(i, 0) + win.x),
                        static_cast<float>(centroids.at<double>(i, 1) + win.y));
    const double d = cv::norm(c - guess);
    if (d < best && d < radius) best = d, out = c;
  }
  return out;
}

// findCirclesGrid sometimes stops one row or column short (on the modified
// grid, typically the row of the large dot). Finds the grid without that line,
// then predicts the missing line through a homography of the found part and
// takes the blob (or the locally re-detected dot) at each predicted place.
// Returns rows x cols centres in OpenCV order, or an empty vector.
std::vector<cv::Point2f> completeGrid(const cv::Mat& gray, int rows, int cols, const cv::Ptr<cv::Feature2D>& detector) {
  std::vector<cv::KeyPoint> blobs;
  detector->detect(gray, blobs);
  for (int missing_row = 0; missing_row < 2; ++missing_row) {
    const int pr = missing_row ? rows - 1 : rows, pc = missing_row ? cols : cols - 1;
    std::vector<cv::Point2f> part;
    bool found = false;
    try {
      found = cv::findCirclesGrid(gray, cv::Size(pc, pr), part, cv::CALIB_CB_SYMMETRIC_GRID, detector);
    } catch (const cv::Exception&) {
    }
    if (!found) continue;
    std::vector<cv::Point2f> idx;
    for (int r = 0; r < pr; ++r)
      for (int c = 0; c < pc; ++c) idx.emplace_back(static_cast<float>(c), static_cast<float>(r));
    const cv::Mat H = cv::findHomography(idx, part);
    if (H.empty()) continue;
    // The missing line is before the first or after the last; keep the side with more blobs.
    std::vector<cv::Point2f> best_line;
    int best_hits = -1;
    bool before = false;
    for (int side = 0; side < 2; ++side) {
      const float at = side == 0 ? -1.0f : static_cast<float>(missing_row ? pr : pc);
      std::vector<cv::Point2f> q, line;
      const int n = missing_row ? cols : rows;
      for (int k = 0; k < n; ++k)
        q.push_back(missing_row ? cv::Point2f(static_cast<float>(k), at) : cv::Point2f(at, static_cast<float>(k)));
      cv::perspectiveTransform(q, line, H);
      std::vector<cv::Point2f> ref;
      const cv::Point2f step = missing_row ? cv::Point2f(0, 1) : cv::Point2f(1, 0);
      cv::perspectiveTransform(std::vector<cv::Point2f>{q[0], q[0] + step}, ref, H);
      const double pitch_px = cv::norm(ref[1] - ref[0]);
      int hits = 0;
      std::vector<cv::Point2f> snapped;
      bool inside = true;
      for (const auto& p : line) {
        if (p.x < 0 || p.y < 0 || p.x >= gray.cols || p.y >= gray.rows) inside = false;
        double bd = 1e30;
        cv::Point2f bp = p;
        for (const auto& b : blobs) {
          const double d = cv::norm(b.pt - p);
          if (d < bd) bd = d, bp = b.pt;
        }
        if (bd < 0.3 * pitch_px) {
          ++hits;
          snapped.push_back(bp);
        } else if (auto local = refineDot(gray, p, 0.45 * pitch_px)) {
          snapped.push_back(*local);
        } else {
          inside = false;
        }
      }
      if (inside && hits > best_hits) best_hits = hits, best_line = snapped, before = side == 0;
    }
    if (best_line.empty() || best_hits < static_cast<int>(best_line.size()) - 2) continue;
    // Assemble in OpenCV order with the new line at its side.
    std::vector<cv::Point2f> full(rows * cols);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const int pr_i = missing_row ? (before ? r - 1 : r) : r;
        const int pc_i = missing_row ? c : (before ? c - 1 : c);
        const bool on_line = missing_row ? (before ? r == 0 : r == rows - 1) : (before ? c == 0 : c == cols - 1);
        full[r * cols + c] = on_line ? best_line[missing_row ? c : r] : part[pr_i * pc + pc_i];
      }
    }
    return full;
  }
  return {};
}

// Largest distance (pixels) between the detected points and the homography
// fit of the object points: near zero for a rigid labelling of a planar target.
double homographyError(const TargetDetection& d) {
  std::vector<cv::Point2f> obj, img, back;
  for (std::size_t i = 0; i < d.image_points.size(); ++i) {
    obj.emplace_back(static_cast<float>(d.object_points[i].x()), static_cast<float>(d.object_points[i].y()));
    img.emplace_back(static_cast<float>(d.image_points[i].x()), static_cast<float>(d.image_points[i].y()));
  }
  const cv::Mat H = cv::findHomography(obj, img, 0);
  if (H.empty()) return 1e30;
  cv::perspectiveTransform(obj, back, H);
  double err = 0;
  for (std::size_t i = 0; i < img.size(); ++i) err = std::max(err, static_cast<double>(cv::norm(back[i] - img[i])));
  return err;
}

// Whether detected centres in grid order form a smooth grid: the second
// difference along every row and column stays small against the spacing (true
// under perspective and lens distortion, false for the scrambled or duplicated
// orders findCirclesGrid sometimes reports). `col_step` is 2 for asymmetric grids,
// whose rows alternate in offset.
bool gridIsRegular(const std::vector<cv::Point2f>& p, int R, int C, int col_step) {
  auto at = [&](int r, int c) { return p[r * C + c]; };
  for (int r = 0; r < R; ++r)
    for (int c = 1; c + 1 < C; ++c) {
      const cv::Point2f d2 = at(r, c - 1) - 2 * at(r, c) + at(r, c + 1);
      if (cv::norm(d2) > 0.3 * cv::norm(at(r, c + 1) - at(r, c))) return false;
    }
  for (int c = 0; c < C; ++c)
    for (int r = col_step; r + col_step < R; ++r) {
      const cv::Point2f d2 = at(r - col_step, c) - 2 * at(r, c) + at(r + col_step, c);
      if (cv::norm(d2) > 0.3 * cv::norm(at(r + col_step, c) - at(r, c))) return false;
    }
  return true;
}

// OpenCV's grid order can come mirrored or turned. Tries the relabelings of
// the (r, c) grid (flips, and transposes for square grids) and keeps the first
// one, OpenCV's own first, whose object points map onto the image by a
// homography (a rigid labelling) that preserves orientation: a board seen from
// the front, target x to the right and y down the page, has a positive
// Jacobian determinant in image coordinates (y down).
std::optional<TargetDetection> labelGrid(const std::vector<cv::Point2f>& centers, int R, int C,
                                         const std::function<Eigen::Vector3d(int, int)>& object) {
  struct Relabel {
    bool flip_r, flip_c, transpose;
  };
  std::vector<Relabel> options = {
      {false, false, false}, {true, true, false}, {true, false, false}, {false, true, false}};
  if (R == C)
    for (int k = 0; k < 4; ++k) options.push_back({options[k].flip_r, options[k].flip_c, true});
  // Typical spacing in the image, for the fit tolerance.
  double pitch_px = 0;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c + 1 < C; ++c) pitch_px += cv::norm(centers[r * C + c + 1] - centers[r * C + c]);
  pitch_px /= std::max(1, R * (C - 1));
  if (!gridIsRegular(centers, R, C, object(1, 0).x() != object(0, 0).x() ? 2 : 1)) return std::nullopt;
  std::optional<TargetDetection> best;
  double best_err = 0.4 * pitch_px;  // a wrong labelling misses by about a pitch
  for (const auto& o : options) {
    std::vector<cv::Point2f> obj;
    TargetDetection d;
    for (int r = 0; r < R; ++r)
      for (int c = 0; c < C; ++c) {
        int rr = o.flip_r ? R - 1 - r : r, cc = o.flip_c ? C - 1 - c : c;
        if (o.transpose) std::swap(rr, cc);
        const Eigen::Vector3d p = object(rr, cc);
        obj.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
        d.image_points.emplace_back(centers[r * C + c].x, centers[r * C + c].y);
        d.object_points.push_back(p);
      }
    const double err = homographyError(d);
    if (err >= best_err) continue;  // not a rigid labelling, or a worse one
    std::vector<cv::Point2f> img;
    for (const auto& q : d.image_points) img.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    const cv::Mat H = cv::findHomography(obj, img, 0);
    // Orientation: Jacobian of the homography at the grid's first object point.
    const double X = obj[0].x, Y = obj[0].y;
    const double w = H.at<double>(2, 0) * X + H.at<double>(2, 1) * Y + H.at<double>(2, 2);
    const double u = (H.at<double>(0, 0) * X + H.at<double>(0, 1) * Y + H.at<double>(0, 2)) / w;
    const double v = (H.at<double>(1, 0) * X + H.at<double>(1, 1) * Y + H.at<double>(1, 2)) / w;
    const double j00 = (H.at<double>(0, 0) - u * H.at<double>(2, 0)) / w,
                 j01 = (H.at<double>(0, 1) - u * H.at<double>(2, 1)) / w;
    const double j10 = (H.at<double>(1, 0) - v * H.at<double>(2, 0)) / w,
                 j11 = (H.at<double>(1, 1) - v * H.at<double>(2, 1)) / w;
    if (j00 * j11 - j01 * j10 <= 0) continue;
    best = d;
    best_err = err;
  }
  return best;
}

// The blob detector can misplace the large dot of a modified grid and its
// neighbours (blobs merged at some thresholds). Repeatedly takes the dot that
// is farthest from where its row and column neighbours put it and re-detects
// it locally at that predicted place, while the grid is not regular.
void repairGrid(const cv::Mat& gray, std::vector<cv::Point2f>& p, int R, int C) {
  if (R < 3 || C < 3) return;
  auto at = [&](int r, int c) { return p[r * C + c]; };
  auto predict1 = [&](int r, int c, int dr, int dc, int n, int i) {
    // Along one direction: the mean of both neighbours inside, else extrapolated from one side.
    if (i > 0 && i + 1 < n) return 0.5f * (at(r - dr, c - dc) + at(r + dr, c + dc));
    const int s = i == 0 ? 1 : -1;
    return 2 * at(r + s * dr, c + s * dc) - at(r + 2 * s * dr, c + 2 * s * dc);
  };
  for (int round = 0; round < 6 && !gridIsRegular(p, R, C, 1); ++round) {
    double worst = 0;
    int wr = -1, wc = -1;
    cv::Point2f wpred;
    double wpitch = 0;
    for (int r = 0; r < R; ++r)
      for (int c = 0; c < C; ++c) {
        const cv::Point2f pred = 0.5f * (predict1(r, c, 0, 1, C, c) + predict1(r, c, 1, 0, R, r));
        const int nc = c + 1 < C ? c + 1 : c - 1, nr = r + 1 < R ? r + 1 : r - 1;
        const double pitch = 0.5 * (cv::norm(at(r, nc) - at(r, c)) + cv::norm(at(nr, c) - at(r, c)));
        const double d = cv::norm(at(r, c) - pred) / std::max(pitch, 1e-9);
        if (d > worst) worst = d, wr = r, wc = c, wpred = pred, wpitch = pitch;
      }
    if (wr < 0 || worst < 0.15) return;
    const auto local = refineDot(gray, wpred, 0.45 * wpitch);
    if (!local) return;
    p[wr * C + wc] = *local;
  }
}

std::optional<TargetDetection> orientRepairedGrid(const cv::Mat& gray, const std::vector<cv::Point2f>& centers,
                                                  const GridSpec& s);

// The modified grid: finds the corner dot that is largest and assigns the
// industrial_calibration frame (origin at the large dot, x along its row, y
// along its column, right-handed with z towards the camera).
std::optional<TargetDetection> orientModifiedGrid(const cv::Mat& gray, const std::vector<cv::Point2f>& centers,
                                                  const GridSpec& s) {
  // OpenCV orders the grid as R' rows of C' points with patternSize (cols, rows).
  const int R = s.rows, C = s.cols;
  std::vector<cv::Point2f> repaired = centers;
  if (!gridIsRegular(repaired, R, C, 1)) repairGrid(gray, repaired, R, C);
  if (!gridIsRegular(repaired, R, C, 1)) return std::nullopt;  // a scrambled order
  return orientRepairedGrid(gray, repaired, s);
}

std::optional<TargetDetection> orientRepairedGrid(const cv::Mat& gray, const std::vector<cv::Point2f>& centers,
                                                  const GridSpec& s) {
  const int R = s.rows, C = s.cols;
  std::vector<cv::KeyPoint> kps;
  blobDetector()->detect(gray, kps);
  auto sizeAt = [&](const cv::Point2f& p) {
    double best = 1e30, size = 0;
    for (const auto& k : kps) {
      const double d = cv::norm(k.pt - p);
      if (d < best) best = d, size = k.size;
    }
    return best < 10 + size ? size : 0.0;
  };
  const int corners[4][2] = {{0, 0}, {0, C - 1}, {R - 1, 0}, {R - 1, C - 1}};
  int origin = -1;
  double sizes[4];
  for (int k = 0; k < 4; ++k) {
    sizes[k] = sizeAt(centers[corners[k][0] * C + corners[k][1]]);
    if (origin < 0 || sizes[k] > sizes[origin]) origin = k;
  }
  // The large dot must stand out from the other three corners.
  for (int k = 0; k < 4; ++k)
    if (k != origin && sizes[k] * 1.25 > sizes[origin]) return std::nullopt;
  const int r0 = corners[origin][0], c0 = corners[origin][1];
  const int dr = r0 == 0 ? 1 : -1, dc = c0 == 0 ? 1 : -1;
  auto at = [&](int r, int c) { return centers[r * C + c]; };
  // Option A: target x along OpenCV's columns; option B: along its rows.
  for (int option = 0; option < 2; ++option) {
    const int nx = option == 0 ? C : R;  // dots along target x
    if (nx != s.cols) continue;
    const cv::Point2f o = at(r0, c0);
    const cv::Point2f px = option == 0 ? at(r0, c0 + dc) : at(r0 + dr, c0);
    const cv::Point2f py = option == 0 ? at(r0 + dr, c0) : at(r0, c0 + dc);
    const cv::Point2f ex = px - o, ey = py - o;
    // Image y points down, so a right-handed board seen from the front has x cross y < 0.
    if (ex.x * ey.y - ex.y * ey.x >= 0) continue;
    TargetDetection d;
    for (int r = 0; r < R; ++r) {
      for (int c = 0; c < C; ++c) {
        const int ix = option == 0 ? (c - c0) * dc : (r - r0) * dr;
        const int iy = option == 0 ? (r - r0) * dr : (c - c0) * dc;
        d.image_points.emplace_back(at(r, c).x, at(r, c).y);
        d.object_points.emplace_back(ix * s.pitch_mm, iy * s.pitch_mm, 0.0);
      }
    }
    return d;
  }
  return std::nullopt;
}

}  // namespace

std::string gridKindName(GridKind k) {
  switch (k) {
    case GridKind::kChessboard:
      return "chessboard";
    case GridKind::kCircles:
      return "circles";
    case GridKind::kAsymmetricCircles:
      return "acircles";
    case GridKind::kModifiedCircles:
      return "modified";
    case GridKind::kCharuco:
      return "charuco";
  }
  return "?";
}

GridSpec parseGridSpec(const std::string& text, const std::string& source) {
  const auto parts = split(text, ':');
  if (parts.size() < 3 || parts.size() > 5) throwInput(source, "grid '" + text + "': " + kGridForm);
  GridSpec s;
  s.text = text;
  std::string kind = parts[0];
  std::transform(kind.begin(), kind.end(), kind.begin(), [](unsigned char c) { return std::tolower(c); });
  if (kind == "chessboard")
    s.kind = GridKind::kChessboard;
  else if (kind == "circles")
    s.kind = GridKind::kCircles;
  else if (kind == "acircles")
    s.kind = GridKind::kAsymmetricCircles;
  else if (kind == "modified" || kind == "modified_circles")
    s.kind = GridKind::kModifiedCircles;
  else if (kind == "charuco")
    s.kind = GridKind::kCharuco;
  else
    throwInput(source, "grid '" + text + "': unknown kind '" + parts[0] + "'; " + kGridForm);
  const auto dims = split(parts[1], 'x');
  double r, c;
  if (dims.size() != 2 || !toNumber(dims[0], r) || !toNumber(dims[1], c) || r != std::floor(r) || c != std::floor(c) ||
      r < 2 || c < 2 || r > 200 || c > 200)
    throwInput(source, "grid '" + text + "': '" + parts[1] + "' is not ROWSxCOLS with whole numbers 2..200");
  s.rows = static_cast<int>(r);
  s.cols = static_cast<int>(c);
  if (s.kind == GridKind::kCharuco && (s.rows < 3 || s.cols < 3))
    throwInput(source, "grid '" + text + "': a ChArUco board needs at least 3x3 squares");
  if (!toNumber(parts[2], s.pitch_mm) || s.pitch_mm <= 0)
    throwInput(source, "grid '" + text + "': pitch '" + parts[2] + "' is not a positive length in mm");
  if (parts.size() >= 4) {
    if (s.kind != GridKind::kCharuco) throwInput(source, "grid '" + text + "': only charuco takes a marker size");
    if (!toNumber(parts[3], s.marker_mm) || s.marker_mm <= 0 || s.marker_mm >= s.pitch_mm)
      throwInput(source, "grid '" + text + "': marker size '" + parts[3] + "' must be in (0, pitch) mm");
  } else if (s.kind == GridKind::kCharuco) {
    s.marker_mm = 0.75 * s.pitch_mm;
  }
  if (parts.size() == 5) {
    dictionaryId(parts[4], source + ": grid '" + text + "'");
    s.dictionary = parts[4];
  }
  return s;
}

Intrinsics parseIntrinsics(const std::string& text, const std::string& source) {
  Intrinsics k;
  // Inline numbers first.
  const auto parts = split(text, ',');
  std::vector<double> v;
  bool numeric = true;
  for (const auto& p : parts) {
    double x;
    if (!toNumber(p, x)) {
      numeric = false;
      break;
    }
    v.push_back(x);
  }
  if (numeric && !v.empty()) {
    if (v.size() != 4 && v.size() != 8 && v.size() != 9)
      throwInput(source, "intrinsics '" + text + "' have " + std::to_string(v.size()) +
                             " numbers; expected fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]");
    k.fx = v[0], k.fy = v[1], k.cx = v[2], k.cy = v[3];
    for (std::size_t i = 4; i < v.size(); ++i) k.dist[i - 4] = v[i];
  } else {
    const std::string content = readFile(text);  // InputError naming the file when missing
    bool ok = false;
    try {
      // OpenCV's YAML reader wants its %YAML:1.0 directive; add it when absent.
      const std::string yaml = content.rfind("%YAML", 0) == 0 ? content : "%YAML:1.0\n---\n" + content;
      cv::FileStorage fs(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
      cv::FileNode km = fs["camera_matrix"].empty() ? fs["K"] : fs["camera_matrix"];
      cv::FileNode in = fs["intrinsics"];
      if (!km.empty()) {
        cv::Mat K;
        km >> K;
        if (K.rows == 3 && K.cols == 3) {
          K.convertTo(K, CV_64F);
          k.fx = K.at<double>(0, 0), k.fy = K.at<double>(1, 1), k.cx = K.at<double>(0, 2), k.cy = K.at<double>(1, 2);
          ok = true;
        }
        cv::FileNode dn = fs["distortion_coefficients"].empty() ? fs["D"] : fs["distortion_coefficients"];
        if (!dn.empty()) {
          cv::Mat D;
          dn >> D;
          D.convertTo(D, CV_64F);
          for (int i = 0; i < std::min<int>(5, static_cast<int>(D.total())); ++i) k.dist[i] = D.at<double>(i);
        }
      } else if (!in.empty() && !in["fx"].empty()) {
        k.fx = static_cast<double>(in["fx"]);
        k.fy = static_cast<double>(in["fy"]);
        k.cx = static_cast<double>(in["cx"]);
        k.cy = static_cast<double>(in["cy"]);
        ok = true;
      }
    } catch (const cv::Exception& e) {
      throwInput(text, std::string("cannot read the intrinsics YAML (") + e.err + ")");
    }
    if (!ok)
      throwInput(text,
                 "no intrinsics found: expected camera_matrix (and distortion_coefficients) or intrinsics: "
                 "{fx, fy, cx, cy}");
  }
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
    throwInput(source, "intrinsics need positive focal lengths fx, fy (pixels)");
  return k;
}

std::optional<TargetDetection> detectTarget(const cv::Mat& image, const GridSpec& s) {
  if (image.empty()) return std::nullopt;
  const cv::Mat gray = toGray(image);
  TargetDetection d;
  switch (s.kind) {
    case GridKind::kChessboard: {
      std::vector<cv::Point2f> corners;
      const cv::Size pattern(s.cols, s.rows);
      if (!cv::findChessboardCorners(gray, pattern, corners,
                                     cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        return std::nullopt;
      cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
      // A mirrored order (seen as from behind) is relabelled first; then the
      // 180-degree ambiguity is fixed: the square between the first four corners is black.
      if (auto labelled = labelGrid(corners, s.rows, s.cols, [](int r, int c) { return Eigen::Vector3d(c, r, 0); })) {
        std::vector<cv::Point2f> reordered(corners.size());
        for (std::size_t i = 0; i < corners.size(); ++i) {
          const auto& o = labelled->object_points[i];
          reordered[static_cast<int>(o.y()) * s.cols + static_cast<int>(o.x())] = corners[i];
        }
        corners = reordered;
      } else {
        return std::nullopt;
      }
      auto mean4 = [&](int a, int b, int c, int e) { return (corners[a] + corners[b] + corners[c] + corners[e]) / 4; };
      const cv::Point2f first = mean4(0, 1, s.cols, s.cols + 1);
      const cv::Point2f next = mean4(1, 2, s.cols + 1, s.cols + 2);
      auto grey = [&](const cv::Point2f& p) {
        const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, gray.cols - 1);
        const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, gray.rows - 1);
        return static_cast<int>(gray.at<uchar>(y, x));
      };
      if (s.cols >= 3 && grey(first) > grey(next)) std::reverse(corners.begin(), corners.end());
      for (int r = 0; r < s.rows; ++r)
        for (int c = 0; c < s.cols; ++c) {
          const auto& p = corners[r * s.cols + c];
          d.image_points.emplace_back(p.x, p.y);
          d.object_points.emplace_back(c * s.pitch_mm, r * s.pitch_mm, 0.0);
        }
      return d;
    }
    case GridKind::kCircles:
    case GridKind::kModifiedCircles:
    case GridKind::kAsymmetricCircles: {
      const bool asym = s.kind == GridKind::kAsymmetricCircles;
      const int flags = asym ? cv::CALIB_CB_ASYMMETRIC_GRID : cv::CALIB_CB_SYMMETRIC_GRID;
      const cv::Size pattern(s.cols, s.rows);
      const double pitch = s.pitch_mm;
      auto object = [asym, pitch](int r, int c) {
        return asym ? Eigen::Vector3d((2 * c + r % 2) * pitch, r * pitch, 0.0)
                    : Eigen::Vector3d(c * pitch, r * pitch, 0.0);
      };
      // findCirclesGrid occasionally reports success with a scrambled order, so
      // every attempt is checked by the labelling; the next one is tried on failure.
      for (int attempt = 0; attempt < 3; ++attempt) {
        std::vector<cv::Point2f> centers;
        bool found = false;
        try {
          if (attempt == 0)
            found = cv::findCirclesGrid(gray, pattern, centers, flags, dotDetector());
          else if (attempt == 1)
            found = cv::findCirclesGrid(gray, pattern, centers, flags | cv::CALIB_CB_CLUSTERING, dotDetector());
        } catch (const cv::Exception&) {
          found = false;
        }
        if (attempt == 2 && !asym) {
          centers = completeGrid(gray, s.rows, s.cols, dotDetector());
          found = !centers.empty();
        }
        if (!found || centers.size() != static_cast<std::size_t>(s.rows * s.cols)) continue;
        auto labelled = s.kind == GridKind::kModifiedCircles ? orientModifiedGrid(gray, centers, s)
                                                             : labelGrid(centers, s.rows, s.cols, object);
        if (labelled) return labelled;
      }
      return std::nullopt;
    }
    case GridKind::kCharuco: {
      const auto board = charucoBoard(s);
      std::vector<int> ids;
      std::vector<std::vector<cv::Point2f>> marker_corners;
      cv::aruco::detectMarkers(gray, board->dictionary, marker_corners, ids);
      if (ids.size() < 2) return std::nullopt;
      std::vector<cv::Point2f> corners;
      std::vector<int> corner_ids;
      cv::aruco::interpolateCornersCharuco(marker_corners, ids, gray, board, corners, corner_ids);
      if (corners.size() < 6) return std::nullopt;
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const cv::Point3f& o = board->chessboardCorners[corner_ids[i]];
        d.image_points.emplace_back(corners[i].x, corners[i].y);
        d.object_points.emplace_back(o.x, o.y, o.z);
      }
      return d;
    }
  }
  return std::nullopt;
}

cv::Mat cameraMatrix(const Intrinsics& k) { return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1); }
cv::Mat distCoeffs(const Intrinsics& k) {
  return (cv::Mat_<double>(1, 5) << k.dist[0], k.dist[1], k.dist[2], k.dist[3], k.dist[4]);
}

namespace {
void toCv(const TargetDetection& d, std::vector<cv::Point3d>& obj, std::vector<cv::Point2d>& img) {
  for (std::size_t i = 0; i < d.image_points.size(); ++i) {
    obj.emplace_back(d.object_points[i].x(), d.object_points[i].y(), d.object_points[i].z());
    img.emplace_back(d.image_points[i].x(), d.image_points[i].y());
  }
}
}  // namespace

Eigen::Isometry3d solveTargetPose(const TargetDetection& d, const Intrinsics& k) {
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  toCv(d, obj, img);
  cv::Mat rvec, tvec;
  // IPPE is made for planar targets; Levenberg-Marquardt then polishes it.
  cv::solvePnP(obj, img, cameraMatrix(k), distCoeffs(k), rvec, tvec, false, cv::SOLVEPNP_IPPE);
  cv::solvePnP(obj, img, cameraMatrix(k), distCoeffs(k), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = R.at<double>(r, c);
    T.translation()[r] = tvec.at<double>(r);
  }
  return T;
}

Eigen::Vector2d projectPoint(const Intrinsics& k, const Eigen::Vector3d& p) {
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const double r2 = x * x + y * y;
  const double radial = 1 + k.dist[0] * r2 + k.dist[1] * r2 * r2 + k.dist[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * k.dist[2] * x * y + k.dist[3] * (r2 + 2 * x * x);
  const double yd = y * radial + k.dist[2] * (r2 + 2 * y * y) + 2 * k.dist[3] * x * y;
  return {k.fx * xd + k.cx, k.fy * yd + k.cy};
}

double reprojectionRms(const TargetDetection& d, const Intrinsics& k, const Eigen::Isometry3d& camera_T_target) {
  double s = 0;
  for (std::size_t i = 0; i < d.image_points.size(); ++i)
    s += (projectPoint(k, camera_T_target * d.object_points[i]) - d.image_points[i]).squaredNorm();
  return d.image_points.empty() ? 0 : std::sqrt(s / d.image_points.size());
}

Intrinsics calibrateIntrinsics(const std::vector<TargetDetection>& detections, int width, int height, double* rms_px) {
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  for (const auto& d : detections) {
    obj.emplace_back();
    img.emplace_back();
    for (std::size_t i = 0; i < d.image_points.size(); ++i) {
      obj.back().emplace_back(d.object_points[i].x(), d.object_points[i].y(), d.object_points[i].z());
      img.back().emplace_back(d.image_points[i].x(), d.image_points[i].y());
    }
  }
  cv::Mat K, D;
  std::vector<cv::Mat> rvecs, tvecs;
  // k3 is fixed: with a dozen planar views it mostly fits noise.
  const double rms = cv::calibrateCamera(obj, img, cv::Size(width, height), K, D, rvecs, tvecs, cv::CALIB_FIX_K3);
  if (rms_px) *rms_px = rms;
  Intrinsics k;
  k.fx = K.at<double>(0, 0), k.fy = K.at<double>(1, 1), k.cx = K.at<double>(0, 2), k.cy = K.at<double>(1, 2);
  for (int i = 0; i < std::min<int>(5, static_cast<int>(D.total())); ++i) k.dist[i] = D.at<double>(i);
  return k;
}

}  // namespace wb::calib
