#include "tracking/face_features.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gazelab {

namespace {

struct Patch {
  int label = 0;
  cv::Rect box;
  cv::Point2d centroid;
  int area = 0;
  bool border = false;
  int bright = 0, dark = 0;  // pixels lighter than the skin around them, and much darker
};

double median(std::vector<float> v) {
  if (v.empty()) return 0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(m), v.end());
  return v[m];
}

// The iris centre: a darkness-weighted centroid inside a disc of the iris's radius, moved to the
// centroid until it settles. Skin-coloured lids weigh nothing (they are as light as the skin
// around them), sclera nothing (lighter), and the dark corners stay outside the disc.
cv::Point2d irisCentre(const cv::Mat& L, const cv::Mat& skin_light, cv::Point2d c, double radius, int iterations) {
  const int r = static_cast<int>(std::ceil(radius));
  for (int it = 0; it < iterations; ++it) {
    double sw = 0, sx = 0, sy = 0;
    const int cx = static_cast<int>(std::lround(c.x)), cy = static_cast<int>(std::lround(c.y));
    for (int y = std::max(0, cy - r); y <= std::min(L.rows - 1, cy + r); ++y)
      for (int x = std::max(0, cx - r); x <= std::min(L.cols - 1, cx + r); ++x) {
        if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) > radius * radius) continue;
        const double w = std::max(0.0, 0.92 * skin_light.at<float>(y, x) - L.at<float>(y, x));
        sw += w;
        sx += w * x;
        sy += w * y;
      }
    if (sw <= 0) break;
    const cv::Point2d next(sx / sw, sy / sw);
    const double moved = std::hypot(next.x - c.x, next.y - c.y);
    c = next;
    if (moved < 0.01) break;
  }
  return c;
}

}  // namespace

FaceFeatures findFaceFeatures(const cv::Mat& bgr, const cv::Rect& face, const FaceFeatureOptions& o, const ExpectedEyes* expected) {
  FaceFeatures out;
  out.face = face & cv::Rect(0, 0, bgr.cols, bgr.rows);
  const cv::Rect R = out.face;
  if (R.width < 16 || R.height < 16) {
    out.reason = "the face is too small for its eyes to be found (" + std::to_string(R.width) + " px wide)";
    return out;
  }
  cv::Mat lab8, L;
  cv::cvtColor(bgr(R), lab8, cv::COLOR_BGR2Lab);
  cv::extractChannel(lab8, L, 0);
  L.convertTo(L, CV_32F);
  // Chromaticity (each channel's share of the sum, in percent): the shading across a face
  // scales all three channels alike and leaves it unchanged, where CIE a, b would scale with it.
  cv::Mat rgb;
  bgr(R).convertTo(rgb, CV_32FC3);
  std::vector<cv::Mat> ch;
  cv::split(rgb, ch);
  const cv::Mat sum = ch[0] + ch[1] + ch[2] + 1.0;
  for (cv::Mat& c : ch) c = 100.0 * c / sum;

  // The skin's chromaticity: the median of the middle of the face, where features are few; of
  // every other pixel of every other row (a quarter of the pixels tell the median as well, and
  // selecting it is most of this function's time otherwise).
  std::vector<float> med[3];
  for (int y = R.height / 5; y < R.height * 4 / 5; y += 2)
    for (int x = R.width / 5; x < R.width * 4 / 5; x += 2)
      for (int k = 0; k < 3; ++k) med[k].push_back(ch[static_cast<size_t>(k)].at<float>(y, x));
  cv::Mat chroma = cv::Mat::zeros(R.size(), CV_32F), grey = cv::Mat::zeros(R.size(), CV_32F);
  double skin_saturation = 0;
  for (int k = 0; k < 3; ++k) {
    const double m = median(med[k]);
    const cv::Mat d = ch[static_cast<size_t>(k)] - m, g = ch[static_cast<size_t>(k)] - 100.0 / 3;
    chroma += d.mul(d);
    grey += g.mul(g);
    skin_saturation += (m - 100.0 / 3) * (m - 100.0 / 3);
  }
  cv::sqrt(chroma, chroma);
  cv::sqrt(grey, grey);  // distance from neutral grey
  skin_saturation = std::sqrt(skin_saturation);

  // The skin's lightness around each pixel (shading changes it across the face): a Gaussian
  // average over skin-chromaticity pixels only.
  cv::Mat skin = chroma < o.chroma_distance;
  cv::Mat skin_f;
  skin.convertTo(skin_f, CV_32F, 1.0 / 255);
  const double sigma = std::max(1.5, R.width / 10.0);
  cv::Mat num = L.mul(skin_f), den = skin_f, skin_light;
  // A field this smooth is as well averaged at a few pixels per sample: on a large face
  // (the head cameras') the blur runs on an image shrunk to a third of sigma's pixels.
  const int shrink = std::max(1, static_cast<int>(sigma / 3.0));
  if (shrink > 1) {
    const cv::Size small((R.width + shrink - 1) / shrink, (R.height + shrink - 1) / shrink);
    cv::resize(num, num, small, 0, 0, cv::INTER_AREA);
    cv::resize(den, den, small, 0, 0, cv::INTER_AREA);
  }
  cv::GaussianBlur(num, num, cv::Size(), sigma / shrink);
  cv::GaussianBlur(den, den, cv::Size(), sigma / shrink);
  skin_light = num / cv::max(den, 1e-3);
  if (shrink > 1) cv::resize(skin_light, skin_light, R.size(), 0, 0, cv::INTER_LINEAR);

  cv::Mat feature = (chroma >= o.chroma_distance) | (L < o.darker * skin_light);
  // White of the eye: about as light as the skin around it or lighter, and nearer neutral grey
  // than half the skin's own colourfulness.
  auto sclera = [&](int y, int x) {
    return L.at<float>(y, x) > 0.95f * skin_light.at<float>(y, x) && grey.at<float>(y, x) < 0.5 * skin_saturation;
  };
  // Patches are cut apart where they join by a pixel or two only (a brow two pixels above its
  // eye, joined by the chroma a JPEG spreads): the mask thinned by one pixel up and down is
  // labelled, and the labels grown back over the mask by two pixels.
  cv::Mat core_mask, labels;
  cv::erode(feature, core_mask, cv::getStructuringElement(cv::MORPH_RECT, {1, 3}));
  const int n = cv::connectedComponents(core_mask, labels, 8, CV_32S);
  for (int grow = 0; grow < 2; ++grow) {
    const cv::Mat before = labels.clone();
    for (int y = 0; y < R.height; ++y)
      for (int x = 0; x < R.width; ++x) {
        if (before.at<int>(y, x) != 0 || !feature.at<uchar>(y, x)) continue;
        const int nb[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
        for (const auto& d : nb) {
          const int yy = y + d[1], xx = x + d[0];
          if (yy < 0 || xx < 0 || yy >= R.height || xx >= R.width) continue;
          if (const int l = before.at<int>(yy, xx)) {
            labels.at<int>(y, x) = l;
            break;
          }
        }
      }
  }
  std::vector<Patch> patches(static_cast<size_t>(n));
  std::vector<cv::Point2d> sums(static_cast<size_t>(n), cv::Point2d(0, 0));
  std::vector<cv::Point> lo(static_cast<size_t>(n), cv::Point(R.width, R.height)), hi(static_cast<size_t>(n), cv::Point(-1, -1));
  for (int y = 0; y < R.height; ++y)
    for (int x = 0; x < R.width; ++x)
      if (const int l = labels.at<int>(y, x)) {
        const size_t i = static_cast<size_t>(l);
        ++patches[i].area;
        sums[i] += cv::Point2d(x, y);
        lo[i] = cv::Point(std::min(lo[i].x, x), std::min(lo[i].y, y));
        hi[i] = cv::Point(std::max(hi[i].x, x), std::max(hi[i].y, y));
      }
  for (int i = 1; i < n; ++i) {
    Patch& p = patches[static_cast<size_t>(i)];
    p.label = i;
    if (p.area == 0) continue;
    p.box = cv::Rect(lo[static_cast<size_t>(i)], hi[static_cast<size_t>(i)] + cv::Point(1, 1));
    p.centroid = sums[static_cast<size_t>(i)] / p.area;
    p.border = p.box.x == 0 || p.box.y == 0 || p.box.br().x == R.width || p.box.br().y == R.height;
  }
  for (int y = 0; y < R.height; ++y)
    for (int x = 0; x < R.width; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      const float v = L.at<float>(y, x), s = skin_light.at<float>(y, x);
      if (sclera(y, x) || v > 1.04f * s) ++patches[static_cast<size_t>(l)].bright;  // white, or at least lighter than the skin
      if (v < 0.62f * s) ++patches[static_cast<size_t>(l)].dark;
    }

  // Eye candidates: white and dark together, inside the face, in its upper part.
  const double w = R.width;
  std::vector<const Patch*> eyes;
  for (int i = 1; i < n; ++i) {
    const Patch& p = patches[static_cast<size_t>(i)];
    if (p.border || p.area < 4 || p.area > 0.05 * w * w || p.bright < 1 || p.dark < 1) continue;
    if (p.centroid.y > std::min(0.65 * R.height, 0.9 * w)) continue;
    eyes.push_back(&p);
  }
  double best = 0;
  const Patch *e0 = nullptr, *e1 = nullptr;
  for (size_t i = 0; i < eyes.size(); ++i)
    for (size_t j = 0; j < eyes.size(); ++j) {
      const Patch &a = *eyes[i], &b = *eyes[j];
      const double dx = b.centroid.x - a.centroid.x, dy = std::abs(b.centroid.y - a.centroid.y);
      if (dx < 0.25 * w || dx > 0.7 * w || dy > 0.15 * w) continue;
      if (std::max(a.area, b.area) > 4 * std::min(a.area, b.area)) continue;
      const double off_centre = std::abs(0.5 * (a.centroid.x + b.centroid.x) - 0.5 * w) / w;
      const double score = std::min(a.area, b.area) * (1.0 - off_centre) * (1.0 - dy / w);
      if (score > best) {
        best = score;
        e0 = &a;
        e1 = &b;
      }
    }
  const cv::Point2d origin(R.x, R.y);
  const Patch* pair[2] = {e0, e1};
  // A pair far from where the head pose puts both eyes is something else (the brows over lids
  // lowered to look at the table): the eyes are looked for alone.
  if (e0 && expected) {
    const double d0 = cv::norm(e0->centroid + origin - expected->at[0]), d1 = cv::norm(e1->centroid + origin - expected->at[1]);
    if (d0 > expected->tolerance_px && d1 > expected->tolerance_px) e0 = e1 = pair[0] = pair[1] = nullptr;
  }
  if (!e0 && expected) {
    // A lone eye: the candidate nearest to where an eye is expected, if near enough.
    double nearest = expected->tolerance_px;
    for (const Patch* p : eyes)
      for (int k = 0; k < 2; ++k) {
        const double d = cv::norm(p->centroid + origin - expected->at[k]);
        if (d <= nearest) {
          nearest = d;
          pair[k] = p;
          pair[1 - k] = nullptr;
        }
      }
  }
  if (!pair[0] && !pair[1]) {
    out.reason = eyes.empty() ? "no open eye in the face (closed, or turned away)" : "no pair of eyes at one height in the face";
    out.no_open_eye = eyes.empty();
    return out;
  }
  for (int k = 0; k < 2; ++k) {
    if (!pair[k]) continue;
    const Patch& p = *pair[k];
    EyeFeature& e = out.eye[k];
    // The opening is an almond, convex along each row: every pixel between a row's first and
    // last feature pixel belongs to it (sclera as pale as the skin would otherwise leave holes).
    // Its rows are those of its white and a margin for the lids: a brow joined to the patch
    // above (by the chroma a JPEG spreads) has no white and stays out.
    // The white's rows: the band around the row with the most white, as far as rows have
    // white (a stray light pixel at a brow's edge is not part of it).
    std::vector<int> white(static_cast<size_t>(p.box.height), 0);
    for (int y = p.box.y; y < p.box.br().y; ++y)
      for (int x = p.box.x; x < p.box.br().x; ++x)
        if (labels.at<int>(y, x) == p.label && sclera(y, x)) ++white[static_cast<size_t>(y - p.box.y)];
    const int peak = static_cast<int>(std::max_element(white.begin(), white.end()) - white.begin());
    int top = peak, bottom = peak;
    while (top > 0 && white[static_cast<size_t>(top - 1)] > 0) --top;
    while (bottom + 1 < p.box.height && white[static_cast<size_t>(bottom + 1)] > 0) ++bottom;
    top += p.box.y;
    bottom += p.box.y;
    const int margin = std::max(2, static_cast<int>(std::lround(0.3 * p.box.width)));
    top = std::max(p.box.y, top - margin);
    bottom = std::min(p.box.br().y - 1, bottom + margin);
    double lmax = 0, lmin = 255, sx = 0, sy = 0;
    int x0 = p.box.br().x, x1 = -1;
    for (int y = top; y <= bottom; ++y) {
      int first = -1, last = -1;
      for (int x = p.box.x; x < p.box.x + p.box.width; ++x)
        if (labels.at<int>(y, x) == p.label) {
          if (first < 0) first = x;
          last = x;
        }
      for (int x = first; first >= 0 && x <= last; ++x) {
        e.pixels.emplace_back(x + R.x, y + R.y);
        sx += x;
        sy += y;
        lmax = std::max(lmax, static_cast<double>(L.at<float>(y, x)));
        lmin = std::min(lmin, static_cast<double>(L.at<float>(y, x)));
      }
      if (first >= 0) {
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
      }
    }
    if (e.pixels.empty()) continue;
    // The corners: the opening's first and last columns, at the mean row of their pixels.
    double ly = 0, ry = 0;
    int ln = 0, rn = 0;
    for (const cv::Point& q : e.pixels) {
      if (q.x - R.x == x0) {
        ly += q.y;
        ++ln;
      }
      if (q.x - R.x == x1) {
        ry += q.y;
        ++rn;
      }
    }
    e.corners[0] = cv::Point2d(x0 + R.x, ly / ln);
    e.corners[1] = cv::Point2d(x1 + R.x, ry / rn);
    e.box = cv::Rect(x0 + R.x, top + R.y, x1 - x0 + 1, bottom - top + 1);
    e.width = e.box.width;
    e.height = e.box.height;
    e.opening = cv::Point2d(sx / e.pixels.size(), sy / e.pixels.size());
    e.contrast = lmax > 0 ? std::clamp((lmax - lmin) / lmax, 0.0, 1.0) : 0.0;
    e.iris = irisCentre(L, skin_light, e.opening, std::max(1.5, 1.3 * o.iris_to_opening * e.width), o.iris_iterations) + origin;
    e.opening += origin;
    ++out.eyes;
  }

  // Without expectations only a pair is an answer (an eye of it may have come out empty).
  out.found = expected ? out.eyes > 0 : out.eyes == 2;
  if (!out.found) out.reason = "no open eye in the face (closed, or turned away)";
  if (out.eyes < 2) return out;
  // The mouth: the largest feature patch below the eyes and between them.
  const double eye_y = 0.5 * (e0->centroid.y + e1->centroid.y);
  const double span = e1->centroid.x - e0->centroid.x;
  int mouth_area = 0;
  for (int i = 1; i < n; ++i) {
    const Patch& p = patches[static_cast<size_t>(i)];
    if (p.border || p.label == e0->label || p.label == e1->label) continue;
    const double below = p.centroid.y - eye_y;
    if (below < 0.8 * span || below > 2.2 * span) continue;
    if (p.centroid.x < e0->centroid.x || p.centroid.x > e1->centroid.x) continue;
    if (p.area > mouth_area) {
      mouth_area = p.area;
      out.mouth = p.centroid + origin;
      out.has_mouth = true;
    }
  }
  return out;
}

}  // namespace gazelab
