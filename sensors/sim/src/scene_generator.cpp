#include "sfc/sim/scene_generator.hpp"

#include "counter_random.hpp"
#include "sfc/sim/part_geometry.hpp"

#include <sfc/range/yaml_reader.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace sfc::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<const char*, 5> kShapeNames = {"box", "pipe", "flat_package", "ball", "brick"};
constexpr std::array<const char*, 5> kSizeNames = {"xs", "s", "m", "l", "xl"};
constexpr std::array<double, 5> kSizeLitres = {0.1, 0.25, 0.5, 1.0, 2.0};
constexpr std::array<const char*, 4> kZoneNames = {"floor", "exhaust", "rail", "wheel_arch"};

// Purposes of the random streams: each is keyed separately so that adding an object or removing
// a part leaves the parking and the passes of a seed as they were.
enum Stream : std::uint64_t { kParking = 1, kPasses = 2, kObjectKind = 3, kPlacement = 4 };

constexpr int kPlacementAttempts = 600;
constexpr int kTriesPerObject = 100;
// An object is fixed kTouchGap from what holds it and must keep kClearance from every part, the
// holder included: it touches within a few tenths of a range bin, and never intersects.
constexpr double kTouchGap = 0.004;   // m
constexpr double kClearance = 0.002;  // m
// An object's underside is at most this fraction of range_far above the sensor (0.55 m for the
// shipped scanner): near the window's end, so that a pass a little to the side still reaches it.
constexpr double kReach = 0.92;
// A rail offers a place under it only with room for an object between it and the range window.
constexpr double kRoomUnder = 0.03;  // m

class Draw {
 public:
  Draw(std::uint64_t seed, Stream stream, std::uint64_t index) : random_(seed, stream, index, 0) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * random_.uniform(); }
  double symmetric(double half) { return uniform(-half, half); }
  std::size_t index(std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(random_.uniform() * double(n))); }

 private:
  detail::CounterRandom random_;
};

template <std::size_t N>
std::vector<std::string> names_of(const std::array<const char*, N>& names) {
  return {names.begin(), names.end()};
}

template <class E, std::size_t N>
std::optional<E> parse_name(const std::array<const char*, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (name == names[i]) return static_cast<E>(i);
  return std::nullopt;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_option(bool ok, const char* name, double value, const std::string& constraint) {
  if (!ok)
    throw std::invalid_argument(std::string(name) + " = " + number(value) + ". Violated constraint: " + constraint);
}

void validate(const GeneratorOptions& o) {
  check_option(o.lateral_offset >= 0 && o.lateral_offset <= 2, "lateral_offset", o.lateral_offset,
               "0 <= lateral_offset <= 2");
  check_option(o.heading_deg >= 0 && o.heading_deg <= 30, "heading_deg", o.heading_deg, "0 <= heading_deg <= 30");
  check_option(o.speed_min > 0, "speed_min", o.speed_min, "speed_min > 0");
  check_option(o.speed_max >= o.speed_min && o.speed_max <= 100, "speed_max", o.speed_max,
               "speed_min <= speed_max <= 100");
  check_option(o.parking_offset >= 0 && o.parking_offset <= 5, "parking_offset", o.parking_offset,
               "0 <= parking_offset <= 5");
  check_option(o.parking_yaw_deg >= 0 && o.parking_yaw_deg <= 180, "parking_yaw_deg", o.parking_yaw_deg,
               "0 <= parking_yaw_deg <= 180");
  check_option(o.coverage_margin >= 0 && o.coverage_margin <= 10, "coverage_margin", o.coverage_margin,
               "0 <= coverage_margin <= 10");
}

bool is_exhaust(PartClass c) {
  return c == PartClass::pipe || c == PartClass::bent_pipe || c == PartClass::can || c == PartClass::muffler;
}
bool is_floor(const Part& p) {
  return p.kind == Part::Kind::plane && p.part_class == PartClass::sheet && std::abs(p.plane.normal.z()) > 0.95 &&
         p.plane.size.prod() >= 0.2;
}
bool is_wall(const Part& p) {
  return p.kind == Part::Kind::plane && p.part_class == PartClass::sheet && std::abs(p.plane.normal.z()) < 0.2;
}

// The scanner reaches a surface at height h above the sensor at some angle of the fan.
double reach(const Scene& scene) { return scene.scanner.range_far; }

std::vector<std::size_t> zone_parts(const Scene& scene, ObjectZone zone) {
  std::vector<std::size_t> out;
  const double sensor = scene.trajectory.sensor_height;
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& p = scene.parts[i];
    bool ok = false;
    switch (zone) {
      case ObjectZone::floor: ok = is_floor(p) && p.plane.center.z() - sensor <= reach(scene); break;
      case ObjectZone::exhaust: ok = is_exhaust(p.part_class) && p.kind == Part::Kind::superquadric; break;
      case ObjectZone::rail:
        if (p.part_class == PartClass::rail && p.kind == Part::Kind::superquadric) {
          const double under = part_bounds(p).lo.z() - sensor;
          ok = under <= kReach * reach(scene) && under - scene.scanner.range_near - 0.02 >= kRoomUnder;
        }
        break;
      case ObjectZone::wheel_arch: ok = is_wall(p); break;
    }
    if (ok) out.push_back(i);
  }
  return out;
}

// The object's shape at the origin, yawed, with the volume of its size class.
superquadric::Parameters object_shape(ObjectShape shape, double volume_m3, double yaw, Draw& draw) {
  superquadric::Parameters p;
  auto jitter = [&] { return draw.uniform(0.85, 1.15); };
  switch (shape) {
    case ObjectShape::box:
      p.size = {1.0 * jitter(), 0.7 * jitter(), 0.5 * jitter()};
      p.epsilon1 = p.epsilon2 = 0.2;
      break;
    case ObjectShape::flat_package:
      p.size = {1.0 * jitter(), 0.7 * jitter(), 0.2 * jitter()};
      p.epsilon1 = 0.15;
      p.epsilon2 = 0.25;
      break;
    case ObjectShape::ball:
      p.size = {1, 1, 1};
      p.epsilon1 = p.epsilon2 = 1;
      break;
    case ObjectShape::brick:  // 215 x 102.5 x 65 mm in proportion
      p.size = {1.0, 102.5 / 215, 65.0 / 215};
      p.epsilon1 = p.epsilon2 = 0.1;
      break;
    case ObjectShape::pipe:  // lying down: the axis (canonical z) horizontal
      p.size = {1.0, 1.0, 3.5 * jitter()};
      p.epsilon1 = 0.15;
      p.epsilon2 = 1;
      break;
  }
  p.size *= std::cbrt(volume_m3 / superquadric_volume(p));
  p.rotation = {yaw, shape == ObjectShape::pipe ? std::numbers::pi / 2 : 0.0, 0.0};
  return p;
}

struct Pass {
  Eigen::Vector2d start, forward;
};

std::vector<Pass> pass_lines(const Trajectory& t) {
  std::vector<Pass> out;
  const Eigen::Vector2d left(-std::sin(t.heading_deg * kDeg), std::cos(t.heading_deg * kDeg));
  for (const PassPlan& p : t.passes) {
    const double h = (t.heading_deg + p.heading_deg) * kDeg;
    out.push_back({t.start + p.lateral_offset * left, {std::cos(h), std::sin(h)}});
  }
  return out;
}

// Why tries were rejected, for the message when none succeeds.
struct Rejections {
  int no_anchor = 0, out_of_window = 0, touches = 0, hidden = 0, unseen = 0;
  std::string describe() const {
    return std::to_string(touches) + " touched a part, " + std::to_string(out_of_window) +
           " fell outside the range window, " + std::to_string(hidden) + " were hidden from below, " +
           std::to_string(unseen) + " were outside every pass's view, " + std::to_string(no_anchor) +
           " found nothing to be fixed to";
  }
};

class Placer {
 public:
  Placer(const Scene& scene, const Eigen::Isometry3d& parking, const Eigen::Vector2d& centre)
      : scene_(scene), boxes_(part_bounds(scene.parts)), parking_(parking), centre_(centre),
        passes_(pass_lines(scene.trajectory)) {}

  // A placed object in the nominal vehicle frame, or nothing if this draw breaks a rule.
  std::optional<superquadric::Parameters> try_place(ObjectZone zone, std::size_t anchor,
                                                    superquadric::Parameters object, Draw& draw) const {
    const Part& a = scene_.parts[anchor];
    const Box local = box_at(object, Eigen::Vector3d::Zero());
    const Eigen::Vector3d half = local.hi;  // the box is symmetric about the object's centre
    const double sensor = scene_.trajectory.sensor_height;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    switch (zone) {
      case ObjectZone::floor: {
        const Plane& pl = a.plane;
        const Eigen::Vector3d v = pl.normal.cross(pl.axis);
        const double r = std::max(half.x(), half.y());
        if (pl.size.x() / 2 <= r || pl.size.y() / 2 <= r) return reject(rejections_.no_anchor);
        const Eigen::Vector3d p = pl.center + draw.symmetric(pl.size.x() / 2 - r) * pl.axis +
                                  draw.symmetric(pl.size.y() / 2 - r) * v;
        const auto above = surface_above(scene_.parts, boxes_, p.x(), p.y(), sensor + 0.01, 3.0);
        if (!above || above->part != anchor) return reject(rejections_.no_anchor);
        c = {p.x(), p.y(), above->z - kTouchGap - half.z()};
        break;
      }
      case ObjectZone::exhaust: {
        const superquadric::Parameters& sq = a.superquadric;
        const double t = draw.symmetric(0.8 * sq.size.z());
        const Eigen::Vector3d on = superquadric::from_canonical(sq, {0, 0, t});
        const Eigen::Vector3d tangent = superquadric::from_canonical(sq, {0, 0, t + 1e-3}) -
                                        superquadric::from_canonical(sq, {0, 0, t - 1e-3});
        Eigen::Vector3d lateral = Eigen::Vector3d::UnitZ().cross(tangent);
        if (lateral.norm() < 1e-6) return reject(rejections_.no_anchor);
        lateral.normalize();
        if (draw.uniform(0, 1) < 0.5) lateral = -lateral;
        const double width = std::max(sq.size.x(), sq.size.y()) * (1 + std::max(std::abs(sq.taper_x), std::abs(sq.taper_y)));
        const double extent = std::abs(lateral.x()) * half.x() + std::abs(lateral.y()) * half.y();
        const Eigen::Vector3d p = on + (width + draw.uniform(0.01, 0.04) + extent) * lateral;
        c = {p.x(), p.y(), on.z()};  // strapped to the pipe at its height ...
        const auto above = surface_above(scene_.parts, boxes_, p.x(), p.y(), sensor + 0.01, 3.0);
        if (above && above->z - on.z() < 0.2 && above->z - 2 * half.z() - kTouchGap - sensor >= scene_.scanner.range_near + 0.02)
          c.z() = above->z - kTouchGap - half.z();  // ... or fixed to what is above it, when that is close
        break;
      }
      case ObjectZone::rail: {
        const superquadric::Parameters& sq = a.superquadric;
        int axis = 0;
        sq.size.maxCoeff(&axis);
        Eigen::Vector3d canonical = Eigen::Vector3d::Zero();
        canonical[axis] = draw.symmetric(0.85 * sq.size[axis]);
        const Eigen::Vector3d on = superquadric::from_canonical(sq, canonical);
        const auto above = surface_above(scene_.parts, boxes_, on.x(), on.y(), sensor + 0.01, 3.0);
        if (!above || above->part != anchor) return reject(rejections_.no_anchor);
        c = {on.x(), on.y(), above->z - kTouchGap - half.z()};
        break;
      }
      case ObjectZone::wheel_arch: {
        const Plane& pl = a.plane;
        Eigen::Vector3d inboard = pl.normal;
        const Eigen::Vector3d to_centre(centre_.x() - pl.center.x(), centre_.y() - pl.center.y(), 0);
        if (inboard.dot(to_centre) < 0) inboard = -inboard;
        const Eigen::Vector3d v = pl.normal.cross(pl.axis);
        auto extent = [&](const Eigen::Vector3d& d) { return d.cwiseAbs().dot(half); };
        const double along = pl.size.x() / 2 - extent(pl.axis);
        if (along <= 0) return reject(rejections_.no_anchor);
        const double bottom = pl.center.z() - pl.size.y() / 2 * std::abs(v.z());
        const Eigen::Vector3d p = pl.center + draw.symmetric(along) * pl.axis +
                                  (kTouchGap + extent(inboard)) * inboard;
        c = {p.x(), p.y(), bottom + half.z() + draw.uniform(0, 0.08)};
        break;
      }
    }
    object.translation = c;
    if (!acceptable(object, box_at(object, Eigen::Vector3d::Zero()).hi)) return std::nullopt;
    return object;
  }

  const Rejections& rejections() const { return rejections_; }

 private:
  static Box box_at(superquadric::Parameters p, const Eigen::Vector3d& at) {
    p.translation = at;
    Part part;
    part.superquadric = p;
    return part_bounds(part);
  }

  std::nullopt_t reject(int& counter) const {
    ++counter;
    return std::nullopt;
  }

  bool acceptable(const superquadric::Parameters& object, const Eigen::Vector3d& half) const {
    Part part;
    part.superquadric = object;
    const Box box = part_bounds(part);
    const double sensor = scene_.trajectory.sensor_height;
    const double height = box.lo.z() - sensor;
    // Within the scanner's range window from below, with room to be seen at an angle too.
    if (height < scene_.scanner.range_near + 0.02 || height > kReach * scene_.scanner.range_far)
      return rejected(rejections_.out_of_window);
    for (std::size_t i = 0; i < scene_.parts.size(); ++i)
      if (boxes_[i].overlaps(box, kClearance) && parts_overlap(part, scene_.parts[i], kClearance))
        return rejected(rejections_.touches);
    // Nothing between the road and the object: its centre and most of its footprint.
    int clear = 0;
    bool centre_clear = false;
    const std::array<Eigen::Vector2d, 5> probes = {Eigen::Vector2d(0, 0), {0.5, 0}, {-0.5, 0}, {0, 0.5}, {0, -0.5}};
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const double x = object.translation.x() + probes[k].x() * half.x();
      const double y = object.translation.y() + probes[k].y() * half.y();
      if (!surface_above(scene_.parts, boxes_, x, y, sensor, box.lo.z() - 1e-3)) {
        ++clear;
        if (k == 0) centre_clear = true;
      }
    }
    if (!centre_clear || clear < 4) return rejected(rejections_.hidden);
    // Inside some pass's fan once the vehicle is parked (the passes stay in the world's lane).
    const Eigen::Vector3d world = parking_ * object.translation;
    const double half_fan = std::tan(scene_.scanner.field_of_view_deg * kDeg / 2);
    for (const Pass& pass : passes_) {
      const Eigen::Vector2d d = world.head<2>() - pass.start;
      const double lateral = std::abs(d.x() * pass.forward.y() - d.y() * pass.forward.x());
      if (lateral <= 0.8 * half_fan * height && std::hypot(lateral, height) <= 0.95 * scene_.scanner.range_far)
        return true;
    }
    return rejected(rejections_.unseen);
  }

  bool rejected(int& counter) const {
    ++counter;
    return false;
  }

  const Scene& scene_;
  std::vector<Box> boxes_;
  Eigen::Isometry3d parking_;
  Eigen::Vector2d centre_;
  std::vector<Pass> passes_;
  mutable Rejections rejections_;
};

// Lengthens (never shortens) the passes so they run `margin` beyond every parked part.
void cover(Scene& scene, double margin) {
  Trajectory& t = scene.trajectory;
  const Eigen::Vector2d forward(std::cos(t.heading_deg * kDeg), std::sin(t.heading_deg * kDeg));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Box& b : part_bounds(scene.parts))
    for (double x : {b.lo.x(), b.hi.x()})
      for (double y : {b.lo.y(), b.hi.y()}) {
        const double s = (Eigen::Vector2d(x, y) - t.start).dot(forward);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
  double steepest = 0;
  for (const PassPlan& p : t.passes) steepest = std::max(steepest, std::abs(p.heading_deg));
  const double shrink = std::cos(std::min(steepest, 80.0) * kDeg);  // a turned pass gains less along the lane
  if (lo - margin < 0) {
    const double shift = (margin - lo) / shrink;
    t.start -= shift * forward;
    t.length += shift;
    hi += shift;
    for (Bump& b : t.bumps) b.at += shift;  // the bumps stay where they are on the road
  }
  t.length = std::max(t.length, (hi + margin) / shrink);
}

}  // namespace

const char* to_string(ObjectShape shape) { return kShapeNames.at(static_cast<std::size_t>(shape)); }
const char* to_string(ObjectSize size) { return kSizeNames.at(static_cast<std::size_t>(size)); }
const char* to_string(ObjectZone zone) { return kZoneNames.at(static_cast<std::size_t>(zone)); }
std::optional<ObjectShape> object_shape_from_string(std::string_view name) { return parse_name<ObjectShape>(kShapeNames, name); }
std::optional<ObjectSize> object_size_from_string(std::string_view name) { return parse_name<ObjectSize>(kSizeNames, name); }
std::optional<ObjectZone> object_zone_from_string(std::string_view name) { return parse_name<ObjectZone>(kZoneNames, name); }
const std::vector<std::string>& object_shape_names() {
  static const auto names = names_of(kShapeNames);
  return names;
}
const std::vector<std::string>& object_size_names() {
  static const auto names = names_of(kSizeNames);
  return names;
}
const std::vector<std::string>& object_zone_names() {
  static const auto names = names_of(kZoneNames);
  return names;
}
double volume_litres(ObjectSize size) { return kSizeLitres.at(static_cast<std::size_t>(size)); }

std::vector<ObjectZone> object_zones(const Scene& vehicle) {
  std::vector<ObjectZone> out;
  for (std::size_t z = 0; z < kZoneNames.size(); ++z)
    if (!zone_parts(vehicle, static_cast<ObjectZone>(z)).empty()) out.push_back(static_cast<ObjectZone>(z));
  return out;
}

Eigen::Isometry3d parking_transform(const GeneratedRecord& r) {
  const Eigen::Vector3d about(r.parking_about.x(), r.parking_about.y(), 0);
  const Eigen::Vector3d offset(r.parking_offset.x(), r.parking_offset.y(), 0);
  return Eigen::Translation3d(about + offset) * Eigen::AngleAxisd(r.parking_yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::Translation3d(-about);
}

Scene random_scene(const Scene& vehicle, std::string_view kind, std::uint64_t seed, const GeneratorOptions& options) {
  validate(options);
  if (vehicle.generated)
    throw std::invalid_argument("scene '" + vehicle.name + "' was itself generated (seed " +
                                std::to_string(vehicle.generated->seed) + "); start from the vehicle's own scene");
  Scene scene = vehicle;
  scene.name = vehicle.name + "-seed-" + std::to_string(seed);
  GeneratedRecord record;
  record.vehicle = std::string(kind);
  record.seed = seed;
  // The centre of the whole nominal vehicle, so removing a part does not move where it parks.
  record.parking_about = parts_bounds(vehicle.parts).centre().head<2>();

  for (const std::string& name : options.remove) {
    auto it = std::find_if(scene.parts.begin(), scene.parts.end(), [&](const Part& p) { return p.name == name; });
    if (it == scene.parts.end()) {
      std::vector<std::string> names;
      for (const Part& p : scene.parts) names.push_back(p.name);
      const std::string near = range::nearest_name(name, names);
      throw std::invalid_argument("remove = '" + name + "': scene '" + vehicle.name + "' has no part of that name." +
                                  (near.empty() ? "" : " Did you mean '" + near + "'?") + " Parts: " + join(names));
    }
    scene.parts.erase(it);
    record.removed.push_back(name);
  }
  if (scene.parts.empty()) throw std::invalid_argument("remove takes out every part of scene '" + vehicle.name + "'");

  Draw parking(seed, kParking, 0);
  record.parking_offset = {parking.symmetric(options.parking_offset), parking.symmetric(options.parking_offset)};
  record.parking_yaw_deg = parking.symmetric(options.parking_yaw_deg);
  const Eigen::Isometry3d parked = parking_transform(record);

  for (std::size_t k = 0; k < scene.trajectory.passes.size(); ++k) {
    Draw draw(seed, kPasses, k);
    PassPlan& p = scene.trajectory.passes[k];
    p.lateral_offset += draw.symmetric(options.lateral_offset);
    p.heading_deg += draw.symmetric(options.heading_deg);
    p.speed = draw.uniform(options.speed_min, options.speed_max);
  }

  if (options.object) {
    const ObjectRequest& request = *options.object;
    const std::vector<ObjectZone> zones = object_zones(scene);
    if (request.zone && std::find(zones.begin(), zones.end(), *request.zone) == zones.end()) {
      std::vector<std::string> names;
      for (ObjectZone z : zones) names.push_back(to_string(z));
      throw std::invalid_argument(std::string("zone = ") + to_string(*request.zone) + ": scene '" + vehicle.name +
                                  "' offers no such place. Zones it has: " + (names.empty() ? "none" : join(names)));
    }
    if (zones.empty()) throw std::invalid_argument("scene '" + vehicle.name + "' offers no place for an object");
    // The spot is drawn anew on every try; what is not requested (shape, size, zone) every
    // kTriesPerObject tries, so that every zone and size has its fair share unless it cannot
    // take the object, which then gives way to another after a fair chance.
    const Placer placer(scene, parked, record.parking_about);
    std::array<std::vector<std::size_t>, kZoneNames.size()> anchors_of;
    for (ObjectZone z : zones) anchors_of[static_cast<std::size_t>(z)] = zone_parts(scene, z);
    std::optional<superquadric::Parameters> placed;
    ObjectZone zone = ObjectZone::floor;
    ObjectShape shape = ObjectShape::box;
    ObjectSize size = ObjectSize::xs;
    for (int attempt = 0; attempt < kPlacementAttempts && !placed; ++attempt) {
      Draw kind_draw(seed, kObjectKind, static_cast<std::uint64_t>(attempt / kTriesPerObject));
      shape = request.shape.value_or(static_cast<ObjectShape>(kind_draw.index(kShapeNames.size())));
      size = request.size.value_or(static_cast<ObjectSize>(kind_draw.index(kSizeNames.size())));
      const double volume = volume_litres(size) * 1e-3;
      zone = request.zone.value_or(zones[kind_draw.index(zones.size())]);
      Draw draw(seed, kPlacement, static_cast<std::uint64_t>(attempt));
      const std::vector<std::size_t>& anchors = anchors_of[static_cast<std::size_t>(zone)];
      const std::size_t anchor = anchors[draw.index(anchors.size())];
      const superquadric::Parameters shape_params = object_shape(shape, volume, draw.uniform(0, 2 * std::numbers::pi), draw);
      placed = placer.try_place(zone, anchor, shape_params, draw);
    }
    if (!placed) {
      auto what = [](const auto& field, auto name) { return field ? std::string(name(*field)) : std::string("any"); };
      throw std::runtime_error("no place found for an object (shape " + what(request.shape, [](ObjectShape v) { return to_string(v); }) +
                               ", size " + what(request.size, [](ObjectSize v) { return to_string(v); }) + ", zone " +
                               what(request.zone, [](ObjectZone v) { return to_string(v); }) + ") under scene '" +
                               vehicle.name + "' (seed " + std::to_string(seed) + "): of " +
                               std::to_string(kPlacementAttempts) + " tries " + placer.rejections().describe());
    }
    Part object;
    std::uint16_t id = 0;
    for (const Part& p : vehicle.parts) id = std::max(id, p.id);
    if (id == 65535) throw std::invalid_argument("scene '" + vehicle.name + "' uses part id 65535: no id is left for the object");
    object.id = static_cast<std::uint16_t>(id + 1);
    object.name = std::string("foreign_") + to_string(shape);
    object.part_class = PartClass::foreign_object;
    object.kind = Part::Kind::superquadric;
    object.superquadric = *placed;
    scene.parts.push_back(object);
    record.foreign_object = GeneratedRecord::ForeignObject{object.id, to_string(shape), to_string(size), to_string(zone),
                                                           volume_litres(size)};
  }

  for (Part& part : scene.parts) transform_part(part, parked);
  cover(scene, options.coverage_margin);
  scene.generated = record;
  return scene;
}

}  // namespace sfc::sim
