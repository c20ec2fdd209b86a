// console: a comms plugin that reports to standard output, one line per frame. It is the
// collection point of a brick on a bench (and of the demo brick): what arrived, from where, and
// the figures that matter for its type. Health frames print one line per module; alarm frames one
// line each (level, kind, value and unit, location, message), never thinned by `every`.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <string>

#include "sfc/plugin.hpp"

namespace {

std::string summary(const sfc::Frame& f) {
  char buf[256];
  switch (f.type()) {
    case SFC_FRAME_SIGNAL_1D: {
      auto s = f.signal_1d();
      double lo = INFINITY, hi = -INFINITY, sum = 0;
      for (double v : s.samples()) lo = std::min(lo, v), hi = std::max(hi, v), sum += v;
      std::snprintf(buf, sizeof buf, "%" PRIu64 " samples @ %.6g Hz, mean %.4g, min %.4g, max %.4g %.*s",
                    s.count(), s.sample_rate_hz(), s.count() ? sum / s.count() : 0.0, lo, hi,
                    static_cast<int>(s.unit().size()), s.unit().data());
      return buf;
    }
    case SFC_FRAME_RANGE_PROFILE: {
      auto p = f.range_profile();
      size_t valid = std::count_if(p.range().begin(), p.range().end(), [&](uint16_t r) { return r != p.no_measurement(); });
      std::snprintf(buf, sizeof buf, "profile %u: %zu of %u columns measured", p.profile_index(), valid, p.columns());
      return buf;
    }
    case SFC_FRAME_RANGE_IMAGE: {
      auto r = f.range_image();
      size_t valid = std::count_if(r.range().begin(), r.range().end(), [&](uint16_t v) { return v != r.no_measurement(); });
      std::snprintf(buf, sizeof buf, "%ux%u range image, %zu pixels measured", r.width(), r.height(), valid);
      return buf;
    }
    case SFC_FRAME_POINT_CLOUD:
      std::snprintf(buf, sizeof buf, "%" PRIu64 " points", f.point_cloud().count());
      return buf;
    case SFC_FRAME_MESH:
    case SFC_FRAME_LABELED_MESH: {
      auto m = f.mesh();
      std::snprintf(buf, sizeof buf, "%" PRIu64 " vertices, %" PRIu64 " triangles", m.vertex_count(), m.triangle_count());
      return buf;
    }
    case SFC_FRAME_SUPERQUADRIC_SET: {
      const auto set = f.superquadric_set();
      std::string s = std::to_string(set.parts().size()) + " parts:";
      if (const sfc_model_summary* m = set.summary()) {
        std::snprintf(buf, sizeof buf, " (%u passes, coverage %.0f %%, registration %.2f mm, %u points unexplained)",
                      m->passes, 100 * m->coverage, 1e3 * m->registration_rms, m->unexplained_points);
        s = std::to_string(set.parts().size()) + " parts" + buf + ":";
      }
      for (size_t i = 0; i < set.parts().size(); ++i) {
        const auto& p = set.parts()[i];
        const char* kind = p.primitive == SFC_PRIMITIVE_PLANAR_PATCH ? "patch" : "superquadric";
        std::snprintf(buf, sizeof buf, " [label %d %s, %u points, size %.3g %.3g %.3g, eps %.2g %.2g, residual %.3g m",
                      p.label, kind, p.point_count, p.params[0], p.params[1], p.params[2], p.params[3], p.params[4],
                      p.residual_mean);
        s += buf;
        if (i < set.details().size()) {
          std::snprintf(buf, sizeof buf, ", seen %.0f %%", 100 * set.details()[i].seen_fraction);
          s += buf;
        }
        s += "]";
      }
      return s;
    }
    case SFC_FRAME_ENCODED_REPORT: {
      auto e = f.encoded_report();
      std::snprintf(buf, sizeof buf, "%zu bytes of %.*s", e.data().size(), static_cast<int>(e.content_type().size()),
                    e.content_type().data());
      return buf;
    }
    case SFC_FRAME_ALARM: {
      auto a = f.alarm();
      static const char* const levels[] = {"INFO", "WARNING", "ALARM", "CRITICAL"};
      const char* level = a.level() >= 0 && a.level() <= SFC_ALARM_CRITICAL ? levels[a.level()] : "LEVEL?";
      const auto& at = a.location().position;
      char line[512];  // the message is at most 255 characters
      std::snprintf(line, sizeof line, "%s %.*s %.4g %.*s at (%.3f, %.3f, %.3f): %.*s", level,
                    static_cast<int>(a.kind().size()), a.kind().data(), a.value(), static_cast<int>(a.unit().size()),
                    a.unit().data(), at[0], at[1], at[2], static_cast<int>(a.message().size()), a.message().data());
      return line;
    }
    default:
      return std::to_string(f.payload().size()) + " payload bytes";
  }
}

class Console : public sfc::Module {
 public:
  Console(sfc::Host& host, const nlohmann::json& c) : Module(host), every_(c.at("every")) {}

  void process(uint32_t input, const sfc::Frame& f) override {
    if (input == 1 || f.type() == SFC_FRAME_HEALTH) return print_health(f);
    if (f.type() != SFC_FRAME_ALARM && ++seen_ % every_ != 0) return;  // an alarm always prints
    std::string inspection;
    if (f.inspection_id() != 0)
      inspection = " inspection " + std::to_string(f.inspection_id()) + " pass " + std::to_string(f.pass_index()) +
                   ((f.inspection_flags() & SFC_PROVISIONAL) ? " (provisional)"
                    : f.ends_inspection()                     ? " (final)"
                                                              : "");
    std::printf("[%.*s] %.*s #%" PRIu64 "%s %s: %s\n", static_cast<int>(f.brick_id().size()), f.brick_id().data(),
                static_cast<int>(f.source().size()), f.source().data(), f.sequence(), inspection.c_str(),
                sfc::layout::type_name(f.type()), summary(f).c_str());
    std::fflush(stdout);
  }

 private:
  void print_health(const sfc::Frame& f) {
    auto h = f.health();
    for (const auto& m : h.modules())
      std::printf("[%.*s] health %s (%s): %s, in %" PRIu64 ", out %" PRIu64 ", drops %" PRIu64 ", errors %" PRIu64
                  ", restarts %" PRIu64 ", queue %u/%u, latency %.1f us%s%s\n",
                  static_cast<int>(f.brick_id().size()), f.brick_id().data(), m.module, m.plugin, m.state, m.frames_in,
                  m.frames_out, m.drops, m.errors, m.restarts, m.queue_depth, m.queue_capacity, m.latency_mean_us,
                  m.last_error[0] ? ", last error: " : "", m.last_error);
    std::fflush(stdout);
  }

  uint64_t every_, seen_ = 0;
};

constexpr sfc_port inputs[] = {{"frames", SFC_FRAME_ANY, "frames to print, any type (alarms readably)"},
                               {"health", SFC_FRAME_HEALTH, "brick health to print"}};

}  // namespace

SFC_PLUGIN(Console, "console", "1.0.0", "prints a line per frame to standard output", SFC_KIND_COMMS, inputs,
           sfc::no_ports, R"({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "every": {"type": "integer", "minimum": 1, "default": 1, "description": "print every Nth data frame"}
  }
})");
