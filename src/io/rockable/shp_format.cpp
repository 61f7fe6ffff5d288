#include "io/rockable/shp_format.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <fstream>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>

#include "geometry/mass_properties.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/text_tokens.hpp"

namespace rdem {
namespace {

const std::vector<std::string> kKeywords = {"name",         "radius",     "preCompDone", "volume",    "I/m",
                                            "obb.extent",   "obb.center", "obb.e1",      "obb.e2",    "obb.e3",
                                            "OBBtreeLevel", "position",   "orientation", "isSurface", "MCnstep",
                                            "fibObbOption", "nv",         "ne",          "nf"};

bool isKeyword(const std::string& t) { return std::find(kKeywords.begin(), kKeywords.end(), t) != kKeywords.end(); }

std::string keywordList() {
  std::string s;
  for (const auto& k : kKeywords) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// Rockable's kwParser treats these as the start of a comment where a keyword is expected.

using Token = TextToken;

/// One block as the file gives it, with the lines needed to point at its parts.
struct Block {
  int line = 0;
  std::map<std::string, int> keyLines;  // each keyword given, and where
  std::string name;
  double radius = 0.0;
  bool preCompDone = false;
  double volume = 0.0;
  Vec3 inertiaPerMass = Vec3::Zero();
  bool isSurface = false;
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 2>> edges;
  std::vector<int> edgeLines;
  std::vector<std::vector<int>> faces;
  std::vector<int> faceLines;
};

class LibraryParser {
  using Vec4 = Eigen::Vector4d;

 public:
  LibraryParser(std::vector<Token> tokens, const std::string& file) : tokens_(std::move(tokens)), file_(file) {}

  std::vector<ShapeLibraryEntry> parse() {
    std::vector<ShapeLibraryEntry> entries;
    std::map<std::string, int> nameLines;
    while (!atEnd()) {
      const Token& t = tokens_[pos_++];
      if (isRockableComment(t.text)) {
        skipRestOfLine(t.line);
        continue;
      }
      if (t.text != "<") fail(t.line, t.text, "expected '<' to open a shape block, got '" + t.text + "'");
      const Block b = parseBlock(t.line);
      const auto [it, fresh] = nameLines.emplace(b.name, b.keyLines.at("name"));
      if (!fresh)
        fail(b.keyLines.at("name"), "name",
             "duplicate shape name '" + b.name + "' (first defined on line " + std::to_string(it->second) + ")");
      entries.push_back(makeEntry(b));
    }
    if (entries.empty()) fail(0, "<", "no shape block ('<' ... '>') in the file");
    return entries;
  }

 private:
  bool atEnd() const { return pos_ >= tokens_.size(); }
  void skipRestOfLine(int line) {
    while (!atEnd() && tokens_[pos_].line == line) ++pos_;
  }
  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    throw InputError(file_, line, key, message);
  }

  // A value is missing when the block ends or the next keyword comes first: that is reported
  // at the key's line, where the user has to add it.
  template <class Describe>
  const Token& value(const Token& key, Describe describe) {
    if (atEnd()) fail(key.line, key.text, "missing value: the file ends where " + describe() + " was expected");
    const Token& t = tokens_[pos_];
    if (t.text == "<" || t.text == ">" || isKeyword(t.text))
      fail(key.line, key.text,
           "missing value: expected " + describe() + ", found '" + t.text + "' on line " + std::to_string(t.line));
    ++pos_;
    return t;
  }

  template <class Describe>
  double number(const Token& key, Describe describe) {
    const Token& t = value(key, describe);
    if (const auto x = parseFiniteNumber(t.text)) return *x;
    fail(t.line, key.text, "expected " + describe() + " (a finite number), got '" + t.text + "'");
  }

  Vec3 vec3(const Token& key) {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = number(key, [] { return std::string("three numbers"); });
    return v;
  }

  template <class Describe>
  long long integer(const Token& key, long long minValue, Describe describe) {
    const Token& t = value(key, describe);
    const auto x = parseInteger(t.text);
    if (!x) fail(t.line, key.text, "expected " + describe() + " (an integer), got '" + t.text + "'");
    if (*x < minValue || *x > INT_MAX)
      fail(t.line, key.text, "expected " + describe() + " >= " + std::to_string(minValue) + ", got " + t.text);
    return *x;
  }

  int count(const Token& key) {
    return static_cast<int>(integer(key, 0, [&] { return "the number of items after '" + key.text + "'"; }));
  }

  Block parseBlock(int openLine) {
    Block b;
    b.line = openLine;
    for (;;) {
      if (atEnd()) fail(openLine, ">", "the block opened on this line is not closed by '>' (end of file)");
      const Token& key = tokens_[pos_++];
      if (key.text == ">") break;
      if (key.text == "<")
        fail(openLine, ">",
             "the block opened on this line is not closed by '>' before the '<' on line " + std::to_string(key.line));
      if (isRockableComment(key.text)) {
        skipRestOfLine(key.line);
        continue;
      }
      if (!isKeyword(key.text)) fail(key.line, key.text, "unknown keyword (known: " + keywordList() + ")");
      const auto [it, fresh] = b.keyLines.emplace(key.text, key.line);
      if (!fresh)
        fail(key.line, key.text, "given twice in one block (first on line " + std::to_string(it->second) + ")");
      readKeyword(key, b);
    }
    checkBlock(b);
    return b;
  }

  void readKeyword(const Token& key, Block& b) {
    const std::string& k = key.text;
    if (k == "name") {
      b.name = value(key, [] { return std::string("the shape's name"); }).text;
    } else if (k == "radius") {
      b.radius = number(key, [] { return std::string("the radius"); });
      if (!(b.radius > 0.0)) fail(key.line, k, "the radius must be > 0, got " + shortestNumber(b.radius));
    } else if (k == "preCompDone") {
      const Token& t = value(key, [] { return std::string("y or n"); });
      if (t.text != "y" && t.text != "n") fail(t.line, k, "expected y or n, got '" + t.text + "'");
      b.preCompDone = t.text == "y";
    } else if (k == "volume") {
      b.volume = number(key, [] { return std::string("the volume"); });
    } else if (k == "I/m") {
      b.inertiaPerMass = vec3(key);
    } else if (k == "position") {
      b.position = vec3(key);
    } else if (k == "orientation") {
      Vec4 q;  // Rockable writes the scalar first: w x y z
      for (int c = 0; c < 4; ++c) q[c] = number(key, [] { return std::string("four numbers w x y z"); });
      if (!(q.norm() > 0.0)) fail(key.line, k, "the quaternion is zero");
      b.orientation = Quat(q[0], q[1], q[2], q[3]).normalized();
    } else if (k == "obb.extent" || k == "obb.center" || k == "obb.e1" || k == "obb.e2" || k == "obb.e3") {
      vec3(key);  // read to validate; the bounds are recomputed from the skeleton
    } else if (k == "OBBtreeLevel" || k == "MCnstep") {
      integer(key, 0, [&] { return "a count after '" + k + "'"; });
    } else if (k == "fibObbOption") {
      integer(key, LLONG_MIN, [] { return std::string("an option number"); });
    } else if (k == "isSurface") {
      b.isSurface = true;
    } else if (k == "nv") {
      const int n = count(key);
      if (n == 0) fail(key.line, k, "a shape needs at least one vertex");
      for (int v = 0; v < n; ++v) {
        Vec3 p;
        for (int c = 0; c < 3; ++c)
          p[c] = number(key, [&] {
            return "coordinate " + std::to_string(c + 1) + " of vertex " + std::to_string(v) + " (of " +
                   std::to_string(n) + ")";
          });
        b.vertices.push_back(p);
      }
    } else if (k == "ne") {
      const int n = count(key);
      for (int e = 0; e < n; ++e) {
        auto describe = [&] {
          return "the two vertex ids of edge " + std::to_string(e) + " (of " + std::to_string(n) + ")";
        };
        if (!atEnd()) b.edgeLines.push_back(tokens_[pos_].line);
        const int from = static_cast<int>(integer(key, 0, describe));
        const int to = static_cast<int>(integer(key, 0, describe));
        b.edges.push_back({from, to});
      }
    } else if (k == "nf") {
      const int n = count(key);
      for (int f = 0; f < n; ++f) {
        if (!atEnd()) b.faceLines.push_back(tokens_[pos_].line);
        const int size = static_cast<int>(integer(key, 0, [&] {
          return "the vertex count of face " + std::to_string(f) + " (of " + std::to_string(n) + ")";
        }));
        if (size < 3)
          fail(b.faceLines.back(), k,
               "face " + std::to_string(f) + " has " + std::to_string(size) + " vertices; a face needs at least 3");
        std::vector<int> loop;
        for (int i = 0; i < size; ++i)
          loop.push_back(static_cast<int>(integer(key, 0, [&] {
            return "vertex id " + std::to_string(i) + " of face " + std::to_string(f) + " (" + std::to_string(size) +
                   " ids)";
          })));
        b.faces.push_back(std::move(loop));
      }
    }
  }

  void checkBlock(const Block& b) const {
    if (!b.keyLines.count("name")) fail(b.line, "name", "the shape block opened on this line has no name");
    if (!b.keyLines.count("radius")) fail(b.line, "radius", "shape '" + b.name + "' has no radius");
    if (!b.keyLines.count("nv")) fail(b.line, "nv", "shape '" + b.name + "' has no vertices");
    const int nv = static_cast<int>(b.vertices.size());
    auto outOfRange = [&](int id) { return id >= nv; };
    for (size_t e = 0; e < b.edges.size(); ++e)
      for (int id : b.edges[e])
        if (outOfRange(id))
          fail(b.edgeLines[e], "ne",
               "edge " + std::to_string(e) + " refers to vertex " + std::to_string(id) + " but the shape has " +
                   std::to_string(nv) + " vertices (ids start at 0)");
    for (size_t f = 0; f < b.faces.size(); ++f)
      for (int id : b.faces[f])
        if (outOfRange(id))
          fail(b.faceLines[f], "nf",
               "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + " but the shape has " +
                   std::to_string(nv) + " vertices (ids start at 0)");
    if (b.preCompDone) {
      // preCompDone y means "trust the mass data": it has to be there and make sense.
      if (!b.keyLines.count("volume")) fail(b.line, "volume", "preCompDone y but shape '" + b.name + "' has no volume");
      if (!b.keyLines.count("I/m")) fail(b.line, "I/m", "preCompDone y but shape '" + b.name + "' has no I/m");
      if (!(b.volume > 0.0))
        fail(b.keyLines.at("volume"), "volume", "the volume must be > 0, got " + shortestNumber(b.volume));
      if (!(b.inertiaPerMass.minCoeff() > 0.0)) fail(b.keyLines.at("I/m"), "I/m", "the three moments must be > 0");
    }
  }

  Shape buildShape(const Block& b) const {
    auto attempt = [&](size_t ne, size_t nf) {
      return Shape::build(b.name, b.radius, b.vertices, {b.edges.begin(), b.edges.begin() + ne},
                          {b.faces.begin(), b.faces.begin() + nf}, b.isSurface);
    };
    try {
      return attempt(b.edges.size(), b.faces.size());
    } catch (const ShapeError& err) {
      // build() names the offending list entry: point at its line.
      const std::string message = std::string(err.what()) + " (block of line " + std::to_string(b.line) + ")";
      const bool known = err.index >= 0;
      if (err.parameter == "edges" && known && static_cast<size_t>(err.index) < b.edgeLines.size())
        fail(b.edgeLines[err.index], "ne", message);
      if (err.parameter == "faces" && known && static_cast<size_t>(err.index) < b.faceLines.size())
        fail(b.faceLines[err.index], "nf", message);
      if (err.parameter == "radius")
        fail(b.keyLines.count("radius") ? b.keyLines.at("radius") : b.line, "radius", message);
      fail(b.keyLines.count("nv") ? b.keyLines.at("nv") : b.line, "nv", message);
    }
  }

  ShapeLibraryEntry makeEntry(const Block& b) const {
    ShapeLibraryEntry entry;
    entry.line = b.line;
    entry.shape = buildShape(b);
    if (b.preCompDone) {
      entry.massPrecomputed = true;
      entry.shape.volume = b.volume;
      entry.shape.inertiaPerMass = b.inertiaPerMass;
      entry.position = b.position;
      entry.orientation = b.orientation;
    } else {
      try {
        const MassProperties mp = moveToPrincipalFrame(entry.shape);
        entry.position = mp.centerOfMass;  // x_original = com + axes * x_principal
        entry.orientation = Quat(mp.principalAxes).normalized();
      } catch (const ShapeError& err) {
        fail(b.line, "preCompDone", std::string("cannot compute the mass properties: ") + err.what());
      }
    }
    return entry;
  }

  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::string file_;
};

void checkWritable(const std::vector<Shape>& shapes, const std::string& file) {
  std::map<std::string, int> seen;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i];
    const bool blank = std::any_of(s.name.begin(), s.name.end(), [](unsigned char c) { return std::isspace(c); });
    if (s.name.empty() || blank || s.name == "<" || s.name == ">" || isKeyword(s.name))
      throw InputError(file, 0, "name",
                       "shape " + std::to_string(i) + " is named '" + s.name +
                           "': a .shp name must be one token, not '<', '>' or a keyword");
    if (!seen.emplace(s.name, static_cast<int>(i)).second)
      throw InputError(file, 0, "name", "two shapes are named '" + s.name + "'");
    if (!(s.volume > 0.0) || !std::isfinite(s.volume) || !(s.inertiaPerMass.minCoeff() > 0.0) ||
        !s.inertiaPerMass.allFinite())
      throw InputError(file, 0, "volume",
                       "shape '" + s.name + "' has no mass data: move it to its principal frame before writing");
  }
}

}  // namespace

std::vector<ShapeLibraryEntry> parseShapeLibraryEntries(std::istream& in, const std::string& fileName) {
  return LibraryParser(tokenizeLines(in), fileName).parse();
}

std::vector<Shape> parseShapeLibrary(std::istream& in, const std::string& fileName) {
  std::vector<Shape> shapes;
  for (auto& entry : parseShapeLibraryEntries(in, fileName)) shapes.push_back(std::move(entry.shape));
  return shapes;
}

std::vector<Shape> readShapeLibrary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the shape library");
  return parseShapeLibrary(in, path);
}

Shape readShapeFromLibrary(const std::string& path, const std::string& name) {
  std::vector<Shape> shapes = readShapeLibrary(path);
  std::string known;
  for (Shape& s : shapes) {
    if (s.name == name) return std::move(s);
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw InputError(path, 0, "name", "no shape named '" + name + "' (the library has: " + known + ")");
}

void writeShapeLibrary(std::ostream& out, const std::vector<Shape>& shapes, const std::string& fileName) {
  checkWritable(shapes, fileName);
  // The first line must not be a block: ExaDEM's reader skips it before looking for '<'.
  // ExaDEM also wants one vertex, edge or face per line, as written below.
  out << "# Shape library written by rdem (Rockable .shp format)\n";
  for (const Shape& s : shapes) {
    // Axis-aligned box of the skeleton in the shape frame, enlarged by the radius.
    Vec3 lo = s.vertices.front(), hi = s.vertices.front();
    for (const Vec3& v : s.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    out << "<\nname " << s.name << "\nradius " << shortestNumber(s.radius) << "\npreCompDone y\nvolume "
        << shortestNumber(s.volume) << "\nI/m " << shortestNumbers(s.inertiaPerMass) << "\nobb.extent "
        << shortestNumbers(0.5 * (hi - lo) + Vec3::Constant(s.radius)) << "\nobb.center "
        << shortestNumbers(0.5 * (lo + hi)) << "\nobb.e1 1 0 0\nobb.e2 0 1 0\nobb.e3 0 0 1\n";
    // Rockable counts a point inside a face set by ray crossing unless isSurface is given,
    // so every face set that is not a closed solid says isSurface.
    if (!s.solid && !s.faces.empty()) out << "isSurface\n";
    out << "nv " << s.vertices.size() << "\n";
    for (const Vec3& v : s.vertices) out << shortestNumbers(v) << "\n";
    out << "ne " << s.edges.size() << "\n";
    for (const auto& e : s.edges) out << e[0] << " " << e[1] << "\n";
    out << "nf " << s.faces.size() << "\n";
    for (const Face& f : s.faces) {
      out << f.loop.size();
      for (int id : f.loop) out << " " << id;
      out << "\n";
    }
    out << ">\n\n";
  }
}

void writeShapeLibrary(const std::string& path, const std::vector<Shape>& shapes) {
  std::ostringstream text;
  writeShapeLibrary(text, shapes, path);  // validate and format before touching the disk
  try {
    writeFileAtomically(path, text.str());
  } catch (const std::runtime_error& e) {
    throw InputError(path, 0, "", e.what());
  }
}

}  // namespace rdem
