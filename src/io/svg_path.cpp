// SVG geometry (SVG 1.1 8.3 path data, 9 basic shapes): attributes in, contours in user space
// out. Quadratics are degree-elevated to cubics (exact); arcs are converted by the
// endpoint-to-centre formulas of SVG 1.1 F.6.5 (out-of-range radii scaled up, F.6.6) into cubics
// of at most 90 degrees (error ~3e-4 of the radius); ellipses and rounded corners are four
// quarter-circle cubics (kKappa).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "io/svg_detail.h"

namespace candela::io::svg_detail {

namespace {

constexpr double kKappa = 0.5522847498307936;  // 4/3 (sqrt(2) - 1): quarter circle as a cubic

}  // namespace

// Parses d into b. Returns an empty string, or what went wrong and where (the path keeps what
// came before the error).
std::string parse_path_data(const char* d, PathBuilder& b) {
  Scanner sc = scan(d);
  char cmd = 0;
  Vec2d last_ctrl;  // reflected by S (cubic) and T (quadratic)
  char last_kind = 0;
  while (!sc.done() && !b.over_budget) {
    const char* at = sc.p;
    if (std::isalpha(static_cast<unsigned char>(*sc.p))) {
      cmd = *sc.p++;
      if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", cmd))
        return "unknown command '" + std::string(1, cmd) + "' at offset " + std::to_string(at - d);
      if (cmd == 'Z' || cmd == 'z') {
        b.close();
        last_kind = 'Z';
        sc.skip_sep();
        continue;
      }
    } else if (cmd == 0 || cmd == 'Z' || cmd == 'z') {
      return "expected a command at offset " + std::to_string(at - d);
    }
    if (!b.open && b.contours.empty() && cmd != 'M' && cmd != 'm')
      return "path data must start with M";
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2d o = rel ? b.cur : Vec2d{};
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    const int argc = up == 'M' || up == 'L' || up == 'T' ? 2
                     : up == 'H' || up == 'V'            ? 1
                     : up == 'C'                         ? 6
                     : up == 'S' || up == 'Q'            ? 4
                                                         : 7;
    double a[7];
    for (int i = 0; i < argc; ++i) {
      bool ok;
      if (up == 'A' && (i == 3 || i == 4)) {
        bool f = false;
        ok = sc.flag(f);
        a[i] = f;
      } else
        ok = sc.number(a[i]);
      if (!ok)
        return "bad or missing number for '" + std::string(1, cmd) + "' at offset " +
               std::to_string(sc.p - d);
      sc.skip_sep();
    }
    // The end point of the segment (H and V, with one argument, build theirs below).
    const Vec2d p = argc >= 2 ? Vec2d{o.x + a[argc - 2], o.y + a[argc - 1]} : b.cur;
    const Vec2d reflected =
        (last_kind == up || (up == 'S' && last_kind == 'C') || (up == 'T' && last_kind == 'Q'))
            ? b.cur * 2 - last_ctrl
            : b.cur;
    char kind = up;
    switch (up) {
      case 'M':
        b.move(p);
        cmd = rel ? 'l' : 'L';
        break;
      case 'L':
        b.line(p);
        break;
      case 'H':
        b.line({o.x + a[0], b.cur.y});
        break;
      case 'V':
        b.line({b.cur.x, (rel ? b.cur.y : 0) + a[0]});
        break;
      case 'C': {
        const Vec2d c2{o.x + a[2], o.y + a[3]};
        b.cubic({o.x + a[0], o.y + a[1]}, c2, p);
        last_ctrl = c2;
        break;
      }
      case 'S': {
        const Vec2d c2{o.x + a[0], o.y + a[1]};
        b.cubic(last_kind == 'C' || last_kind == 'S' ? reflected : b.cur, c2, p);
        last_ctrl = c2;
        kind = 'C';
        break;
      }
      case 'Q':
      case 'T': {
        const Vec2d q =
            up == 'Q' ? Vec2d{o.x + a[0], o.y + a[1]} : (last_kind == 'Q' ? reflected : b.cur);
        const Vec2d p0 = b.cur;  // degree elevation: exact
        b.cubic(p0 + (q - p0) * (2.0 / 3), p + (q - p) * (2.0 / 3), p);
        last_ctrl = q;
        kind = 'Q';
        break;
      }
      case 'A':
        b.arc(a[0], a[1], a[2], a[3] != 0, a[4] != 0, p);
        break;
    }
    if (up == 'M' || up == 'L' || up == 'H' || up == 'V' || up == 'A') kind = up;
    last_kind = kind;
  }
  return {};
}

namespace {

void ellipse_contours(PathBuilder& b, double cx, double cy, double rx, double ry) {
  const double kx = rx * kKappa, ky = ry * kKappa;
  b.move({cx + rx, cy});
  b.cubic({cx + rx, cy + ky}, {cx + kx, cy + ry}, {cx, cy + ry});
  b.cubic({cx - kx, cy + ry}, {cx - rx, cy + ky}, {cx - rx, cy});
  b.cubic({cx - rx, cy - ky}, {cx - kx, cy - ry}, {cx, cy - ry});
  b.cubic({cx + kx, cy - ry}, {cx + rx, cy - ky}, {cx + rx, cy});
  b.close();
}

}  // namespace

// Elliptical arc from cur to p (SVG 1.1 F.6.5, out-of-range radii F.6.6).
void PathBuilder::arc(double rx, double ry, double phi_deg, bool large, bool sweep, Vec2d p) {
  const Vec2d p0 = cur;
  rx = std::fabs(rx);
  ry = std::fabs(ry);
  if (p0 == p) return;
  if (rx == 0 || ry == 0 || !std::isfinite(rx) || !std::isfinite(ry)) {
    line(p);
    return;
  }
  const double phi = phi_deg * kPi / 180, c = std::cos(phi), s = std::sin(phi);
  const double hx = (p0.x - p.x) / 2, hy = (p0.y - p.y) / 2;
  const double x1 = c * hx + s * hy, y1 = -s * hx + c * hy;
  const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (large == sweep) k = -k;
  const double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
  const Vec2d centre{c * cx1 - s * cy1 + (p0.x + p.x) / 2, s * cx1 + c * cy1 + (p0.y + p.y) / 2};
  auto angle = [](double ux, double uy, double vx, double vy) {
    return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  };
  const double t1 = angle(1, 0, (x1 - cx1) / rx, (y1 - cy1) / ry);
  double dt = angle((x1 - cx1) / rx, (y1 - cy1) / ry, (-x1 - cx1) / rx, (-y1 - cy1) / ry);
  if (!sweep && dt > 0) dt -= 2 * kPi;
  if (sweep && dt < 0) dt += 2 * kPi;
  if (!std::isfinite(dt) || !std::isfinite(t1)) {
    line(p);
    return;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(dt) / (kPi / 2) - 1e-9)));
  const double step = dt / n, kk = 4.0 / 3.0 * std::tan(step / 4);
  auto point = [&](double t) {
    return Vec2d{centre.x + rx * c * std::cos(t) - ry * s * std::sin(t),
                 centre.y + rx * s * std::cos(t) + ry * c * std::sin(t)};
  };
  auto deriv = [&](double t) {
    return Vec2d{-rx * c * std::sin(t) - ry * s * std::cos(t),
                 -rx * s * std::sin(t) + ry * c * std::cos(t)};
  };
  double t = t1;
  for (int i = 0; i < n; ++i) {
    const double tn = t + step;
    const Vec2d a = point(t), b = i == n - 1 ? p : point(tn);
    cubic(a + deriv(t) * kk, b - deriv(tn) * kk, b);
    t = tn;
  }
}

// Builds the element's contours; returns an error message for unusable attributes.
std::string shape_contours(const pugi::xml_node& n, const std::string& kind, PathBuilder& b) {
  std::string bad;
  auto num = [&](const char* key, double fallback) {
    const auto a = n.attribute(key);
    if (!a) return fallback;
    const auto v = length(a.value());
    if (!v || !std::isfinite(*v)) {
      bad = std::string("bad ") + key + " '" + a.value() + "'";
      return fallback;
    }
    return *v;
  };
  if (kind == "rect") {
    const double x = num("x", 0), y = num("y", 0), w = num("width", 0), h = num("height", 0);
    double rx = num("rx", -1), ry = num("ry", -1);
    if (!bad.empty()) return bad;
    if (w < 0 || h < 0) return "negative width or height";
    if (w == 0 || h == 0) return {};  // disables rendering (SVG 1.1 9.2)
    if (rx < 0) rx = ry;
    if (ry < 0) ry = rx;
    rx = std::clamp(rx, 0.0, w / 2);
    ry = std::clamp(ry, 0.0, h / 2);
    if (rx == 0 || ry == 0) {
      b.move({x, y});
      b.line({x + w, y});
      b.line({x + w, y + h});
      b.line({x, y + h});
      b.close();
      return {};
    }
    const double kx = rx * kKappa, ky = ry * kKappa;
    b.move({x + rx, y});
    b.line({x + w - rx, y});
    b.cubic({x + w - rx + kx, y}, {x + w, y + ry - ky}, {x + w, y + ry});
    b.line({x + w, y + h - ry});
    b.cubic({x + w, y + h - ry + ky}, {x + w - rx + kx, y + h}, {x + w - rx, y + h});
    b.line({x + rx, y + h});
    b.cubic({x + rx - kx, y + h}, {x, y + h - ry + ky}, {x, y + h - ry});
    b.line({x, y + ry});
    b.cubic({x, y + ry - ky}, {x + rx - kx, y}, {x + rx, y});
    b.close();
  } else if (kind == "circle" || kind == "ellipse") {
    const double cx = num("cx", 0), cy = num("cy", 0);
    const double rx = kind == "circle" ? num("r", 0) : num("rx", 0);
    const double ry = kind == "circle" ? rx : num("ry", 0);
    if (!bad.empty()) return bad;
    if (rx < 0 || ry < 0) return "negative radius";
    if (rx > 0 && ry > 0) ellipse_contours(b, cx, cy, rx, ry);
  } else if (kind == "line") {
    const double x1 = num("x1", 0), y1 = num("y1", 0), x2 = num("x2", 0), y2 = num("y2", 0);
    if (!bad.empty()) return bad;
    b.move({x1, y1});
    b.line({x2, y2});
  } else if (kind == "polyline" || kind == "polygon") {
    Scanner sc = scan(n.attribute("points").value());
    double x, y;
    bool first = true;
    while (!sc.done()) {
      if (!sc.number(x))
        return "bad number in points at offset " +
               std::to_string(sc.p - n.attribute("points").value());
      sc.skip_sep();
      if (!sc.number(y)) return "odd number of coordinates in points";
      sc.skip_sep();
      if (first)
        b.move({x, y});
      else
        b.line({x, y});
      first = false;
    }
    if (kind == "polygon" && !first) b.close();
  } else if (kind == "path") {
    if (std::string e = parse_path_data(n.attribute("d").value(), b); !e.empty())
      return "path data: " + e;
  }
  return {};
}

}  // namespace candela::io::svg_detail
