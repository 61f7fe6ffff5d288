#include "io/checkpoint.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <type_traits>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"

namespace rdem {
namespace {

constexpr char kMagic[8] = {'R', 'D', 'E', 'M', 'C', 'K', 'P', 'T'};
// Version 2 added the membrane's contact damping and the R' of its forces (its implicit
// half kick); version 1 files still read, with both taken as for no contact damping.
// Version 3 added the wall time of the run so far (the last field); older files read with 0.
// Version 4 writes the boundaries as one list, each as its name and its archived fields
// (boundary/boundary.hpp), and merges the two vertex-boundary contact types into one; older
// files read their walls, then their sphere, into that list.
// Version 5 added the rolling and twisting springs of the contacts (empty without rolling
// resistance) after the boundary contacts; older files read with none.
// Version 6 added the periodic cell's normal-stress control (boundary/periodic_cell.hpp,
// archived after its earlier fields); older files read with none.
// Version 7 added the command's phase (the last field: a compaction's soft-phase record once
// it is stiffened); older files read with none, the first phase.
constexpr std::uint32_t kVersion = 7;
constexpr std::uint32_t kByteOrder = 0x01020304;

std::uint64_t fnv1a(const char* data, size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (size_t k = 0; k < size; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ull;
  }
  return h;
}

class Encoder {
 public:
  template <class T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put(const Vec3& v) {
    put(v.x());
    put(v.y());
    put(v.z());
  }
  void put(const Quat& q) {
    put(q.w());
    put(q.x());
    put(q.y());
    put(q.z());
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  template <class T>
  void put(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    for (const T& v : values) put(v);
  }
  void put(const Contact& c) {
    put(c.i);
    put(c.j);
    put(c.geometry.type);
    put(c.geometry.featureI);
    put(c.geometry.featureJ);
    put(c.geometry.normal);
    put(c.geometry.point);
    put(c.geometry.overlap);
    put(c.tangentialSpring);
    put(c.normalForce);
    put(c.tangentialForce);
  }
  void put(const AngularSprings& a) {
    put(a.rolling);
    put(a.twisting);
    put(a.torque);
  }
  /// Archive interface of boundary/boundary.hpp.
  void operator()(const double& v) { put(v); }
  void operator()(const Vec3& v) { put(v); }
  bool since(int) const { return true; }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Decoder {
 public:
  Decoder(const std::string& bytes, size_t end, std::string file) : bytes_(bytes), end_(end), file_(std::move(file)) {}
  void field(const char* name) { field_ = name; }
  void setVersion(std::uint32_t version) { version_ = version; }
  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  Vec3 getVec3() {
    const double x = get<double>(), y = get<double>(), z = get<double>();
    return {x, y, z};
  }
  Quat getQuat() {
    const double w = get<double>(), x = get<double>(), y = get<double>(), z = get<double>();
    return {w, x, y, z};
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  /// Count of a vector whose items take at least `itemBytes` each (a damaged count fails
  /// here instead of allocating terabytes).
  size_t getCount(size_t itemBytes) {
    const auto n = get<std::uint64_t>();
    if (itemBytes > 0 && n > (end_ - at_) / itemBytes) fail("the file is shorter than its contents say");
    return static_cast<size_t>(n);
  }
  template <class T, class Read>
  std::vector<T> getVector(size_t itemBytes, Read read) {
    std::vector<T> v(getCount(itemBytes));
    for (T& item : v) item = read();
    return v;
  }
  Contact getContact() {
    Contact c;
    c.i = get<int>();
    c.j = get<int>();
    c.geometry.type = get<ContactType>();
    // Versions 1 to 3 had VertexWall (6) and VertexSphere (7): both are VertexBoundary now.
    if (version_ < 4 && static_cast<int>(c.geometry.type) == 7) c.geometry.type = ContactType::VertexBoundary;
    if (static_cast<int>(c.geometry.type) > static_cast<int>(ContactType::VertexBoundary)) fail("unknown contact type");
    c.geometry.featureI = get<int>();
    c.geometry.featureJ = get<int>();
    c.geometry.normal = getVec3();
    c.geometry.point = getVec3();
    c.geometry.overlap = get<double>();
    c.tangentialSpring = getVec3();
    c.normalForce = get<double>();
    c.tangentialForce = getVec3();
    return c;
  }
  /// Archive interface of boundary/boundary.hpp.
  void operator()(double& v) { v = get<double>(); }
  void operator()(Vec3& v) { v = getVec3(); }
  bool since(int version) const { return version_ >= static_cast<std::uint32_t>(version); }
  bool atEnd() const { return at_ == end_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(file_, 0, field_, why + " (not a checkpoint of this rdem, or damaged)");
  }

 private:
  void need(size_t n) {
    if (n > end_ - at_) fail("the file ends early");
  }
  const std::string& bytes_;
  size_t at_ = 0, end_;
  std::string file_, field_ = "header";
  std::uint32_t version_ = kVersion;
};

/// Version 4: a count, then each boundary as its name and its archived fields.
std::vector<Boundary> decodeBoundaries(Decoder& d) {
  std::vector<Boundary> out(d.getCount(1));
  for (Boundary& b : out) {
    const std::string name = d.getString();
    if (!boundaryNamed(name, b)) d.fail("unknown boundary '" + name + "'");
    std::visit([&](auto& boundary) { boundary.archive(d); }, b);
  }
  return out;
}

/// Versions 1 to 3: the walls (point, normal, velocity), then an optional sphere (without its
/// contact damping and R' of the forces before version 2).
std::vector<Boundary> decodeVersion3Boundaries(Decoder& d, std::uint32_t version) {
  std::vector<Boundary> out;
  const size_t walls = d.getCount(72);
  for (size_t k = 0; k < walls; ++k) {
    Wall w;
    w.point = d.getVec3();
    w.normal = d.getVec3();
    w.velocity = d.getVec3();
    out.push_back(w);
  }
  if (d.get<std::uint8_t>()) {
    PressureSphere p;
    p.center = d.getVec3();
    for (double* v : {&p.radius, &p.radialVelocity, &p.mass, &p.pressure, &p.terminalSpeed, &p.outwardForce})
      *v = d.get<double>();
    if (version >= 2) {
      p.contactDamping = d.get<double>();
      p.velocityAtForces = d.get<double>();
    } else {
      p.velocityAtForces = p.radialVelocity;
    }
    out.push_back(p);
  }
  return out;
}

constexpr size_t kContactBytes = 2 * sizeof(int) + 1 + 2 * sizeof(int) + 14 * sizeof(double);

}  // namespace

std::uint64_t checkpointChecksum(const char* data, size_t size) { return fnv1a(data, size); }

std::string checkpointPath(const std::string& directory) {
  return (std::filesystem::path(directory) / "checkpoint.bin").string();
}

std::string encodeCheckpoint(const Checkpoint& c) {
  Encoder e;
  e.bytes().append(kMagic, sizeof kMagic);
  e.put(kVersion);
  e.put(kByteOrder);
  e.put(c.command);
  e.put(c.options);
  const RestartState& s = c.simulation;
  e.put(s.time);
  e.put(s.step);
  e.put(s.timeStep);
  e.put(s.neighborSkin);
  e.put(s.listBuilds);
  const GrainSet& g = s.grains;
  e.put(g.shape);
  e.put(g.mass);
  e.put(g.principalInertia);
  e.put(g.position);
  e.put(g.velocity);
  e.put(g.angularMomentum);
  e.put(g.orientation);
  e.put(g.angularVelocity);
  e.put(g.force);
  e.put(g.torque);
  e.put(s.positionsAtListBuild);
  e.put(s.orientationsAtListBuild);
  e.put<std::uint64_t>(s.boundaries.size());
  for (const Boundary& b : s.boundaries) {
    e.put(std::string(boundaryName(b)));
    Boundary copy = b;
    std::visit([&](auto& boundary) { boundary.archive(e); }, copy);
  }
  e.put(s.grainContacts);
  e.put<std::uint64_t>(s.grainContactGroups.size());
  for (size_t v : s.grainContactGroups) e.put<std::uint64_t>(v);
  e.put(s.boundaryContacts);
  e.put<std::uint64_t>(s.boundaryContactGroups.size());
  for (size_t v : s.boundaryContactGroups) e.put<std::uint64_t>(v);
  e.put(s.grainAngularSprings);
  e.put(s.boundaryAngularSprings);
  e.put<std::uint64_t>(c.stop.samples.size());
  for (const auto& [step, elastic] : c.stop.samples) {
    e.put(step);
    e.put(elastic);
  }
  e.put(c.stop.elasticChange);
  e.put(c.stop.reason);
  e.put(c.wallSeconds);
  e.put(c.phase);
  const std::uint64_t sum = fnv1a(e.bytes().data(), e.bytes().size());
  e.put(sum);
  return std::move(e.bytes());
}

Checkpoint decodeCheckpoint(const std::string& bytes, const std::string& file) {
  if (bytes.size() < sizeof kMagic + 8 + sizeof(std::uint64_t) || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(file, 0, "header", "not an rdem checkpoint (it does not start with RDEMCKPT)");
  const size_t end = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + end, sizeof stored);
  Decoder d(bytes, end, file);
  d.field("header");
  for (size_t k = 0; k < sizeof kMagic; ++k) d.get<char>();
  const auto version = d.get<std::uint32_t>();
  if (d.get<std::uint32_t>() != kByteOrder) d.fail("written on a machine of another byte order");
  if (version < 1 || version > kVersion)
    d.fail("version " + std::to_string(version) + ", this rdem reads versions 1 to " + std::to_string(kVersion));
  if (fnv1a(bytes.data(), end) != stored) d.fail("its checksum does not match its contents");
  d.setVersion(version);

  Checkpoint c;
  d.field("command");
  c.command = d.getString();
  d.field("options");
  c.options = d.getString();
  RestartState& s = c.simulation;
  d.field("clock");
  s.time = d.get<double>();
  s.step = d.get<long>();
  s.timeStep = d.get<double>();
  s.neighborSkin = d.get<double>();
  s.listBuilds = d.get<long>();
  d.field("grains");
  GrainSet& g = s.grains;
  auto vec3 = [&] { return d.getVec3(); };
  auto quat = [&] { return d.getQuat(); };
  g.shape = d.getVector<int>(sizeof(int), [&] { return d.get<int>(); });
  g.mass = d.getVector<double>(sizeof(double), [&] { return d.get<double>(); });
  g.principalInertia = d.getVector<Vec3>(24, vec3);
  g.position = d.getVector<Vec3>(24, vec3);
  g.velocity = d.getVector<Vec3>(24, vec3);
  g.angularMomentum = d.getVector<Vec3>(24, vec3);
  g.orientation = d.getVector<Quat>(32, quat);
  g.angularVelocity = d.getVector<Vec3>(24, vec3);
  g.force = d.getVector<Vec3>(24, vec3);
  g.torque = d.getVector<Vec3>(24, vec3);
  d.field("verlet lists");
  s.positionsAtListBuild = d.getVector<Vec3>(24, vec3);
  s.orientationsAtListBuild = d.getVector<Quat>(32, quat);
  d.field("boundaries");
  s.boundaries = version >= 4 ? decodeBoundaries(d) : decodeVersion3Boundaries(d, version);
  auto offset = [&] { return static_cast<size_t>(d.get<std::uint64_t>()); };
  d.field("grain contacts");
  s.grainContacts = d.getVector<Contact>(kContactBytes, [&] { return d.getContact(); });
  s.grainContactGroups = d.getVector<size_t>(8, offset);
  d.field("boundary contacts");
  s.boundaryContacts = d.getVector<Contact>(kContactBytes, [&] { return d.getContact(); });
  s.boundaryContactGroups = d.getVector<size_t>(8, offset);
  if (version >= 5) {
    d.field("angular springs");
    auto springs = [&] {
      AngularSprings a;
      a.rolling = d.getVec3();
      a.twisting = d.get<double>();
      a.torque = d.getVec3();
      return a;
    };
    s.grainAngularSprings = d.getVector<AngularSprings>(7 * sizeof(double), springs);
    s.boundaryAngularSprings = d.getVector<AngularSprings>(7 * sizeof(double), springs);
  }
  d.field("stop criterion");
  c.stop.samples = d.getVector<std::pair<long, double>>(16, [&] {
    const long step = d.get<long>();
    return std::pair<long, double>(step, d.get<double>());
  });
  c.stop.elasticChange = d.get<double>();
  c.stop.reason = d.getString();
  if (version >= 3) {
    d.field("wall time");
    c.wallSeconds = d.get<double>();
  }
  if (version >= 7) {
    d.field("phase");
    c.phase = d.getString();
  }
  if (!d.atEnd()) d.fail("bytes left over after the last field");
  return c;
}

void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint) {
  const std::string bytes = encodeCheckpoint(checkpoint);
  AtomicFile file(path);
  // Test hook: RDEM_CHECKPOINT_WRITE_PAUSE_MS holds the write half done, so that a test can
  // kill the run in the middle of writing for certain (tests/app/test_resume.cpp).
  static const char* pause = std::getenv("RDEM_CHECKPOINT_WRITE_PAUSE_MS");
  const size_t half = pause ? bytes.size() / 2 : bytes.size();
  file.stream().write(bytes.data(), static_cast<std::streamsize>(half));
  if (pause) {
    file.stream().flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(std::atol(pause)));
    file.stream().write(bytes.data() + half, static_cast<std::streamsize>(bytes.size() - half));
  }
  file.commit();
}

Checkpoint readCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the checkpoint (was the run started with --checkpoint-every?)");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return decodeCheckpoint(bytes.str(), path);
}

}  // namespace rdem
