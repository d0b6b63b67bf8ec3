// Reading back the SVGs the figure writer makes (QSvgGenerator's subset): every text and every
// drawn shape with its points in the document's coordinates (the <g> transforms applied), so
// that tests can check tick labels and where the data were drawn. Qt Core only.
#pragma once
#include <QRegularExpression>
#include <QString>
#include <QXmlStreamReader>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace svgtest {

struct Point {
  double x = 0, y = 0;
};
struct Shape {
  std::string element;  // polyline, polygon, path, rect, ellipse, circle
  std::string stroke, fill;  // as inherited from the enclosing groups ("" when none said)
  std::vector<Point> points;  // polyline/polygon vertices, path end points, rect corners, ellipse centre
};
struct Text {
  std::string text;
  Point at;
};
struct Svg {
  std::string error;  // the XML parser's, "" when the document is well formed
  std::string root;   // the document element's name
  int images = 0;     // embedded raster images
  std::vector<Text> texts;
  std::vector<Shape> shapes;
  // Whether some shape has an edge from a to b (either way) within tol: QtCharts draws a line
  // series as one polyline per segment, a QPainter polyline is one element.
  template <class P>
  bool hasEdge(P a, P b, double tol = 0.05) const {
    const auto near = [tol](const Point& p, const P& q) { return std::abs(p.x - q.x()) < tol && std::abs(p.y - q.y()) < tol; };
    for (const auto& s : shapes)
      for (std::size_t i = 0; i + 1 < s.points.size(); ++i)
        if ((near(s.points[i], a) && near(s.points[i + 1], b)) || (near(s.points[i], b) && near(s.points[i + 1], a)))
          return true;
    return false;
  }
  bool hasText(const std::string& t) const {
    for (const auto& x : texts)
      if (x.text == t) return true;
    return false;
  }
};

namespace detail {
using Matrix = std::array<double, 6>;  // SVG matrix(a, b, c, d, e, f)
inline Matrix multiply(const Matrix& m, const Matrix& n) {  // m then n inside it: m * n
  return {m[0] * n[0] + m[2] * n[1], m[1] * n[0] + m[3] * n[1], m[0] * n[2] + m[2] * n[3],
          m[1] * n[2] + m[3] * n[3], m[0] * n[4] + m[2] * n[5] + m[4], m[1] * n[4] + m[3] * n[5] + m[5]};
}
inline Point apply(const Matrix& m, double x, double y) { return {m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]}; }
inline std::vector<double> numbers(const QString& s) {
  static const QRegularExpression num("[-+]?(?:\\d+\\.?\\d*|\\.\\d+)(?:[eE][-+]?\\d+)?");
  std::vector<double> out;
  for (auto it = num.globalMatch(s); it.hasNext();) out.push_back(it.next().captured().toDouble());
  return out;
}
inline Matrix transformOf(const QString& t) {
  Matrix m{1, 0, 0, 1, 0, 0};
  if (t.startsWith("matrix(")) {
    const auto v = numbers(t);
    if (v.size() == 6) m = {v[0], v[1], v[2], v[3], v[4], v[5]};
  } else if (t.startsWith("translate(")) {
    const auto v = numbers(t);
    if (!v.empty()) m[4] = v[0], m[5] = v.size() > 1 ? v[1] : 0;
  }
  return m;
}
// The end point of each command of a path's d (M, L, C, Q, Z: absolute, as QSvgGenerator writes).
inline std::vector<std::pair<double, double>> pathPoints(const QString& d) {
  std::vector<std::pair<double, double>> out;
  static const QRegularExpression cmd("([MLCQ])([^MLCQZz]*)");
  for (auto it = cmd.globalMatch(d); it.hasNext();) {
    const auto m = it.next();
    const auto v = numbers(m.captured(2));
    if (v.size() >= 2) out.emplace_back(v[v.size() - 2], v[v.size() - 1]);
  }
  return out;
}
}  // namespace detail

inline Svg readSvg(const std::string& bytes) {
  using namespace detail;
  Svg out;
  QXmlStreamReader xml(QByteArray::fromStdString(bytes));
  struct Frame {
    Matrix m;
    std::string stroke, fill;
  };
  std::vector<Frame> stack{{{1, 0, 0, 1, 0, 0}, "", ""}};
  while (!xml.atEnd()) {
    const auto tok = xml.readNext();
    if (tok == QXmlStreamReader::EndElement) {
      stack.pop_back();
      continue;
    }
    if (tok != QXmlStreamReader::StartElement) continue;
    const auto a = xml.attributes();
    const std::string name = xml.name().toString().toStdString();
    if (out.root.empty()) out.root = name;
    Frame f = stack.back();
    if (a.hasAttribute("transform")) f.m = multiply(f.m, transformOf(a.value("transform").toString()));
    if (a.hasAttribute("stroke")) f.stroke = a.value("stroke").toString().toStdString();
    if (a.hasAttribute("fill")) f.fill = a.value("fill").toString().toStdString();
    stack.push_back(f);
    const auto num = [&](const char* k) { return a.value(k).toDouble(); };
    Shape s{name, f.stroke, f.fill, {}};
    if (name == "polyline" || name == "polygon") {
      const auto v = numbers(a.value("points").toString());
      for (std::size_t i = 0; i + 1 < v.size(); i += 2) s.points.push_back(apply(f.m, v[i], v[i + 1]));
    } else if (name == "path") {
      for (const auto& [x, y] : pathPoints(a.value("d").toString())) s.points.push_back(apply(f.m, x, y));
    } else if (name == "rect") {
      const double x = num("x"), y = num("y"), w = num("width"), h = num("height");
      s.points = {apply(f.m, x, y), apply(f.m, x + w, y), apply(f.m, x + w, y + h), apply(f.m, x, y + h)};
    } else if (name == "ellipse" || name == "circle") {
      s.points = {apply(f.m, num("cx"), num("cy"))};
    } else if (name == "image") {
      ++out.images;
      continue;
    } else if (name == "text") {
      const Point at = apply(f.m, num("x"), num("y"));
      const QString t = xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
      stack.pop_back();  // readElementText consumed the end element
      out.texts.push_back({t.toStdString(), at});
      continue;
    } else {
      continue;
    }
    out.shapes.push_back(s);
  }
  if (xml.hasError())
    out.error = "line " + std::to_string(xml.lineNumber()) + ": " + xml.errorString().toStdString();
  return out;
}

}  // namespace svgtest
