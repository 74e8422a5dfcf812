#include "render/svg.h"

#include <cstdio>

namespace fieldcov::render {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string paint(Rgba c) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c.r, c.g, c.b);
  std::string s = buf;
  return s;
}

std::string opacity(const char* attr, Rgba c) {
  std::string s;
  if (c.a == 255) return s;
  s += ' ';
  s += attr;
  s += "=\"";
  s += num(c.a / 255.0);
  s += '"';
  return s;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string points(const std::vector<Px>& pts) {
  std::string s;
  for (const Px& p : pts) {
    if (!s.empty()) s += ' ';
    s += num(p.x);
    s += ',';
    s += num(p.y);
  }
  return s;
}

}  // namespace

SvgCanvas::SvgCanvas(int width, int height, Font* font)
    : m_width(width), m_height(height), m_font(font) {}

void SvgCanvas::fill_rect(Px a, Px b, Rgba c) {
  m_body += "<rect x=\"" + num(std::min(a.x, b.x)) + "\" y=\"" + num(std::min(a.y, b.y)) +
            "\" width=\"" + num(std::abs(b.x - a.x)) + "\" height=\"" + num(std::abs(b.y - a.y)) +
            "\" fill=\"" + paint(c) + "\"" + opacity("fill-opacity", c) + "/>\n";
}

void SvgCanvas::fill_polygon(const std::vector<Px>& pts, Rgba c) {
  m_body += "<polygon points=\"" + points(pts) + "\" fill=\"" + paint(c) + "\"" +
            opacity("fill-opacity", c) + "/>\n";
}

void SvgCanvas::polyline(const std::vector<Px>& pts, Rgba c, double width, bool closed,
                         double dash) {
  if (pts.size() < 2) return;
  m_body += std::string(closed ? "<polygon" : "<polyline") + " points=\"" + points(pts) +
            "\" fill=\"none\" stroke=\"" + paint(c) + "\"" + opacity("stroke-opacity", c) +
            " stroke-width=\"" + num(width) + "\" stroke-linejoin=\"round\"" +
            (dash > 0 ? " stroke-dasharray=\"" + num(dash) + " " + num(dash * 0.7) + "\"" : "") +
            "/>\n";
}

void SvgCanvas::disc(Px o, double r, Rgba c) {
  m_body += "<circle cx=\"" + num(o.x) + "\" cy=\"" + num(o.y) + "\" r=\"" + num(r) + "\" fill=\"" +
            paint(c) + "\"" + opacity("fill-opacity", c) + "/>\n";
}

void SvgCanvas::text(Px at, const std::string& s, const TextStyle& st) {
  const char* anchor = st.h == HAlign::Left ? "start" : st.h == HAlign::Center ? "middle" : "end";
  const char* base = st.v == VAlign::Top      ? "hanging"
                     : st.v == VAlign::Middle ? "central"
                     : st.v == VAlign::Bottom ? "text-after-edge"
                                              : "alphabetic";
  m_body += "<text x=\"" + num(at.x) + "\" y=\"" + num(at.y) + "\" font-size=\"" +
            num(st.pixel_size) + "\" text-anchor=\"" + anchor + "\" dominant-baseline=\"" + base +
            "\" fill=\"" + paint(st.color) + "\"" +
            (st.vertical ? " transform=\"rotate(-90 " + num(at.x) + " " + num(at.y) + ")\"" : "") +
            ">" + escape(s) + "</text>\n";
}

double SvgCanvas::text_width(const std::string& s, int pixel_size) {
  if (m_font) return m_font->width(s, pixel_size);
  return 0.58 * pixel_size * static_cast<double>(decode_utf8(s).size());
}

std::string SvgCanvas::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "width=\"" +
         std::to_string(m_width) + "\" height=\"" + std::to_string(m_height) + "\" viewBox=\"0 0 " +
         std::to_string(m_width) + " " + std::to_string(m_height) +
         "\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n" + m_body + "</svg>\n";
}

}  // namespace fieldcov::render
